#!/usr/bin/env bash
# Idempotent set-up of everything pkflutter needs on a fresh machine of this
# workplace (registries only: crates.io, npm, Debian). About 6 minutes the
# first time, a few seconds after. See docs/toolchain.md.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "setup: $*" >&2; }

rustup component list --installed 2>/dev/null | grep -q '^rustfmt' || rustup component add rustfmt clippy
rustup target list --installed | grep -qx wasm32-unknown-unknown \
  || { say "adding the wasm32 target"; rustup target add wasm32-unknown-unknown; }
wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen 0.2.130" \
  || { say "installing wasm-bindgen-cli 0.2.130 (about 3 min)"; cargo install wasm-bindgen-cli --version 0.2.130; }
command -v wasm-pack >/dev/null \
  || { say "installing wasm-pack (about 2 min)"; cargo install wasm-pack --locked; }
if [ -f package-lock.json ]; then
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    say "npm ci"; npm ci --no-audit --no-fund
  fi
elif [ -f package.json ]; then
  npm install --no-audit --no-fund
fi
if ! command -v chromium >/dev/null; then
  say "installing Debian's chromium for the browser tests"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium >/dev/null
fi
say "ready"
