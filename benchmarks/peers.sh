#!/usr/bin/env bash
# Issue 12 item 5: the peers side by side, in one run. `sh9 coeffs` against
# Babylon.js's own path (its .hdr decode and PanoramaToCubeMapTools, then
# CubeMapToSphericalPolynomialTools; benchmarks/peers/babylon_coeffs.mjs)
# and a vectorised numpy projection (benchmarks/python/project_numpy.py) on
# the same maps: a 1k latlong, the same box-resampled to 4096x2048, and a
# vertical cross. Then the brute force against numpy (benchmarks/brute.sh).
# Whole processes, interleaved; minima and medians. cmft is not installable
# here: its figures in BENCHMARKS.md are from an earlier session.
# Usage: bash benchmarks/peers.sh   (RUNS=N; SKIP_BRUTE=1 for the first part
# only; needs .venv with numpy and tests/engines/node_modules; prints Markdown)
source "$(dirname "$0")/common.sh"
RUNS="${RUNS:-3}"
PY="${PYTHON:-$ROOT/.venv/bin/python}"
BAB="$ROOT/benchmarks/peers/babylon_coeffs.mjs"
NPP="$ROOT/benchmarks/python/project_numpy.py"
[ -d "$ROOT/tests/engines/node_modules/@babylonjs/core" ] || bash "$ROOT/scripts/setup.d/30-node-engines.sh" >&2
build_release
LAT1="$SHARED/probes/polyhaven/royal_esplanade_1k.hdr"
CROSS="$SHARED/probes/cross/grace_cross.hdr"
LAT4="$WORK/lat4k.hdr"
"$SH9" bench --files "$LAT1" --resample "$LAT4" --size 4096x2048 >&2
"$SH9" bench --files "$LAT1" --resample "$WORK/lat1.pfm" --size 1024x512 >&2
"$SH9" bench --files "$LAT4" --resample "$WORK/lat4.pfm" --size 4096x2048 >&2
"$SH9" bench --files "$CROSS" --resample "$WORK/cross.pfm" --size 768x1024 >&2
# label, .hdr file, .pfm for numpy, layout, Babylon's cube face edge
CASES=("l1 $LAT1 lat1 latlong 256" "l4 $LAT4 lat4 latlong 1024" "x $CROSS cross vcross 256")
# inner LABEL KEY CMD...: runs CMD (timed whole as LABEL) and appends the
# value of KEY in its JSON line, in seconds, to $WORK/LABEL_in.t
inner() {
    local label="$1" key="$2"; shift 2
    local t0 t1
    t0=$(now)
    "$@" > "$WORK/out.json" 2> /dev/null
    t1=$(now)
    echo "$t1 - $t0" | bc -l >> "$WORK/$label.t"
    "$PY" -c "import json; v=json.load(open('$WORK/out.json'))['$key']; v=v[0] if isinstance(v, list) else v; print(v / 1000 if '$key'.endswith('_ms') else v)" >> "$WORK/${label}_in.t"
}
BEFORE=$(load_avg)
for _ in $(seq "$RUNS"); do
    for c in "${CASES[@]}"; do
        set -- $c
        time_cmd "sh9_$1" "$SH9" coeffs "$2"
        inner "bab_$1" project_ms node "$BAB" "$2" "$([ "$4" = latlong ] && echo latlong || echo cross)" "$5"
        inner "np_$1" product_s "$PY" "$NPP" "$WORK/$3.pfm" "$4"
    done
done
AFTER=$(load_avg)
row() {
    echo "| $2 | $(stats "sh9_$1") | $(stats "bab_$1") | $(stats "bab_$1_in") | $(stats "np_$1") | $(stats "np_$1_in") | $(ratio "bab_$1" "sh9_$1") | $(ratio "np_$1" "sh9_$1") | $(ratio "np_$1_in" "sh9_$1") |"
}
cat <<MD
### The peers side by side (issue 12 item 5)

\`bash benchmarks/peers.sh\` (RUNS=$RUNS interleaved runs of each command, whole
processes; $(machine); load average $BEFORE before, $AFTER after; node
$(node --version), Babylon.js $(node -p "require('$ROOT/tests/engines/node_modules/@babylonjs/core/package.json').version"),
numpy $("$PY" -c 'import numpy; print(numpy.__version__)')).
Maps: \`royal_esplanade_1k.hdr\` (1024x512), the same box-resampled to
4096x2048, \`grace_cross.hdr\` (vertical cross 768x1024).

- sh9: \`sh9 coeffs MAP.hdr\` (decode, projection, the table on stdout).
- Babylon.js: \`node benchmarks/peers/babylon_coeffs.mjs MAP.hdr\`: its RGBE
  decode and PanoramaToCubeMapTools to faces of 256^2 (1k, cross) or 1024^2
  (4k), as HDRCubeTexture does, then
  \`CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial\`;
  the cross is decoded by Babylon and cut into faces by the script.
- numpy: \`python benchmarks/python/project_numpy.py MAP.pfm LAYOUT\`: the
  float32 matrix B (basis at texel centres times exact solid angles) built,
  then \`B.T @ img\`; it reads the map as PFM (sh9 decoded it beforehand: no
  decode is timed for numpy). "product" is \`B.T @ img\` alone, as if B were
  kept from an earlier map of the same size: the most favourable case.

Times in ms (min, median); ratios peer / sh9, median (min).

| map | sh9 coeffs | Babylon, process | Babylon, projection alone | numpy, process | numpy, product alone | Babylon / sh9 | numpy / sh9 | numpy product / sh9 |
|---|---|---|---|---|---|---|---|---|
$(row l1 "1024x512 latlong")
$(row l4 "4096x2048 latlong")
$(row x "768x1024 cross")
MD
if [ -z "${SKIP_BRUTE:-}" ]; then
    echo
    RUNS="${BRUTE_RUNS:-3}" bash "$ROOT/benchmarks/brute.sh"
fi
