#!/usr/bin/env bash
# The browser viewer: unit tests of the page's TypeScript (vitest), then the
# page in Debian's chromium (headless, WebGPU and WebGL2 on SwiftShader)
# served by `sh9 view` on loopback (node's test runner + playwright-core).
# Screenshots go to web/test-artifacts/. Needs scripts/setup.d/40-web.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
if [ ! -f web/dist/index.html ]; then
  echo "40-browser: web/dist/ is missing; run bash scripts/setup.d/40-web.sh first" >&2
  exit 1
fi
# The shared debug sh9 (scripts/debug-bin.sh); it embeds web/dist.
SH9_BIN="$(bash scripts/debug-bin.sh)"
export SH9_BIN
cd web
rm -rf test-artifacts && mkdir -p test-artifacts
npx --no-install vitest run
timeout 600 node --test --test-concurrency=1 --test-reporter=spec test/browser/viewer.test.mjs
