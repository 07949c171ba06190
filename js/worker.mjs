// "pkflutter/worker" for browsers and bundlers: createPool() runs the
// package's functions in module Web Workers (js/pool-worker.mjs, found next
// to this file), asynchronously and cancellably. See js/pool.mjs.
import * as codec from "./api.mjs";
import { poolFactory } from "./pool.mjs";

export { PkflutterError } from "./api.mjs";

function spawn() {
  // this exact form lets bundlers find and bundle the worker script
  const w = new Worker(new URL("./pool-worker.mjs", import.meta.url), { type: "module" });
  return {
    post: (m) => w.postMessage(m),
    listen(onMessage, onError) {
      w.onmessage = (e) => onMessage(e.data);
      w.onerror = (e) => {
        e.preventDefault();
        onError(new Error(`pkflutter/worker: the worker failed: ${e.message || "its script did not load"}`));
      };
      w.onmessageerror = () => onError(new Error("pkflutter/worker: a message from the worker could not be read"));
    },
    terminate: () => w.terminate(),
  };
}

const defaultSize = () => Math.max(1, Math.min(4, (globalThis.navigator?.hardwareConcurrency ?? 2) - 1));

/** A pool of `size` workers (default: the cores less one, 1 to 4). */
export const createPool = poolFactory(codec, spawn, defaultSize);
