#!/usr/bin/env bash
# Issue 12 item 3: `sh9 coeffs` on a 16384x8192 Radiance map streams the
# rows into the projection. Goal: peak memory under 256 MB and at most 1.3x
# the time of decoding the file alone (the same streaming decode with the
# rows dropped). Also a 6144x8192 vertical cross.
# Usage: bash benchmarks/streaming.sh   (needs ~2 GB of memory and ~1 GB
# of temporary disk to make the inputs; RUNS=N; prints Markdown)
source "$(dirname "$0")/common.sh"
RUNS="${RUNS:-3}"
build_release
BIG="$WORK/latlong_16384x8192.hdr"
CROSS="$WORK/vcross_6144x8192.hdr"
"$SH9" bench --files "$SHARED/probes/latlong/stpeters_latlong_1500x750.hdr" \
    --resample "$BIG" --size 16384x8192
"$SH9" bench --files "$SHARED/probes/cross/grace_cross.hdr" \
    --resample "$CROSS" --size 6144x8192
BEFORE=$(load_avg)
rss() { /usr/bin/time -f '%M' "$SH9" coeffs "$1" 2>&1 >/dev/null | tail -1; }
RSS_BIG=$(rss "$BIG")
RSS_CROSS=$(rss "$CROSS")
TABLE=$("$SH9" bench --stream --repeats "$RUNS" --files "$BIG" "$CROSS")
for _ in $(seq "$RUNS"); do
    time_cmd coeffs_big "$SH9" coeffs "$BIG"
done
AFTER=$(load_avg)
cat <<MD
### Streaming huge maps (issue 12 item 3)

\`bash benchmarks/streaming.sh\` ($(machine); load average $BEFORE before,
$AFTER after). Inputs: \`stpeters_latlong_1500x750.hdr\` box-resampled to
16384x8192 ($(du -m "$BIG" | cut -f1) MB RLE file, 1.5 GiB as f32) and
\`grace_cross.hdr\` to 6144x8192. Peak memory of the whole \`sh9 coeffs FILE\`
process (\`/usr/bin/time -f %M\`): **$((RSS_BIG / 1024)) MB** for the 16k latlong,
**$((RSS_CROSS / 1024)) MB** for the cross (goal: under 256 MB). \`sh9 coeffs\` on the 16k
map end to end: $(stats coeffs_big) ms (min, median of $RUNS).

Medians of $RUNS runs of the streaming load from the file (\`sh9 bench --stream\`),
decode alone (rows dropped) vs decode + the streamed projection (goal:
ratio at most 1.3):

$TABLE
MD
