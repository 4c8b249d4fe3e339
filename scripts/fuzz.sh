#!/usr/bin/env bash
# Coverage-guided fuzzing of sh9's decoders and mesh loaders (cargo-fuzz,
# libFuzzer, nightly toolchain), and the mutation run.
#
#   bash scripts/fuzz.sh TARGET SECONDS   # one target: hdr exr pfm png obj gltf glb
#   bash scripts/fuzz.sh all SECONDS      # every target in turn, SECONDS each
#   bash scripts/fuzz.sh --mutate         # the stable-toolchain mutation run
#                                         # (10,000 decoder + 1,000 mesh inputs)
#
# Runs under `nice -n 19`. The corpus grows in fuzz/corpus/TARGET (only the
# seeds are committed; new entries land in fuzz/corpus-new/TARGET, ignored
# by git); crashes in fuzz/artifacts/TARGET. The last lines of each run are
# libFuzzer's summary (`Done N runs in S second(s)`), which is what
# docs/robustness.md records. Needs: rustup toolchain install nightly
# --profile minimal; cargo install cargo-fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
TARGETS="hdr exr pfm png obj gltf glb"

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

if [ "${1:-}" = "--mutate" ]; then
  SH9_MUTATE_DECODERS="${SH9_MUTATE_DECODERS:-10000}" \
  SH9_MUTATE_MESHES="${SH9_MUTATE_MESHES:-1000}" \
    exec nice -n 19 cargo test -p sh9-mesh --test mutate -- --nocapture
fi
[ $# -eq 2 ] || usage
target="$1"; secs="$2"
case "$secs" in ''|*[!0-9]*) usage ;; esac
if [ "$target" = all ]; then
  for t in $TARGETS; do bash "$0" "$t" "$secs"; done
  exit 0
fi
case " $TARGETS " in *" $target "*) ;; *) echo "fuzz.sh: unknown target '$target' (one of: $TARGETS)" >&2; exit 2 ;; esac
command -v cargo-fuzz >/dev/null || { echo "fuzz.sh: cargo-fuzz not installed: cargo install cargo-fuzz" >&2; exit 1; }
mkdir -p "fuzz/corpus-new/$target" "fuzz/artifacts/$target"
cd fuzz
# -rss_limit_mb: the 4 GiB budget the loaders promise to stay within
# (a bigger allocation is a finding); -timeout: one input taking more than
# 10 s is a hang.
features=()
case "$target" in obj|gltf|glb) features=(--features mesh) ;; esac
# A dictionary of the format's tokens (fuzz/dict/TARGET.dict) where there is
# one: glTF keys and enums, GLB magics, OBJ statements.
dict=()
[ -f "dict/$target.dict" ] && dict=(-dict="dict/$target.dict")
# One process, one job (the machine is shared): libFuzzer's default; -jobs
# and -workers are left out so its summary stays on stderr.
exec nice -n 19 cargo +nightly fuzz run "${features[@]}" "$target" \
  "corpus-new/$target" "corpus/$target" -- \
  -max_total_time="$secs" -rss_limit_mb=4096 -malloc_limit_mb=4096 -timeout=10 \
  "${dict[@]}" -artifact_prefix="artifacts/$target/" -print_final_stats=1
