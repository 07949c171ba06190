#!/usr/bin/env bash
# Every test of pkflutter, in the order a failure is cheapest to find:
# format, lints (Rust and JS), native Rust tests (the quick ones in debug, then
# all in release), the wasm package (typecheck, JS tests, wasm-bindgen tests
# under Node, packaging test), then the browser tests. Set-up first, so it
# works on a fresh machine.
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
step "cargo doc -D warnings: the library's documentation builds with every link resolved"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --lib --quiet
step "Rust tests in debug (debug_assert and overflow checks on): the library's own and the integration tests that take seconds"
# Release builds compile debug_assert and overflow checks out, so this is the
# only run of them. The tests that take minutes in debug are left to the
# release run below (every test in debug: about 19 min of running on two
# cores). Measured: 7 min from an empty target/ with the two cores shared
# (3 min building, 4 min of tests), 2.5 min of tests with them idle.
cargo test --lib --test accepted_roots --test cli --test conventions \
  --test censoring --test derivative_curves --test edge_cases --test examples --test governing \
  --test iabse --test import_modes \
  --test invalid --test mechanism --test onsets --test physics --test run_guard --test schema \
  --test sensitivity --test solver_steps --test suspension --test text_robustness \
  --test tracking --test uncertainty --test validation -- \
  --skip every_input_derivative_matches --skip table_curve_derivatives_match \
  --skip fast_path_agrees --skip monte_carlo_agrees --skip generated_close_modes \
  --skip step_2a_keeps_every_mode --skip step_2a_with_pairs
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
