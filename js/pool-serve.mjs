// Inside a pool worker (js/pool-worker.mjs in browsers, js/pool-worker-node.mjs
// under Node): load the raw glue once, then run each call on it and post
// the answer's text back (protocol: js/pool.mjs). The texts arrive as
// strings and are encoded here, by the layer's callExport, as the export
// takes them.
import { callExport } from "./api.mjs";

/**
 * @param {(wasm: unknown) => Promise<Record<string, Function>>} load the raw glue, loaded
 * @param {(message: unknown) => void} post
 * @returns {(message: any) => Promise<void>} the worker's message handler
 */
export function serve(load, post) {
  let raw = null;
  const fail = (id, e) =>
    post({
      id,
      fail: {
        name: e instanceof Error ? e.name : "Error",
        message: e instanceof Error ? e.message : String(e),
        stack: e instanceof Error ? e.stack : undefined,
      },
    });
  return async (m) => {
    if (m?.type === "init") {
      raw = load(m.wasm);
      raw.catch(() => {}); // reported with the first call
      return;
    }
    if (m?.type !== "call") return;
    let glue;
    try {
      glue = await (raw ?? (raw = load(undefined)));
    } catch (e) {
      fail(m.id, e);
      return;
    }
    if (typeof glue[m.raw] !== "function") {
      fail(m.id, new TypeError(`pkflutter worker: no export ${String(m.raw)}`));
      return;
    }
    let out;
    try {
      out = callExport(glue, m.raw, m.texts);
    } catch (e) {
      if (typeof e === "string") post({ id: m.id, problems: e });
      else fail(m.id, e);
      return;
    }
    post({ id: m.id, out });
  };
}
