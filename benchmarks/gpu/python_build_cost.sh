#!/usr/bin/env bash
# What the Python crate's `gpu` feature (sh9.gpu_project, issue #13) costs
# CI: the release build of the extension that scripts/setup.d/20-python.sh
# makes (`maturin build --release`), from an empty target directory, without
# the feature and with it, one after the other. Prints one Markdown section:
# wall time, CPU time (user + sys, less sensitive to other load than the
# wall time), peak memory, packages compiled and the wheel's size.
#
# Needs the venv of scripts/setup.d/20-python.sh (.venv/bin/maturin). Two
# clean release builds: about 3 minutes on an idle 2-core machine, much
# longer under load (the CPU times are what to compare then).
#
#   bash benchmarks/gpu/python_build_cost.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
repo="$PWD"
. "$HOME/.cargo/env" 2>/dev/null || true
if [ ! -x .venv/bin/maturin ]; then
  echo "python_build_cost: .venv/bin/maturin is missing; run bash scripts/setup.d/20-python.sh" >&2
  exit 1
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/sh9-pybuild.XXXXXX")"
trap 'rm -rf "$work"' EXIT
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
# Fetch once so that neither build downloads anything.
cargo fetch -q --manifest-path python/Cargo.toml

# build NAME FEATURES: one clean release build into $work/NAME.
build() {
  local name="$1" features="$2"
  CARGO_TARGET_DIR="$work/$name" PATH="$repo/.venv/bin:$PATH" \
    /usr/bin/time -f '%e %U %S %M' -o "$work/$name.time" \
    nice -n 19 .venv/bin/maturin build --release --quiet -m python/Cargo.toml \
    --features "$features" --interpreter .venv/bin/python --out "$work/$name-whl" \
    > "$work/$name.log" 2>&1 || { tail -20 "$work/$name.log" >&2; exit 1; }
}
# packages NAME FEATURES: the packages the build compiles (normal and build
# dependencies of the extension, each name-version once).
packages() {
  cargo tree -q --manifest-path python/Cargo.toml -e normal,build --prefix none \
    --features "$2" | sed 's/ (\*)$//; s/ (proc-macro)//' | awk '{print $1, $2}' | sort -u | wc -l
}

build light extension-module
build gpu extension-module,gpu
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"

row() {
  local name="$1" features="$2" e u s m whl
  read -r e u s m < "$work/$name.time"
  whl="$(du -k "$work/$name-whl"/*.whl | cut -f1)"
  printf '| `%s` | %s | %.0f | %.0f | %.0f | %d | %d |\n' "$features" "$(packages "$name" "$features")" \
    "$e" "$(echo "$u + $s" | bc -l)" "$(echo "($u + $s) / 2" | bc -l)" "$((m / 1024))" "$whl"
}
echo "### The Python extension's build with and without \`gpu\` (issue 13)"
echo
echo "\`bash benchmarks/gpu/python_build_cost.sh\`: \`maturin build --release\` of"
echo "python/ from an empty target directory, as scripts/setup.d/20-python.sh"
echo "runs it in CI; $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//');"
echo "load average $load_before before, $load_after after; nice -n 19."
echo
echo '| features | packages | wall s | CPU s (user+sys) | CPU s / 2 | peak MB | wheel KiB |'
echo '|---|---|---|---|---|---|---|'
row light extension-module
row gpu extension-module,gpu
read -r el ul sl _ < "$work/light.time"
read -r eg ug sg _ < "$work/gpu.time"
echo
printf 'The feature adds %.0f s of wall time here and %.0f s of CPU time (%.2fx the light build'"'"'s CPU); on an idle 2-core runner the added wall time is about the added CPU time / 2 = %.0f s.\n' \
  "$(echo "$eg - $el" | bc -l)" "$(echo "$ug + $sg - $ul - $sl" | bc -l)" \
  "$(echo "($ug + $sg) / ($ul + $sl)" | bc -l)" "$(echo "($ug + $sg - $ul - $sl) / 2" | bc -l)"
