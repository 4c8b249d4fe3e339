#!/usr/bin/env bash
# Node.js (>= 18, for node:test) and the engines' npm packages the engine
# tests run (three, @babylonjs/core, @babylonjs/loaders, filament,
# playwright-core; versions pinned in tests/engines/package.json and
# package-lock.json).
set -euo pipefail
cd "$(dirname "$0")/../.."
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ] && ! command -v sudo >/dev/null; then
    echo "sh9 setup: node and npm are missing (run as root: apt-get install -y nodejs npm)" >&2
    exit 1
  fi
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq nodejs npm >/dev/null
fi
major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$major" -lt 18 ]; then
  echo "sh9 setup: node $(node --version) is too old for the engine tests (need >= 18 for node:test)" >&2
  exit 1
fi
cd tests/engines
# Reinstall only when the lock changed (npm ci wipes node_modules).
stamp=node_modules/.sh9-lock-sha
want=$(sha256sum package-lock.json | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ] || [ ! -d node_modules/three ] || [ ! -d node_modules/@babylonjs/core ] || [ ! -d node_modules/@babylonjs/loaders ] || [ ! -d node_modules/filament ]; then
  npm ci --no-audit --no-fund --loglevel=error
  echo "$want" > "$stamp"
fi
