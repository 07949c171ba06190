// The Uncertainty card: the case's `uncertainty` block (coefficients of
// variation, samples, seed) as fields bound to their JSON pointers (undo,
// autosave and messages as for every input), a Monte Carlo run over every
// worker with progress and Cancel (mc-runner.js), and its result: the
// core's summary (mean, std, quantiles, histogram, P(U_f < design speed)),
// the core's first-order estimate beside it, and downloads (the CSVs
// written by the core: `uncertaintySamplesCsv`, `uncertaintyHistogramCsv`,
// byte for byte `pkflutter --samples-csv` and `--histogram-csv`). Speeds are
// shown in the case's unit (a unit conversion); downloads are in m/s.

import { html, useMemo } from "../ui/html.js";
import { AnchoredHint, NumberField, useStore } from "../ui/fields.js";
import { download, fmt, sig, slug } from "../ui/dom.js";
import { speedIn } from "../ui/units.js";
import { Histogram, SvgFigure } from "../ui/svg-charts.js";
import { DEFAULT_SAMPLES, cancelUncertainty, runUncertainty } from "../mc-runner.js";
import { pk } from "../engine.js";

/** The block's fields; the placeholders are the defaults of docs/case-format.md ("Uncertainty"). */
const FIELDS = [
  { key: "derivatives_cov", label: "CoV of each derivative curve", placeholder: "0.1 (default)" },
  { key: "frequency_cov", label: "CoV of each frequency", placeholder: "0.02 (default)" },
  { key: "damping_cov", label: "CoV of each damping ratio", placeholder: "0.3 (default)" },
  { key: "mass_cov", label: "CoV of each mass", placeholder: "0 (default)" },
  { key: "samples", label: "Monte Carlo samples", placeholder: `${DEFAULT_SAMPLES} (default)` },
  { key: "seed", label: "Seed", placeholder: "1 (default)" },
];

/** @param {unknown} name */
function fileBase(name) {
  return `${slug(name || "pkflutter-case")}-uncertainty`;
}

/** Everything the run gave, as one JSON document (m/s). @param {any} store */
export function uncertaintyJson(store) {
  const mc = store.state.mc;
  return {
    name: store.state.case.name,
    flutter_velocity_m_s: mc.flutterSpeed,
    design_speed_m_s: mc.designSpeed,
    uncertainty: { fosm: mc.fosm, monte_carlo: mc.summary },
    version: store.state.version,
  };
}

/** @param {any} store @param {'json' | 'samples' | 'histogram'} what */
function exportMc(store, what) {
  const mc = store.state.mc;
  if (!mc || !mc.summary) return store.setStatus("Run the Monte Carlo samples first.");
  const base = fileBase(store.state.case.name);
  try {
    if (what === "json")
      download(`${base}.json`, JSON.stringify(uncertaintyJson(store), null, 2) + "\n", "application/json");
    else if (what === "samples") download(`${base}-samples.csv`, pk.uncertaintySamplesCsv(mc.samples), "text/csv");
    else download(`${base}-histogram.csv`, pk.uncertaintyHistogramCsv(mc.summary), "text/csv");
  } catch (e) {
    store.setStatus(`Export failed: ${e instanceof Error ? e.message : e}`);
  }
}

/** @param {{mc: any}} props */
function McChart({ mc }) {
  const spec = useMemo(() => {
    const u = mc.unit;
    const sp = speedIn(u);
    /** @type {import('../ui/svg-charts.js').Mark[]} */
    const marks = [];
    if (mc.flutterSpeed !== null)
      marks.push({
        value: sp(mc.flutterSpeed),
        label: `deterministic U_f ${sig(sp(mc.flutterSpeed))} ${u}`,
        color: "#111",
      });
    if (mc.designSpeed !== null)
      marks.push({ value: sp(mc.designSpeed), label: `design speed ${sig(sp(mc.designSpeed))} ${u}`, color: "#b00" });
    return {
      edges: mc.summary.histogram.edges.map(sp),
      counts: mc.summary.histogram.counts,
      marks,
      unit: u,
    };
  }, [mc.summary, mc.unit, mc.flutterSpeed, mc.designSpeed]);
  const title = `Monte Carlo flutter speeds (${mc.summary.samples} samples${mc.partial ? ", partial" : ""})`;
  return html`<${SvgFigure} id="uncertainty-histogram" title=${title}>
    <${Histogram}
      title=${title}
      xLabel=${`flutter speed (${spec.unit})`}
      edges=${spec.edges}
      counts=${spec.counts}
      marks=${spec.marks}
    />
  </${SvgFigure}>`;
}

/** @param {{mc: any, stale: boolean}} props */
function McResult({ mc, stale }) {
  const store = useStore();
  const s = mc.summary;
  const u = mc.unit;
  const sp = speedIn(u);
  const speed = (/** @type {number | null} */ x) => (x === null || x === undefined ? "–" : `${fmt(sp(x), 2)} ${u}`);
  const q = s.quantiles;
  const censored = s.quantiles_censored || {};
  // a quantile the core could not place (it needs samples outside the
  // range) is shown by the core's bound: "> x" above u_max, "< x" below u_min
  const quantile = (/** @type {"p05" | "p50" | "p95"} */ k) => {
    const c = censored[k];
    if (q[k] !== null || !c) return speed(q[k]);
    if (c.side === "above_u_max") return `> ${speed(c.bound_m_s)}`;
    if (c.side === "below_u_min") return `< ${speed(c.bound_m_s)}`;
    return "unknown (samples beyond both ends of the range)";
  };
  const all = s.fluttered === s.samples;
  /** @type {[string, any, string][]} */
  const facts = [
    [
      "Structure sampled",
      "the main structure (Monte Carlo and FOSM vary its inputs; the angles of incidence and the stages are not sampled, and P(U_f < design speed) is of the main structure)",
      "mc-structure",
    ],
    ["Samples", `${s.samples} (seed ${s.seed}; ${s.fluttered} flutter in the wind range)`, "mc-count"],
    [
      all ? "Mean ± std (Monte Carlo)" : `Mean ± std of the ${s.fluttered} that fluttered (Monte Carlo)`,
      `${speed(s.mean_m_s)} ± ${s.std_m_s === null ? "–" : fmt(sp(s.std_m_s), 2)}`,
      "mc-mean",
    ],
    [
      "Mean ± std (first order, FOSM)",
      mc.fosm
        ? `${speed(mc.fosm.mean_m_s)} ± ${fmt(sp(mc.fosm.std_m_s), 2)}`
        : "not defined: no flutter point to differentiate in the range (see the warnings)",
      "mc-fosm",
    ],
    ["Quantiles p05 / p50 / p95", `${quantile("p05")} / ${quantile("p50")} / ${quantile("p95")}`, "mc-quantiles"],
    ["Deterministic U_f", speed(mc.flutterSpeed), "mc-deterministic"],
    [
      "P(U_f < design speed)",
      s.p_below_design === null
        ? mc.designSpeed === null
          ? "– (the case has no design speed)"
          : "– (cannot be told from these samples)"
        : `${sig(s.p_below_design, 4)} (from ${s.samples} samples)`,
      "mc-p-below",
    ],
    ["No flutter up to the top of the range", String(s.no_flutter), "mc-no-flutter"],
    ["Unstable already at the bottom of the range", String(s.below_range), "mc-below-range"],
  ];
  return html`<div class=${stale ? "mc-result stale" : "mc-result"} data-testid="mc-result">
    ${stale ? html`<p class="hint">The inputs have changed since this Monte Carlo run: run it again to update it.</p>` : null}
    ${
      mc.partial
        ? html`<p class="field-msg warn" data-testid="mc-partial">
            Partial: the run was cancelled. Everything below is of samples 0 to ${s.samples - 1} (${s.samples} of the
            ${mc.total} asked for), the chunks finished in a row from the first.
          </p>`
        : null
    }
    <dl class="facts">
      ${facts.map(
        ([k, v, tid]) =>
          html`<dt key=${k + "t"}>${k}</dt>
            <dd key=${k} data-testid=${tid}>${v}</dd>`,
      )}
    </dl>
    <p class="hint approx">
      Approximate: Monte Carlo numbers carry sampling error (about std/√${s.samples} on the mean; the quantiles and the
      probability are estimates from ${s.samples} samples), and each sample is found on the wind grid's first crossing,
      refined as the main analysis is. FOSM is first order: exact derivatives, but U_f is taken as linear in the inputs.
    </p>
    ${
      s.histogram.counts.length
        ? html`<${McChart} mc=${mc} />`
        : html`<p class="hint">No sample fluttered in the wind range: no histogram.</p>`
    }
    <div class="row noprint">
      <button type="button" data-testid="export-mc-json" onClick=${() => exportMc(store, "json")}>
        Uncertainty (JSON)
      </button>
      <button type="button" data-testid="export-mc-samples" onClick=${() => exportMc(store, "samples")}>
        Samples (CSV)
      </button>
      <button type="button" data-testid="export-mc-histogram" onClick=${() => exportMc(store, "histogram")}>
        Histogram (CSV)
      </button>
    </div>
  </div>`;
}

export function UncertaintyCard() {
  const store = useStore();
  const s = store.state;
  const mc = s.mc;
  const running = !!(mc && mc.running);
  const per = s.case.uncertainty && s.case.uncertainty.per_derivative;
  const perText =
    per && typeof per === "object" && !Array.isArray(per)
      ? Object.entries(per)
          .map(([k, v]) => `${k}: ${v}`)
          .join(", ")
      : "";
  // printed only with a run to show
  return html`<div
    class=${mc && mc.summary ? "card" : "card noprint"}
    id="uncertainty-card"
    data-testid="uncertainty-card"
  >
    <h2>Uncertainty of the flutter speed</h2>
    <p class="hint">
      Each derivative curve of each set, each frequency, damping ratio and mass is multiplied by its own factor 1 + ε, ε
      normal with the coefficient of variation (CoV = std / mean) given here, truncated at ±3σ and to positive damping.
      Empty fields take the default; the block is saved with the case (<code>uncertainty</code>).
    </p>
    <div class="grid3 noprint">
      ${FIELDS.map(
        (f) =>
          html`<${NumberField}
            key=${f.key}
            path=${`/uncertainty/${f.key}`}
            label=${f.label}
            optional
            placeholder=${f.placeholder}
            testid=${`mc-${f.key}`}
            id=${`f-mc-${f.key}`}
          />`,
      )}
    </div>
    <${AnchoredHint} path="/uncertainty" cls="hint noprint">
      ${perText ? `CoV of single curves (per_derivative): ${perText}. ` : ""}CoVs of single curves
      (<code>per_derivative</code>, e.g. <code>{"A2": 0.25}</code>) are edited in the Case JSON.
    </${AnchoredHint}>
    <div class="runbar noprint">
      <button type="button" data-testid="mc-run" class="primary" onClick=${() => runUncertainty(store)}>Run Monte Carlo</button>
      <button type="button" data-testid="mc-cancel" disabled=${!running} onClick=${() => cancelUncertainty(store)}>
        Cancel
      </button>
      ${
        mc && (running || mc.cancelled || mc.error)
          ? html`<span class="mc-progress">
              <progress data-testid="mc-progress" max=${mc.total} value=${mc.done}></progress>
              <span data-testid="mc-progress-text">
                ${mc.done} of ${mc.total}
                samples${running ? ` on ${mc.workers} worker${mc.workers === 1 ? "" : "s"}` : ""}${mc.cancelled && !running ? " (cancelled)" : ""}
              </span>
            </span>`
          : null
      }
    </div>
    ${mc && mc.error ? html`<p class="field-msg error" data-testid="mc-error">Monte Carlo failed: ${mc.error}</p>` : null}
    ${mc && mc.summary ? html`<${McResult} mc=${mc} stale=${mc.caseText !== s.caseText} />` : null}
  </div>`;
}
