#!/usr/bin/env bash
# The `sh9 fit` table of RESULTS.md: every shared Debevec probe, a diffuse
# ball rendered by the exact integral, fitted clean and with 1% noise
# (crates/sh9/examples/fit_results.rs; about a minute on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
exec nice -n 19 cargo run -q -p sh9 --example fit_results
