#!/usr/bin/env bash
# Python bindings: a virtual environment at .venv (gitignored) with maturin,
# numpy, scipy (the independent projection of test_bands.py), pytest,
# dask[distributed] and mypy (for the typing test) from PyPI,
# and the sh9 wheel, built once by `maturin build --release` into .whl/
# (the abi3 wheel a user installs: the README's second install command) and
# installed into .venv. test.d/25-wheel.sh installs the same file into a
# fresh venv, so the wheel is built once per change, not once per use.
# (`pip install ./python`, the README's first command, runs the same
# maturin build through pip.)
#
# Idempotent: the venv and its tools are reused when they import; the sh9
# wheel is rebuilt only when a file it is built from has changed (a hash of
# python/, the Rust crates it links and the workspace manifests is kept in
# .venv/sh9-build.sha256). SH9_PYTHON picks the interpreter (default python3,
# which must be 3.9 or newer).
set -euo pipefail
cd "$(dirname "$0")/../.."
repo="$PWD"
venv="$repo/.venv"
. "$HOME/.cargo/env" 2>/dev/null || true

py="${SH9_PYTHON:-python3}"
if ! command -v "$py" >/dev/null 2>&1; then
  echo "sh9 setup (python): '$py' not found; install Python 3.9+ (apt-get install -y python3 python3-venv) or set SH9_PYTHON" >&2
  exit 1
fi
if ! "$py" -c 'import sys; sys.exit(sys.version_info < (3, 9))'; then
  echo "sh9 setup (python): $("$py" --version 2>&1) is too old; sh9 needs Python 3.9 or newer (set SH9_PYTHON)" >&2
  exit 1
fi

if ! "$venv/bin/python" -c 'import sys' >/dev/null 2>&1; then
  echo "creating the virtual environment $venv" >&2
  rm -rf "$venv"
  if ! "$py" -m venv "$venv"; then
    echo "sh9 setup (python): '$py -m venv' failed; on Debian: apt-get install -y python3-venv" >&2
    exit 1
  fi
fi

if ! "$venv/bin/python" -c 'import numpy, scipy, pytest, distributed, mypy' >/dev/null 2>&1 \
   || ! "$venv/bin/maturin" --version >/dev/null 2>&1; then
  echo "installing maturin, numpy, scipy, pytest, dask[distributed], mypy into $venv" >&2
  "$venv/bin/python" -m pip install -q --upgrade pip
  "$venv/bin/python" -m pip install -q "maturin>=1.5,<2" "numpy>=1.21" "scipy>=1.7" "pytest>=7" "dask[distributed]>=2023.1" "mypy>=1.5"
fi

# Everything the wheel is built from.
# The dev/CI build turns on the Python crate's `gpu` feature (sh9.gpu_project
# on sh9-render's projector; python/README.md gives its cost in build time
# and wheel size); SH9_PY_GPU=0 builds the light wheel a plain pip install
# from source makes.
py_features="extension-module,gpu"
[ "${SH9_PY_GPU:-1}" = 0 ] && py_features="extension-module"
inputs=(Cargo.toml Cargo.lock assets python/Cargo.toml python/pyproject.toml python/README.md
        python/src python/sh9 crates/sh9 crates/sh9-io crates/sh9-export crates/sh9-render)
stamp="$venv/sh9-build.sha256"
hash="$(for p in "${inputs[@]}"; do [ -e "$p" ] && find "$p" -type f ! -name '*.pyc' ! -path '*/__pycache__/*' ! -path '*/tests/*'; done \
        | LC_ALL=C sort | xargs -d '\n' sha256sum | { cat; echo "features=$py_features"; } | sha256sum | cut -d' ' -f1)"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$hash" ] && "$venv/bin/python" -c 'import sh9' >/dev/null 2>&1; then
  exit 0
fi

if ! command -v cargo >/dev/null 2>&1; then
  echo "sh9 setup (python): cargo not found (scripts/setup.d/00-rust.sh installs it)" >&2
  exit 1
fi
echo "building the sh9 wheel (maturin build --release, into .whl/) and installing it into $venv" >&2
# Its own target dir: the extension is a release build with pyo3's
# extension-module feature, which shares nothing with the debug workspace.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$repo/target-py}"
rm -rf "$repo/.whl"
PATH="$venv/bin:$PATH" "$venv/bin/maturin" build --release --quiet -m python/Cargo.toml \
  ${py_features:+--features "$py_features"} \
  --interpreter "$venv/bin/python" --out "$repo/.whl" >&2
wheels=("$repo"/.whl/sh9-*.whl)
if [ "${#wheels[@]}" -ne 1 ] || [ ! -f "${wheels[0]}" ]; then
  echo "sh9 setup (python): expected one wheel in .whl/, found: ${wheels[*]}" >&2
  exit 1
fi
"$venv/bin/python" -m pip install -q --force-reinstall --no-deps "${wheels[0]}"
"$venv/bin/python" -c 'import sh9' || { echo "sh9 setup (python): the installed package does not import" >&2; exit 1; }
echo "$hash" > "$stamp"
