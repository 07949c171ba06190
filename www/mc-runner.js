// The Uncertainty card's Monte Carlo run: the case's samples split into
// chunks spread over every worker of the pool (the package's
// `uncertaintySamples(case, start, count)`: sample i depends only on the case
// and i, so the split changes nothing), collected in order and summarized by
// the core (`uncertaintySummary`: what `analyze` gives in
// `uncertainty.monte_carlo`). Beside it `uncertaintyFosm(case)` gives the
// core's first-order estimate (analyze's `uncertainty.fosm`), the
// deterministic flutter speed and the design speed in m/s, from the main
// structure's flutter point alone. Cancel aborts every chunk (the pool ends
// the busy workers and starts new ones) and keeps what is done: the core's
// summary of the samples 0 .. N−1 of the chunks finished in a row from the
// first, marked partial (the chunks after a gap are dropped, so the samples
// kept are a prefix of the run, as in a run of N samples).
//
// At most one chunk per worker is queued at a time (the next when one ends),
// so a main Run started meanwhile (runner.js: the pool serves in order) waits
// for one chunk, not for the whole Monte Carlo run. A large case's outline
// gets its long arrays back from the case worker (state/large.js) first.

import { callInWorker, workers } from "./engine.js";
import { readyToRun } from "./runner.js";
import { fullText } from "./state/large.js";

/** @typedef {import('./state/store.js').Store} Store */
/** @typedef {import('./state/store.js').McState} McState */

/** uncertainty.samples when the case does not say (docs/case-format.md, "Uncertainty"): needed to split the run. */
export const DEFAULT_SAMPLES = 1000;
/** At most this many samples per call, and about this many chunks per worker, for a progress bar that moves. */
const MAX_CHUNK = 250;
const CHUNKS_PER_WORKER = 8;

/** @type {AbortController | null} */
let controller = null;
/**
 * What the run under way has done, for Cancel: the whole case text (once read), the chunks'
 * samples (by chunk), the display unit and the case text the run is of.
 * @type {{whole: string | null, parts: any[][], caseText: string, unit: string} | null}
 */
let progress = null;

/** @param {Store} store @param {Partial<McState>} patch */
function update(store, patch) {
  store.set({ mc: /** @type {McState} */ ({ ...store.state.mc, ...patch }) });
}

/** The chunks [start, count] of a run of `total` samples on `n` workers. @param {number} total @param {number} n */
export function chunks(total, n) {
  const size = Math.max(1, Math.min(MAX_CHUNK, Math.ceil(total / (n * CHUNKS_PER_WORKER))));
  /** @type {[number, number][]} */
  const out = [];
  for (let start = 0; start < total; start += size) out.push([start, Math.min(size, total - start)]);
  return out;
}

/**
 * Run `tasks` (functions starting a call), at most `n` at a time, in order.
 * @param {(() => Promise<unknown>)[]} tasks @param {number} n
 */
function limited(tasks, n) {
  let next = 0;
  const lane = async () => {
    while (next < tasks.length) await tasks[next++]();
  };
  return Promise.all(Array.from({ length: Math.min(n, tasks.length) }, lane));
}

/** @param {Store} store */
export function runUncertainty(store) {
  const s = store.state;
  if (!readyToRun(store)) return;
  if (controller) controller.abort();
  const mine = new AbortController();
  controller = mine;
  const c = JSON.parse(s.caseText); // a large case's outline: small
  // no block: every default (the core's "uncertainty": {})
  const spec = c.uncertainty && typeof c.uncertainty === "object" ? c.uncertainty : {};
  c.uncertainty = spec;
  const total = spec.samples === undefined ? DEFAULT_SAMPLES : spec.samples;
  const n = workers();
  const list = chunks(total, n);
  const unit = (c.wind && c.wind.unit) === "km/h" ? "km/h" : "m/s";
  const t0 = performance.now();
  /** @type {any[][]} */
  const parts = new Array(list.length);
  let done = 0;
  progress = { whole: null, parts, caseText: s.caseText, unit };
  const mineProgress = progress;
  update(store, { running: true, done: 0, total, workers: n, error: null, cancelled: false, partial: false });
  store.setStatus(`Monte Carlo: ${total} samples on ${n} worker${n === 1 ? "" : "s"}…`);
  const work = fullText(JSON.stringify(c)).then((whole) => {
    if (mine.signal.aborted) throw new DOMException("This operation was aborted", "AbortError");
    mineProgress.whole = whole;
    const point = callInWorker("uncertaintyFosm", [whole], mine.signal);
    const samples = limited(
      list.map(
        ([start, count], i) =>
          () =>
            callInWorker("uncertaintySamples", [whole, start, count], mine.signal).then((r) => {
              parts[i] = r.samples;
              done += count;
              if (controller === mine) update(store, { done });
            }),
      ),
      n,
    );
    // the core's summary, in a worker too: it reads the whole case
    return Promise.all([point, samples]).then(([estimate]) => {
      const all = parts.flat();
      return callInWorker("uncertaintySummary", [whole, all], mine.signal).then((summary) => ({
        estimate,
        all,
        summary,
      }));
    });
  });
  work.then(
    ({ estimate, all, summary }) => {
      if (controller !== mine) return;
      controller = null;
      const seconds = (performance.now() - t0) / 1000;
      update(store, {
        running: false,
        caseText: s.caseText,
        unit,
        samples: all,
        summary,
        fosm: estimate.fosm,
        flutterSpeed: estimate.flutter_velocity_m_s,
        designSpeed: estimate.design_speed_m_s,
        seconds,
      });
      store.setStatus(`Monte Carlo: ${total} samples in ${seconds.toFixed(2)} s on ${n} worker${n === 1 ? "" : "s"}.`);
    },
    (e) => {
      if (controller !== mine) return;
      controller = null;
      mine.abort(); // the other chunks
      if (!(e instanceof DOMException && e.name === "AbortError")) failed(store, e);
    },
  );
}

/** @param {Store} store @param {unknown} e */
function failed(store, e) {
  const err = /** @type {any} */ (e);
  const first = err && Array.isArray(err.problems) && err.problems[0];
  const message = first ? `${first.path ? first.path + ": " : ""}${first.message}` : String(err && err.message);
  update(store, { running: false, error: message });
  store.setStatus("The Monte Carlo run stopped with an error (see the Uncertainty card).");
}

/** Is a Monte Carlo run going on? */
export function uncertaintyRunning() {
  return controller !== null;
}

/** @param {Store} store */
export function cancelUncertainty(store) {
  if (!controller) return;
  const c = controller;
  controller = null;
  c.abort();
  const mc = store.state.mc;
  const total = mc ? mc.total : 0;
  update(store, { running: false, cancelled: true });
  const kept = progress;
  progress = null;
  // the chunks finished in a row from the first: samples 0 .. N-1
  let k = 0;
  while (kept && k < kept.parts.length && kept.parts[k]) k++;
  const prefix = kept ? kept.parts.slice(0, k).flat() : [];
  if (!kept || kept.whole === null || prefix.length === 0) {
    store.setStatus(
      `Monte Carlo cancelled after ${mc ? mc.done : 0} of ${total} samples, before the first chunk was complete. The previous run (if any) is still shown.`,
    );
    return;
  }
  const whole = kept.whole;
  const signal = new AbortController().signal; // the summary of what is kept is not cancelled
  Promise.all([
    callInWorker("uncertaintyFosm", [whole], signal),
    callInWorker("uncertaintySummary", [whole, prefix], signal),
  ]).then(
    ([estimate, summary]) => {
      if (controller !== null) return; // a new run started meanwhile
      update(store, {
        partial: true,
        caseText: kept.caseText,
        unit: kept.unit,
        samples: prefix,
        summary,
        fosm: estimate.fosm,
        flutterSpeed: estimate.flutter_velocity_m_s,
        designSpeed: estimate.design_speed_m_s,
      });
      store.setStatus(
        `Monte Carlo cancelled: the summary shown is of samples 0 to ${prefix.length - 1} (${prefix.length} of ${total}), marked partial.`,
      );
    },
    (e) => failed(store, e),
  );
}
