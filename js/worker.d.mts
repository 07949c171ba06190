// Declarations of "pkflutter/worker" (js/worker.mjs in browsers, js/worker-node.mjs under Node).
import type { AnalysisResult, CaseInput, FunctionName, Functions } from "./types.js";

export { PkflutterError } from "./types.js";

export interface PoolOptions {
  /** Number of workers, 1 to 64 (default: the cores less one, 1 to 4). */
  size?: number;
  /** Browsers: what each worker loads the WebAssembly module from (a
   * WebAssembly.Module compiled once, bytes or a URL); default
   * pkg/pkflutter_bg.wasm of the package. Ignored under Node. */
  wasm?: WebAssembly.Module | BufferSource | URL | string;
}

export interface CallOptions {
  /** Aborting it rejects the call (with the signal's reason, by default an
   * AbortError DOMException); a running computation's worker is ended and
   * replaced. */
  signal?: AbortSignal;
}

/** Workers that run the package's functions asynchronously. Calls queue when
 * every worker is busy; results do not depend on the pool's size. */
export interface Pool {
  /** The number of workers. */
  readonly size: number;
  /** analyze(case) in a worker. */
  analyze(c: CaseInput, options?: CallOptions): Promise<AnalysisResult>;
  /** Any of the package's functions in a worker: `call("validate", [c])`. */
  call<N extends FunctionName>(
    name: N,
    args: Parameters<Functions[N]>,
    options?: CallOptions,
  ): Promise<ReturnType<Functions[N]>>;
  /** End every worker; pending and later calls reject with an AbortError. */
  terminate(): void;
}

/** Start a pool of workers (module Web Workers in browsers, worker_threads
 * under Node). Throws a PkflutterError for a bad size. */
export function createPool(options?: PoolOptions): Pool;
