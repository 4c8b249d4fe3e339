#!/usr/bin/env bash
# The light binary (sh9-cli --no-default-features, no GPU stack) must compile
# every shared dependency with the same features as the full binary, so that
# scripts/quickstart.sh's second build (the full one) reuses its artifacts.
# Compares the resolved features of both builds (`cargo tree`, no compiling)
# and names any dependency that differs; the fix is a feature pin in
# crates/sh9-cli/Cargo.toml. sh9-io differs on purpose: the light build
# leaves out its PNG/JPEG/EXR codecs (features `ldr`, `exr`), so the full
# build recompiles sh9-io and what depends on it (sh9-export does not).
set -euo pipefail
cd "$(dirname "$0")/.."
. "$HOME/.cargo/env" 2>/dev/null || true
tree() {
  cargo tree -q -p sh9-cli -e normal,build --prefix none -f '{p}|{f}' "$@" | sed 's/ (\*)$//' | LC_ALL=C sort -u
}
light="$(tree --no-default-features)"
full="$(tree)"
diff="$(LC_ALL=C join -t'|' <(echo "$light") <(echo "$full") | awk -F'|' '$2 != $3 && $1 !~ /^sh9-(cli|io) /')"
if [ -n "$diff" ]; then
  echo "check-light-build: these dependencies are built with other features in the light binary (light | full); pin them in crates/sh9-cli/Cargo.toml:" >&2
  echo "$diff" >&2
  exit 1
fi
echo "check-light-build: the light and full sh9 builds share every dependency's features" >&2
