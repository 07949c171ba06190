// The wind range (in m/s or km/h), the method, the design speed, the angles
// of incidence of a flutter profile, and a note on construction stages.

import { html } from "../ui/html.js";
import { Input, Messages, NumberField, Select, setOptions, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { changeUnit, removeAt, setNames } from "../state/edits.js";

const METHODS = [
  { value: "", label: "pkf (default)" },
  { value: "pkf", label: "pkf: the paper's determinant iteration" },
  { value: "eigen", label: "eigen: eigenvalue form (cross-check)" },
];

const DAMPINGS = [
  { value: "", label: "harmonic (default)" },
  { value: "harmonic", label: "harmonic: at the response frequency (the paper)" },
  { value: "complex", label: "complex: on the decaying motion (IABSE)" },
];

export function WindCard() {
  const store = useStore();
  const c = store.state.case;
  const unit = (c.wind && c.wind.unit) === "km/h" ? "km/h" : "m/s";
  const stages = Array.isArray(c.stages) ? c.stages.length : 0;
  useAnchor("/stages");
  useAnchor("/wind");
  const addAngle = () =>
    store.commit((cc) => {
      (cc.incidence = Array.isArray(cc.incidence) ? cc.incidence : []).push({
        angle_deg: 0,
        derivatives: setNames(cc)[0] || "",
      });
    });
  return html`<fieldset class="card" id="sec-wind">
    <legend>Wind range and method</legend>
    <${Messages} host="/wind" />
    <div class="grid4">
      <div class="field">
        <label for="f-unit">Unit</label>
        <select
          id="f-unit"
          value=${unit}
          onChange=${(/** @type {any} */ e) => changeUnit(store, e.currentTarget.value)}
        >
          <option value="m/s" selected=${unit === "m/s"}>m/s</option>
          <option value="km/h" selected=${unit === "km/h"}>km/h</option>
        </select>
      </div>
      <${NumberField} path="/wind/u_min" label="From" id="f-u_min" />
      <${NumberField} path="/wind/u_max" label="To" id="f-u_max" />
      <${NumberField} path="/wind/u_step" label="Step" id="f-u_step" />
    </div>
    <div class="grid2">
      <div class="field">
        <label for="f-method">Method</label>
        <${Select} path="/method" name="Method" id="f-method" optional options=${METHODS} />
        <${Messages} host="/method" />
      </div>
      <div class="field">
        <label for="f-aerodynamic_damping">In-wind damping (curves below flutter; the flutter point is the same)</label>
        <${Select}
          path="/aerodynamic_damping"
          name="In-wind damping"
          id="f-aerodynamic_damping"
          optional
          options=${DAMPINGS}
        />
        <${Messages} host="/aerodynamic_damping" />
      </div>
      <${NumberField}
        path="/design_speed"
        label=${`Design wind speed (${unit}, optional)`}
        id="f-design_speed"
        optional
      />
    </div>
    <div class="subhead" id="incidence-head">Flutter profile over angle of incidence (optional)</div>
    <${Incidence} />
    <button type="button" id="add-angle" data-testid="add-angle" onClick=${addAngle}>Add angle</button>
    <div id="stages-note" class="hint" data-path="/stages">
      ${stages ? `${stages} construction stage(s) are analysed too: edit them in the Case JSON.` : ""}
      <${Messages} host="/stages" />
    </div>
  </fieldset>`;
}

function Incidence() {
  const store = useStore();
  const list = Array.isArray(store.state.case.incidence) ? store.state.case.incidence : [];
  const host = "grid:/incidence";
  useAnchor("/incidence", host);
  if (!list.length) {
    return html`<div id="incidence" data-path="/incidence">
      <p class="hint">
        Add angles to compute the flutter speed for each angle with its own derivative set (paper Fig. 12, Table 2).
      </p>
      <${Messages} host=${host} />
    </div>`;
  }
  return html`<div id="incidence" data-path="/incidence" class="table-wrap">
    <table class="grid">
      <thead>
        <tr>
          <th scope="col">Angle of incidence (°)</th>
          <th scope="col">Derivative set</th>
          <th scope="col"><span class="visually-hidden">Actions</span></th>
        </tr>
      </thead>
      <tbody>
        ${list.map(
          (_a, i) =>
            html`<tr key=${i} data-path=${`/incidence/${i}`}>
              <td>
                <${Input}
                  path=${`/incidence/${i}/angle_deg`}
                  name=${`Angle ${i + 1} in degrees`}
                  label=${`Angle ${i + 1} in degrees`}
                  cls="cell"
                  host=${host}
                />
              </td>
              <td>
                <${Select}
                  path=${`/incidence/${i}/derivatives`}
                  name=${`Derivative set at angle ${i + 1}`}
                  label=${`Derivative set at angle ${i + 1}`}
                  options=${setOptions(store.state.case)}
                  host=${host}
                />
              </td>
              <td>
                <button
                  type="button"
                  class="mini danger"
                  aria-label=${`Remove angle ${i + 1}`}
                  data-testid=${`remove-angle-${i}`}
                  onClick=${() => removeAt(store, "/incidence", i, true)}
                >
                  Remove
                </button>
              </td>
            </tr>`,
        )}
      </tbody>
    </table>
    <${Messages} host=${host} />
  </div>`;
}
