#!/usr/bin/env bash
# The viewer page in web/dist/ is committed, built (web/build.sh) from the
# files listed here; this prints one SHA-256 over all of them (their paths and
# contents), which web/build.sh writes to web/dist/SOURCES.sha256 and
# `--check` compares with it.
#
#   bash scripts/web-sources.sh           # the hash of the current sources
#   bash scripts/web-sources.sh --check   # exit 1 when web/dist is stale
#
# The inputs: the page's own files (web/, less its tests, its build output
# and the generated wasm bindings), the Rust crates compiled into its wasm
# (crates/sh9-wasm and what it links: sh9, sh9-io, sh9-export, with the
# embedded map in assets/), and the renderer's WGSL the page imports.
# Cargo.lock is left out on purpose: it changes with every dependency any
# crate of the workspace adds, which would mark the page stale with no change
# to it; the wasm's own dependencies are pinned in crates/sh9-wasm/Cargo.toml.
set -euo pipefail
cd "$(dirname "$0")/.."
inputs=(web/index.html web/package.json web/package-lock.json web/tsconfig.json
        web/vite.config.ts web/build.sh web/src web/public
        crates/sh9-wasm crates/sh9 crates/sh9-io crates/sh9-export assets
        crates/sh9-render/src/shaders/sh9.wgsl crates/sh9-render/src/shaders/project.wgsl)
hash="$(for p in "${inputs[@]}"; do
          [ -e "$p" ] && find "$p" -type f ! -path 'web/src/wasm/pkg/*' ! -path '*/tests/*' \
            ! -path '*/benches/*' ! -path '*/examples/*' ! -name '*.md'
        done | LC_ALL=C sort | xargs -d '\n' sha256sum | sha256sum | cut -d' ' -f1)"
if [ "${1:-}" = --check ]; then
  have="$(cat web/dist/SOURCES.sha256 2>/dev/null || echo none)"
  if [ "$have" != "$hash" ]; then
    echo "web/dist is stale: built from sources $have, the sources are now $hash. Rebuild and commit it: SH9_BUILD_WEB=1 bash scripts/setup.d/40-web.sh (installs the tools, runs web/build.sh) && git add web/dist" >&2
    exit 1
  fi
  echo "web/dist is current with its sources ($hash)" >&2
  exit 0
fi
echo "$hash"
