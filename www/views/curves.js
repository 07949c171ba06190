// Charts of the result: δ, damping ratio and frequency of every mode
// against wind speed (paper Figs. 13-16), and the flutter profile over the
// angle of incidence (Fig. 12). Numbers are the core's; this file only
// arranges them on a common speed axis, in the unit of the case.

import { html, useMemo } from "../ui/html.js";
import { Chart } from "../ui/chart.js";
import { PALETTE } from "../ui/charts.js";
import { fmt } from "../ui/dom.js";
import { minScanlan, speedIn } from "../ui/units.js";

/** @param {any} r @param {string} u */
function curveSpecs(r, u) {
  const sp = speedIn(u);
  const modes = r.modes || [];
  const all = new Set();
  for (const m of modes) for (const v of m.curve.velocity_m_s) all.add(v);
  const xsMs = Array.from(all).sort((a, b) => a - b);
  const idx = new Map(xsMs.map((v, i) => [v, i]));
  const col = (/** @type {string} */ key) =>
    modes.map((/** @type {any} */ m, /** @type {number} */ j) => {
      const out = new Array(xsMs.length).fill(null);
      m.curve.velocity_m_s.forEach((/** @type {number} */ v, /** @type {number} */ k) => {
        out[/** @type {number} */ (idx.get(v))] = m.curve[key][k];
      });
      return { label: m.name, values: out, color: PALETTE[j % PALETTE.length] };
    });
  const x = xsMs.map(sp);
  const fl = r.flutter;
  const vlines = fl
    ? [{ value: sp(fl.velocity_m_s), label: `flutter ${fmt(sp(fl.velocity_m_s), 1)} ${u}`, color: "#b00" }]
    : [];
  const xLabel = `wind speed (${u})`;
  return [
    {
      id: "delta",
      title: "δ against wind speed (paper Figs. 13, 15)",
      xLabel,
      yLabel: "δ = Re p / Im p",
      x,
      spanGaps: true,
      series: col("delta"),
      hlines: [{ value: 0, color: "#444" }],
      vlines,
    },
    {
      id: "damping",
      title: "Damping ratio ζ against wind speed",
      xLabel,
      yLabel: "ζ = −δ/√(1+δ²)",
      x,
      spanGaps: true,
      series: col("damping_ratio"),
      hlines: [{ value: 0, color: "#444" }],
      vlines,
    },
    {
      id: "frequency",
      title: "Frequency against wind speed (paper Figs. 14, 16)",
      xLabel,
      yLabel: "frequency (Hz)",
      x,
      spanGaps: true,
      series: col("frequency_hz"),
      vlines,
      yZero: true,
    },
  ];
}

/** @param {{result: any, unit: string}} props */
export function Curves({ result, unit }) {
  const specs = useMemo(() => curveSpecs(result, unit), [result, unit]);
  return specs.map((s) => html`<${Chart} key=${s.id} spec=${s} height=${230} />`);
}

/** @param {{result: any, unit: string}} props */
export function ProfileChart({ result, unit }) {
  const spec = useMemo(() => {
    const sp = speedIn(unit);
    const prof = result.profile || [];
    return {
      id: "profile",
      title: "Flutter speed over angle of incidence",
      xLabel: "angle of incidence (°)",
      yLabel: `flutter speed (${unit})`,
      x: prof.map((/** @type {any} */ p) => p.angle_deg),
      series: [
        {
          label: "pK-F",
          values: prof.map((/** @type {any} */ p) => (p.flutter ? sp(p.flutter.velocity_m_s) : null)),
          color: PALETTE[0],
          points: true,
        },
        {
          label: "Scanlan criterion",
          values: prof.map((/** @type {any} */ p) => {
            const s = minScanlan(p.scanlan);
            return s ? sp(s.velocity_m_s) : null;
          }),
          color: PALETTE[1],
          points: true,
          dash: true,
        },
      ],
      hlines:
        result.design_speed_m_s !== undefined
          ? [{ value: sp(result.design_speed_m_s), label: "design wind speed", color: "#b00" }]
          : [],
    };
  }, [result, unit]);
  return html`<div id="chart-profile"><${Chart} spec=${spec} height=${260} /></div>`;
}
