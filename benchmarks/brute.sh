#!/usr/bin/env bash
# Issue 12 item 4: the brute-force irradiance map (the exact sum over every
# input texel) against numpy float32 BLAS on the same input and output
# sizes: 64x32 and 128x64 latlong outputs from 1024x512 and 2048x1024
# latlong inputs. Goal: sh9 at least 10x faster. sh9 is timed as a whole
# process (decode, setup, sum, write); numpy as its sum alone, in-process,
# with OpenBLAS on its default threads and on one thread (the better median
# is the baseline). numpy sums every output row (ROWS_FRACTION=4 sums a
# quarter of them and scales the time: quicker, but a session-4 run showed
# the scaled time 2.2x numpy's full run, per-chunk overheads not being
# linear in the normals). Also sh9's other two paths: a cross (face rows)
# and an angular map (tile by tile: one sum for each tile wholly lit,
# the texels of the tiles a normal's great circle crosses).
# Usage: bash benchmarks/brute.sh   (RUNS=N; needs .venv with numpy; prints Markdown)
source "$(dirname "$0")/common.sh"
RUNS="${RUNS:-5}"
PY="${PYTHON:-$ROOT/.venv/bin/python}"
NP="$ROOT/benchmarks/python/brute_numpy.py"
build_release
SRC="$SHARED/probes/polyhaven/royal_esplanade_1k.hdr"
"$SH9" bench --files "$SRC" --resample "$WORK/in1k.pfm" --size 1024x512 >&2
"$SH9" bench --files "$SRC" --resample "$WORK/in2k.pfm" --size 2048x1024 >&2
"$SH9" bench --files "$SHARED/probes/cross/grace_cross.hdr" --resample "$WORK/cross.pfm" --size 768x1024 >&2
# case label, input, output height, numpy rows summed
F="${ROWS_FRACTION:-1}"
CASES=("a in1k 32 $((32 / F))" "b in1k 64 $((64 / F))" "c in2k 32 $((32 / F))" "d in2k 64 $((64 / F))")
# numpy LABEL ARGS...: appends numpy's (scaled) seconds to $WORK/LABEL.t
numpy_run() {
    local label="$1"; shift
    "$PY" "$NP" "$@" > "$WORK/np.json"
    "$PY" -c "import json; print(json.load(open('$WORK/np.json'))['seconds'][0])" >> "$WORK/$label.t"
}
BEFORE=$(load_avg)
for _ in $(seq "$RUNS"); do
    for c in "${CASES[@]}"; do
        set -- $c
        time_cmd "sh9_$1" "$SH9" irradiance "$WORK/$2.pfm" --method brute --size "$3" -o "$WORK/$1.pfm"
        numpy_run "np_$1" "$WORK/$2.pfm" "$3" --rows "$4" --check "$WORK/$1.pfm"
        cp "$WORK/np.json" "$WORK/check_$1.json"
        OPENBLAS_NUM_THREADS=1 numpy_run "np1_$1" "$WORK/$2.pfm" "$3" --rows "$4"
    done
    time_cmd sh9_cross "$SH9" irradiance "$WORK/cross.pfm" --method brute --size 32 -o "$WORK/x.pfm"
    time_cmd sh9_ang "$SH9" irradiance "$SHARED/probes/angular/grace_probe.hdr" --method brute --size 32 -o "$WORK/g.pfm"
done
AFTER=$(load_avg)
# best LABEL: the numpy setting (default threads or one) with the lower median.
best() {
    local a b
    a=($(stats "np_$1")); b=($(stats "np1_$1"))
    if awk -v x="${a[1]}" -v y="${b[1]}" 'BEGIN {exit !(x <= y)}'; then echo "np_$1"; else echo "np1_$1"; fi
}
field() { "$PY" -c "import json; print('%.2g' % json.load(open('$1'))['$2'])"; }
row() {
    local l="$1" what="$2" b; b=$(best "$l")
    echo "| $what | $(stats "sh9_$l") | $(stats "np_$l") | $(stats "np1_$l") | $(ratio "$b" "sh9_$l") | $(field "$WORK/check_$l.json" max_diff_over_max_e) |"
}
cat <<MD
### Brute force against numpy (issue 12 item 4)

\`bash benchmarks/brute.sh\` (RUNS=$RUNS interleaved runs; $(machine); load
average $BEFORE before, $AFTER after; numpy $("$PY" -c 'import numpy; print(numpy.__version__)'), OpenBLAS).
Input: \`royal_esplanade_1k.hdr\` as 1024x512 and box-resampled to 2048x1024 (PFM,
the same file for both). sh9: \`sh9 irradiance IN.pfm --method brute --size H -o OUT.pfm\`,
the whole process (a latlong input is summed row by row, \`sh9::reference::arcs\`).
numpy: \`benchmarks/python/brute_numpy.py\`, the sum alone (float32 BLAS, chunks of
1024 texels: \`max(N @ W.T, 0) @ L\`), on 1/$F of the output rows (evenly
spaced; the time scaled by $F).
Times in ms, min and median; ratio = numpy (the better thread setting) / sh9,
median (min); agreement = max |E_numpy - E_sh9| / max E on the rows numpy summed.

| output from input | sh9 | numpy, default threads | numpy, 1 thread | numpy / sh9 | agreement |
|---|---|---|---|---|---|
$(row a "64x32 from 1024x512")
$(row b "128x64 from 1024x512")
$(row c "64x32 from 2048x1024")
$(row d "128x64 from 2048x1024")

sh9's other exact paths, 64x32 outputs, whole process (min, median):
a cube input summed face row by face row (\`sh9::reference::segments\`),
\`grace_cross.hdr\` resampled to 768x1024 (6 x 256^2 texels): $(stats sh9_cross) ms;
a disc layout summed tile by tile (\`sh9::reference::tiles\`),
\`grace_probe.hdr\` (angular, 1000x1000, 785k texels in the disc): $(stats sh9_ang) ms.
MD
