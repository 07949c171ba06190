// "Flutter mode" card: why the deck flutters, from the core's mechanism at
// the flutter point (result.flutter: participation, energy, dof_share,
// deck_motion; docs/results.md). Bars show the core's numbers as they are;
// the page computes no engineering quantity (the animation only evaluates
// the core's complex amplitudes for drawing, views/animation.js).

import { html, useMemo, useState } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { Chart } from "../ui/chart.js";
import { PALETTE } from "../ui/charts.js";
import { download, fmt, sig, slug } from "../ui/dom.js";
import { DeckAnimation } from "./animation.js";
import { pk } from "../engine.js";

/** @param {number} frac 0..1 of the bar's full length */
const pct = (frac) => `${Math.max(0, Math.min(1, frac)) * 100}%`;

/** @param {{fl: any}} props */
function Participation({ fl }) {
  return html`<table class="data mech-table" id="mechanism-participation" data-testid="mechanism-participation">
    <caption>
      Participation of each mode in the flutter mode (|vᵢ|, the largest is 1) and its phase
    </caption>
    <thead>
      <tr>
        <th scope="col">Mode</th>
        <th scope="col">Amplitude</th>
        <th scope="col" class="bar-col">|vᵢ|</th>
        <th scope="col">Phase (°)</th>
      </tr>
    </thead>
    <tbody>
      ${fl.participation.map(
        (/** @type {any} */ p, /** @type {number} */ i) =>
          html`<tr key=${i}>
            <th scope="row">${p.mode}</th>
            <td>${sig(p.amplitude, 3)}</td>
            <td class="bar-col"><span class="bar pos" style=${{ width: pct(p.amplitude) }}></span></td>
            <td>${p.amplitude > 0 ? fmt(p.phase_deg, 1) : "–"}</td>
          </tr>`,
      )}
    </tbody>
  </table>`;
}

/** @param {{fl: any}} props */
function Energy({ fl }) {
  const e = fl.energy;
  const big = e.terms.reduce((/** @type {number} */ m, /** @type {any} */ t) => Math.max(m, Math.abs(t.work)), 0) || 1;
  return html`<table class="data mech-table" id="mechanism-energy" data-testid="mechanism-energy">
    <caption>
      Work per cycle of each derivative term (simiu-scanlan form): positive feeds energy into the motion, negative
      absorbs it. Structural damping dissipates ${sig(e.structural_damping)} J per cycle; each share is W/Wₛ, and the
      shares sum to 1.
    </caption>
    <thead>
      <tr>
        <th scope="col">Set</th>
        <th scope="col">Term</th>
        <th scope="col">Work (J)</th>
        <th scope="col">Share</th>
        <th scope="col" class="bar-col">absorbs ← → feeds</th>
      </tr>
    </thead>
    <tbody>
      ${e.terms.map(
        (/** @type {any} */ t, /** @type {number} */ i) =>
          html`<tr key=${i} class=${t.work > 0 ? "feeds" : "absorbs"}>
            <td>${t.set}</td>
            <th scope="row">${t.derivative}*</th>
            <td>${sig(t.work)}</td>
            <td>${t.share === null ? "–" : sig(t.share, 3)}</td>
            <td class="bar-col">
              <span class="diverging">
                <span class="half neg"
                  >${t.work < 0 ? html`<span class="bar neg" style=${{ width: pct(-t.work / big) }}></span>` : null}</span
                >
                <span class="half"
                  >${t.work > 0 ? html`<span class="bar pos" style=${{ width: pct(t.work / big) }}></span>` : null}</span
                >
              </span>
            </td>
          </tr>`,
      )}
    </tbody>
  </table>`;
}

/** @param {{fl: any}} props */
function Shares({ fl }) {
  const s = fl.dof_share;
  return html`<div>
    <dl class="facts mech-shares" id="mechanism-shares" data-testid="mechanism-shares">
      ${[
        ["Heave", s.heave],
        ["Sway", s.sway],
        ["Twist", s.torsion],
      ].map(
        ([k, v]) =>
          html`<dt key=${k + "t"}>${k} (kinetic energy)</dt>
            <dd key=${k}>
              <span class="bar pos share" style=${{ width: pct(/** @type {number} */ (v) * 0.6) }}></span> ${fmt(
                /** @type {number} */ (v) * 100,
                1,
              )}
              %
            </dd>`,
      )}
    </dl>
    <p class="hint">
      Approximate for a mode that moves several degrees of freedom at once: its kinetic energy is split as for a deck
      whose mass has radius of gyration B/2 (the case carries no mass distribution per degree of freedom;
      docs/results.md). Modes that move one degree of freedom are attributed exactly.
    </p>
  </div>`;
}

/** The station of largest motion (heave, sway, twist × B/2 compared in m). @param {any} dm */
export function largestStation(dm) {
  let best = 0;
  let max = -1;
  dm.x.forEach((/** @type {number} */ _x, /** @type {number} */ i) => {
    const m = Math.max(dm.heave.amplitude[i], dm.sway.amplitude[i], dm.torsion.edge_amplitude_m[i]);
    if (m > max) {
      max = m;
      best = i;
    }
  });
  return best;
}

/** More stations than this are picked by number, not from a list (a list of 20 001 options is slow to build). */
const MAX_OPTIONS = 500;

/** @param {{result: any}} props */
function Envelope({ result }) {
  const spec = useMemo(() => {
    const dm = result.flutter.deck_motion;
    return {
      id: "mechanism-envelope",
      title: "Flutter motion along the deck (amplitude envelope)",
      xLabel: "x along the deck (m)",
      yLabel: "amplitude (m)",
      x: dm.x,
      series: [
        { label: "heave", values: dm.heave.amplitude, color: PALETTE[0] },
        { label: "sway", values: dm.sway.amplitude, color: PALETTE[2] },
        { label: "twist × B/2", values: dm.torsion.edge_amplitude_m, color: PALETTE[1], dash: true },
      ],
      yZero: true,
    };
  }, [result]);
  return html`<div id="chart-mechanism-envelope"><${Chart} spec=${spec} height=${220} /></div>`;
}

/** @param {any} store */
function exportMechanism(store) {
  const r = store.state.result;
  const fl = r && r.flutter;
  if (!fl) return store.setStatus("No flutter point: nothing to export.");
  const doc = {
    name: r.name,
    version: r.version,
    deck_width: r.deck_width,
    flutter: {
      velocity_m_s: fl.velocity_m_s,
      frequency_hz: fl.frequency_hz,
      mode: fl.mode,
      kind: fl.kind,
      participation: fl.participation,
      energy: fl.energy,
      dof_share: fl.dof_share,
      deck_motion: fl.deck_motion,
    },
  };
  download(
    `${slug(store.state.case.name || "pkflutter-case")}-flutter-mode.json`,
    JSON.stringify(doc, null, 2) + "\n",
    "application/json",
  );
}

/** The core's flutter-mode CSV (mechanismCsv) of the whole result. @param {any} store */
function exportMechanismCsv(store) {
  const r = store.state.result;
  if (!r || !r.flutter) return store.setStatus("No flutter point: nothing to export.");
  try {
    download(`${slug(store.state.case.name || "pkflutter-case")}-flutter-mode.csv`, pk.mechanismCsv(r), "text/csv");
  } catch (e) {
    store.setStatus(`Export failed: ${e instanceof Error ? e.message : e}`);
  }
}

/** @param {HTMLCanvasElement | null} canvas @param {any} store */
function exportFrame(canvas, store) {
  if (!canvas) return;
  canvas.toBlob((b) => {
    if (b) download(`${slug(store.state.case.name || "pkflutter-case")}-flutter-mode.png`, b, "image/png");
  }, "image/png");
}

export function MechanismCard() {
  const store = useStore();
  const r = store.state.result;
  const fl = r && r.flutter;
  const [playing, setPlaying] = useState(true);
  const [exaggeration, setExaggeration] = useState(30);
  const [picked, setPicked] = useState(/** @type {number | null} */ (null));
  const dm = fl && fl.deck_motion;
  const n = dm ? dm.x.length : 0;
  // once per result: a frame of 20 000 members has 20 001 stations
  const largest = useMemo(() => (dm ? largestStation(dm) : 0), [dm]);
  const stationIndex = dm ? (picked !== null && picked < n ? picked : largest) : 0;
  const b = r ? r.deck_width : 1;
  const station = useMemo(
    () =>
      dm && n
        ? {
            h: dm.heave.amplitude[stationIndex],
            hPhase: dm.heave.phase_deg[stationIndex],
            p: dm.sway.amplitude[stationIndex],
            pPhase: dm.sway.phase_deg[stationIndex],
            a: dm.torsion.amplitude[stationIndex],
            aPhase: dm.torsion.phase_deg[stationIndex],
          }
        : null,
    [dm, n, stationIndex],
  );
  if (!fl || !fl.participation) {
    return html`<div class="card" id="mechanism-card" hidden=${true}></div>`;
  }
  // one factor for all three components: the largest displacement at the
  // station (twist as B/2 × α) becomes `exaggeration` % of the half width
  const big = station ? Math.max(station.h, station.p, (station.a * b) / 2) : 0;
  const scale = big > 0 ? ((exaggeration / 100) * (b / 2)) / big : 0;
  const canvasId = "mechanism-canvas";
  return html`<div class="card" id="mechanism-card" data-testid="mechanism-card">
    <h2>Flutter mode: why it flutters</h2>
    <p class="hint">
      At the flutter point of the main structure (${fmt(fl.velocity_m_s, 2)} m/s, ${fmt(fl.frequency_hz, 3)} Hz,
      critical mode ${fl.mode}). Computed by the core from the flutter eigenvector; profile angles and stages carry the
      same in the result JSON.
    </p>
    <div class="mech-grid">
      <${Participation} fl=${fl} />
      <${Shares} fl=${fl} />
    </div>
    <${Energy} fl=${fl} />
    <h3 class="subhead">Cross-section at flutter${n > 1 ? html` at x = ${sig(dm.x[stationIndex])} m` : null}</h3>
    <div class="row noprint mech-controls">
      <button
        type="button"
        id="mechanism-play"
        data-testid="mechanism-play"
        aria-pressed=${playing ? "true" : "false"}
        onClick=${() => setPlaying(!playing)}
      >
        ${playing ? "Pause" : "Play"}
      </button>
      <label for="mechanism-amplitude">Amplitude (exaggerated, % of B/2)</label>
      <input
        id="mechanism-amplitude"
        data-testid="mechanism-amplitude"
        type="range"
        min="1"
        max="100"
        step="1"
        value=${exaggeration}
        onInput=${(/** @type {any} */ e) => setExaggeration(Number(e.currentTarget.value))}
      />
      <span>${exaggeration} %</span>
      ${
        n > MAX_OPTIONS
          ? html`<label for="mechanism-station">Station (of ${n}; largest motion at ${largest})</label>
              <input
                id="mechanism-station"
                data-testid="mechanism-station"
                type="number"
                min="0"
                max=${String(n - 1)}
                step="1"
                value=${String(stationIndex)}
                onChange=${(/** @type {any} */ e) => {
                  const i = Number(e.currentTarget.value);
                  if (Number.isInteger(i) && i >= 0 && i < n) setPicked(i);
                }}
              />`
          : n > 1
            ? html`<label for="mechanism-station">Station</label>
                <select
                  id="mechanism-station"
                  data-testid="mechanism-station"
                  value=${String(stationIndex)}
                  onChange=${(/** @type {any} */ e) => setPicked(Number(e.currentTarget.value))}
                >
                  ${dm.x.map(
                    (/** @type {number} */ x, /** @type {number} */ i) =>
                      html`<option key=${i} value=${String(i)}>
                        x = ${sig(x)} m${i === largest ? " (largest motion)" : ""}
                      </option>`,
                  )}
                </select>`
            : null
      }
      <button
        type="button"
        class="mini"
        data-testid="png-mechanism-frame"
        onClick=${() => exportFrame(/** @type {HTMLCanvasElement} */ (document.getElementById(canvasId)), store)}
      >
        Frame (PNG)
      </button>
    </div>
    ${
      station
        ? html`<${DeckAnimation}
            station=${station}
            b=${b}
            scale=${scale}
            playing=${playing}
            label=${`Deck cross-section moving at flutter: heave ${sig(station.h, 3)} m, sway ${sig(station.p, 3)} m, twist ${sig(station.a, 3)} rad (exaggerated)`}
          />`
        : null
    }
    <p class="hint">
      Heave (down), sway (downwind) and twist (nose-up) with their phases, all magnified by one factor; one cycle every
      3 s, not to time scale. Amplitudes are for the eigenvector's scaling (largest modal component 1).
    </p>
    ${n > 1 ? html`<${Envelope} result=${r} />` : null}
    <div class="row noprint">
      <button
        type="button"
        id="export-mechanism"
        data-testid="export-mechanism"
        onClick=${() => exportMechanism(store)}
      >
        Flutter mode (JSON)
      </button>
      <button
        type="button"
        id="export-mechanism-csv"
        data-testid="export-mechanism-csv"
        onClick=${() => exportMechanismCsv(store)}
      >
        Flutter mode (CSV)
      </button>
    </div>
  </div>`;
}
