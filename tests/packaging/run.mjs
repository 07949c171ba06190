// Packaging test: the npm tarball, installed into throwaway consumer projects
// the way a user installs it, gives the native CLI's flutter speed.
//
//   npm pack → pkflutter-X.Y.Z.tgz (in a temp dir)
//   consumer/ (Node ESM): npm install --no-audit --no-fund ./pkflutter-X.Y.Z.tgz
//     index.mjs  import { analyze } from "pkflutter"        (Node entry)
//                import init, * as web from "pkflutter/web" (browser entry, init with bytes)
//                import { createPool } from "pkflutter/worker" (worker pool, abort)
//     index.cjs  require("pkflutter") (and the same module through import())
//     check.ts, check.cts  tsc --noEmit against the installed declarations (ESM and CommonJS)
//   each must match `cargo run --release -q -- examples/flat-plate-section.json`
//   to 1e-9 relative.
//
// Run after `npm run build`: `npm run test:pack` (or node tests/packaging/run.mjs).
// PKFLUTTER_KEEP_PACK=1 keeps the temp dir for inspection.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("../..", import.meta.url));
const example = join(root, "examples", "flat-plate-section.json");
const npm = process.platform === "win32" ? "npm.cmd" : "npm";
let tmp, consumer, tarball, native;

function run(cmd, args, cwd) {
  try {
    return execFileSync(cmd, args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
  } catch (e) {
    throw new Error(`${cmd} ${args.join(" ")} failed in ${cwd}:\n${e.stdout ?? ""}${e.stderr ?? ""}`, { cause: e });
  }
}
const close = (got, want) => Math.abs(got - want) <= 1e-9 * Math.abs(want);

before(() => {
  tmp = mkdtempSync(join(tmpdir(), "pkflutter-pack-"));
  const packed = JSON.parse(run(npm, ["pack", "--json", "--pack-destination", tmp], root));
  tarball = join(tmp, packed[0].filename);
  globalThis.packedFiles = packed[0].files.map((f) => f.path);
  consumer = join(tmp, "consumer");
  mkdirSync(consumer);
  writeFileSync(
    join(consumer, "package.json"),
    JSON.stringify({ name: "consumer", private: true, type: "module" }, null, 2),
  );
  run(npm, ["install", "--no-audit", "--no-fund", "--no-package-lock", tarball], consumer);
  const cli = run("cargo", ["run", "--release", "-q", "--bin", "pkflutter", "--", example], root);
  native = JSON.parse(cli).flutter;
  assert.ok(native && native.velocity_m_s > 0, "the native CLI finds flutter in the example");
});

after(() => {
  if (process.env.PKFLUTTER_KEEP_PACK === "1") console.log(`kept ${tmp}`);
  else if (tmp) rmSync(tmp, { recursive: true, force: true });
});

test("the tarball holds the JS layer, both builds, the types and the README, and no sources", () => {
  const files = globalThis.packedFiles;
  for (const f of [
    "package.json",
    "js/README.md",
    "js/api.mjs",
    "js/api.cjs",
    "js/types.d.ts",
    "js/web.mjs",
    "js/web.d.mts",
    "js/node.cjs",
    "js/node.d.cts",
    "js/node.mjs",
    "js/node.d.mts",
    "js/worker.mjs",
    "js/worker-node.mjs",
    "js/worker.d.mts",
    "js/pool.mjs",
    "js/pool-serve.mjs",
    "js/pool-worker.mjs",
    "js/pool-worker-node.mjs",
    "pkg/pkflutter.js",
    "pkg/pkflutter_bg.wasm",
    "pkg/package.json",
    "pkg-node/pkflutter.js",
    "pkg-node/pkflutter_bg.wasm",
    "pkg-node/package.json",
  ]) {
    assert.ok(files.includes(f), `${f} missing from the tarball`);
  }
  for (const f of files) {
    assert.ok(!/^(src|tests|target|node_modules|www|scripts)\//.test(f), `${f} should not be packed`);
    assert.ok(
      !/^js\/(build|bench|size|native-results|require-build)\.mjs$|typed-usage|www-globals/.test(f),
      `${f} is not for users`,
    );
  }
});

test("Node ESM consumer: the Node, web and worker entries give the CLI's flutter speed", () => {
  writeFileSync(
    join(consumer, "index.mjs"),
    `import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { analyze, version, PkflutterError } from "pkflutter";
import init, * as web from "pkflutter/web";
import { createPool, PkflutterError as PoolError } from "pkflutter/worker";

const c = JSON.parse(readFileSync(process.argv[2], "utf8"));
const node = analyze(c).flutter;
const wasm = readFileSync(createRequire(import.meta.url).resolve("pkflutter/pkflutter_bg.wasm"));
await init({ module_or_path: wasm });
const browser = web.analyze(JSON.stringify(c)).flutter;
let error;
try { analyze({ ...c, deck_width: "31 m" }); } catch (e) {
  error = { code: e.code, path: e.path, isError: e instanceof Error, isPk: e instanceof PkflutterError, name: e.name };
}
const pool = createPool({ size: 2 });
const [a, b] = await Promise.all([pool.analyze(c), pool.call("analyze", [JSON.stringify(c)])]);
const aborted = await pool.analyze(c, { signal: AbortSignal.abort() }).catch((e) => e.name);
const poolError = await pool.analyze({ ...c, deck_width: NaN }).catch((e) => [e instanceof PoolError, e.path]);
pool.terminate();
console.log(JSON.stringify({ node, browser, pool: [a.flutter, b.flutter], aborted, poolError, version: version(), error }));
`,
  );
  const out = JSON.parse(run(process.execPath, ["index.mjs", example], consumer));
  assert.ok(
    close(out.node.velocity_m_s, native.velocity_m_s),
    `node ${out.node.velocity_m_s} vs CLI ${native.velocity_m_s}`,
  );
  assert.ok(
    close(out.browser.velocity_m_s, native.velocity_m_s),
    `web ${out.browser.velocity_m_s} vs CLI ${native.velocity_m_s}`,
  );
  assert.deepEqual(out.pool, [out.node, out.node], "the pool gives the synchronous result");
  assert.ok(close(out.node.frequency_hz, native.frequency_hz));
  assert.equal(out.node.mode, native.mode);
  assert.equal(out.aborted, "AbortError");
  assert.deepEqual(out.poolError, [true, "/deck_width"]);
  assert.deepEqual(out.error, {
    code: "invalid_input",
    path: "/deck_width",
    isError: true,
    isPk: true,
    name: "PkflutterError",
  });
});

test("CommonJS consumer: require('pkflutter') loads synchronously; import() gives the same module", () => {
  writeFileSync(
    join(consumer, "index.cjs"),
    `const pk = require("pkflutter");
const c = JSON.parse(require("node:fs").readFileSync(process.argv[2], "utf8"));
let isPk;
try { pk.analyze({}); } catch (e) { isPk = e instanceof pk.PkflutterError && e.name === "PkflutterError"; }
import("pkflutter").then((esm) => {
  const same = esm.analyze === pk.analyze && esm.PkflutterError === pk.PkflutterError && require("pkflutter/node") === pk;
  console.log(JSON.stringify({ flutter: pk.analyze(c).flutter, isPk, same }));
});
`,
  );
  const out = JSON.parse(run(process.execPath, ["index.cjs", example], consumer));
  assert.ok(close(out.flutter.velocity_m_s, native.velocity_m_s));
  assert.equal(out.isPk, true);
  assert.equal(out.same, true, "one module instance for require and import");
});

test("TypeScript consumer: the installed declarations type-check, ESM and CommonJS", () => {
  writeFileSync(
    join(consumer, "check.ts"),
    `import { analyze, PkflutterError, type Case, type AnalysisResult } from "pkflutter";
import init, { validate, derivativeCurves } from "pkflutter/web";
import { createPool, type Pool } from "pkflutter/worker";
const c: Case = { deck_width: 31, derivatives: { p: { theodorsen: {} } },
  structure: { section: { mass: 1, inertia: 1, derivatives: "p", modes: [{ dof: "heave", frequency_hz: 0.1, damping_ratio: 0.005 }] } },
  wind: { u_min: 1, u_max: 2, u_step: 1 } };
export async function f(signal: AbortSignal): Promise<number | undefined> {
  await init();
  const problems: { code: string }[] = validate(c);
  const sets: number = derivativeCurves(c, { points: 10 }).sets.length;
  const pool: Pool = createPool({ size: 1 });
  const viaPool: AnalysisResult = await pool.analyze(c, { signal });
  try { const r: AnalysisResult = analyze(c); return r.flutter?.velocity_m_s ?? problems.length + sets + viaPool.modes.length; }
  catch (e) { return e instanceof PkflutterError ? e.problems.length : undefined; }
}
`,
  );
  writeFileSync(
    join(consumer, "check.cts"),
    `import { analyze, PkflutterError, type AnalysisResult, type Problem } from "pkflutter";
import pk = require("pkflutter");
export function g(text: string): number {
  try { const r: AnalysisResult = analyze(text); return r.modes.length; }
  catch (e) { const list: Problem[] = e instanceof PkflutterError ? e.problems : pk.validate(text); return list.length; }
}
`,
  );
  writeFileSync(
    join(consumer, "tsconfig.json"),
    JSON.stringify({
      compilerOptions: {
        strict: true,
        noEmit: true,
        module: "nodenext",
        moduleResolution: "nodenext",
        target: "es2022",
        lib: ["es2022", "dom"],
        types: [],
      },
      files: ["check.ts", "check.cts"],
    }),
  );
  const tsc = join(root, "node_modules", "typescript", "bin", "tsc");
  run(process.execPath, [tsc, "-p", "tsconfig.json"], consumer);
});
