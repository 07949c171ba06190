// Instruction count of the wasm package's analysis, for callgrind under V8
// (exact and repeatable where wall time on a shared machine is not):
//
//   valgrind --tool=callgrind --smc-check=all-non-file node --single-threaded \
//     --no-liftoff --no-wasm-tier-up --no-wasm-lazy-compilation \
//     scripts/count-wasm.cjs K [CASE]
//
// runs K `analyzeText` calls of the Node build (pkg-node/, `npm run build`;
// PKFLUTTER_PKG=dir for another build of the same source: the export takes
// the case as UTF-8 bytes, which the layer's callExport, js/api.cjs, encodes
// in each call as the package does) on CASE (default
// target/bench-cases/b-modal-18.json, written by
// `cargo bench --bench flutter -- --write-cases`). Instructions per analysis
// = (Ir at K = 3 − Ir at K = 1) / 2: the difference removes Node's start,
// the module's compilation (TurboFan only, eagerly: the flags above) and
// the reading of the case. Prints the first result's flutter speed of each
// call so that a broken build shows.
"use strict";
const { readFileSync } = require("node:fs");
const { join, resolve } = require("node:path");

const root = join(__dirname, "..");
const k = Number(process.argv[2] ?? "1");
const file = resolve(process.argv[3] ?? join(root, "target", "bench-cases", "b-modal-18.json"));
const pkg = require(join(resolve(root, process.env.PKFLUTTER_PKG ?? "pkg-node"), "pkflutter.js"));
const { callExport } = require(join(root, "js", "api.cjs"));
const text = readFileSync(file, "utf8");
for (let i = 0; i < k; i++) {
  const out = JSON.parse(callExport(pkg, "analyzeText", [text]));
  console.log(i, out.flutter?.velocity_m_s ?? "no flutter speed");
}
