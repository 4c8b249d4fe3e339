#!/usr/bin/env bash
# Issue 12 item 6: `sh9 coeffs --jsonl` over a folder of a few hundred 1k
# maps (links to the six Poly Haven 1k maps), on one thread and on two,
# interleaved, with the peak memory and the CPU time per map. Goal on an
# idle machine: two threads at least 1.8x faster than one.
#
# "One thread" is measured two ways: RAYON_NUM_THREADS=1 alone (since
# session 5 that is one thread in all: the CLI decodes inline on one thread
# and inside a batch's workers, where it used to decode each file on a
# thread of its own), and pinned to one core with taskset
# (RAYON_NUM_THREADS=1, `taskset -c 0`) against two (`taskset -c 0,1`): the
# throughput of one core against two. The CPU time (user + sys) per map
# does not depend on the load, so it shows what running on two threads
# costs in extra work.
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

# timed LABEL CMD...: wall time to $WORK/LABEL.t, user + sys to LABEL.c,
# peak RSS (KB) to LABEL.m.
timed() {
    local label="$1"; shift
    # Wall time from the clock in ns (time's %e has 10 ms steps: 2-4% of a
    # run here); time still gives the CPU time and the peak.
    local t0 t1
    t0=$(date +%s%N)
    /usr/bin/time -f '%e %U %S %M' -o "$WORK/time.out" "$@" > /dev/null 2>&1
    t1=$(date +%s%N)
    read -r _ user sys rss < "$WORK/time.out"
    echo "($t1 - $t0) / 1000000000" | bc -l >> "$WORK/$label.t"
    echo "$user + $sys" | bc -l >> "$WORK/$label.c"
    echo "$rss" >> "$WORK/$label.m"
}
cpu_ms_per_map() { sort -g "$WORK/$1.c" | awk -v n="$COPIES" '{v[NR]=$1} END {printf "%.2f", v[int((NR+1)/2)]*1000/n}'; }
peak_mb() { sort -g "$WORK/$1.m" | tail -1 | awk '{printf "%d", $1/1024}'; }
PIN=0
if command -v taskset > /dev/null && [ "$(nproc)" -ge 2 ]; then PIN=1; fi

BEFORE=$(load_avg)
for _ in $(seq "$RUNS"); do
    timed t1 env RAYON_NUM_THREADS=1 "$SH9" coeffs --jsonl "$WORK/maps"
    timed t2 env RAYON_NUM_THREADS=2 "$SH9" coeffs --jsonl "$WORK/maps"
    if [ "$PIN" = 1 ]; then
        timed p1 taskset -c 0 env RAYON_NUM_THREADS=1 "$SH9" coeffs --jsonl "$WORK/maps"
        timed p2 taskset -c 0,1 env RAYON_NUM_THREADS=2 "$SH9" coeffs --jsonl "$WORK/maps"
    fi
done
AFTER=$(load_avg)
row() {
    local label="$1" what="$2"
    echo "| $what | $(stats "$label") | $(stats "$label" | awk -v n="$COPIES" '{printf "%.0f", n/($2/1000)}') | $(cpu_ms_per_map "$label") | $(peak_mb "$label") |"
}
cat <<MD
### Batch throughput: \`--jsonl\` over $COPIES 1k maps (issue 12 item 6)

\`bash benchmarks/batch.sh\` ($(machine); load average $BEFORE before,
$AFTER after; $RUNS interleaved runs of each line). $COPIES links to the six
Poly Haven 1k maps in \`../shared/probes/polyhaven\`.

| run | wall ms (min, median) | maps/s (median) | CPU ms per map (median) | peak memory MB |
|---|---|---|---|---|
$(row t1 "RAYON_NUM_THREADS=1")
$(row t2 "RAYON_NUM_THREADS=2")
MD
if [ "$PIN" = 1 ]; then
    row p1 "one core: taskset -c 0, RAYON_NUM_THREADS=1"
    row p2 "two cores: taskset -c 0,1, RAYON_NUM_THREADS=2"
fi
echo
echo "Speed-up on two threads: $(ratio t1 t2) (goal on an idle machine: 1.8)."
if [ "$PIN" = 1 ]; then
    echo "Two cores against one (pinned): $(ratio p1 p2)."
fi
