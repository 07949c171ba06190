// Large cases (megabytes of JSON: a frame of 20 000 members, a modal model
// of 10 000 stations) on the main thread: never parsed, validated or
// written out here. The case worker (../case-worker.js) reads such a text
// and gives back its outline: the case with each long array replaced by a
// placeholder {"pkflutter_part": id, "items": n} (the array itself stays in
// the worker and in IndexedDB). The store holds the outline as the case, so
// editing, undo, autosave (localStorage) and rendering cost what a small
// case costs; validation (`check`) and the whole text for a run or an
// export (`fullText`) come from the worker, asynchronously.

import { wasmModule } from "../engine.js";
import { isOutline } from "./outline.js";

export { isOutline, itemCount } from "./outline.js";

/** A text longer than this (characters) is opened through the worker. Any case below it fits in localStorage. */
export const LARGE = 1_000_000;

/** @type {Worker | null} */
let worker = null;
/** The whole text of the last outline opened or put together: [outline, text] (a run or export after it needs no round trip). */
let known = /** @type {[string, string] | null} */ (null);
let nextId = 1;
/** @type {Map<number, {resolve: (v: any) => void, reject: (e: Error) => void, onPhase?: (p: string) => void}>} */
const waiting = new Map();

function ensure() {
  if (worker) return worker;
  const w = new Worker(new URL("../case-worker.js", import.meta.url), { type: "module" });
  w.onmessage = (e) => {
    const m = e.data;
    const t = waiting.get(m.id);
    if (!t) return;
    if ("phase" in m) return t.onPhase && t.onPhase(m.phase);
    waiting.delete(m.id);
    if ("error" in m) t.reject(new Error(m.error));
    else t.resolve(m.out);
  };
  w.onerror = (e) => {
    e.preventDefault();
    const err = new Error(`the case worker failed: ${e.message || "its script did not load"}`);
    for (const t of waiting.values()) t.reject(err);
    waiting.clear();
    worker = null;
  };
  worker = w;
  // a failure to start shows in the first call's answer
  ask("init", { module: wasmModule() }).catch(() => {});
  return w;
}

/** @param {string} type @param {Record<string, unknown>} payload @param {(phase: string) => void} [onPhase] @returns {Promise<any>} */
function ask(type, payload, onPhase) {
  const w = ensure();
  const id = nextId++;
  return new Promise((resolve, reject) => {
    waiting.set(id, { resolve, reject, onPhase });
    w.postMessage({ id, type, ...payload });
  });
}

/**
 * Read a large text in the worker: a case, or a frame model put into the
 * current case.
 * @param {string} text @param {string} current the current case text @param {string} name where it came from
 * @param {(phase: string) => void} onPhase @param {boolean} [asFrame] read it as a frame model (importFrame) whatever its form
 * @returns {Promise<{outline: string, problems: any[], chars: number, frame: boolean, notSaved: string | null}>}
 */
export function openLarge(text, current, name, onPhase, asFrame = false) {
  return ask("open", { text, current, name, asFrame }, onPhase);
}

/** The core's problems of the whole case an outline stands for. @param {string} text @returns {Promise<any[]>} */
export async function check(text) {
  return (await ask("check", { text })).problems;
}

/**
 * The whole case's JSON text (an outline with its parts put back); any other
 * text as it is, at once.
 * @param {string} text @param {(phase: string) => void} [onPhase]
 * @returns {Promise<string>}
 */
export async function fullText(text, onPhase) {
  if (!isOutline(text)) return text;
  if (known && known[0] === text) return known[1];
  const whole = await ask("full", { text }, onPhase);
  known = [text, whole];
  return whole;
}

/** Let the worker forget the parts that none of these texts (the case, undo and redo) refers to. @param {string[]} texts */
export function keepParts(texts) {
  if (!worker) return;
  const ids = new Set();
  const re = /"pkflutter_part":"([^"]+)"/g;
  for (const t of texts) for (const m of t.matchAll(re)) ids.add(m[1]);
  ask("keep", { ids: [...ids] }).catch(() => {});
}

/**
 * Open a large text (a file, a paste) as the store's case: read and checked
 * in the worker, with `state.busy.phase` saying what is under way. Resolves
 * true when the case (or a frame model put into it) was opened; false, with
 * the reason at the Case JSON, when nothing changed.
 * @param {import('./store.js').Store} store @param {string} text @param {string} name
 * @param {boolean} [asFrame] a frame model for the current case (the structure card's import)
 */
export async function openLargeCase(store, text, name, asFrame = false) {
  const mb = (text.length / 1e6).toFixed(1);
  const phase = (/** @type {string} */ p) => store.set({ loading: { phase: `${p} (${name}, ${mb} MB, in a worker)` } });
  phase("Reading the case");
  let r;
  try {
    r = await openLarge(text, store.state.caseText, name, phase, asFrame);
  } catch (e) {
    store.set({ loading: null });
    store.setLocal("", e instanceof Error ? e.message : String(e));
    return false;
  }
  store.set({ loading: null });
  if (r.frame) store.clearLocalUnder("/structure");
  store.partsNotSaved = r.notSaved
    ? `The long arrays of this ${mb} MB case could not be stored in this browser (${r.notSaved}): they stay in this tab only. Export the case (JSON) to keep it.`
    : null;
  store.setCase(JSON.parse(r.outline), { problems: r.problems, keepLocal: r.frame });
  const s = store.state;
  // the text read is the case (a frame model's case was put together in the worker)
  if (!r.frame) known = [s.caseText, text];
  keepParts([s.caseText, ...s.undo, ...s.redo]);
  return true;
}
