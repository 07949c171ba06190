// WebAssembly benchmark of bridgeModes (BENCHMARKS.md, "Suspension-bridge
// modes"): the package's bridgeModes(case) in Node on
// examples/suspension-bridge-parameters.json with 100 elements and 12 modes
// (4 per family), after `npm run build`. Median and fastest of 30 runs after
// a warm-up, wall time (the machine may be shared: the fastest run is the
// better estimate then). Not a test: it asserts nothing.
// `node js/bench-bridge.mjs`; native: `cargo bench --bench bridge`.
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const pk = require("./node.cjs");
const c = JSON.parse(readFileSync(new URL("../examples/suspension-bridge-parameters.json", import.meta.url), "utf8"));
console.log("| elements | modes | bridgeModes, wasm in Node (median ms) | fastest (ms) |");
console.log("|---|---|---|---|");
for (const elements of [50, 100, 200]) {
  c.structure.suspension_bridge.elements = elements;
  c.structure.suspension_bridge.modes = { vertical: 4, torsional: 4, lateral: 4 };
  pk.bridgeModes(c);
  const t = [];
  for (let i = 0; i < 30; i++) {
    const t0 = process.hrtime.bigint();
    pk.bridgeModes(c);
    t.push(Number(process.hrtime.bigint() - t0) / 1e6);
  }
  t.sort((a, b) => a - b);
  console.log(`| ${elements} | 12 | ${t[15].toFixed(2)} | ${t[0].toFixed(2)} |`);
}
