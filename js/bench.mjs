// WebAssembly benchmark in Node: `npm run bench` (after `npm run build` and
// `cargo bench --bench flutter`, whose medians give the wasm/native ratio).
//
// Same cases as the native benchmark (benches/support/cases.rs is the one source of
// truth; `cargo bench --bench flutter -- --write-cases` writes them to
// target/bench-cases/, which this script does itself when they are missing).
// Each timing is the package's `analyze(case)` (the JS layer, js/api.mjs, as
// users call it) on the case as a plain object (strict serialisation to JSON
// text, parse, build, sweep, refine, Scanlan, result text back and
// JSON.parse), median CPU time of the main thread over at least 10 runs after a
// warm-up (CPU time, not wall time: the machine may be shared). Not a test: it asserts
// nothing, it prints the medians, the ratios and the targets of the issue.
//
//   node js/bench.mjs               headline cases (a)-(d), wasm size
//   node js/bench.mjs --scaling     also the scaling series (slow, ~2 min)
//   PKFLUTTER_PKG=dir node js/bench.mjs   the layer over another build of
//                                   the Node glue (default pkg-node/)
//   PKFLUTTER_NO_HARNESS=1          skip the core rows (benches/wasm-harness)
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
const require = createRequire(import.meta.url);
// the public API (js/api.cjs, as require("pkflutter") uses it) over the glue of pkgDir
const layer = require("./api.cjs");
const pk = layer.createApi(require(join(pkgDir, "pkflutter.js")));

const target = process.env.CARGO_TARGET_DIR ? resolve(process.env.CARGO_TARGET_DIR) : join(root, "target");
const caseDir = join(target, "bench-cases");
const resultDir = join(target, "bench-results");
if (!existsSync(join(caseDir, "scaling-index.json"))) {
  console.log("writing the benchmark cases (cargo bench --bench flutter -- --write-cases) ...");
  execFileSync("cargo", ["bench", "--bench", "flutter", "--", "--write-cases"], { cwd: root, stdio: "inherit" });
}
const load = (file) => JSON.parse(readFileSync(join(caseDir, file), "utf8"));

// CPU time of this (the main JS) thread in ms, as the native benchmark
// measures it: Linux /proc/thread-self/schedstat; wall time elsewhere.
const schedstat = "/proc/thread-self/schedstat";
const cpuMs = existsSync(schedstat)
  ? () => Number(readFileSync(schedstat, "utf8").split(" ")[0]) / 1e6
  : () => performance.now();

/**
 * Median CPU time in ms of one call of `f`: one warm-up, then ≥ `min`
 * samples and ≥ `seconds`, each sample a batch of calls long enough
 * (≥ `batchMs`) that the clock's granularity (a scheduler tick, 4 ms here)
 * does not matter.
 */
function median(f, { min = 10, seconds = 3, max = 200, batchMs = 200 } = {}) {
  const w = performance.now();
  f();
  const once = Math.max(performance.now() - w, 1e-3);
  const reps = Math.max(1, Math.ceil(batchMs / once));
  const t = [];
  const start = performance.now();
  while (t.length < min || (performance.now() - start < seconds * 1e3 && t.length < max)) {
    const s = cpuMs();
    for (let i = 0; i < reps; i++) f();
    t.push((cpuMs() - s) / reps);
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
const DT = JSON.stringify(D);

const rows = [];
function bench(name, f, targetMs) {
  const ms = median(f);
  rows.push({ name, wasm: ms, native: native[name], target: targetMs });
  const nat = native[name];
  console.log(
    `  ${name.padEnd(34)} ${ms.toFixed(3).padStart(10)} ms` +
      (nat ? `   native ${nat.toFixed(3)} ms, ratio ${(ms / nat).toFixed(2)}` : ""),
  );
}

console.log(
  `pkflutter ${pk.version()} (${pkgDir}), Node ${process.version}, ${cpus()[0]?.model ?? "?"} × ${cpus().length}`,
);
console.log("wasm medians:");
bench("a_luling_profile/analyze", () => pk.analyze(A), 10);
bench("b_modal_18/analyze", () => pk.analyze(B), 100);
bench("c_modal_12/analyze", () => pk.analyze(C), 150);
bench("d_frame_2000/analyze", () => pk.analyze(D), null);
// validation alone: the JS -> JSON conversion and parsing that every call pays
bench("d_frame_2000/validate", () => pk.validate(D), null);
bench("d_frame_2000/validate_text", () => pk.validate(DT), null);
bench("d_frame_2000/analyze_text", () => pk.analyze(DT), null);
// the layer's strict serialisation alone (one walk + one JSON.stringify)
bench("d_frame_2000/serialize", () => layer.toJsonText(D), null);
// The core without the binding: benches/wasm-harness (a cdylib over the same
// crate, same release profile, wasm-opt -O as wasm-pack does) for what the
// package does not expose: assembly alone and the exact oracle, and the
// analysis without the JS <-> JSON conversion.
const harness = loadHarness();
if (harness) {
  console.log("wasm core (benches/wasm-harness, no JS conversion):");
  const core = (name, file, fn, targetMs) => {
    harness.load(file);
    const ms = median(() => harness.exports[fn]());
    const nat = native[name];
    rows.push({ name: `${name} [core]`, wasm: ms, native: nat, target: targetMs });
    console.log(
      `  ${name.padEnd(34)} ${ms.toFixed(3).padStart(10)} ms` +
        (nat ? `   native ${nat.toFixed(3)} ms, ratio ${(ms / nat).toFixed(2)}` : ""),
    );
  };
  core("a_luling_profile/analyze", "a-luling-profile.json", "bench_analyze", 10);
  core("b_modal_18/analyze", "b-modal-18.json", "bench_analyze", 100);
  core("c_modal_12/analyze", "c-modal-12.json", "bench_analyze", 150);
  core("d_frame_2000/assembly", "d-frame-2000.json", "bench_assembly", 20);
  core("d_frame_2000/analyze", "d-frame-2000.json", "bench_analyze", null);
  core("e_oracle_profile/lowest", "a-luling-profile.json", "bench_oracle", null);
}

function loadHarness() {
  if (process.env.PKFLUTTER_NO_HARNESS) return null;
  const dir = join(target, "bench-wasm-harness");
  const built = join(dir, "wasm32-unknown-unknown", "release", "pkflutter_bench_wasm.wasm");
  const opt = join(dir, "pkflutter_bench_wasm.opt.wasm");
  try {
    execFileSync(
      "cargo",
      [
        "build",
        "--release",
        "--target",
        "wasm32-unknown-unknown",
        "--manifest-path",
        join(root, "benches", "wasm-harness", "Cargo.toml"),
      ],
      { cwd: root, env: { ...process.env, CARGO_TARGET_DIR: dir }, stdio: ["ignore", "ignore", "inherit"] },
    );
    const wasmOpt = join(root, "node_modules", ".bin", "wasm-opt");
    if (existsSync(wasmOpt))
      execFileSync(wasmOpt, [
        "-O",
        "--enable-simd",
        "--enable-bulk-memory",
        "--enable-nontrapping-float-to-int",
        "--enable-sign-ext",
        "--enable-mutable-globals",
        "--enable-reference-types",
        "--enable-multivalue",
        built,
        "-o",
        opt,
      ]);
  } catch (e) {
    console.log(`(benches/wasm-harness did not build: ${e.message.split("\n")[0]}; core rows left out)`);
    return null;
  }
  const mod = new WebAssembly.Module(readFileSync(existsSync(opt) ? opt : built));
  // the crate's wasm-bindgen imports are never called by the harness
  const imports = {};
  for (const { module, name } of WebAssembly.Module.imports(mod)) {
    (imports[module] ??= {})[name] = () => {
      throw new Error(`harness: unexpected call of ${module}.${name}`);
    };
  }
  const { exports } = new WebAssembly.Instance(mod, imports);
  return {
    exports,
    load(file) {
      const text = readFileSync(join(caseDir, file));
      const ptr = exports.bench_alloc(text.length);
      new Uint8Array(exports.memory.buffer, ptr, text.length).set(text);
      if (exports.bench_load(ptr, text.length) !== 1) throw new Error(`harness: ${file} is not a valid case`);
    },
  };
}

const bytes = readFileSync(wasmFile);
const gz = gzipSync(bytes, { level: 9 }).length;

console.log("\n| case | wasm median (ms) | native median (ms) | wasm/native | target (wasm) | met |");
console.log("|---|---:|---:|---:|---:|---|");
for (const r of rows) {
  const ratio = r.native ? r.wasm / r.native : NaN;
  const met =
    r.target == null
      ? ""
      : r.wasm <= r.target && !(ratio > 1.3)
        ? "yes"
        : r.wasm <= r.target
          ? "time yes, ratio no"
          : "no";
  console.log(
    `| ${r.name} | ${r.wasm.toFixed(2)} | ${r.native ? r.native.toFixed(2) : "n/a"} | ${Number.isFinite(ratio) ? ratio.toFixed(2) : "n/a"} | ${r.target == null ? "" : `≤ ${r.target} ms, ratio ≤ 1.3`} | ${met} |`,
  );
}
console.log(
  `\n.wasm: ${bytes.length} bytes raw, ${gz} bytes gzip -9 (${(gz / 1024).toFixed(1)} KiB; target ≤ 200 KB): ${gz <= 200_000 ? "met" : "not met"}`,
);

const out = {
  package: pkgDir,
  node: process.version,
  cpu: cpus()[0]?.model,
  cpus: cpus().length,
  wasm_bytes: bytes.length,
  wasm_gzip: gz,
  rows,
};

if (process.argv.includes("--scaling")) {
  const nsFile = join(resultDir, "native-scaling.json");
  const ns = existsSync(nsFile) ? JSON.parse(readFileSync(nsFile, "utf8")) : [];
  console.log(`\n| case | wasm run (ms${harness ? ", core" : ""}) | native run (ms) | wasm/native |`);
  console.log("|---|---:|---:|---:|");
  out.scaling = [];
  for (const { file, label } of load("scaling-index.json")) {
    // the core (harness) when built: the compute cost, without JS conversion
    let ms;
    if (harness) {
      harness.load(file);
      ms = median(() => harness.exports.bench_analyze(), { min: 3, seconds: 1, batchMs: 100 });
    } else {
      const c = load(file);
      ms = median(() => pk.analyze(c), { min: 3, seconds: 1, batchMs: 100 });
    }
    const nat = ns.find((r) => r.file === file)?.run_ms;
    out.scaling.push({ file, label, run_ms: ms, native_ms: nat, core: !!harness });
    console.log(
      `| ${label} | ${ms.toFixed(2)} | ${nat ? nat.toFixed(2) : "n/a"} | ${nat ? (ms / nat).toFixed(2) : "n/a"} |`,
    );
  }
}

mkdirSync(resultDir, { recursive: true });
writeFileSync(join(resultDir, "wasm.json"), JSON.stringify(out, null, 2) + "\n");
