#!/usr/bin/env bash
# Rust: formatting, clippy with warnings as errors (the workspace, and the
# light sh9 binary without the `gpu` feature that the quick start builds
# first), the light build's dependency features, the whole workspace's tests.
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
cargo fmt --all -- --check
bash scripts/check-light-build.sh
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy -p sh9-cli --no-default-features -- -D warnings
cargo test --workspace
