#!/usr/bin/env bash
# The committed viewer page (web/dist/, embedded in sh9 for `sh9 view`) was
# built from the sources as they are now: the hash of its inputs
# (scripts/web-sources.sh) equals the one web/build.sh wrote beside it.
# A change to the page, its wasm crates or the WGSL it imports fails here
# until the page is rebuilt and committed.
set -euo pipefail
cd "$(dirname "$0")/../.."
for f in web/dist/index.html web/dist/SOURCES.sha256; do
  if ! git ls-files --error-unmatch "$f" >/dev/null 2>&1; then
    echo "05-web-current: $f is not committed (web/dist is kept in the repository: bash web/build.sh && git add web/dist)" >&2
    exit 1
  fi
done
bash scripts/web-sources.sh --check
