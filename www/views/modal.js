// The modal model: derivative sets along the deck (one, or per segment),
// mass and inertia per length, mode shapes pasted at stations (read by the
// core's parseShapes) and their plot.

import { html, useMemo, useState } from "../ui/html.js";
import { Input, Messages, NumberField, Select, setOptions, useStore, AnchoredHint } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { pushAt, readShapes, removeAt, setNames } from "../state/edits.js";
import { Chart } from "../ui/chart.js";
import { PALETTE } from "../ui/charts.js";
import { sig } from "../ui/dom.js";
import { ModesTable } from "./modes-input.js";
import { itemCount } from "../state/large.js";

/** @param {{pk: any, base: string, m: any}} props */
export function ModalModel({ pk, base, m }) {
  const store = useStore();
  const c = store.state.case;
  const segs = Array.isArray(m.segments);
  const stations = Array.isArray(m.stations) ? m.stations : [];
  const toggle = (/** @type {boolean} */ toSegments) => {
    // what was typed into the inputs that go away goes with them
    store.clearLocalUnder(toSegments ? `${base}/width` : `${base}/segments`);
    store.commit((cc) => {
      const mm = cc.structure.modal;
      const first = setNames(cc)[0] || "";
      if (toSegments) {
        store.stash("modalDerivatives", mm.derivatives);
        const xs = Array.isArray(mm.stations) && mm.stations.length ? mm.stations : [0, 1];
        mm.segments = store.state.stash.modalSegments || [
          { from: xs[0], to: xs[xs.length - 1], derivatives: mm.derivatives || first },
        ];
        delete mm.derivatives;
      } else {
        store.stash("modalSegments", mm.segments);
        mm.derivatives =
          store.state.stash.modalDerivatives || (mm.segments && mm.segments[0] && mm.segments[0].derivatives) || first;
        delete mm.segments;
      }
    });
  };
  /** @param {string} k @param {string} label */
  const scalar = (k, label) =>
    itemCount(m[k]) !== null
      ? html`<${AnchoredHint} path=${`${base}/${k}`}>${label}: one value per station (${itemCount(m[k])} values; edit in the Case JSON).</${AnchoredHint}>`
      : html`<${NumberField} path=${`${base}/${k}`} label=${`${label} (optional)`} optional />`;
  return html`<div class="kind" role="radiogroup" aria-label="Derivatives along the deck">
      <label
        ><input type="radio" name="modal-sets" value="one" checked=${!segs} onChange=${() => toggle(false)} /> One set
        for the whole deck</label
      >
      <label
        ><input type="radio" name="modal-sets" value="segments" checked=${segs} onChange=${() => toggle(true)} /> Sets
        per deck portion (segments)</label
      >
    </div>
    ${
      segs
        ? html`<${Segments} base=${base} segments=${m.segments} />`
        : html`<div class="grid3">
            <div class="field">
              <label for="modal-derivatives">Derivative set</label>
              <${Select}
                path=${`${base}/derivatives`}
                name="Derivative set"
                id="modal-derivatives"
                options=${setOptions(c)}
              />
              <${Messages} host=${`${base}/derivatives`} />
            </div>
            <${NumberField}
              path=${`${base}/width`}
              label="Deck width of this model (m, optional)"
              optional
              placeholder=${String(c.deck_width ?? "")}
            />
          </div>`
    }
    <div class="grid2">
      ${scalar("mass_per_length", "Mass per length (kg/m)")}
      ${scalar("inertia_per_length", "Inertia per length (kg·m²/m)")}
    </div>
    <${ShapesPaste} pk=${pk} base=${base} stations=${stations} count=${itemCount(m.stations) || 0} />
    <${ModesTable} base=${base} modes=${m.modes} kind="modal" />
    <${ShapesPlot} stations=${stations} modes=${m.modes} />`;
}

/** @param {{base: string, segments: any[]}} props */
function Segments({ base, segments }) {
  const store = useStore();
  const sp = `${base}/segments`;
  const host = `grid:${sp}`;
  useAnchor(sp, host);
  const add = () => {
    const last = segments[segments.length - 1];
    pushAt(store, sp, {
      from: last ? last.to : 0,
      to: last ? last.to + 100 : 100,
      derivatives: setNames(store.state.case)[0] || "",
    });
  };
  return html`<div class="table-wrap" data-path=${sp}>
      <table class="grid">
        <caption>
          Deck portions: each interval between stations takes the set of the segment holding its midpoint
        </caption>
        <thead>
          <tr>
            ${["From x (m)", "To x (m)", "Derivative set", "Width (m)", ""].map((t) => html`<th scope="col" key=${t}>${t}</th>`)}
          </tr>
        </thead>
        <tbody>
          ${segments.map(
            (_s, i) =>
              html`<tr key=${i}>
                <td>
                  <${Input}
                    path=${`${sp}/${i}/from`}
                    name=${`Segment ${i + 1} from x (m)`}
                    label=${`Segment ${i + 1} from x (m)`}
                    cls="cell"
                    host=${host}
                  />
                </td>
                <td>
                  <${Input}
                    path=${`${sp}/${i}/to`}
                    name=${`Segment ${i + 1} to x (m)`}
                    label=${`Segment ${i + 1} to x (m)`}
                    cls="cell"
                    host=${host}
                  />
                </td>
                <td>
                  <${Select}
                    path=${`${sp}/${i}/derivatives`}
                    name=${`Derivative set of segment ${i + 1}`}
                    label=${`Derivative set of segment ${i + 1}`}
                    options=${setOptions(store.state.case)}
                    host=${host}
                  />
                </td>
                <td>
                  <${Input}
                    path=${`${sp}/${i}/width`}
                    name=${`Segment ${i + 1} deck width (m, optional)`}
                    label=${`Segment ${i + 1} deck width (m, optional)`}
                    optional
                    cls="cell"
                    host=${host}
                  />
                </td>
                <td>
                  <button
                    type="button"
                    class="mini danger"
                    aria-label=${`Remove segment ${i + 1}`}
                    onClick=${() => removeAt(store, sp, i)}
                  >
                    Remove
                  </button>
                </td>
              </tr>`,
          )}
        </tbody>
      </table>
      <${Messages} host=${host} />
    </div>
    <button type="button" onClick=${add}>Add segment</button>`;
}

/** @param {{pk: any, base: string, stations: number[], count: number}} props (`count`: also of a large case's placeholder) */
function ShapesPaste({ pk, base, stations, count }) {
  const store = useStore();
  const key = "paste:/structure/modal/stations";
  const [text, setText] = useState(store.state.paste[key] || "");
  const mark = useAnchor(key);
  const read = () => {
    readShapes(store, pk, text);
    if (!store.state.local.has(key)) setText("");
  };
  return html`<div class="field">
      <label for="shapes-paste">
        Paste mode shapes at deck stations: first column x (m), then one column per mode and component, headed "mode:heave" (m,
        downward), "mode:sway" (m, downwind) or "mode:torsion" (rad, nose-up)
      </label>
      <textarea
        id="shapes-paste"
        rows="5"
        class=${mark === "error" ? "paste invalid" : "paste"}
        spellcheck=${false}
        data-path=${key}
        data-testid="shapes-paste"
        placeholder=${"x\tbend1:heave\ttors1:torsion\n0\t0\t0\n50\t0.71\t0.012\n100\t1.00\t0.017\n…"}
        value=${text}
        onInput=${(/** @type {any} */ e) => {
          setText(e.currentTarget.value);
          store.setPaste(key, e.currentTarget.value);
        }}
      ></textarea>
      <${Messages} host=${key} />
    </div>
    <div class="row">
      <button type="button" data-testid="shapes-read" onClick=${read}>Use pasted mode shapes</button>
      <${AnchoredHint} path=${`${base}/stations`} cls="hint inline">
        ${
          stations.length
            ? `${stations.length} stations, x = ${sig(stations[0])} to ${sig(stations[stations.length - 1])} m.`
            : count
              ? `${count} stations (a large case: its shapes are not drawn here).`
              : "No stations yet."
        }
      </${AnchoredHint}>
    </div>`;
}

/** @param {{stations: number[], modes: any}} props */
function ShapesPlot({ stations, modes }) {
  const spec = useMemo(() => {
    if (stations.length < 2 || !Array.isArray(modes)) return null;
    /** @type {any[]} */
    const series = [];
    modes.forEach((md, i) => {
      for (const k of ["heave", "sway", "torsion"]) {
        if (md && Array.isArray(md[k]) && md[k].length === stations.length) {
          series.push({
            label: `${md.name || "mode " + (i + 1)} ${k}`,
            values: md[k],
            color: PALETTE[series.length % PALETTE.length],
            dash: k === "torsion",
          });
        }
      }
    });
    if (!series.length) return null;
    return {
      id: "mode-shapes",
      title: "Mode shapes at the stations",
      xLabel: "x (m)",
      yLabel: "shape (m or rad)",
      x: stations,
      series,
      yZero: true,
    };
  }, [stations, modes]);
  return spec ? html`<${Chart} spec=${spec} height=${200} />` : null;
}
