#!/usr/bin/env bash
# Rust: formatting, clippy with warnings as errors (the workspace, and the
# light sh9 binary without the `gpu` feature that the quick start builds
# first), the light build's dependency features, the library crates' API
# docs with rustdoc warnings as errors (broken intra-doc links; about 30 s
# after clippy, measured at load 25), the whole workspace's tests.
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
cargo fmt --all -- --check
bash scripts/check-light-build.sh
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy -p sh9-cli --no-default-features -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps \
  -p sh9 -p sh9-io -p sh9-export -p sh9-mesh -p sh9-render -p sh9-figure
cargo test --workspace
