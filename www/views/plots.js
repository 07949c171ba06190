// A derivative set's curves against U/(NB), as the core computes them
// (derivativeCurves: the solver's own interpolation, extrapolation,
// Theodorsen and quasi-steady functions). This file only draws them.

import { html, useMemo, useState } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { Chart } from "../ui/chart.js";
import { PALETTE } from "../ui/charts.js";
import { sig, slug } from "../ui/dom.js";
import { describe } from "../state/convention.js";

/** @param {{pk: any, name: string, open: boolean}} props */
export function DerivativePlots({ pk, name, open: open0 }) {
  const store = useStore();
  const [open, setOpen] = useState(open0);
  const caseText = store.state.caseText;
  const curves = useMemo(() => {
    if (!open) return null;
    try {
      return pk.derivativeCurves(caseText, { set: name });
    } catch (e) {
      return { error: e instanceof Error ? e.message : String(e) };
    }
  }, [open, caseText, name]);
  return html`<details class="plots" open=${open} onToggle=${(/** @type {any} */ e) => setOpen(e.currentTarget.open)}>
    <summary>Derivatives of "${name}" against reduced velocity U/(NB)</summary>
    <div class="deriv-plots" data-plots-for=${name}>
      ${curves ? html`<${Plots} curves=${curves} name=${name} />` : null}
    </div>
  </details>`;
}

/** @param {{curves: any, name: string}} props */
function Plots({ curves, name }) {
  const specs = useMemo(() => chartSpecs(curves, name), [curves, name]);
  if (curves.error) return html`<p class="hint">Plots appear once the set is valid: ${curves.error}</p>`;
  const set = curves.sets[0];
  if (!set || !specs.length) return html`<p class="hint">Nothing to plot.</p>`;
  const reached = curves.reached;
  const range = reached ? ` (about ${sig(reached[0], 3)} to ${sig(reached[1], 3)})` : "";
  const hint =
    set.kind === "table"
      ? `In ${set.convention ? describe(set.convention) : "the convention of the table (not stated yet)"}. Dots: tabulated values; solid: linear interpolation; dashed red: linear extrapolation of the end segments, as the program does outside the table. Grey lines: reduced velocities reached in the wind range${range}.`
      : `${set.kind === "theodorsen" ? "Theodorsen" : "Quasi-steady"}, in ${describe(set.convention)}, over the reduced velocities reached in the wind range${range}.`;
  return html`<p class="hint">${hint}</p>
    <div class="small-multiples">
      ${specs.map((s) => html`<${Chart} key=${s.id} spec=${s} small cls="sm-cell" />`)}
    </div>`;
}

/** @param {any} curves @param {string} name */
function chartSpecs(curves, name) {
  if (!curves || curves.error || !curves.sets || !curves.sets[0]) return [];
  const set = curves.sets[0];
  const x = set.reduced_velocity;
  const reached = curves.reached;
  const vlines = reached ? reached.map((/** @type {number} */ v) => ({ value: v, color: "#999" })) : [];
  const source =
    set.kind === "table"
      ? describe(set.convention)
      : `${set.kind === "theodorsen" ? "Theodorsen" : "quasi-steady"}, ${describe(set.convention)}`;
  return set.derivatives.map((/** @type {{name: string, values: number[], extrapolated: boolean[]}} */ d) => {
    const base = {
      id: `d-${slug(name)}-${d.name}`,
      title: `${d.name}* (${name}, ${source})`,
      caption: `${d.name}*`,
      xLabel: "U/(NB)",
      yLabel: `${d.name}*`,
      x,
      yZero: true,
      vlines,
    };
    if (set.kind !== "table")
      return {
        ...base,
        series: [
          { label: set.kind === "theodorsen" ? "Theodorsen" : "quasi-steady", values: d.values, color: PALETTE[0] },
        ],
      };
    const tab = set.tabulated;
    const tabulated = tab && tab.values[d.name] ? tab.values[d.name] : [];
    const at = new Map(
      tab ? tab.reduced_velocity.map((/** @type {number} */ r, /** @type {number} */ k) => [r, tabulated[k]]) : [],
    );
    const [lo, hi] = set.table_range || [x[0], x[x.length - 1]];
    // the curve drawn solid inside the table and dashed outside, each side
    // on its own so the two ends are not joined across the table
    const inside = d.values.map((v, k) => (d.extrapolated[k] && x[k] !== lo && x[k] !== hi ? null : v));
    const below = d.values.map((v, k) => (x[k] <= lo ? v : null));
    const above = d.values.map((v, k) => (x[k] >= hi ? v : null));
    return {
      ...base,
      series: [
        {
          label: "tabulated",
          values: x.map((/** @type {number} */ r) => (at.has(r) ? at.get(r) : null)),
          color: "#111",
          points: true,
          line: false,
        },
        { label: "interpolated", values: inside, color: PALETTE[0] },
        { label: "extrapolated", values: below, color: PALETTE[1], dash: true },
        { label: "extrapolated", values: above, color: PALETTE[1], dash: true, legend: false },
      ],
    };
  });
}
