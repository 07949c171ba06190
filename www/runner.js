// Runs: refuse while inputs are unparsed or invalid, else send the case's
// JSON text to the worker pool; one run at a time, cancellable. The status
// line (its own subscription, so the ticker re-renders nothing else) says
// what happens.
//
// The run is the deterministic analysis with its exact sensitivities (the
// package's `sensitivity`: the result document with `sensitivity` added; if
// that fails, `analyze`, and the sensitivity card says why). The case's `uncertainty`
// block is left out of it: its Monte Carlo samples are the Uncertainty card's
// own run (mc-runner.js), spread over every worker, with progress and Cancel.
//
// A large case (state/large.js) is held as its outline: the case worker puts
// its long arrays back (`fullText`) before the text goes to the pool. While
// a run is under way `state.busy.phase` says what it is waiting for (the
// results show a progress bar with it); the main thread only sends texts and
// shows what comes back.

import { callInWorker } from "./engine.js";
import { withoutUncertainty } from "./state/store.js";
import { fullText } from "./state/large.js";

/** @typedef {import('./state/store.js').Store} Store */

/** @type {AbortController | null} */
let controller = null;
/** @type {ReturnType<typeof setInterval> | undefined} */
let ticker;
let note = "";

/** A note for the next "Done" status (e.g. "Example loaded: …"). @param {string} text */
export function noteForNextRun(text) {
  note = text;
}

/**
 * May the case be run? Not while inputs are unparsed or the case has
 * problems (the status line says which); the main Run and the Monte Carlo
 * run both ask.
 * @param {Store} store
 */
export function readyToRun(store) {
  const s = store.state;
  if (s.local.size) {
    store.setStatus("Fix the inputs marked in red first (they were not applied).");
    return false;
  }
  if (s.problems.length) {
    store.setStatus("The case has input errors: see the list above the inputs.");
    document.getElementById("error")?.scrollIntoView({ block: "nearest" });
    return false;
  }
  return true;
}

/** @param {Store} store */
export function run(store) {
  const s = store.state;
  if (!readyToRun(store)) return;
  if (controller) controller.abort();
  const mine = new AbortController();
  controller = mine;
  const text = s.caseText;
  const unit = (s.case.wind && s.case.wind.unit) === "km/h" ? "km/h" : "m/s";
  const t0 = performance.now();
  /** @param {string} phase */
  const phase = (phase) => {
    if (controller === mine) store.set({ busy: { phase } });
  };
  store.set({ running: true, runError: null, busy: { phase: "Analysing" } });
  store.setStatus("Running…");
  clearInterval(ticker);
  ticker = setInterval(
    () => store.setStatus(`Running… ${((performance.now() - t0) / 1000).toFixed(1)} s (Cancel stops it)`),
    250,
  );
  deterministic(text, mine.signal, phase, () => !!(s.mc && s.mc.running)).then(
    ({ result, sensitivityError }) => {
      if (controller !== mine) return;
      finish(store);
      store.set({ result, sensitivityError, resultCaseText: text, resultUnit: unit, runError: null });
      store.setStatus(`${note ? note + " " : ""}Done in ${((performance.now() - t0) / 1000).toFixed(2)} s.`);
      note = "";
    },
    (e) => {
      if (controller !== mine) return;
      finish(store);
      if (mine.signal.aborted) return;
      const err = /** @type {any} */ (e);
      store.set({ runError: { message: String(err && err.message), problems: err && err.problems } });
      store.setStatus("The analysis stopped with an error (see above the inputs).");
    },
  );
}

/**
 * The analysis with sensitivities when the package computes them; if that
 * fails where a plain analysis does not, the analysis and why the
 * sensitivities failed (shown by the sensitivity card).
 * @param {string} caseText @param {AbortSignal} signal @param {(phase: string) => void} phase
 * @param {() => boolean} monteCarlo is a Monte Carlo run using the workers?
 * @returns {Promise<{result: any, sensitivityError: string | null}>}
 */
async function deterministic(caseText, signal, phase, monteCarlo) {
  // the outline of a large case is small: the block is cut from it, the worker puts the arrays back
  const whole = await fullText(withoutUncertainty(caseText), phase);
  if (signal.aborted) throw new DOMException("This operation was aborted", "AbortError");
  // the Monte Carlo run keeps at most one chunk per worker queued (mc-runner.js): this run
  // starts when the first of those ends
  phase(monteCarlo() ? "Analysing (after the Monte Carlo chunks under way)" : "Analysing");
  return analysis(whole, signal);
}

/**
 * The page's run options: a run the core estimates above 60 s of computation is refused before
 * it starts (too_large, naming what to change), so that no tab is kept busy for minutes by a typo
 * in the wind step. The library itself has no limit (docs/api.md, "Run options").
 */
const RUN_OPTIONS = Object.freeze({ max_run_seconds: 60 });

/** @param {string} text @param {AbortSignal} signal @returns {Promise<{result: any, sensitivityError: string | null}>} */
async function analysis(text, signal) {
  try {
    return { result: await callInWorker("sensitivity", [text, RUN_OPTIONS], signal), sensitivityError: null };
  } catch (e) {
    if (signal.aborted) throw e;
    const result = await callInWorker("analyze", [text, RUN_OPTIONS], signal);
    return { result, sensitivityError: String(e instanceof Error ? e.message : e) };
  }
}

/** @param {Store} store */
function finish(store) {
  controller = null;
  clearInterval(ticker);
  store.set({ running: false, busy: null });
}

/** @param {Store} store */
export function cancel(store) {
  if (!controller) return;
  const c = controller;
  finish(store);
  c.abort();
  store.setStatus("Cancelled. The previous result (if any) is still shown.");
}
