// The page's access to the pkflutter package, used exactly as a user of the
// npm package would: the browser entry on the main thread (validation, pasted
// tables, derivative curves, CSV), and the worker pool of `pkflutter/worker`
// for analyses, so a long run never freezes the page. scripts/start.sh copies
// the package's files, in their package layout, to www/pkflutter/.

import init, * as pk from "./pkflutter/js/web.mjs";
import { createPool } from "./pkflutter/js/worker.mjs";

/** @type {import('./pkflutter/js/worker.mjs').Pool | null} */
let pool = null;
/** @type {WebAssembly.Module | null} */
let compiled = null;

/** One worker per logical core the browser reports (1 to 64, the pool's limit). */
function workerCount() {
  const n = Math.floor(Number(globalThis.navigator?.hardwareConcurrency) || 1);
  return Math.max(1, Math.min(64, n));
}

/**
 * Compile the WebAssembly module once, instantiate it on the main thread and
 * hand the same compiled module to the workers (no second fetch or compile
 * there). The pool has `navigator.hardwareConcurrency` workers: an analysis
 * takes one, a Monte Carlo run spreads its chunks of samples over all.
 */
export async function start() {
  const url = new URL("./pkflutter/pkg/pkflutter_bg.wasm", import.meta.url);
  const module = await WebAssembly.compileStreaming(fetch(url));
  compiled = module;
  await init({ module_or_path: module });
  pool = createPool({ size: workerCount(), wasm: module });
  return pk;
}

export { pk };

/** The compiled WebAssembly module (for the page's case worker, state/large.js). */
export function wasmModule() {
  if (!compiled) throw new Error("the package is not started");
  return compiled;
}

/** The number of workers in the pool (0 before start). */
export function workers() {
  return pool ? pool.size : 0;
}

/**
 * Any of the package's functions in a worker (`pool.call`); rejects with an
 * AbortError when `signal` aborts.
 * @template {import('./pkflutter/js/types.js').FunctionName} N
 * @param {N} name @param {Parameters<import('./pkflutter/js/types.js').Functions[N]>} args @param {AbortSignal} signal
 * @returns {Promise<ReturnType<import('./pkflutter/js/types.js').Functions[N]>>}
 */
export function callInWorker(name, args, signal) {
  if (!pool) throw new Error("the analysis workers are not started");
  return pool.call(name, args, { signal });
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
