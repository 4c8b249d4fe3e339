#!/usr/bin/env bash
# The browser viewer (web/, served by `sh9 view`): Node.js >= 20.19 (Vite 7),
# Debian's chromium for the browser tests and the page's npm packages (npm
# ci) -- what the page's tests need.
#
# The built page, web/dist/, is committed (the README says why), so neither
# the quick start nor the tests build it. Only to rebuild it after changing
# its sources (scripts/web-sources.sh lists them; test.d/05-web-current.sh
# fails until it is rebuilt), run this with SH9_BUILD_WEB=1: it also installs
# the wasm32 Rust target and the wasm-bindgen CLI at the version
# crates/sh9-wasm pins, and runs web/build.sh. The page is also built when
# web/dist/index.html is missing. Idempotent: each step is skipped when done.
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
apt_install() {
  if [ -n "$SUDO" ] && ! command -v sudo >/dev/null; then
    echo "sh9 setup: missing Debian packages: $* (run as root: apt-get install -y $*)" >&2
    exit 1
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "$@" >/dev/null
}

# 1. Node.js (Vite 7 needs >= 20.19) and npm.
node_ok() {
  command -v node >/dev/null && command -v npm >/dev/null &&
    node -e 'const [a,b]=process.versions.node.split(".").map(Number);process.exit(a>20||(a===20&&b>=19)?0:1)'
}
if ! node_ok; then
  apt_install nodejs npm || true
fi
if ! node_ok; then
  echo "sh9 setup: Node.js >= 20.19 with npm is needed for the viewer (found: $(node --version 2>/dev/null || echo none)); install it from your distribution or nodejs.org" >&2
  exit 1
fi

# 2. Chromium for the browser tests (driven by playwright-core, never a
#    downloaded browser).
if [ ! -x /usr/bin/chromium ]; then
  echo "installing Debian's chromium (browser tests)" >&2
  apt_install chromium
fi

# 3. npm packages, reinstalled only when the lock file changed.
stamp=web/node_modules/.sh9-lock-stamp
lock_sum="$(sha256sum web/package-lock.json | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$lock_sum" ]; then
  echo "npm ci in web/" >&2
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > "$stamp"
fi

# 4. The page itself (wasm + bindings + Vite) into web/dist/, only when
#    asked or missing; first the wasm toolchain.
build_web="${SH9_BUILD_WEB:-0}"
[ -f web/dist/index.html ] || build_web=1
if [ "$build_web" = 1 ]; then
  # Rust target for the page's core.
  if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
    echo "installing the wasm32-unknown-unknown Rust target" >&2
    rustup target add wasm32-unknown-unknown
  fi

  # wasm-bindgen CLI, exactly the version the crate pins (=0.2.x).
  wb_version="$(sed -n 's/^wasm-bindgen = "=\([0-9.]*\)".*/\1/p' crates/sh9-wasm/Cargo.toml)"
  if [ -z "$wb_version" ]; then
    echo "sh9 setup: cannot read the pinned wasm-bindgen version from crates/sh9-wasm/Cargo.toml" >&2
    exit 1
  fi
  if ! wasm-bindgen --version 2>/dev/null | grep -q " $wb_version\$"; then
    echo "installing wasm-bindgen-cli $wb_version (a few minutes)" >&2
    cargo install -q wasm-bindgen-cli --version "$wb_version" --locked 2>/dev/null \
      || cargo install -q wasm-bindgen-cli --version "$wb_version" --force
  fi

  bash web/build.sh
fi
