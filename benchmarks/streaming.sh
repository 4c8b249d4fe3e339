#!/usr/bin/env bash
# Issue 12 item 3: `sh9 coeffs` on 16384x8192 maps streams the rows into the
# projection (Radiance HDR and PFM 64 rows at a time, scanline OpenEXR a
# chunk at a time, six faces a face at a time). Goals: peak memory under
# 256 MB and at most 1.3x the time of decoding the file alone (the same
# streaming decode with the rows dropped). Also a 6144x8192 vertical cross
# and a folder of six 2048x2048 faces.
# Usage: bash benchmarks/streaming.sh   (needs ~2 GB of memory and ~3 GB of
# temporary disk for the inputs; RUNS=N, default 3; prints Markdown)
RUNS="${RUNS:-3}"
source "$(dirname "$0")/common.sh"
build_release
LL="$SHARED/probes/latlong/stpeters_latlong_1500x750.hdr"
HDR="$WORK/latlong_16384x8192.hdr"
PFM="$WORK/latlong_16384x8192.pfm"
EXR="$WORK/latlong_16384x8192.exr"
CROSS="$WORK/vcross_6144x8192.hdr"
FACES="$WORK/faces_2048"
for out in "$HDR" "$PFM" "$EXR"; do
    "$SH9" bench --files "$LL" --resample "$out" --size 16384x8192
done
"$SH9" bench --files "$SHARED/probes/cross/grace_cross.hdr" \
    --resample "$CROSS" --size 6144x8192
mkdir -p "$FACES"
for f in px nx py ny pz nz; do
    "$SH9" bench --files "$SHARED/probes/cube/pisa/$f.hdr" \
        --resample "$FACES/$f.hdr" --size 2048x2048
done
BEFORE=$(load_avg)
rss() { /usr/bin/time -f '%M' "$SH9" coeffs "$1" 2>&1 >/dev/null | tail -1; }
mb() { du -m "$1" | cut -f1; }
ROWS=""
for f in "$HDR" "$PFM" "$EXR" "$CROSS" "$FACES"; do
    ROWS="$ROWS| \`$(basename "$f")\` | $(mb "$f") | $(( $(rss "$f") / 1024 )) |
"
done
TABLE=$("$SH9" bench --stream --repeats "$RUNS" --files "$HDR" "$PFM" "$EXR" "$CROSS" "$FACES" \
    | sed "s|$WORK/||")
for _ in $(seq "$RUNS"); do
    time_cmd coeffs_hdr "$SH9" coeffs "$HDR"
    time_cmd coeffs_pfm "$SH9" coeffs "$PFM"
    time_cmd coeffs_exr "$SH9" coeffs "$EXR"
done
AFTER=$(load_avg)
cat <<MD
### Streaming huge maps (issue 12 item 3)

\`bash benchmarks/streaming.sh\` ($(machine); load average $BEFORE before,
$AFTER after). Inputs: \`stpeters_latlong_1500x750.hdr\` box-resampled to
16384x8192 and written as Radiance (RLE), PFM and OpenEXR (sh9's writer:
float, ZIP, 16-scanline chunks), 1.5 GiB each as f32; \`grace_cross.hdr\` to
a 6144x8192 cross; the six \`cube/pisa\` faces to 2048x2048 each. Peak
memory of the whole \`sh9 coeffs FILE\` process (\`/usr/bin/time -f %M\`;
goal: under 256 MB):

| input | file MB | peak MB |
|---|---|---|
$ROWS
\`sh9 coeffs\` end to end, min and median of $RUNS runs (ms): Radiance
$(stats coeffs_hdr), PFM $(stats coeffs_pfm), OpenEXR $(stats coeffs_exr).

Medians of $RUNS runs inside one process (\`sh9 bench --stream\`): a plain
read of the file (\`std::fs::read\`), the streaming load with the rows
dropped (decode alone, with the pixel policy), the streamed projection
alone (a 64-row block fed at every row, no decode), and decode + project
(what \`sh9 coeffs\` runs: decoding on one thread, projecting on the
others). Goal: ratio at most 1.3. The last column is the ratio if the
two overlapped fully (each on a core of its own, neither waiting):

$TABLE
MD
