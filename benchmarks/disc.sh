#!/usr/bin/env bash
# Issue 12 item 2: disc layouts (angular, mirror ball) against a latlong map
# of the same pixel count, end to end: `sh9 coeffs`, `sh9 irradiance` from
# the nine coefficients and by the brute-force sum. Goal: within 1.5x.
# Usage: bash benchmarks/disc.sh   (RUNS=N for more runs; SH9_BASE=an older
# sh9 binary adds its `coeffs` and its brute force on both disc maps as a
# baseline, timed in the same rounds, e.g. a build from before the disc
# brute force went tile by tile, session 5; prints Markdown). About 2-3
# minutes with RUNS=7.
source "$(dirname "$0")/common.sh"
build_release
ANG="$SHARED/probes/angular/grace_probe.hdr"           # 1000 x 1000
LAT="$WORK/latlong_1414x707.hdr"                        # 999,698 pixels
"$SH9" bench --files "$SHARED/probes/latlong/stpeters_latlong_1500x750.hdr" \
    --resample "$LAT" --size 1414x707
BEFORE=$(load_avg)
for _ in $(seq "$RUNS"); do
    if [ -n "${SH9_BASE:-}" ]; then
        time_cmd base_ang "$SH9_BASE" coeffs "$ANG"
        time_cmd base_ball "$SH9_BASE" coeffs --layout mirrorball "$ANG"
        time_cmd base_brute_ang "$SH9_BASE" irradiance "$ANG" --method brute --size 16 -o "$WORK/b4.exr"
        time_cmd base_brute_ball "$SH9_BASE" irradiance --layout mirrorball "$ANG" --method brute --size 16 -o "$WORK/b5.exr"
    fi
    time_cmd coeffs_ang "$SH9" coeffs "$ANG"
    time_cmd coeffs_ball "$SH9" coeffs --layout mirrorball "$ANG"
    time_cmd coeffs_lat "$SH9" coeffs "$LAT"
    time_cmd irr_ang "$SH9" irradiance "$ANG" -o "$WORK/i1.exr"
    time_cmd irr_ball "$SH9" irradiance --layout mirrorball "$ANG" -o "$WORK/i3.exr"
    time_cmd irr_lat "$SH9" irradiance "$LAT" -o "$WORK/i2.exr"
    time_cmd brute_ang "$SH9" irradiance "$ANG" --method brute --size 16 -o "$WORK/b1.exr"
    time_cmd brute_ball "$SH9" irradiance --layout mirrorball "$ANG" --method brute --size 16 -o "$WORK/b3.exr"
    time_cmd brute_lat "$SH9" irradiance "$LAT" --method brute --size 16 -o "$WORK/b2.exr"
done
AFTER=$(load_avg)
# In process: the angular layout's table build and the projection alone
# (sh9 bench, medians of 5, 1 and 2 threads; it also times other layouts).
# A baseline binary's columns may differ from this one's (its own header).
INPROC=$("$SH9" bench --threads 1,2 --repeats 5)
HEAD=$(grep -E '^\| map' <<<"$INPROC" || true)
ROWS=$(grep -E '^\| angular' <<<"$INPROC" || true)
SEP=$(awk -F'|' '{s = "|"; for (i = 2; i < NF; i++) s = s "---|"; print s}' <<<"$HEAD")
# The streaming load of both files (what `sh9 coeffs` runs): the decode
# alone, the streamed projection alone and both, medians of 11: where the
# end-to-end difference between a disc map and a latlong map goes.
STREAM=$("$SH9" bench --stream --files "$ANG" "$LAT" --repeats 11 2>/dev/null | sed "s#$SHARED/probes/angular/##; s#$WORK/##")
[ -n "${SH9_BASE:-}" ] && INBASE=$("$SH9_BASE" bench --threads 1,2 --repeats 5 | grep -E '^\| angular' | sed 's/^| angular/| baseline angular/' || true)
# The baseline binary's rows (each starts a new table line when present).
if [ -n "${SH9_BASE:-}" ]; then
    BASE_COEFFS=$'\n'"| \`sh9 coeffs\`, baseline binary \`$SH9_BASE\` | $(stats base_ang) | $(stats base_ball) | | new / baseline: angular $(ratio coeffs_ang base_ang); ball $(ratio coeffs_ball base_ball) |"
    BASE_BRUTE=$'\n'"| \`sh9 irradiance --method brute --size 16\`, baseline binary | $(stats base_brute_ang) | $(stats base_brute_ball) | | new / baseline: angular $(ratio brute_ang base_brute_ang); ball $(ratio brute_ball base_brute_ball) |"
fi
cat <<MD
### Disc layouts against latlong (issue 12 item 2)

\`bash benchmarks/disc.sh\` (RUNS=$RUNS interleaved runs of each command,
whole processes; $(machine); load average $BEFORE before, $AFTER after).
Angular and mirror ball: \`grace_probe.hdr\` (1000x1000, read as each
layout); latlong: \`stpeters_latlong_1500x750.hdr\` box-resampled to
1414x707 (999,698 pixels). Goal: disc within 1.5x of latlong.

| command | angular ms (min, median) | mirror ball ms | latlong ms | disc / latlong (median, min) |
|---|---|---|---|---|
| \`sh9 coeffs\` | $(stats coeffs_ang) | $(stats coeffs_ball) | $(stats coeffs_lat) | angular $(ratio coeffs_ang coeffs_lat); ball $(ratio coeffs_ball coeffs_lat) |${BASE_COEFFS:-}
| \`sh9 irradiance -o irr.exr\` (from the nine) | $(stats irr_ang) | $(stats irr_ball) | $(stats irr_lat) | angular $(ratio irr_ang irr_lat); ball $(ratio irr_ball irr_lat) |
| \`sh9 irradiance --method brute --size 16\` | $(stats brute_ang) | $(stats brute_ball) | $(stats brute_lat) | angular $(ratio brute_ang brute_lat); ball $(ratio brute_ball brute_lat) |${BASE_BRUTE:-}

In process (\`sh9 bench\`, synthetic 1000x1000 angular map, medians of 5;
"layout build" is the solid-angle and direction tables):

$HEAD
$SEP
$ROWS
${INBASE:-}

Streaming load (\`sh9 bench --stream\`, medians of 11; "project alone"
feeds one constant block at every row, on a layout already built):

$STREAM
MD
