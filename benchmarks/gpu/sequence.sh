#!/usr/bin/env bash
# The README's 60-frame rotating-environment sequence of the shared spot
# (issue 13's done-when), its command line read from README.md and rendered
# twice in a temporary folder: as the README gives it, and with a black
# background so that the frame-to-frame figures are the lighting of the mesh
# alone; benchmarks/gpu/sequence_stats.py on both. Prints one Markdown
# section: the time, the adapter, the figures.
# The binary: $SH9_BIN, else the shared debug build (scripts/debug-bin.sh,
# the one the tests use). Needs the venv (scripts/setup.d/20-python.sh).
#
#   bash benchmarks/gpu/sequence.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
repo="$PWD"
bin="${SH9_BIN:-$(bash scripts/debug-bin.sh)}"
work="$(mktemp -d "${TMPDIR:-/tmp}/sh9-seq.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# The README's command itself (its one line with --frames 60), run with
# $bin in a scratch folder, ../shared made absolute.
cmd="$(grep -m1 -e '--frames 60' README.md)"
case "$cmd" in
  "target/release/sh9 render "*) ;;
  *) echo "sequence.sh: README.md has no 'target/release/sh9 render ... --frames 60' line" >&2; exit 1 ;;
esac
args="${cmd#target/release/sh9 }"
args="${args//..\/shared/$repo/../shared}"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
render() { # DIR EXTRA...
  local dir="$work/$1"; shift
  mkdir -p "$dir"
  local t0 t1
  t0=$(date +%s.%N)
  (cd "$dir" && eval nice -n 19 "\"\$bin\"" $args '"$@"' 2>&1 | grep -v XDG_RUNTIME_DIR > "$dir/log")
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l > "$dir/seconds"
}
render readme
render black --background '#000000'
stats() { (cd "$work/$1" && "$repo/.venv/bin/python" -W ignore "$repo/benchmarks/gpu/sequence_stats.py" spot_00[0-5]?.png | tail -1); }
echo "### The README's 60-frame spot sequence (issue 13)"
echo
echo "\`bash benchmarks/gpu/sequence.sh\` ($bin; load average $load_before before, $(cut -d' ' -f1-3 /proc/loadavg) after)."
echo "The command: \`$cmd\`; $(cat "$work/readme/log")."
echo
echo '| render | seconds for 60 frames at 512x512 | frame-to-frame figures (8-bit codes) |'
echo '|---|---|---|'
printf '| as in the README (the background turns) | %.1f | %s |\n' "$(cat "$work/readme/seconds")" "$(stats readme)"
printf "| \`--background '#000000'\` (the lit mesh alone) | %.1f | %s |\n" "$(cat "$work/black/seconds")" "$(stats black)"
