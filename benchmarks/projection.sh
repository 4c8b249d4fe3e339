#!/usr/bin/env bash
# Issue 12 item 1: the in-memory projection against a streaming read of the
# same buffer (`sh9 bench`: 12 f64 accumulators, four texels of three
# channels), latlong 1k and 4k, angular 1000^2, vertical crosses 768x1024
# and 3072x4096, on one and two threads, three times (the spread is the
# noise). Each line also times the all-f64 projection (`project_f64`, the
# kernels before the f32 lanes) and a read of only the texels the layout
# uses (a cross's faces, half its buffer) in the same run; every
# repetition times all four on one thread and on two in turn (interleaved),
# each call after a broadcast that wakes the pool's threads, and the last
# column is the two-thread speed-up of the projection and of the read.
# Goals: projection within 1.5x of the read on one thread (latlong and
# crosses); two threads at least 1.8x faster than one (idle machine).
# Usage: bash benchmarks/projection.sh   (REPEATS=N; prints Markdown;
# SH9_BASE=/path/to/sh9 also runs that binary's bench before each of the
# three runs, its lines marked "baseline")
source "$(dirname "$0")/common.sh"
REPEATS="${REPEATS:-15}"
build_release
BEFORE=$(load_avg)
# base: the baseline binary's rows (none without SH9_BASE).
base() {
    [ -n "${SH9_BASE:-}" ] || return 0
    "$SH9_BASE" bench --repeats "$REPEATS" --threads 1,2 | tail -n +3 | sed 's/^| /| baseline /'
}
B1=$(base)
T1=$("$SH9" bench --repeats "$REPEATS" --threads 1,2)
B2=$(base)
T2=$("$SH9" bench --repeats "$REPEATS" --threads 1,2 | tail -n +3)
B3=$(base)
T3=$("$SH9" bench --repeats "$REPEATS" --threads 1,2 | tail -n +3)
AFTER=$(load_avg)
cat <<MD
### Projection against a streaming read (issue 12 item 1)

\`bash benchmarks/projection.sh\` ($(machine); load average $BEFORE before,
$AFTER after): \`sh9 bench --repeats $REPEATS --threads 1,2\` three times in
a row, medians of $REPEATS per line after one untimed round (the three
blocks show the spread); each repetition times the projection, the all-f64
projection, the read of the buffer and the read of the texels the layout
uses on one thread and then on two, each call after waking the pool's
threads.

$(printf '%s\n' "$T1" "$B1" "$T2" "$B2" "$T3" "$B3" | grep -v '^$')
MD
