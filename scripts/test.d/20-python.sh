#!/usr/bin/env bash
# Python bindings: (re)installs the package when its sources changed
# (scripts/setup.d/20-python.sh, a no-op when up to date), takes the shared
# debug CLI (scripts/debug-bin.sh) for the parity tests, runs pytest on python/tests. pytest's exit 5 (no
# test collected) is a failure.
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
bash scripts/setup.d/20-python.sh
SH9_CLI="$(bash scripts/debug-bin.sh)"
export SH9_CLI
set +e
.venv/bin/python -m pytest python/tests -q -p no:cacheprovider
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "20-python: pytest collected no tests" >&2
  exit 1
fi
exit "$rc"
