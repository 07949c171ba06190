// The page's access to the pkflutter package, used exactly as a user of the
// npm package would: the browser entry on the main thread (validation, pasted
// tables, derivative curves, CSV), and the worker pool of `pkflutter/worker`
// for analyses, so a long run never freezes the page. scripts/start.sh copies
// the package's files, in their package layout, to www/pkflutter/.

import init, * as pk from "./pkflutter/js/web.mjs";
import { createPool } from "./pkflutter/js/worker.mjs";

/** @type {import('./pkflutter/js/worker.mjs').Pool | null} */
let pool = null;

/**
 * Compile the WebAssembly module once, instantiate it on the main thread and
 * hand the same compiled module to the analysis worker (no second fetch or
 * compile there).
 */
export async function start() {
  const url = new URL("./pkflutter/pkg/pkflutter_bg.wasm", import.meta.url);
  const module = await WebAssembly.compileStreaming(fetch(url));
  await init({ module_or_path: module });
  pool = createPool({ size: 1, wasm: module });
  return pk;
}

export { pk };

/**
 * Analyse a case (its JSON text) in the worker pool; rejects with an
 * AbortError when `signal` aborts, with a PkflutterError for a bad case.
 * @param {string} caseText @param {AbortSignal} signal
 */
export function analyzeInWorker(caseText, signal) {
  if (!pool) throw new Error("the analysis worker is not started");
  return pool.analyze(caseText, { signal });
}

// A module of one function using a v128 (the test of the wasm-feature-detect
// project): valid exactly when the engine supports WebAssembly SIMD.
export function wasmSimdSupported() {
  try {
    return WebAssembly.validate(
      new Uint8Array([
        0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11,
      ]),
    );
  } catch {
    return false;
  }
}
