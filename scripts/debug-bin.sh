#!/usr/bin/env bash
# Prints the absolute path of the debug `sh9` the test parts share, after
# making sure it is built -- by the same command as test.d/10-rust.sh
# (`cargo test --workspace`, here with --no-run), so that after that part it
# is a no-op and never rebuilds sh9 or its dependencies with a different
# feature set. Progress on stderr, the path alone on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
. "$HOME/.cargo/env" 2>/dev/null || true
cargo test -q --workspace --no-run >&2
target="${CARGO_TARGET_DIR:-target}"
bin="$(cd "$target/debug" && pwd)/sh9"
if [ ! -x "$bin" ]; then
  echo "debug-bin: $bin was not built by cargo test --workspace --no-run" >&2
  exit 1
fi
# A light build (--no-default-features) left at the same path by hand would
# lack `sh9 render`: say so instead of failing later.
if "$bin" render --help 2>/dev/null | grep -q 'not in this light build'; then
  echo "debug-bin: $bin is a light build without the gpu feature; rebuild it: cargo build -p sh9-cli" >&2
  exit 1
fi
echo "$bin"
