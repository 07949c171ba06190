// The worker pool behind "pkflutter/worker", independent of where it runs:
// js/worker.mjs (browsers: module Web Workers) and js/worker-node.mjs (Node:
// worker_threads) give it a way to start a worker, and the codec (js/api.mjs
// or its CommonJS twin, so that errors are the entry's own PkflutterError).
//
// Arguments are serialised on the calling thread with the layer's strict
// serializer (prepareCall: the same errors as the synchronous functions, and
// only strings cross to the worker); the worker calls the raw export
// (js/pool-serve.mjs, through the layer's callExport, which encodes the texts
// as the export takes them) and posts back its text; finishCall parses it here. So
// a result does not depend on the pool, its size or which worker ran it.
//
// Messages to a worker: {type: "init", wasm}, then {type: "call", id, raw,
// texts}. From a worker: {id, out} | {id, problems} (the JSON text of
// problems the export threw) | {id, fail: {name, message, stack}} (anything
// else, e.g. a WebAssembly trap or a failure to load the module).

const MAX_SIZE = 64;

function abortReason(signal) {
  return signal.reason !== undefined ? signal.reason : new DOMException("This operation was aborted", "AbortError");
}

/** An Error of the kind the worker reported (WebAssembly.RuntimeError for a
 * trap, ...), with the worker's message and stack. */
function failure(fail) {
  const name = typeof fail?.name === "string" ? fail.name : "Error";
  const message = typeof fail?.message === "string" ? fail.message : String(fail);
  const Kind =
    name === "RuntimeError" || name === "CompileError" || name === "LinkError"
      ? WebAssembly[name]
      : typeof globalThis[name] === "function" && globalThis[name].prototype instanceof Error
        ? globalThis[name]
        : Error;
  const e = new Kind(message);
  if (Kind === Error && name !== "Error") e.name = name;
  if (typeof fail?.stack === "string") e.stack = fail.stack;
  return e;
}

/**
 * createPool for one environment.
 * @param {{prepareCall: Function, finishCall: Function, errorFromProblemsText: Function, PkflutterError: any}} codec
 * @param {() => {post(m: unknown): void, listen(onMessage: (m: any) => void, onError: (e: Error) => void): void,
 *   terminate(): void, busy?(yes: boolean): void}} spawn
 * @param {() => number} defaultSize
 */
export function poolFactory(codec, spawn, defaultSize) {
  const { prepareCall, finishCall, errorFromProblemsText, PkflutterError } = codec;

  return function createPool(options = {}) {
    if (options === null || typeof options !== "object") {
      throw new PkflutterError([
        { code: "invalid_input", path: "/options", message: "options must be an object such as {size: 2}" },
      ]);
    }
    const size = options.size === undefined ? defaultSize() : options.size;
    if (!Number.isInteger(size) || size < 1 || size > MAX_SIZE) {
      throw new PkflutterError([
        {
          code: "invalid_input",
          path: "/options/size",
          message: `size is ${String(size)}, expected a whole number of workers from 1 to ${MAX_SIZE}`,
        },
      ]);
    }
    const wasm = options.wasm;
    let nextId = 1;
    let closed = false;
    /** tasks waiting for a free worker, oldest first */
    const queue = [];
    /** one per worker: {worker, task} (worker null until needed again) */
    const slots = Array.from({ length: size }, () => ({ worker: null, task: null }));

    function start(slot) {
      const worker = spawn();
      slot.worker = worker;
      worker.listen(
        (m) => {
          if (slot.worker === worker) onMessage(slot, m);
        },
        (e) => {
          if (slot.worker === worker) onWorkerError(slot, e);
        },
      );
      worker.post({ type: "init", wasm });
      worker.busy?.(false);
    }

    function stop(slot) {
      const w = slot.worker;
      slot.worker = null;
      if (w) w.terminate();
    }

    function settle(slot) {
      const task = slot.task;
      slot.task = null;
      if (task?.signal) task.signal.removeEventListener("abort", task.onAbort);
      slot.worker?.busy?.(false);
      return task;
    }

    function onMessage(slot, m) {
      const task = slot.task;
      if (!task || m?.id !== task.id) return;
      settle(slot);
      if ("out" in m) {
        let value;
        try {
          value = finishCall(task.name, m.out);
        } catch (e) {
          task.reject(e);
          pump();
          return;
        }
        task.resolve(value);
      } else if ("problems" in m) {
        task.reject(errorFromProblemsText(m.problems));
      } else {
        const e = failure(m.fail);
        // a trapped instance is unusable: replace the worker
        if (e instanceof WebAssembly.RuntimeError) {
          stop(slot);
          if (!closed) start(slot);
        }
        task.reject(e);
      }
      pump();
    }

    function onWorkerError(slot, e) {
      const task = settle(slot);
      stop(slot); // started again when a task needs it
      if (task) task.reject(e);
      pump();
    }

    function pump() {
      while (!closed && queue.length > 0) {
        const slot = slots.find((s) => s.task === null);
        if (!slot) return;
        const task = queue.shift();
        if (!slot.worker) start(slot);
        slot.task = task;
        slot.worker.busy?.(true);
        slot.worker.post({ type: "call", id: task.id, raw: task.raw, texts: task.texts });
      }
    }

    function call(name, args = [], { signal } = {}) {
      return new Promise((resolve, reject) => {
        if (closed) {
          reject(new DOMException("The pool was terminated", "AbortError"));
          return;
        }
        if (signal?.aborted) {
          reject(abortReason(signal));
          return;
        }
        if (!Array.isArray(args)) {
          reject(
            new PkflutterError([
              { code: "invalid_input", path: "/args", message: "args must be an array of the function's arguments" },
            ]),
          );
          return;
        }
        let prepared;
        try {
          prepared = prepareCall(name, args);
        } catch (e) {
          reject(e);
          return;
        }
        if ("result" in prepared) {
          resolve(prepared.result);
          return;
        }
        const task = { id: nextId++, name, raw: prepared.raw, texts: prepared.texts, resolve, reject, signal };
        if (signal) {
          task.onAbort = () => {
            const i = queue.indexOf(task);
            if (i >= 0) {
              queue.splice(i, 1);
            } else {
              const slot = slots.find((s) => s.task === task);
              if (!slot) return;
              settle(slot);
              // the only way to stop a computation: end its worker, start another
              stop(slot);
              if (!closed) start(slot);
            }
            reject(abortReason(signal));
            pump();
          };
          signal.addEventListener("abort", task.onAbort, { once: true });
        }
        queue.push(task);
        pump();
      });
    }

    function terminate() {
      if (closed) return;
      closed = true;
      const reason = new DOMException("The pool was terminated", "AbortError");
      for (const task of queue.splice(0)) {
        task.signal?.removeEventListener("abort", task.onAbort);
        task.reject(reason);
      }
      for (const slot of slots) {
        const task = settle(slot);
        stop(slot);
        task?.reject(reason);
      }
    }

    for (const slot of slots) start(slot);

    return {
      get size() {
        return size;
      },
      analyze: (c, opts) => call("analyze", [c], opts),
      call,
      terminate,
    };
  };
}
