#!/bin/sh
# npm start: build what the page needs, copy it into www/, serve www/.
#
#   1. pkg/ (wasm-pack --target web) is rebuilt when missing or older than
#      src/ or Cargo.toml, with the package's build script (npm run build:web,
#      else npm run build, else wasm-pack directly).
#   2. the package's files (js/ and pkg/) are copied to www/pkflutter/ (the page
#      imports ./pkflutter/js/web.mjs exactly as a user of the npm package would) and examples/*.json to
#      www/examples/ (+ index.json). Both are generated: never edit them
#      (www/.gitignore). uPlot, Preact and htm are committed in www/vendor/.
#   3. scripts/offline.mjs lists the files the service worker caches
#      (www/offline-files.js, generated).
#   4. node scripts/serve.mjs serves www/ on 127.0.0.1:${PORT:-8080}.
#
# Environment: PORT (0 = any free port), PKFLUTTER_SKIP_BUILD=1 (never build,
# use pkg/ as it is), PKFLUTTER_PREPARE_ONLY=1 (prepare www/, do not serve).
set -eu
cd "$(dirname "$0")/.."
ROOT=$PWD
export PATH="$ROOT/node_modules/.bin:$PATH"   # npm's wasm-opt (binaryen) first

say() { echo "start: $*" >&2; }

needs_build() {
  [ -f pkg/pkflutter.js ] && [ -f pkg/pkflutter_bg.wasm ] || return 0
  [ -n "$(find src Cargo.toml -newer pkg/pkflutter_bg.wasm -print 2>/dev/null | head -n 1)" ]
}

if [ "${PKFLUTTER_SKIP_BUILD:-}" != 1 ] && needs_build; then
  say "pkg/ is missing or older than src/: building the WebAssembly package"
  script=$(node -e 'const s=(require("./package.json").scripts)||{};process.stdout.write(s["build:web"]?"build:web":s.build?"build":"")' 2>/dev/null || true)
  if [ -n "$script" ]; then
    npm run -s "$script" >&2
  else
    wasm-pack build --release --target web --out-dir pkg >&2
  fi
fi
[ -f pkg/pkflutter.js ] || { say "pkg/pkflutter.js not found; build the package first"; exit 1; }

# Copy into a temporary directory, then swap, so a running page never sees a
# half-copied package.
copy_dir() { # src dst [find-args...]
  src=$1; dst=$2; shift 2
  tmp="$dst.tmp.$$"
  rm -rf "$tmp"; mkdir -p "$tmp"
  (cd "$src" && find . -maxdepth 1 -type f "$@" -exec cp {} "$ROOT/$tmp/" \;)
  rm -rf "$dst"; mv "$tmp" "$dst"
}
# The package's own files (package.json "files": the JS layer in js/ and the
# web glue in pkg/), in their package layout, so the page imports
# ./pkflutter/js/web.mjs exactly as a user of the npm package would.
node -e '
const fs = require("fs"), path = require("path");
const files = require("./package.json").files.filter((f) => /^(js|pkg)\//.test(f) && !/\.(cjs|d\.cts)$/.test(f));
const tmp = "www/pkflutter.tmp." + process.pid;
fs.rmSync(tmp, { recursive: true, force: true });
for (const f of files) {
  if (!fs.existsSync(f)) {
    fs.rmSync(tmp, { recursive: true, force: true });
    console.error("start: " + f + " is missing; build the package first (npm run build)");
    process.exit(1);
  }
  fs.mkdirSync(path.join(tmp, path.dirname(f)), { recursive: true });
  fs.cpSync(f, path.join(tmp, f), { recursive: true });
}
fs.writeFileSync(path.join(tmp, "package.json"), fs.readFileSync("package.json"));
fs.rmSync("www/pkflutter", { recursive: true, force: true });
fs.renameSync(tmp, "www/pkflutter");
'
rm -rf www/pkg
copy_dir examples www/examples -name '*.json'
# www/examples/index.json: every example with its name (www/examples.json,
# committed, says which one opens first and the order of the others).
node -e '
const fs = require("fs");
const files = fs.readdirSync("www/examples").filter((f) => f.endsWith(".json") && f !== "index.json").sort();
const list = files.map((file) => {
  let name = file, description = "";
  try { const c = JSON.parse(fs.readFileSync("www/examples/" + file, "utf8")); name = c.name || file; description = c.description || ""; } catch {}
  return { file, name, description };
});
fs.writeFileSync("www/examples/index.json", JSON.stringify(list, null, 1) + "\n");
'

# www/offline-files.js: the files the service worker caches (www/sw.js).
node scripts/offline.mjs

[ "${PKFLUTTER_PREPARE_ONLY:-}" = 1 ] && exit 0
exec node scripts/serve.mjs
