#!/usr/bin/env bash
# Installs everything the build and the tests need on a fresh Debian machine
# (run as root, or with sudo available). Each part is a file in setup.d/,
# run in name order; every part is idempotent and says what it installs.
# Stops at the first part that fails; prints each part's wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/parts.sh
status=0
run_parts setup scripts/setup.d stop || status=1
print_times
exit $status
