#!/usr/bin/env bash
# Issue 12 item 1: the in-memory projection against a streaming read of the
# same buffer (`sh9 bench`: 12 f64 accumulators, four texels of three
# channels), latlong 1k and 4k, angular 1000^2, vertical crosses 768x1024
# and 3072x4096, on one and two threads, three times (the spread is the
# noise). Each line also times the all-f64 projection (`project_f64`, the
# kernels before the f32 lanes) in the same run. Goals: projection within
# 1.5x of the read on one thread (latlong and crosses); two threads at
# least 1.8x faster than one (idle machine).
# Usage: bash benchmarks/projection.sh   (REPEATS=N; prints Markdown)
source "$(dirname "$0")/common.sh"
REPEATS="${REPEATS:-15}"
build_release
BEFORE=$(load_avg)
T1=$("$SH9" bench --repeats "$REPEATS" --threads 1,2)
T2=$("$SH9" bench --repeats "$REPEATS" --threads 1,2 | tail -n +3)
T3=$("$SH9" bench --repeats "$REPEATS" --threads 1,2 | tail -n +3)
AFTER=$(load_avg)
cat <<MD
### Projection against a streaming read (issue 12 item 1)

\`bash benchmarks/projection.sh\` ($(machine); load average $BEFORE before,
$AFTER after): \`sh9 bench --repeats $REPEATS --threads 1,2\` three times in
a row, medians of $REPEATS per line after one untimed run (the three blocks
show the spread).

$T1
$T2
$T3
MD
