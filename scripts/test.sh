#!/usr/bin/env bash
# Every test of pkflutter, in the order a failure is cheapest to find:
# format, lints (Rust and JS), native Rust tests, the wasm package (typecheck, JS tests,
# wasm-bindgen tests under Node, packaging test), then the browser tests. Set-up first, so it works on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"
step() { printf '\n== %s\n' "$*" >&2; }

step "cargo fmt --check"
cargo fmt --all -- --check
step "JS: ESLint and Prettier check (js/, www/, tests, scripts)"
npm run -s lint
npm run -s format:check
step "cargo clippy -D warnings"
cargo clippy --all-targets -- -D warnings
step "Rust tests (native)"
cargo test --release
step "JS package: build, typecheck, JS, wasm-bindgen (Node), packaging tests"
npm test
step "clippy -D warnings on the wasm binding (after npm test wrote target/native-results.json)"
cargo clippy --target wasm32-unknown-unknown --lib --test wasm -- -D warnings
step "the page: copy the package into www/pkflutter/, then tsc --checkJs over www/ against its declarations"
PKFLUTTER_SKIP_BUILD=1 PKFLUTTER_PREPARE_ONLY=1 sh scripts/start.sh
npm run -s typecheck:www
step "browser tests (Playwright, Debian chromium)"
PKFLUTTER_SKIP_BUILD=1 npm run test:browser
