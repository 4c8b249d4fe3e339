#!/usr/bin/env bash
# sh9's exports read by three.js and Babylon.js's own code, a glTF by
# Babylon's glTF loader, and drawn by three.js's, Babylon.js's and
# Filament's renderers in headless Chromium (Node test runner).
# Fails loudly when node or the packages are missing (run scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
if ! command -v node >/dev/null 2>&1; then
  echo "30-engines: node not found; run scripts/setup.sh (setup.d/30-node-engines.sh)" >&2
  exit 1
fi
for pkg in three @babylonjs/core @babylonjs/loaders filament playwright-core; do
  if [ ! -f "tests/engines/node_modules/$pkg/package.json" ]; then
    echo "30-engines: npm package $pkg missing in tests/engines; run scripts/setup.sh" >&2
    exit 1
  fi
done
SH9_BIN="$(bash scripts/debug-bin.sh)"
export SH9_BIN
cd tests/engines
node --test
