#!/usr/bin/env bash
# GPU projection vs the CPU core and dynamic vs static lighting (issue #13),
# in a release build: the tables of BENCHMARKS.md's "GPU projection" section.
# Prints the adapter (and whether it has timestamp queries) first, so a run
# on any machine says what it measured. Pick an adapter with WGPU_BACKEND
# (vulkan, metal, dx12, gl) or WGPU_ADAPTER_NAME as for any wgpu program;
# software adapters (Mesa lavapipe/llvmpipe) are used when there is no GPU.
#
#   bash benchmarks/gpu/run.sh            # nice -n 19, one run
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
nice -n 19 cargo build -q --release -p sh9-render --example project_bench
target_dir="${CARGO_TARGET_DIR:-target}"
nice -n 19 "$target_dir/release/examples/project_bench"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
