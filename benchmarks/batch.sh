#!/usr/bin/env bash
# Issue 12 item 6: `sh9 coeffs --jsonl` over a folder of a few hundred 1k
# maps (links to the six Poly Haven 1k maps), on one thread and on two
# (RAYON_NUM_THREADS), interleaved, with the peak memory. Goal on an idle
# machine: two threads at least 1.8x faster than one.
# Usage: bash benchmarks/batch.sh   (COPIES=N maps, RUNS=N; prints Markdown)
source "$(dirname "$0")/common.sh"
COPIES="${COPIES:-240}"
RUNS="${RUNS:-3}"
build_release
mkdir -p "$WORK/maps"
i=0
while [ "$i" -lt "$COPIES" ]; do
    for f in "$SHARED"/probes/polyhaven/*_1k.hdr; do
        [ "$i" -lt "$COPIES" ] || break
        ln -s "$f" "$WORK/maps/$(printf '%04d' "$i")_$(basename "$f")"
        i=$((i + 1))
    done
done
BEFORE=$(load_avg)
for _ in $(seq "$RUNS"); do
    time_cmd t1 env RAYON_NUM_THREADS=1 "$SH9" coeffs --jsonl "$WORK/maps"
    time_cmd t2 env RAYON_NUM_THREADS=2 "$SH9" coeffs --jsonl "$WORK/maps"
done
RSS1=$(env RAYON_NUM_THREADS=1 /usr/bin/time -f '%M' "$SH9" coeffs --jsonl "$WORK/maps" 2>&1 >/dev/null | tail -1)
RSS2=$(env RAYON_NUM_THREADS=2 /usr/bin/time -f '%M' "$SH9" coeffs --jsonl "$WORK/maps" 2>&1 >/dev/null | tail -1)
AFTER=$(load_avg)
cat <<MD
### Batch throughput: \`--jsonl\` over $COPIES 1k maps (issue 12 item 6)

\`bash benchmarks/batch.sh\` ($(machine); load average $BEFORE before,
$AFTER after; $RUNS interleaved runs each). $COPIES links to the six Poly
Haven 1k maps in \`../shared/probes/polyhaven\`.

| threads | ms (min, median) | maps/s (median) | peak memory MB |
|---|---|---|---|
| 1 | $(stats t1) | $(stats t1 | awk -v n="$COPIES" '{printf "%.0f", n/($2/1000)}') | $((RSS1 / 1024)) |
| 2 | $(stats t2) | $(stats t2 | awk -v n="$COPIES" '{printf "%.0f", n/($2/1000)}') | $((RSS2 / 1024)) |

Speed-up on two threads: $(ratio t1 t2) (goal on an idle machine: 1.8).
MD
