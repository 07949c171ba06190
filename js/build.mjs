// Build the npm package's two WebAssembly targets with wasm-pack:
//   pkg/       --target web     ES module; call the default export init() once
//   pkg-node/  --target nodejs  CommonJS, loads the .wasm synchronously
// `node js/build.mjs [web] [nodejs]` builds only the targets named.
// wasm-opt must be npm's binaryen (node_modules/.bin, version 132): wasm-pack
// would otherwise download one (no internet here) or pick up an old system
// binaryen whose output fails to load (see shared/docs/toolchain.md).
import { execFileSync } from "node:child_process";
import { existsSync, rmSync, writeFileSync } from "node:fs";
import { delimiter, join } from "node:path";
import { fileURLToPath } from "node:url";
import { report } from "./size.mjs";

const root = fileURLToPath(new URL("..", import.meta.url));
const bin = join(root, "node_modules", ".bin");
if (!existsSync(join(bin, "wasm-opt"))) {
  console.error("js/build.mjs: node_modules/.bin/wasm-opt is missing; run `npm ci` first");
  process.exit(1);
}
const env = { ...process.env, PATH: `${bin}${delimiter}${process.env.PATH}` };

const all = [
  { target: "web", dir: "pkg", type: "module" },
  { target: "nodejs", dir: "pkg-node", type: "commonjs" },
];
// `node js/build.mjs web` (npm run build:web) builds pkg/ only, for the page.
const only = process.argv.slice(2);
const targets = only.length ? all.filter((t) => only.includes(t.target)) : all;
if (!targets.length) {
  console.error(`js/build.mjs: unknown target ${only.join(" ")}; expected web and/or nodejs`);
  process.exit(2);
}
for (const { target, dir, type } of targets) {
  rmSync(join(root, dir), { recursive: true, force: true });
  execFileSync(
    "wasm-pack",
    ["build", "--release", "--target", target, "--out-dir", dir, "--out-name", "pkflutter", "--no-pack"],
    { cwd: root, env, stdio: "inherit" },
  );
  // wasm-pack may leave a `.gitignore` of `*` (which would also hide the
  // files from `npm pack`); the package's own package.json and README are at
  // the top level, so drop any generated ones.
  for (const extra of [".gitignore", "package.json", "README.md", "LICENSE", "LICENSE-MIT", "LICENSE-APACHE"]) {
    rmSync(join(root, dir, extra), { force: true });
  }
  // Each folder states its module system, so that Node reads pkg/ as ESM and
  // pkg-node/ as CommonJS whatever the top-level package.json says.
  writeFileSync(join(root, dir, "package.json"), JSON.stringify({ type }, null, 2) + "\n");
}
report(join(root, "pkg", "pkflutter_bg.wasm"));
