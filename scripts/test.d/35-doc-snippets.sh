#!/usr/bin/env bash
# The shell blocks of README.md, BENCHMARKS.md, RESULTS.md and docs/*.md run
# as written (scripts/doc-snippets.py says how, and how a block that cannot
# run here is marked), with the shared debug sh9 (scripts/debug-bin.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
SH9="$(bash scripts/debug-bin.sh)"
timeout 900 python3 scripts/doc-snippets.py "$SH9"
