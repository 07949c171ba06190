#!/usr/bin/env bash
# Every test of pkflutter, in the order a failure is cheapest to find:
# format, lints, native Rust tests, the wasm package (typecheck, JS tests,
# wasm-bindgen tests under Node, packaging test), then the browser tests. Set-up first, so it works on a fresh machine.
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
step "JS package: build, typecheck, JS, wasm-bindgen (Node), packaging tests"
npm test
step "clippy -D warnings on the wasm binding (after npm test wrote target/native-results.json)"
cargo clippy --target wasm32-unknown-unknown --lib --test wasm -- -D warnings
step "browser tests (Playwright, Debian chromium)"
PKFLUTTER_SKIP_BUILD=1 npm run test:browser
