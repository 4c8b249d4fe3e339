#!/usr/bin/env bash
# Builds the browser viewer into web/dist/: the sh9 core to wasm
# (crates/sh9-wasm, wasm32-unknown-unknown, release), its JS bindings
# (wasm-bindgen --target web into web/src/wasm/pkg/), then the type check
# and the Vite build, then the hash of the sources it was built from into
# web/dist/SOURCES.sha256 (scripts/web-sources.sh). web/dist/ is committed
# (see the README, "Browser viewer"): commit it after running this. Needs
# what `SH9_BUILD_WEB=1 bash scripts/setup.d/40-web.sh` installs. After it,
# rebuild sh9 (cargo build -p sh9-cli) to embed the page.
set -euo pipefail
cd "$(dirname "$0")/.."
. "$HOME/.cargo/env" 2>/dev/null || true
target_dir="${CARGO_TARGET_DIR:-target}"
cargo build -q --release -p sh9-wasm --lib --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir web/src/wasm/pkg --out-name sh9_wasm \
  "$target_dir/wasm32-unknown-unknown/release/sh9_wasm.wasm"
cd web
npx --no-install tsc --noEmit
npx --no-install vite build --logLevel warn
cd ..
bash scripts/web-sources.sh > web/dist/SOURCES.sha256
echo "web/dist: $(du -sh web/dist | cut -f1) ($(ls web/dist/assets | wc -l) assets), sources $(cat web/dist/SOURCES.sha256)" >&2
