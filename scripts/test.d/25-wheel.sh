#!/usr/bin/env bash
# The Python package as a user installs it: the abi3 wheel that
# `maturin build --release` made (scripts/setup.d/20-python.sh, in .whl/)
# goes into a fresh virtual environment holding only numpy, and the Python
# examples of README.md and python/README.md run there as written, beside
# copies of the shared probes they name. No source tree on sys.path: the
# examples run from a temporary folder.
set -euo pipefail
cd "$(dirname "$0")/../.."
repo="$PWD"
py="${SH9_PYTHON:-python3}"
bash scripts/setup.d/20-python.sh

wheels=("$repo"/.whl/sh9-*.whl)
if [ "${#wheels[@]}" -ne 1 ] || [ ! -f "${wheels[0]}" ]; then
  echo "25-wheel: expected one wheel in .whl/ (scripts/setup.d/20-python.sh builds it), found: ${wheels[*]}" >&2
  exit 1
fi
wheel="${wheels[0]}"
# One wheel for every CPython >= 3.9 (pyo3's abi3-py39 feature).
case "$(basename "$wheel")" in
  *-cp39-abi3-*.whl) ;;
  *) echo "25-wheel: $(basename "$wheel") is not a cp39-abi3 wheel" >&2; exit 1 ;;
esac

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$py" -m venv "$tmp/venv"
"$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check "numpy>=1.21"
# --no-index: the wheel must need nothing but numpy.
"$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check --no-index "$wheel"
extra="$("$tmp/venv/bin/python" -m pip list --format=freeze --disable-pip-version-check \
  | grep -viE '^(numpy|sh9|pip|setuptools|wheel)==' || true)"
if [ -n "$extra" ]; then
  echo "25-wheel: the fresh venv holds more than numpy and sh9: $extra" >&2
  exit 1
fi

# The probes the examples name, by file name, in the examples' folder.
mkdir "$tmp/run"
for f in ../shared/probes/angular/grace_probe.hdr ../shared/probes/cross/stpeters_cross.hdr; do
  cp "$f" "$tmp/run/"
done
n=0
for doc in README.md python/README.md; do
  # Each ```python block of the document, in order, into one script.
  "$py" - "$repo/$doc" "$tmp/run/example_$n.py" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
blocks = re.findall(r"^```python\n(.*?)^```", text, re.S | re.M)
if not blocks:
    sys.exit(f"25-wheel: {sys.argv[1]} has no python example")
open(sys.argv[2], "w", encoding="utf-8").write("\n".join(blocks))
PY
  echo "25-wheel: running the Python examples of $doc with the installed wheel" >&2
  if ! (cd "$tmp/run" && "$tmp/venv/bin/python" -I "example_$n.py"); then
    echo "25-wheel: the Python example of $doc failed with the wheel $(basename "$wheel")" >&2
    exit 1
  fi
  n=$((n + 1))
done
echo "25-wheel: $(basename "$wheel") installs beside numpy alone and runs the README examples" >&2
