// The input as facts, for the printed one-page report.

import { html } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { setKind, setNames, structureKind } from "../state/edits.js";
import { itemCount } from "../state/large.js";
import { describe } from "../state/convention.js";

export function PrintFacts() {
  const store = useStore();
  const c = store.state.case;
  const kind = structureKind(c);
  const inner = (c.structure || {})[kind] || {};
  const w = c.wind || {};
  const structure =
    kind === "section"
      ? `section model, m = ${inner.mass} kg/m, I = ${inner.inertia} kg·m²/m`
      : kind === "modal"
        ? `modal model, ${itemCount(inner.stations) || 0} stations`
        : kind === "suspension_bridge"
          ? `suspension bridge, span ${inner.span} m, sag ${inner.sag} m (modes computed)`
          : `frame model, ${itemCount(inner.nodes) || 0} nodes, ${itemCount(inner.members) || 0} members`;
  const facts = [
    ["Case", c.name || "(unnamed)"],
    ["Deck width B", `${c.deck_width} m`],
    ["Air density ρ", `${c.air_density ?? 1.25} kg/m³`],
    ["Derivative convention", describe(c.derivative_convention)],
    [
      "Derivative sets",
      setNames(c)
        .map((n) => `${n}: ${setKind(c.derivatives[n]).replace("_", "-")}`)
        .join("; "),
    ],
    ["Structure", structure],
    [
      "Modes",
      (Array.isArray(inner.modes) ? inner.modes : [])
        .map((/** @type {any} */ m) => `${m && m.name}: ${m && m.frequency_hz} Hz, ζ = ${m && m.damping_ratio}`)
        .join("; "),
    ],
    [
      "Wind range",
      `${w.u_min} to ${w.u_max} ${w.unit || "m/s"}, step ${w.u_step}; method ${c.method || "pkf"}; in-wind damping ${c.aerodynamic_damping || "harmonic"}`,
    ],
    ...(c.design_speed !== undefined ? [["Design wind speed", `${c.design_speed} ${w.unit || "m/s"}`]] : []),
    ...(c.uncertainty && typeof c.uncertainty === "object"
      ? [
          [
            "Uncertainty (CoV; empty: default)",
            ["derivatives_cov", "frequency_cov", "damping_cov", "mass_cov", "samples", "seed", "per_derivative"]
              .filter((k) => c.uncertainty[k] !== undefined)
              .map((k) => `${k} ${JSON.stringify(c.uncertainty[k])}`)
              .join("; ") || "every default",
          ],
        ]
      : []),
    ["Computed with", `pkflutter ${store.state.version}`],
  ];
  return html`<div class="card printonly" id="print-case">
    <h2>Input</h2>
    <dl class="facts" id="print-facts">
      ${facts.map(
        ([k, v]) =>
          html`<dt key=${k + "t"}>${k}</dt>
            <dd key=${k}>${v}</dd>`,
      )}
    </dl>
  </div>`;
}
