// Runs: refuse while inputs are unparsed or invalid, else send the case's
// JSON text to the worker pool; one run at a time, cancellable. The status
// line (its own subscription, so the ticker re-renders nothing else) says
// what happens.

import { analyzeInWorker } from "./engine.js";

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

/** @param {Store} store */
export function run(store) {
  const s = store.state;
  if (s.local.size) {
    store.setStatus("Fix the inputs marked in red first (they were not applied).");
    return;
  }
  if (s.problems.length) {
    store.setStatus("The case has input errors: see the list above the inputs.");
    document.getElementById("error")?.scrollIntoView({ block: "nearest" });
    return;
  }
  if (controller) controller.abort();
  const mine = new AbortController();
  controller = mine;
  const text = s.caseText;
  const unit = (s.case.wind && s.case.wind.unit) === "km/h" ? "km/h" : "m/s";
  const t0 = performance.now();
  store.set({ running: true, runError: null });
  store.setStatus("Running…");
  clearInterval(ticker);
  ticker = setInterval(
    () => store.setStatus(`Running… ${((performance.now() - t0) / 1000).toFixed(1)} s (Cancel stops it)`),
    250,
  );
  analyzeInWorker(text, mine.signal).then(
    (result) => {
      if (controller !== mine) return;
      finish(store);
      store.set({ result, resultCaseText: text, resultUnit: unit, runError: null });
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

/** @param {Store} store */
function finish(store) {
  controller = null;
  clearInterval(ticker);
  store.set({ running: false });
}

/** @param {Store} store */
export function cancel(store) {
  if (!controller) return;
  const c = controller;
  finish(store);
  c.abort();
  store.setStatus("Cancelled. The previous result (if any) is still shown.");
}
