// "pkflutter/worker" under Node: createPool() runs the package's functions
// in worker_threads (js/pool-worker-node.mjs). Idle workers do not keep the
// process alive. Errors are the PkflutterError of require("pkflutter").
import { availableParallelism } from "node:os";
import { Worker } from "node:worker_threads";
import codec from "./api.cjs";
import { poolFactory } from "./pool.mjs";

export const { PkflutterError } = codec;

function spawn() {
  // the parent's flags, less --input-type (which a worker's file refuses)
  const execArgv = process.execArgv.filter((a) => !a.startsWith("--input-type"));
  const w = new Worker(new URL("./pool-worker-node.mjs", import.meta.url), { execArgv });
  let ended = false;
  return {
    post: (m) => w.postMessage(m),
    listen(onMessage, onError) {
      w.on("message", onMessage);
      w.on("error", (e) => onError(e instanceof Error ? e : new Error(String(e))));
      w.on("exit", (code) => {
        if (!ended) onError(new Error(`pkflutter/worker: the worker exited (code ${code})`));
      });
    },
    terminate() {
      ended = true;
      w.terminate();
    },
    busy: (yes) => (yes ? w.ref() : w.unref()),
  };
}

const defaultSize = () => Math.max(1, Math.min(4, availableParallelism() - 1));

/** A pool of `size` workers (default: the cores less one, 1 to 4). */
export const createPool = poolFactory(codec, spawn, defaultSize);
