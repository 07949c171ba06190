// The structure kind "suspension_bridge": the bridge's parameters (units in
// the labels), and the modes the core computes from them (bridgeModes: the
// equivalent modal case), shown as a frequency table and shape plots. This
// file computes nothing: it displays what pk.bridgeModes returns.

import { html, useMemo } from "../ui/html.js";
import { Messages, NumberField, Select, setOptions, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { Chart } from "../ui/chart.js";
import { PALETTE } from "../ui/charts.js";
import { sig } from "../ui/dom.js";

/** The families: mode-name prefix, shape key, label and unit. */
const FAMILIES = [
  { prefix: "V", key: "heave", label: "Vertical", unit: "heave" },
  { prefix: "T", key: "torsion", label: "Torsional", unit: "twist (rad)" },
  { prefix: "L", key: "sway", label: "Lateral", unit: "sway" },
];

/** @param {{pk: any, base: string}} props */
export function BridgeModel({ pk, base }) {
  const store = useStore();
  useAnchor(base);
  const f = (/** @type {string} */ p, /** @type {string} */ label, optional = false) =>
    html`<${NumberField}
      path=${`${base}/${p}`}
      label=${label}
      optional=${optional}
      testid=${`bridge-${p.replace("/", "-")}`}
    />`;
  return html`<div data-testid="bridge-model">
    <${Messages} host=${base} />
    <h4>Geometry</h4>
    <div class="grid3">
      ${f("span", "Span L (m)")} ${f("sag", "Cable sag at mid-span d (m)")}
      ${f("hanger_length_mid", "Hanger length at mid-span (m)", true)} ${f("cable_spacing", "Cable spacing (m)", true)}
    </div>
    <h4>Each main cable</h4>
    <div class="grid3">
      ${f("cable/area", "Steel area A (m²)")} ${f("cable/modulus", "Modulus E (Pa)")}
      ${f("cable/mass_per_length", "Mass per length (kg/m)")}
    </div>
    <h4>Deck (without the cables)</h4>
    <div class="grid3">
      ${f("deck/mass_per_length", "Mass per length (kg/m)")}
      ${f("deck/inertia_per_length", "Mass moment of inertia (kg·m²/m)", true)}
      ${f("deck/ei_vertical", "Vertical EI (N·m²)", true)} ${f("deck/ei_lateral", "Lateral EI (N·m²)", true)}
      ${f("deck/gj", "St Venant GJ (N·m²)", true)} ${f("deck/ei_warping", "Warping EI_w (N·m⁴)", true)}
    </div>
    <h4>Modes and model</h4>
    <div class="grid3">
      ${f("modes/vertical", "Vertical modes", true)} ${f("modes/torsional", "Torsional modes", true)}
      ${f("modes/lateral", "Lateral modes", true)} ${f("damping_ratio", "Damping ratio (0.005 = 0.5 %)")}
      ${f("elements", "Finite elements (default 100)", true)} ${f("gravity", "Gravity g (m/s², default 9.81)", true)}
      <div class="field">
        <label for="bridge-derivatives">Derivative set of the deck</label>
        <${Select}
          path=${`${base}/derivatives`}
          name="Derivative set"
          id="bridge-derivatives"
          options=${setOptions(store.state.case)}
        />
        <${Messages} host=${`${base}/derivatives`} />
      </div>
    </div>
    <${BridgeModes} pk=${pk} />
  </div>`;
}

/** The computed modes: memoised on the case text, as the derivative plots are.
 * @param {{pk: any}} props */
function BridgeModes({ pk }) {
  const store = useStore();
  const caseText = store.state.caseText;
  const modal = useMemo(() => {
    try {
      const c = pk.bridgeModes(caseText);
      return { structure: c.structure.modal };
    } catch (e) {
      return { error: e instanceof Error ? e.message : String(e) };
    }
  }, [caseText]);
  const specs = useMemo(() => (modal.structure ? shapeSpecs(modal.structure) : []), [modal]);
  if (modal.error)
    return html`<p class="hint" data-testid="bridge-modes-error">
      Frequencies and mode shapes appear once the parameters are valid (${modal.error}).
    </p>`;
  const modes = modal.structure.modes;
  return html`<h4>Computed modes</h4>
    <table class="data" data-testid="bridge-frequencies">
      <thead>
        <tr>
          <th scope="col">Mode</th>
          <th scope="col">Frequency (Hz)</th>
          <th scope="col">Generalized mass</th>
        </tr>
      </thead>
      <tbody>
        ${modes.map(
          (/** @type {any} */ m) =>
            html`<tr key=${m.name}>
              <td>${m.name}</td>
              <td>${sig(m.frequency_hz, 5)}</td>
              <td>${sig(m.generalized_mass, 4)}</td>
            </tr>`,
        )}
      </tbody>
    </table>
    <p class="hint">
      Computed by the program's finite-element model (docs/case-format.md, suspension_bridge). Shapes are the deck's,
      largest value 1; generalized masses include the cables (kg for heave and sway, kg·m² for twist).
    </p>
    <div class="small-multiples">
      ${specs.map((s) => html`<${Chart} key=${s.id} spec=${s} small cls="sm-cell" />`)}
    </div>`;
}

/** One chart per family with modes: the shapes along the span.
 * @param {{stations: number[], modes: any[]}} m */
function shapeSpecs(m) {
  return FAMILIES.flatMap((fam) => {
    const modes = m.modes.filter((/** @type {any} */ x) => Array.isArray(x[fam.key]));
    if (!modes.length) return [];
    return [
      {
        id: `bridge-${fam.key}`,
        title: `${fam.label} mode shapes along the span`,
        caption: `${fam.label} modes`,
        xLabel: "x (m)",
        yLabel: fam.unit,
        x: m.stations,
        yZero: true,
        series: modes.map((/** @type {any} */ x, /** @type {number} */ i) => ({
          label: x.name,
          values: x[fam.key],
          color: PALETTE[i % PALETTE.length],
        })),
      },
    ];
  });
}
