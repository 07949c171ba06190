// pkflutter for browsers and bundlers (the package's "." outside Node, and
// "pkflutter/web"): the public API of js/api.mjs over the web glue
// (../pkg/pkflutter.js, wasm-pack --target web). Call `await init()` (or
// initSync) once before any other function.
//
// The glue is reached by a relative path that holds in the package layout
// (js/ beside pkg/), so a copy of the package's files in that layout (as the
// page's www/pkflutter/) works without a bundler.
import initGlue, * as raw from "../pkg/pkflutter.js";
import { createApi, PkflutterError } from "./api.mjs";

let loaded = false;

/**
 * Load the WebAssembly module: with no argument, fetch pkflutter_bg.wasm next
 * to pkg/pkflutter.js; or `{module_or_path}`: a URL, a Response, bytes or a
 * WebAssembly.Module.
 */
export default async function init(options) {
  await initGlue(options);
  loaded = true;
}

/** Load the WebAssembly module synchronously: `{module}`, bytes or a
 * WebAssembly.Module (for workers, or this build under Node). */
export function initSync(options) {
  raw.initSync(options);
  loaded = true;
}

export { init };
export { PkflutterError };

const api = createApi(raw, () => !loaded);

export const {
  analyze,
  sensitivity,
  validate,
  scanlanCriterion,
  bridgeModes,
  theodorsenTable,
  convertTable,
  parseTable,
  derivativeCurves,
  curvesCsv,
  summaryCsv,
  mechanismCsv,
  sensitivityCsv,
  parseShapes,
  importFrame,
  importModes,
  solveFor,
  uncertaintySamples,
  uncertaintySummary,
  uncertaintyFosm,
  uncertaintySamplesCsv,
  uncertaintyHistogramCsv,
  version,
} = api;
