// Downloads: the case (JSON), the result (JSON), and the curves and summary
// as CSV, written by the core (curvesCsv is byte for byte `pkflutter --csv`).

import { html } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { download, slug } from "../ui/dom.js";
import { fullText, isOutline } from "../state/large.js";

/** @param {any} store @param {string} ext */
function fileName(store, ext) {
  return `${slug(store.state.case.name || "pkflutter-case")}${ext}`;
}

/** The case as a file; a large case whole (from the case worker), without indentation. @param {any} store */
export function exportCase(store) {
  const text = store.state.caseText;
  if (!isOutline(text))
    return download(fileName(store, ".json"), JSON.stringify(store.state.case, null, 2) + "\n", "application/json");
  const name = fileName(store, ".json");
  store.setStatus("Writing the case (in a worker)…");
  fullText(text).then(
    (whole) => {
      download(name, whole + "\n", "application/json");
      store.setStatus(`Case exported (${(whole.length / 1e6).toFixed(1)} MB).`);
    },
    (e) => store.setStatus(`Export failed: ${e instanceof Error ? e.message : e}`),
  );
}

/** @param {any} store @param {any} pk @param {'curves' | 'summary' | 'result'} what */
function exportResult(store, pk, what) {
  const r = store.state.result;
  if (!r) return store.setStatus("Run the analysis first.");
  try {
    if (what === "curves") download(fileName(store, "-curves.csv"), pk.curvesCsv(r), "text/csv");
    else if (what === "summary") download(fileName(store, "-summary.csv"), pk.summaryCsv(r), "text/csv");
    else download(fileName(store, "-result.json"), JSON.stringify(r, null, 2) + "\n", "application/json");
  } catch (e) {
    store.setStatus(`Export failed: ${e instanceof Error ? e.message : e}`);
  }
}

/** @param {{pk: any}} props */
export function ExportCard({ pk }) {
  const store = useStore();
  return html`<div class="card noprint" id="export-card">
    <h2>Export</h2>
    <div class="row">
      <button type="button" id="export-csv" data-testid="export-csv" onClick=${() => exportResult(store, pk, "curves")}>
        Curves (CSV)
      </button>
      <button
        type="button"
        id="export-summary"
        data-testid="export-summary"
        onClick=${() => exportResult(store, pk, "summary")}
      >
        Summary (CSV)
      </button>
      <button
        type="button"
        id="export-result"
        data-testid="export-result"
        onClick=${() => exportResult(store, pk, "result")}
      >
        Result (JSON)
      </button>
      <button type="button" id="export-case-2" onClick=${() => exportCase(store)}>Case (JSON)</button>
    </div>
    <p class="hint">Each chart has its own PNG and SVG buttons.</p>
  </div>`;
}
