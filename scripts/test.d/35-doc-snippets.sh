#!/usr/bin/env bash
# The shell and Python blocks of README.md, BENCHMARKS.md, RESULTS.md and
# docs/*.md run as written (scripts/doc-snippets.py says how, and how a block
# that cannot run here is marked), with the shared debug sh9
# (scripts/debug-bin.sh) and the Python bindings of .venv
# (scripts/setup.d/20-python.sh). README.md's Python blocks run against the
# wheel in 25-wheel.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
SH9="$(bash scripts/debug-bin.sh)"
# Absolute: the blocks run in a scratch folder, where a relative path to the
# venv would not resolve.
PY="${SH9_DOC_PYTHON:-$PWD/.venv/bin/python}"
if ! "$PY" -c 'import sh9, numpy' >/dev/null 2>&1; then
  echo "35-doc-snippets: $PY cannot import sh9 and numpy; run scripts/setup.d/20-python.sh" >&2
  exit 1
fi
timeout 900 python3 scripts/doc-snippets.py "$SH9" "$PY"
