#!/usr/bin/env bash
# Set up, build and serve the calculator on http://127.0.0.1:${PORT:-8080}/
# with a worked example loaded.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"
if [ -f www/index.html ]; then
  exec npm start
fi
# Until the page exists: run the program on the default example.
cargo run --release -q -- examples/flat-plate-section.json
