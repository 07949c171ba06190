// The sensitivity card: the core's exact sensitivities of the flutter speed
// (the run's `sensitivity`: every input and every whole derivative curve,
// each with its elasticity), the largest as a tornado chart and a table
// whose input paths go to their fields (focusPath, as the error list's
// links), and downloads of the whole lists (the CSV written by the core,
// `sensitivityCsv`: byte for byte `pkflutter --sensitivity-csv`).

import { html, useMemo, useState } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { download, sig, slug } from "../ui/dom.js";
import { ptrJoin } from "../state/pointer.js";
import { SvgFigure, Tornado } from "../ui/svg-charts.js";
import { focusPath } from "./error-box.js";
import { pk } from "../engine.js";

/** How many of the largest elasticities the chart and table show. */
const SHOWN = 12;

/**
 * Where a curve's link goes: the column's first cell in a table set, else the set.
 * @param {any} c the case @param {string} set @param {string} derivative
 */
function curvePath(c, set, derivative) {
  const table = c && c.derivatives && c.derivatives[set] && c.derivatives[set].table;
  return table && Array.isArray(table[derivative]) && table[derivative].length
    ? ptrJoin("/derivatives", set, "table", derivative, 0)
    : ptrJoin("/derivatives", set);
}

/**
 * Inputs and curves in one list, largest |elasticity| first (each of the
 * core's lists is sorted so; the merge keeps that order).
 * @param {any} sens @param {any} c the case the sensitivities are of
 * @returns {{kind: 'input' | 'curve', label: string, path: string, value: number | null,
 *   d_velocity: number, d_frequency: number | null, elasticity: number}[]}
 */
export function tornadoRows(sens, c) {
  const inputs = (sens.inputs || []).map((/** @type {any} */ x) => ({
    kind: /** @type {const} */ ("input"),
    label: x.path,
    path: x.path,
    value: x.value,
    d_velocity: x.d_velocity,
    d_frequency: x.d_frequency,
    elasticity: x.elasticity,
  }));
  const curves = (sens.curves || []).map((/** @type {any} */ x) => ({
    kind: /** @type {const} */ ("curve"),
    label: `${x.set}: whole ${x.derivative} curve`,
    path: curvePath(c, x.set, x.derivative),
    value: null,
    d_velocity: x.d_velocity,
    d_frequency: null,
    elasticity: x.elasticity,
  }));
  return [...inputs, ...curves].sort((a, b) => Math.abs(b.elasticity) - Math.abs(a.elasticity));
}

/** @param {any} store @param {'csv' | 'json'} what */
function exportSensitivity(store, what) {
  const r = store.state.result;
  const sens = r && r.sensitivity;
  if (!sens) return store.setStatus("Run the analysis first (the sensitivities come with it).");
  const base = `${slug(store.state.case.name || "pkflutter-case")}-sensitivity`;
  if (what === "csv") {
    try {
      download(`${base}.csv`, pk.sensitivityCsv(r), "text/csv");
    } catch (e) {
      store.setStatus(`Export failed: ${e instanceof Error ? e.message : e}`);
    }
  } else {
    const doc = { name: r.name, flutter_velocity_m_s: r.flutter ? r.flutter.velocity_m_s : null, sensitivity: sens };
    download(`${base}.json`, JSON.stringify(doc, null, 2) + "\n", "application/json");
  }
}

export function SensitivityCard() {
  const store = useStore();
  const r = store.state.result;
  const [all, setAll] = useState(false);
  const sens = r ? r.sensitivity : undefined;
  const resultCase = store.state.resultCaseText;
  const rows = useMemo(() => (sens ? tornadoRows(sens, JSON.parse(resultCase || "{}")) : []), [sens, resultCase]);
  if (!r) return null;
  const stale = store.resultIsStale();
  const why =
    sens === undefined
      ? `Not computed: ${store.state.sensitivityError || "the result has no sensitivities"}.`
      : sens === null
        ? "No flutter point in the wind range, so no sensitivities (see the warnings)."
        : null;
  const shown = all ? rows : rows.slice(0, SHOWN);
  const title = `Elasticities of the flutter speed (largest ${Math.min(SHOWN, rows.length)})`;
  return html`<div class=${stale ? "card stale" : "card"} id="sensitivity-card" data-testid="sensitivity-card">
    <h2>Which input matters: sensitivities of the flutter speed</h2>
    ${
      why
        ? html`<p class="hint" data-testid="sensitivity-none">${why}</p>`
        : html`<p class="hint">
              Elasticity = θ/U_f · dU_f/dθ: a 1 % larger input moves U_f by about that many per cent. Exact first
              derivatives at the flutter point (implicit differentiation of the flutter determinant), so the estimate is
              first order: for a finite change of an input it is approximate. A curve's row scales that whole curve by 1
              + ε (a 10 % error moves U_f by about 0.1 × dU_f/dε).
            </p>
            ${rows.length ? html`<${TornadoChart} rows=${rows.slice(0, SHOWN)} title=${title} />` : null}
            <div class="table-wrap">
              <table class="data" data-testid="sensitivity-table">
                <thead>
                  <tr>
                    <th scope="col">Input</th>
                    <th scope="col">Value</th>
                    <th scope="col">dU_f/dθ<br />m/s per unit</th>
                    <th scope="col">df_f/dθ<br />Hz per unit</th>
                    <th scope="col">Elasticity</th>
                  </tr>
                </thead>
                <tbody>
                  ${shown.map(
                    (x, i) =>
                      html`<tr key=${i}>
                        <th scope="row">
                          <button
                            type="button"
                            class="linkish"
                            data-testid="sensitivity-link"
                            data-target=${x.path}
                            title=${`Go to the field of ${x.path}`}
                            onClick=${() => focusPath(x.path)}
                          >
                            ${x.label}
                          </button>
                        </th>
                        <td>${x.value === null ? "–" : sig(x.value)}</td>
                        <td>${sig(x.d_velocity)}</td>
                        <td>${x.d_frequency === null ? "–" : sig(x.d_frequency)}</td>
                        <td data-testid="elasticity">${sig(x.elasticity, 3)}</td>
                      </tr>`,
                  )}
                </tbody>
              </table>
            </div>
            <div class="row noprint">
              ${
                rows.length > SHOWN
                  ? html`<button type="button" data-testid="sensitivity-all" onClick=${() => setAll(!all)}>
                      ${all ? `Show the largest ${SHOWN}` : `Show all ${rows.length}`}
                    </button>`
                  : null
              }
              <button
                type="button"
                data-testid="export-sensitivity-csv"
                onClick=${() => exportSensitivity(store, "csv")}
              >
                Sensitivities (CSV)
              </button>
              <button
                type="button"
                data-testid="export-sensitivity-json"
                onClick=${() => exportSensitivity(store, "json")}
              >
                Sensitivities (JSON)
              </button>
            </div>`
    }
  </div>`;
}

/** @param {{rows: ReturnType<typeof tornadoRows>, title: string}} props */
function TornadoChart({ rows, title }) {
  const bars = useMemo(() => rows.map((x) => ({ label: x.label, value: x.elasticity })), [rows]);
  return html`<${SvgFigure} id="tornado" title=${title}>
    <${Tornado} title=${title} xLabel="elasticity (relative change of U_f per relative change of the input)" bars=${bars} />
  </${SvgFigure}>`;
}
