// pkflutter page: starts the package, picks the first case (share link, else
// the last session's, else the first example), and renders the App. The
// store (state/store.js) holds the case; views/ render it; the core computes
// everything through the package (engine.js).

import { html, render, useEffect, useLayoutEffect, useReducer, useState } from "./ui/html.js";
import { StoreContext, useStore } from "./ui/fields.js";
import { EMPTY, PlacementContext, place, resetAnchors, samePlacement } from "./ui/messages.js";
import { resizeAll } from "./ui/charts.js";
import { chartsWaiting } from "./ui/chart.js";
import { Store } from "./state/store.js";
import { caseFromHash, dropHash, loadSavedCase } from "./state/persist.js";
import { importFrame } from "./state/edits.js";
import { start, pk, wasmSimdSupported } from "./engine.js";
import { LARGE, check, openLargeCase } from "./state/large.js";
import { run, cancel, noteForNextRun } from "./runner.js";
import { Toolbar } from "./views/toolbar.js";
import { ErrorBox, errorItems } from "./views/error-box.js";
import { CaseCard, DeckCard } from "./views/case-deck.js";
import { DerivativesCard } from "./views/derivatives.js";
import { StructureCard } from "./views/structure.js";
import { WindCard } from "./views/wind.js";
import { JsonCard } from "./views/json-editor.js";
import { CurvesCard, ModesResult, PrintVerdict, Profile, Stages, Summary, Warnings } from "./views/results.js";
import { MechanismCard } from "./views/mechanism.js";
import { SensitivityCard } from "./views/tornado.js";
import { UncertaintyCard } from "./views/uncertainty.js";
import { ExportCard } from "./views/exports.js";
import { PrintFacts } from "./views/print.js";
import { registerOffline } from "./offline.js";

/** A valid case to start from when there is nothing else. */
const FALLBACK = {
  name: "New case",
  deck_width: 30,
  air_density: 1.25,
  derivatives: { deck: { theodorsen: {} } },
  structure: {
    section: {
      mass: 20000,
      inertia: 2e6,
      derivatives: "deck",
      modes: [
        { name: "heave", dof: "heave", frequency_hz: 0.1, damping_ratio: 0.005 },
        { name: "torsion", dof: "torsion", frequency_hz: 0.3, damping_ratio: 0.005 },
      ],
    },
  },
  wind: { u_min: 1, u_max: 100, u_step: 1 },
};

async function loadExampleList() {
  /** @type {{file: string, name?: string}[]} */
  let order = [];
  /** @type {{file: string, name: string}[]} */
  let all = [];
  try {
    const r = await fetch("examples.json");
    if (r.ok) order = (await r.json()).examples || [];
  } catch {
    /* optional */
  }
  try {
    const r = await fetch("examples/index.json");
    if (r.ok) all = await r.json();
  } catch {
    /* optional */
  }
  const seen = new Set();
  const list = [];
  for (const e of order) {
    const found = all.find((a) => a.file === e.file);
    if (seen.has(e.file) || (all.length && !found)) continue; // listed twice, or not shipped
    seen.add(e.file);
    list.push({ file: e.file, name: e.name || (found && found.name) || e.file });
  }
  for (const a of all) if (!seen.has(a.file)) list.push(a);
  return list;
}

/** @param {string} file */
async function fetchExample(file) {
  const r = await fetch("examples/" + encodeURIComponent(file));
  if (!r.ok) throw new Error(`example ${file}: HTTP ${r.status}`);
  return r.json();
}

/** @param {Store} store @param {string} file */
async function loadExample(store, file) {
  try {
    const c = await fetchExample(file);
    store.setCase(c);
    noteForNextRun(`Example loaded: ${c.name || file}.`);
    run(store);
  } catch (e) {
    store.setLocal("", e instanceof Error ? e.message : String(e));
  }
}

/**
 * A case (or a frame model) from a file the user chose or dropped. A large
 * one (state/large.js) is read and checked in the case worker, with
 * progress; the main thread never parses it.
 * @param {Store} store @param {File} file
 */
async function importFile(store, file) {
  let text;
  store.set({ loading: { phase: `Reading the file ${file.name} (${(file.size / 1e6).toFixed(1)} MB)` } });
  try {
    text = await file.text();
  } catch (e) {
    return store.setLocal("", `${file.name}: cannot read (${e instanceof Error ? e.message : e}).`);
  } finally {
    store.set({ loading: null });
  }
  if (text.length > LARGE) {
    if (!(await openLargeCase(store, text, file.name))) return;
    noteForNextRun(`Opened ${file.name} (${(text.length / 1e6).toFixed(1)} MB: read in a worker).`);
    return run(store);
  }
  let v;
  try {
    v = JSON.parse(text);
  } catch (e) {
    return store.setLocal(
      "",
      `${file.name} is not a JSON case (${e instanceof Error ? e.message : e}); nothing changed.`,
    );
  }
  if (!v || typeof v !== "object" || Array.isArray(v))
    return store.setLocal("", `${file.name}: expected a JSON object (a case); nothing changed.`);
  if (Array.isArray(v.nodes) || (v.frame && !v.structure)) return importFrame(store, pk, text, file.name);
  store.setCase(v);
  noteForNextRun(`Opened ${file.name}.`);
  if (!store.state.problems.length) run(store);
  else store.setStatus(`Opened ${file.name}.`);
}

function Status() {
  const store = useStore();
  const [, bump] = useReducer((/** @type {number} */ x) => x + 1, 0);
  useEffect(() => store.subscribeStatus(() => bump(1)), [store]);
  return html`<span id="status" data-testid="status" class="status" aria-live="polite">${store.status}</span>`;
}

/** The steps of opening a large case and running it, in order (state/large.js, case-worker.js, runner.js). */
const STEPS = [
  "Reading the file",
  "Reading the case",
  "Reading the frame model",
  "Checking the case",
  "Saving in this browser",
  "Preparing the case",
  "Analysing",
];

/**
 * What the page is waiting for (reading a file, the case worker, the
 * analysis): a bar of the steps done and the step under way. The workers do
 * not report fractions of a step. Not an indeterminate bar: its animation
 * repainted the results column every frame (measured: most of the main
 * thread's long tasks while the workers ran).
 */
function Progress() {
  const s = useStore().state;
  const what = s.loading || s.busy;
  const phase = what ? what.phase : s.checking ? "Checking the case (in a worker)" : null;
  if (!phase) return null;
  const step = STEPS.findIndex((p) => phase.startsWith(p)) + 1 || STEPS.length;
  return html`<div class="run-progress" data-testid="run-progress" role="status">
    <progress aria-label="Work under way" value=${step} max=${STEPS.length}></progress>
    <span data-testid="run-phase">${phase}… (step ${step} of ${STEPS.length})</span>
  </div>`;
}

/** Why the case is not kept in this browser, if it is not. */
function StorageNote() {
  const why = useStore().state.storage;
  if (!why) return null;
  return html`<p class="storage-note" data-testid="storage-note" role="alert">
    ${/^The long arrays/.test(why) ? why : `This case could not be saved in this browser (${why}): it stays in this tab only. Export the case (JSON) to keep it.`}
  </p>`;
}

/** @param {{store: Store}} props */
function App({ store }) {
  const [, bump] = useReducer((/** @type {number} */ x) => x + 1, 0);
  const [placement, setPlacement] = useState(EMPTY);
  useEffect(() => store.subscribe(() => bump(1)), [store]);
  resetAnchors();
  // after the children registered their anchors: place the messages
  useLayoutEffect(() => {
    const warnings =
      store.state.result && !store.resultIsStale()
        ? (store.state.result.warnings || []).filter((/** @type {any} */ w) => w.path)
        : [];
    const next = place([
      ...errorItems(store),
      ...warnings.map((/** @type {any} */ w) => ({ path: w.path, message: w.message, kind: "warning" })),
    ]);
    if (!samePlacement(next, placement)) setPlacement(next);
  });
  const s = store.state;
  const stale = store.resultIsStale();
  return html`<${StoreContext.Provider} value=${store}>
    <${PlacementContext.Provider} value=${placement}>
      <${PrintVerdict} />
      <a class="skip" href="#results">Skip to results</a>
      <${Toolbar} onLoadExample=${(/** @type {string} */ f) => loadExample(store, f)} onImport=${(/** @type {File} */ f) => importFile(store, f)} />
      <main class="layout">
        <form id="inputs" class="inputs" novalidate aria-label="Inputs" onSubmit=${(/** @type {Event} */ e) => e.preventDefault()}>
          <${ErrorBox} />
          <${CaseCard} />
          <${DeckCard} pk=${pk} />
          <${DerivativesCard} pk=${pk} />
          <${StructureCard} pk=${pk} />
          <${WindCard} />
          <${JsonCard} />
        </form>
        <section id="results" class=${["results", s.running ? "busy" : "", stale ? "stale" : ""].join(" ")} aria-label="Results" tabindex="-1">
          <div class="runbar">
            <button type="button" id="run" data-testid="run" class="primary" onClick=${() => run(store)}>Run analysis</button>
            <button type="button" id="cancel" data-testid="cancel" disabled=${!s.running} onClick=${() => cancel(store)}>Cancel</button>
            <${Status} />
          </div>
          <${Progress} />
          <${StorageNote} />
          <${Summary} />
          <${Warnings} />
          <${ModesResult} />
          <${MechanismCard} />
          <${SensitivityCard} />
          <${UncertaintyCard} />
          <${Profile} />
          <${Stages} />
          <${CurvesCard} />
          <${ExportCard} pk=${pk} />
          <${PrintFacts} />
        </section>
      </main>
      <footer class="foot">pkflutter ${s.version} · method: Namini, Albrecht & Bosch, J. Struct. Eng. 118(6), 1992 · charts: uPlot · views: Preact</footer>
    </${PlacementContext.Provider}>
  </${StoreContext.Provider}>`;
}

/** @param {Store} store */
function wireWindow(store) {
  document.addEventListener("keydown", (e) => {
    const t = /** @type {HTMLElement} */ (e.target);
    const typing =
      t &&
      (t.tagName === "TEXTAREA" ||
        (t.tagName === "INPUT" &&
          !["checkbox", "radio", "file", "button"].includes(/** @type {HTMLInputElement} */ (t).type)));
    if (e.key === "Enter" && (e.ctrlKey || e.metaKey) && t.id !== "case-json") {
      e.preventDefault();
      // the focused field has committed itself on Enter (ui/fields.js) before this runs
      run(store);
    } else if ((e.ctrlKey || e.metaKey) && !typing && (e.key === "z" || e.key === "Z" || e.key === "y")) {
      e.preventDefault();
      if (e.key === "y" || e.shiftKey) store.redo();
      else store.undo();
    }
  });
  let depth = 0;
  const hint = document.getElementById("drop-hint");
  const hasFiles = (/** @type {DragEvent} */ e) =>
    !!e.dataTransfer && Array.from(e.dataTransfer.types || []).includes("Files");
  document.addEventListener("dragenter", (e) => {
    if (hasFiles(e)) {
      depth++;
      if (hint) hint.hidden = false;
    }
  });
  document.addEventListener("dragleave", () => {
    depth = Math.max(0, depth - 1);
    if (!depth && hint) hint.hidden = true;
  });
  document.addEventListener("dragover", (e) => {
    if (hasFiles(e)) e.preventDefault();
  });
  document.addEventListener("drop", (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth = 0;
    if (hint) hint.hidden = true;
    const f = e.dataTransfer && e.dataTransfer.files[0];
    if (f) importFile(store, f);
  });
  window.addEventListener("hashchange", () => {
    const r = caseFromHash();
    if (!r) return;
    dropHash();
    if (r.case) {
      store.setCase(r.case);
      noteForNextRun("Opened from a share link.");
      run(store);
    } else if (r.error) store.setLocal("", r.error);
  });
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let t;
  window.addEventListener("resize", () => {
    clearTimeout(t);
    t = setTimeout(resizeAll, 120);
  });
}

async function main() {
  const root = /** @type {HTMLElement} */ (document.getElementById("app"));
  const [examples] = await Promise.all([loadExampleList(), start()]);
  const store = new Store({ validate: (text) => pk.validate(text), check });
  store.state.examples = examples;
  store.state.version = pk.version();
  const fromHash = caseFromHash();
  let initial = null;
  let note = "";
  if (fromHash && fromHash.case) {
    initial = fromHash.case;
    note = "Opened from a share link.";
  } else {
    const saved = loadSavedCase();
    if (saved) {
      store.restoreDrafts();
      initial = saved;
      note = "Restored from your last session (this browser).";
    }
    if (fromHash && fromHash.error) store.state.local.set("", { message: fromHash.error });
  }
  if (!initial && examples.length) {
    initial = await fetchExample(examples[0].file);
    note = `Example: ${examples[0].name}.`;
  }
  dropHash();
  store.setCase(initial || FALLBACK, { history: false, keepLocal: true });
  wireWindow(store);
  root.replaceChildren();
  render(html`<${App} store=${store} />`, root);
  // for tests and the console
  Object.defineProperty(window, "pkflutterPage", { value: { store, chartsWaiting }, configurable: true });
  noteForNextRun(note);
  run(store);
  // after the first run has started: the service worker's caching competes for nothing it needs
  registerOffline();
}

main().catch((e) => {
  console.error(e);
  const box = document.getElementById("app") || document.body;
  const why = wasmSimdSupported()
    ? "Is the WebAssembly package built (npm start builds it)?"
    : "This browser does not support WebAssembly SIMD, which pkflutter needs (Chrome and Edge 91 or later, Firefox 89 or later, Safari 16.4 or later).";
  const p = document.createElement("p");
  p.className = "error-box";
  p.setAttribute("data-testid", "error");
  p.textContent = `The page could not start: ${e && e.message ? e.message : e}. ${why}`;
  box.replaceChildren(p);
});
