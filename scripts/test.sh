#!/usr/bin/env bash
# Every test of pkflutter, in the order a failure is cheapest to find:
# format, lints, native Rust tests, then (added as they land) wasm, JS,
# packaging and browser tests. Set-up first, so it works on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"
step() { printf '\n== %s\n' "$*" >&2; }

step "cargo fmt --check"
cargo fmt --all -- --check
step "cargo clippy -D warnings"
cargo clippy --all-targets -- -D warnings
step "Rust tests (native)"
cargo test --release
