// The result of the last run: the flutter point, warnings, every mode's
// pK-F onset (computed by the core) beside Scanlan's criterion, the profile
// over angle of incidence and the construction stages. Speeds in the unit
// of the case the result belongs to.

import { html } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { fmt, sig } from "../ui/dom.js";
import { minScanlan, speedIn } from "../ui/units.js";
import { focusPath } from "./error-box.js";
import { Curves, ProfileChart } from "./curves.js";
import { describe } from "../state/convention.js";
import { verdictSentence } from "../ui/verdict.js";

const KIND = {
  "damping-driven": "damping-driven (the mode loses its damping; single-degree, torsional flutter)",
  "stiffness-driven": "stiffness-driven (coupled flutter: aerodynamic stiffness couples modes)",
};

export function Summary() {
  const store = useStore();
  const r = store.state.result;
  const unit = store.state.resultUnit;
  const sp = speedIn(unit);
  const fl = r && r.flutter;
  const w = (r && r.wind_m_s) || [];
  const stale = store.resultIsStale();
  /** @type {[string, string, string?][]} */
  const facts = [];
  if (fl) {
    facts.push(["Flutter frequency", `${fmt(fl.frequency_hz, 3)} Hz`, "flutter-frequency"]);
    facts.push(["Critical mode", fl.mode, "flutter-mode"]);
    facts.push(["Kind", /** @type {any} */ (KIND)[fl.kind] || fl.kind, "flutter-kind"]);
    facts.push(["Reduced velocity U/(NB)", fmt(fl.reduced_velocity, 2)]);
    facts.push(["Reduced frequency K = Bω/U", fmt(fl.reduced_frequency, 3)]);
  }
  if (r && r.design_speed_m_s !== undefined)
    facts.push(["Design wind speed", `${fmt(r.design_speed_m_s * 3.6, 1)} km/h = ${fmt(r.design_speed_m_s, 2)} m/s`]);
  if (r && r.margin !== undefined)
    facts.push(["Margin (lowest flutter speed / design speed)", fmt(r.margin, 2), "margin"]);
  if (r) {
    facts.push(["Method", r.method === "eigen" ? "eigen (eigenvalue form)" : "pK-F (determinant iteration)"]);
    facts.push([
      "In-wind damping",
      r.aerodynamic_damping === "complex"
        ? "complex: on the velocity of the decaying motion"
        : "harmonic: at the response frequency (the paper's eqs. 13-14)",
    ]);
    facts.push(["Wind range", `${sig(sp(w[0]))} to ${sig(sp(w[1]))} ${unit}, step ${sig(sp(w[2]))}`]);
    facts.push(["Derivative convention", r.derivative_convention ? describe(r.derivative_convention) : "no tables"]);
  }
  const headline = !r
    ? "–"
    : fl
      ? `${fmt(fl.velocity_m_s, 2)} m/s = ${fmt(fl.velocity_km_h, 1)} km/h`
      : `No flutter from ${sig(sp(w[0]))} to ${sig(sp(w[1]))} ${unit}`;
  const v = verdictSentence(r, unit);
  return html`<div class="card summary" id="summary">
    <h2>Flutter</h2>
    <${VerdictLine} v=${v} testid="verdict" />
    <p class="main-speed" id="main-speed">
      <span class="label" data-testid="main-speed-label"
        >${r && (r.profile || r.stages) ? "Main structure: " : "Flutter speed: "}</span
      >
      <span class="big" data-testid="flutter-velocity" id="flutter-velocity">${headline}</span>
    </p>
    <dl class="facts" id="facts">
      ${facts.map(
        ([k, v, tid]) =>
          html`<dt key=${k + "t"}>${k}</dt>
            <dd key=${k} data-testid=${tid}>${v}</dd>`,
      )}
    </dl>
    <p class="hint" id="result-note">
      ${stale ? "The inputs have changed since this result: press Run analysis (or Ctrl+Enter) to update it." : ""}
    </p>
  </div>`;
}

/**
 * The core's verdict as one sentence (ui/verdict.js), as text (htm inserts
 * strings as text nodes, never as HTML: a stage name is the user's).
 * @param {{v: {verdict: string, text: string} | null, testid: string}} props
 */
export function VerdictLine({ v, testid }) {
  return html`<p
    class=${"verdict" + (v ? " verdict-" + v.verdict : "")}
    data-testid=${testid}
    data-verdict=${v ? v.verdict : ""}
  >
    ${v ? v.text : "–"}
  </p>`;
}

/** The printed report's first line: the same sentence as the summary's. */
export function PrintVerdict() {
  const store = useStore();
  const v = verdictSentence(store.state.result, store.state.resultUnit);
  return html`<div class="printonly print-verdict"><${VerdictLine} v=${v} testid="print-verdict" /></div>`;
}

export function Warnings() {
  const store = useStore();
  const r = store.state.result;
  const list = (r && r.warnings) || [];
  const unit = store.state.resultUnit;
  const sp = speedIn(unit);
  return html`<div class="card" id="warnings-card" hidden=${!list.length}>
    <h2>Warnings</h2>
    <ul id="warnings" data-testid="warnings" class="warnings">
      ${list.map((/** @type {any} */ w, /** @type {number} */ i) => {
        const extra = [];
        if (w.mode) extra.push(`mode ${w.mode}`);
        if (w.velocity_m_s !== undefined) extra.push(`at ${sig(sp(w.velocity_m_s))} ${unit}`);
        return html`<li key=${i}>
          ${w.message}${extra.length ? html`<span class="hint"> (${extra.join(", ")})</span>` : null}
          ${w.path ? html` <button type="button" class="linkish" onClick=${() => focusPath(w.path)}>go to ${w.path}</button>` : null}
        </li>`;
      })}
    </ul>
  </div>`;
}

export function ModesResult() {
  const store = useStore();
  const r = store.state.result;
  const fl = r && r.flutter;
  return html`<div class="card" id="modes-card">
    <h2>Modes: pK-F and Scanlan's single-mode criterion</h2>
    <div class="table-wrap">
      <table id="modes-table" data-testid="modes-table" class="data">
        <thead>
          <tr>
            <th scope="col" rowspan="2">Mode</th>
            <th scope="col" rowspan="2">f (Hz)</th>
            <th scope="col" rowspan="2">ζ mech.</th>
            <th scope="col" rowspan="2">Generalized mass</th>
            <th scope="colgroup" colspan="3">pK-F (δ = 0)</th>
            <th scope="colgroup" colspan="3">Scanlan criterion</th>
          </tr>
          <tr>
            ${["km/h", "m/s", "Hz", "km/h ", "m/s ", "Hz "].map((x) => html`<th scope="col" key=${x}>${x.trim()}</th>`)}
          </tr>
        </thead>
        <tbody>
          ${((r && r.modes) || []).map((/** @type {any} */ m, /** @type {number} */ i) => {
            const sc = (r.scanlan || [])[i];
            const crit = fl && fl.mode === m.name;
            const on = m.onset;
            return html`<tr key=${i} class=${crit ? "critical" : ""}>
              <th scope="row">${m.name}${crit ? html`<span class="badge">critical</span>` : null}</th>
              <td>${fmt(m.natural_frequency_hz, 4)}</td>
              <td>${sig(m.mechanical_damping_ratio * 100, 3)} %</td>
              <td>${sig(m.generalized_mass)}</td>
              <td>${on ? fmt(on.velocity_km_h, 1) : "–"}</td>
              <td>${on ? fmt(on.velocity_m_s, 2) : "–"}</td>
              <td>${on ? fmt(on.frequency_hz, 3) : "–"}</td>
              <td>${sc ? fmt(sc.velocity_km_h, 1) : "–"}</td>
              <td>${sc ? fmt(sc.velocity_m_s, 2) : "–"}</td>
              <td>${sc ? fmt(sc.frequency_hz, 3) : "–"}</td>
            </tr>`;
          })}
        </tbody>
        <caption>
          – : no flutter of this mode in the wind range. Each mode's pK-F speed is where its own δ first crosses zero
          (refined by the core, as the flutter point is).
        </caption>
      </table>
    </div>
    <p class="hint">
      Scanlan's criterion ignores aerodynamic coupling between modes: it finds damping-driven flutter of one mode. It
      should agree with pK-F when flutter is of a single mode (paper Table 2: within about 2 %); a much higher Scanlan
      speed means coupled, stiffness-driven flutter.
    </p>
  </div>`;
}

export function Profile() {
  const store = useStore();
  const r = store.state.result;
  const prof = (r && r.profile) || [];
  return html`<div class="card" id="profile-card" hidden=${!prof.length}>
    <h2>Flutter profile over angle of incidence</h2>
    <div class="table-wrap">
      <table id="profile-table" class="data">
        <thead>
          <tr>
            <th scope="col" rowspan="2">Angle (°)</th>
            <th scope="col" rowspan="2">Set</th>
            <th scope="colgroup" colspan="3">pK-F</th>
            <th scope="colgroup" colspan="3">Scanlan criterion</th>
            <th scope="col" rowspan="2">Margin</th>
          </tr>
          <tr>
            ${["km/h", "Hz", "mode", "km/h ", "Hz ", "mode "].map((x) => html`<th scope="col" key=${x}>${x.trim()}</th>`)}
          </tr>
        </thead>
        <tbody>
          ${prof.map((/** @type {any} */ p, /** @type {number} */ i) => {
            const sc = minScanlan(p.scanlan);
            const f = p.flutter;
            return html`<tr key=${i}>
              <td>${sig(p.angle_deg)}</td>
              <td>${p.derivatives}</td>
              <td>${f ? fmt(f.velocity_km_h, 0) : "–"}</td>
              <td>${f ? fmt(f.frequency_hz, 3) : "–"}</td>
              <td>${f ? f.mode : "–"}</td>
              <td>${sc ? fmt(sc.velocity_km_h, 0) : "–"}</td>
              <td>${sc ? fmt(sc.frequency_hz, 3) : "–"}</td>
              <td>${sc ? sc.mode : "–"}</td>
              <td>${p.margin !== undefined ? fmt(p.margin, 2) : "–"}</td>
            </tr>`;
          })}
        </tbody>
      </table>
    </div>
    ${prof.length ? html`<${ProfileChart} result=${r} unit=${store.state.resultUnit} />` : null}
  </div>`;
}

export function Stages() {
  const store = useStore();
  const r = store.state.result;
  const st = (r && r.stages) || [];
  return html`<div class="card" id="stages-card" hidden=${!st.length}>
    <h2>Construction stages</h2>
    <div class="table-wrap">
      <table id="stages-table" class="data">
        <thead>
          <tr>
            ${["Stage", "Flutter km/h", "m/s", "Hz", "Mode", "Kind", "Lowest Scanlan km/h"].map((x) => html`<th scope="col" key=${x}>${x}</th>`)}
          </tr>
        </thead>
        <tbody>
          ${st.map((/** @type {any} */ s, /** @type {number} */ i) => {
            const f = s.flutter;
            const sc = minScanlan(s.scanlan);
            return html`<tr key=${i}>
              <th scope="row">${s.name}</th>
              <td>${f ? fmt(f.velocity_km_h, 1) : "–"}</td>
              <td>${f ? fmt(f.velocity_m_s, 2) : "–"}</td>
              <td>${f ? fmt(f.frequency_hz, 3) : "–"}</td>
              <td>${f ? f.mode : "–"}</td>
              <td>${f ? f.kind : "–"}</td>
              <td>${sc ? fmt(sc.velocity_km_h, 1) : "–"}</td>
            </tr>`;
          })}
        </tbody>
      </table>
    </div>
  </div>`;
}

export function CurvesCard() {
  const store = useStore();
  return html`<div class="card" id="charts-card">
    <h2>Damping and frequency against wind speed</h2>
    <p class="hint">
      ${'δ is the paper\'s "logarithmic decrement", Re p / Im p (growth per radian): δ < 0 stable, δ = 0 flutter. '}
      ${"The damping ratio is ζ = −δ/√(1+δ²) (total: mechanical plus aerodynamic)."}
    </p>
    <div class="charts" id="charts">
      ${store.state.result ? html`<${Curves} result=${store.state.result} unit=${store.state.resultUnit} />` : null}
    </div>
  </div>`;
}
