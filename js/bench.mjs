// WebAssembly benchmark in Node: `npm run bench` (after `npm run build` and
// `cargo bench --bench flutter`, whose medians give the wasm/native ratio).
//
// Same cases as the native benchmark (benches/cases.rs is the one source of
// truth; `cargo bench --bench flutter -- --write-cases` writes them to
// target/bench-cases/, which this script does itself when they are missing).
// Each timing is the package's `analyze(case)` on the case as a plain object
// (conversion from JS, parse, build, sweep, refine, Scanlan, result back to
// JS), median of at least 10 runs after a warm-up. Not a test: it asserts
// nothing, it prints the medians, the ratios and the targets of the issue.
//
//   node js/bench.mjs               headline cases (a)-(d), wasm size
//   node js/bench.mjs --scaling     also the scaling series (slow, ~2 min)
//   PKFLUTTER_PKG=dir node js/bench.mjs   another build of the package
//                                   (default pkg-node/)
import { execFileSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { cpus } from "node:os";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";

const root = fileURLToPath(new URL("..", import.meta.url));
const pkgDir = resolve(root, process.env.PKFLUTTER_PKG ?? "pkg-node");
const wasmFile = join(pkgDir, "pkflutter_bg.wasm");
if (!existsSync(wasmFile)) {
  console.error(`js/bench.mjs: ${wasmFile} is missing; run \`npm run build\` first`);
  process.exit(1);
}
const pk = createRequire(import.meta.url)(join(pkgDir, "pkflutter.js"));

const target = process.env.CARGO_TARGET_DIR ? resolve(process.env.CARGO_TARGET_DIR) : join(root, "target");
const caseDir = join(target, "bench-cases");
const resultDir = join(target, "bench-results");
if (!existsSync(join(caseDir, "scaling-index.json"))) {
  console.log("writing the benchmark cases (cargo bench --bench flutter -- --write-cases) ...");
  execFileSync("cargo", ["bench", "--bench", "flutter", "--", "--write-cases"], { cwd: root, stdio: "inherit" });
}
const load = (file) => JSON.parse(readFileSync(join(caseDir, file), "utf8"));

/** Median wall time in ms of `f`: one warm-up, then ≥ `min` runs and ≥ `seconds`. */
function median(f, { min = 10, seconds = 3, max = 200 } = {}) {
  f();
  const t = [];
  const start = performance.now();
  while (t.length < min || (performance.now() - start < seconds * 1e3 && t.length < max)) {
    const s = performance.now();
    f();
    t.push(performance.now() - s);
  }
  t.sort((a, b) => a - b);
  const n = t.length;
  return n % 2 ? t[(n - 1) / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

const nativeFile = join(resultDir, "native.json");
const native = existsSync(nativeFile) ? JSON.parse(readFileSync(nativeFile, "utf8")) : {};
if (!existsSync(nativeFile)) console.log(`(no ${nativeFile}: run \`cargo bench --bench flutter\` for the ratios)`);

const A = load("a-luling-profile.json");
const B = load("b-modal-18.json");
const C = load("c-modal-12.json");
const D = load("d-frame-2000.json");
const D1 = load("d-frame-2000-two-speeds.json");

const rows = [];
function bench(name, f, targetMs) {
  const ms = median(f);
  rows.push({ name, wasm: ms, native: native[name], target: targetMs });
  const nat = native[name];
  console.log(`  ${name.padEnd(34)} ${ms.toFixed(3).padStart(10)} ms` + (nat ? `   native ${nat.toFixed(3)} ms, ratio ${(ms / nat).toFixed(2)}` : ""));
}

console.log(`pkflutter ${pk.version()} (${pkgDir}), Node ${process.version}, ${cpus()[0]?.model ?? "?"} × ${cpus().length}`);
console.log("wasm medians:");
bench("a_luling_profile/analyze", () => pk.analyze(A), 10);
bench("b_modal_18/analyze", () => pk.analyze(B), 100);
bench("c_modal_12/analyze", () => pk.analyze(C), 150);
bench("d_frame_2000/analyze", () => pk.analyze(D), null);
bench("d_frame_2000/validate", () => pk.validate(D), null);
bench("d_frame_2000/analyze_two_speeds", () => pk.analyze(D1), null);
// The package has no "assembly only" entry point: a run at two wind speeds
// minus validation (JS conversion and parsing) is assembly plus a 24-point
// sweep, an upper bound on assembly alone.
const get = (n) => rows.find((r) => r.name === n);
const asm = get("d_frame_2000/analyze_two_speeds").wasm - get("d_frame_2000/validate").wasm;
const asmNative = native["d_frame_2000/analyze_two_speeds"] - native["d_frame_2000/validate"];
rows.push({ name: "d_frame_2000/assembly (two speeds − validate)", wasm: asm, native: asmNative, target: 20 });
console.log(`  ${"d: assembly ≤ two speeds − validate".padEnd(34)} ${asm.toFixed(3).padStart(10)} ms`);

const bytes = readFileSync(wasmFile);
const gz = gzipSync(bytes, { level: 9 }).length;

console.log("\n| case | wasm median (ms) | native median (ms) | wasm/native | target (wasm) | met |");
console.log("|---|---:|---:|---:|---:|---|");
for (const r of rows) {
  const ratio = r.native ? r.wasm / r.native : NaN;
  const met = r.target == null ? "" : r.wasm <= r.target && !(ratio > 1.5) ? "yes" : r.wasm <= r.target ? "time yes, ratio no" : "no";
  console.log(
    `| ${r.name} | ${r.wasm.toFixed(2)} | ${r.native ? r.native.toFixed(2) : "n/a"} | ${Number.isFinite(ratio) ? ratio.toFixed(2) : "n/a"} | ${r.target == null ? "" : `≤ ${r.target} ms, ratio ≤ 1.5`} | ${met} |`,
  );
}
console.log(`| e_oracle_profile/lowest | n/a (not in the package API) | ${native["e_oracle_profile/lowest"]?.toFixed(2) ?? "n/a"} | | | |`);
console.log(`\n.wasm: ${bytes.length} bytes raw, ${gz} bytes gzip -9 (${(gz / 1024).toFixed(1)} KiB; target ≤ 250 KB): ${gz <= 250_000 ? "met" : "not met"}`);

const out = { package: pkgDir, node: process.version, cpu: cpus()[0]?.model, cpus: cpus().length, wasm_bytes: bytes.length, wasm_gzip: gz, rows };

if (process.argv.includes("--scaling")) {
  const nsFile = join(resultDir, "native-scaling.json");
  const ns = existsSync(nsFile) ? JSON.parse(readFileSync(nsFile, "utf8")) : [];
  console.log("\n| case | wasm run (ms) | native run (ms) | wasm/native |");
  console.log("|---|---:|---:|---:|");
  out.scaling = [];
  for (const { file, label } of load("scaling-index.json")) {
    const c = load(file);
    const ms = median(() => pk.analyze(c), { min: 3, seconds: 1 });
    const nat = ns.find((r) => r.file === file)?.run_ms;
    out.scaling.push({ file, label, run_ms: ms, native_ms: nat });
    console.log(`| ${label} | ${ms.toFixed(2)} | ${nat ? nat.toFixed(2) : "n/a"} | ${nat ? (ms / nat).toFixed(2) : "n/a"} |`);
  }
}

mkdirSync(resultDir, { recursive: true });
writeFileSync(join(resultDir, "wasm.json"), JSON.stringify(out, null, 2) + "\n");
