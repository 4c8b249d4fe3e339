#!/usr/bin/env bash
# Builds sh9 and runs the main job, `sh9 coeffs`, on the embedded default
# map (Poly Haven "Royal Esplanade", CC0). Extra arguments go to `sh9 coeffs`.
#
# Two builds, so the first result comes early: the light binary (no GPU
# stack and no PNG/JPEG/EXR codecs: cargo features `gpu` and `codecs` off;
# the embedded map is Radiance HDR, read by sh9's own decoder) prints the
# coefficients, then the full binary (GPU renderer, browser viewer, every
# format) replaces it at target/release/sh9. The second build reuses every
# artifact of the first but sh9-io and the crates above it
# (scripts/check-light-build.sh keeps it so).
# Progress goes to stderr (cargo's own lines), the coefficients to stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '== sh9 quick start [%dm%02ds]: %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*" >&2; }
say "the first build takes minutes: the coefficients come after the light build, then the full binary (GPU renderer) builds for several more minutes; on 2 busy cores each step can take half an hour. cargo shows its progress below."
say "step 1/3: the Rust toolchain"
bash scripts/setup.d/00-rust.sh
. "$HOME/.cargo/env" 2>/dev/null || true
say "step 2/3: building the light sh9 (CPU commands) for the first result"
cargo build --release -p sh9-cli --no-default-features
./target/release/sh9 coeffs "$@"
say "step 3/3: building the full sh9 (adds the GPU renderer: sh9 render, sh9 figures) into target/release/sh9"
cargo build --release -p sh9-cli
say "done: target/release/sh9 is the full binary; see the README for what to run next"
