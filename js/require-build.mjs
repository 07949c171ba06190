// Fail early, with the fix, when the package has not been built; bring
// js/api.cjs (generated from js/api.mjs) up to date, which needs no build.
import { existsSync, readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { cjsTwin, writeCjsTwin } from "./build.mjs";

const at = (f) => fileURLToPath(new URL(`../${f}`, import.meta.url));
const missing = [
  "pkg/pkflutter.js",
  "pkg/pkflutter_bg.wasm",
  "pkg-node/pkflutter.js",
  "pkg-node/pkflutter_bg.wasm",
].filter((f) => !existsSync(at(f)));
if (missing.length) {
  console.error(`not built: ${missing.join(", ")} missing; run \`npm run build\` first`);
  process.exit(1);
}
const twin = cjsTwin(readFileSync(at("js/api.mjs"), "utf8"));
if (!existsSync(at("js/api.cjs")) || readFileSync(at("js/api.cjs"), "utf8") !== twin) {
  writeCjsTwin();
  console.error("js/api.cjs regenerated from js/api.mjs");
}
