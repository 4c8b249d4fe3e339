#!/usr/bin/env bash
# The whole test suite: installs what it needs (the parts of setup.d/, as
# scripts/setup.sh does), then runs every part in test.d/ in name order.
# Fails if any part fails; ends with a table of each part's wall time.
#
# The parts share one build: 10-rust.sh's `cargo test --workspace` builds the
# debug sh9 with the workspace's unified features, and the later parts use
# that binary (scripts/debug-bin.sh) instead of building sh9-cli again with
# another feature set (which recompiled wgpu and the rest a second time).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/parts.sh
export SH9_REQUIRE_GPU="${SH9_REQUIRE_GPU:-1}"
status=0
if run_parts setup scripts/setup.d stop; then
  run_parts test scripts/test.d continue || status=1
else
  status=1
fi
print_times
exit $status
