# Sourced by setup.sh and test.sh: runs the numbered parts of a folder in
# name order, timing each, and prints the table of wall times at the end.
# Not executable on its own.

# "kind<TAB>part<TAB>seconds<TAB>status" per part run so far.
SH9_PART_TIMES=()

# run_parts KIND DIR MODE: MODE "stop" returns 1 at the first failing part
# (setup: later parts need earlier ones); "continue" runs every part and
# returns 1 if any failed (tests: report all failures at once).
run_parts() {
  local kind="$1" dir="$2" mode="$3" failed=0 part name t0 status
  for part in "$dir"/*.sh; do
    name="$(basename "$part")"
    echo "== $kind: $name" >&2
    t0=$SECONDS
    if bash "$part"; then status=ok; else status=FAILED; failed=1; fi
    SH9_PART_TIMES+=("$kind	$name	$((SECONDS - t0))	$status")
    if [ "$status" = FAILED ]; then
      echo "== FAILED: $kind $name" >&2
      [ "$mode" = stop ] && return 1
    fi
  done
  return $failed
}

# print_times: the table, on stderr, with the load average (the machine may
# be shared; a time means little without it).
print_times() {
  local row kind name secs status total=0
  {
    echo "== wall time per part (load average at the end: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown), $(nproc 2>/dev/null || echo '?') cores)"
    printf '%-6s %-28s %9s  %s\n' kind part time status
    for row in "${SH9_PART_TIMES[@]}"; do
      IFS=$'\t' read -r kind name secs status <<<"$row"
      total=$((total + secs))
      printf '%-6s %-28s %5dm%02ds  %s\n' "$kind" "$name" $((secs / 60)) $((secs % 60)) "$status"
    done
    printf '%-6s %-28s %5dm%02ds\n' total '' $((total / 60)) $((total % 60))
  } >&2
}
