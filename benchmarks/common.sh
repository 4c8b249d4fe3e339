# Helpers shared by the benchmark scripts (sourced, not run).
# Every script: builds the light release binary, makes its inputs from
# ../shared in a temporary directory, runs the commands interleaved and
# prints one Markdown section for BENCHMARKS.md on stdout.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SHARED="${SH9_SHARED:-$ROOT/../shared}"
RUNS="${RUNS:-7}"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/sh9-bench.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT

build_release() {
    (cd "$ROOT" && cargo build --release -q -p sh9-cli --no-default-features --features codecs) >&2
    SH9="$ROOT/target/release/sh9"
}

# now: seconds since the epoch, with nanoseconds.
now() { date +%s.%N; }

# time_cmd LABEL CMD...: runs CMD once (output discarded) and appends the
# wall time in seconds to $WORK/LABEL.t
time_cmd() {
    local label="$1"; shift
    local t0 t1
    t0=$(now)
    "$@" > /dev/null 2>&1
    t1=$(now)
    echo "$t1 - $t0" | bc -l >> "$WORK/$label.t"
}

# stats LABEL: "min median" of the recorded times, in milliseconds.
stats() {
    sort -g "$WORK/$1.t" | awk '{v[NR]=$1*1000} END {m=(NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2; printf "%.1f %.1f", v[1], m}'
}

# ratio A B: median(A) / median(B), and min(A) / min(B).
ratio() {
    local a b
    a=($(stats "$1")); b=($(stats "$2"))
    awk -v am="${a[1]}" -v bm="${b[1]}" -v an="${a[0]}" -v bn="${b[0]}" \
        'BEGIN {printf "%.2f (min %.2f)", am/bm, an/bn}'
}

load_avg() { cut -d' ' -f1-3 /proc/loadavg; }

machine() {
    echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(free -g | awk '/Mem:/ {print $2}') GiB"
}
