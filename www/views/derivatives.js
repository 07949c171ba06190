// Flutter-derivative sets: name, source (pasted table, Theodorsen, quasi-
// steady coefficients), the table grid, and each set's curves (plots.js).

import { html, useState } from "../ui/html.js";
import { Input, Messages, NumberField, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { ptrJoin } from "../state/pointer.js";
import {
  addSet,
  changeSetKind,
  isSetReferenced,
  readPastedTable,
  removeSet,
  renameSet,
  setKind,
  setNames,
} from "../state/edits.js";
import { DerivativePlots } from "./plots.js";

const NAMES = [
  "H1",
  "H2",
  "H3",
  "H4",
  "H5",
  "H6",
  "P1",
  "P2",
  "P3",
  "P4",
  "P5",
  "P6",
  "A1",
  "A2",
  "A3",
  "A4",
  "A5",
  "A6",
];

/** @param {{pk: any}} props */
export function DerivativesCard({ pk }) {
  const store = useStore();
  const names = setNames(store.state.case);
  // a name refused (a set of that name exists) stays typed, also across a reload
  const [typed, setTyped] = useState(() => store.state.local.get("newset")?.raw ?? "");
  const newMark = useAnchor("newset");
  const add = () => {
    const name = addSet(store, typed);
    if (name === null) return;
    setTyped("");
    const idx = setNames(store.state.case).indexOf(name);
    requestAnimationFrame(() => document.getElementById(`paste-${idx}`)?.focus());
  };
  return html`<fieldset class="card" id="sec-derivatives">
    <legend>Flutter derivatives</legend>
    <p class="hint">
      One set per angle of incidence or per deck portion. Paste a table straight from a spreadsheet (header row U/NB,
      H1*, A2*, …; one row per reduced velocity), or use Theodorsen's flat plate or quasi-steady coefficients.
    </p>
    <div id="sets">
      ${names.map((name, idx) => html`<${SetEditor} key=${name} pk=${pk} name=${name} idx=${idx} many=${names.length > 2} />`)}
    </div>
    <div class="add-row">
      <label for="new-set-name">New set named</label>
      <input
        id="new-set-name"
        autocomplete="off"
        placeholder="e.g. deck 0°"
        value=${typed}
        class=${newMark === "error" ? "invalid" : undefined}
        aria-invalid=${newMark === "error" ? "true" : undefined}
        onInput=${(/** @type {any} */ e) => setTyped(e.currentTarget.value)}
        onKeyDown=${(/** @type {KeyboardEvent} */ e) => e.key === "Enter" && add()}
      />
      <button type="button" id="add-set" data-testid="add-set" onClick=${add}>Add set</button>
      <${Messages} host="newset" />
    </div>
  </fieldset>`;
}

/** @param {{pk: any, name: string, idx: number, many: boolean}} props */
function SetEditor({ pk, name, idx, many }) {
  const store = useStore();
  const c = store.state.case;
  const spec = c.derivatives[name];
  const base = ptrJoin("/derivatives", name);
  const kind = setKind(spec);
  const sid = `set-${idx}`;
  const renameKey = `rename:${name}`;
  const local = store.state.local.get(renameKey);
  const [draft, setDraft] = useState(/** @type {string | null} */ (null));
  const mark = useAnchor(renameKey);
  useAnchor(base);
  const used = isSetReferenced(c, name);
  const rename = (/** @type {string} */ v) => {
    setDraft(null);
    renameSet(store, name, v.trim());
  };
  return html`<div class="set" data-path=${base}>
    <div class="set-head">
      <div class="field">
        <label for=${`${sid}-name`}>Set name</label>
        <input
          id=${`${sid}-name`}
          data-testid=${`set-name-${idx}`}
          autocomplete="off"
          value=${draft ?? (local && local.raw !== undefined ? local.raw : name)}
          class=${mark === "error" ? "invalid" : undefined}
          aria-invalid=${mark === "error" ? "true" : undefined}
          onInput=${(/** @type {any} */ e) => setDraft(e.currentTarget.value)}
          onChange=${(/** @type {any} */ e) => rename(e.currentTarget.value)}
          onBlur=${() => setDraft(null)}
          onKeyDown=${(/** @type {any} */ e) => e.key === "Enter" && rename(e.currentTarget.value)}
        />
      </div>
      <div class="field">
        <label for=${`${sid}-kind`}>Source</label>
        <select
          id=${`${sid}-kind`}
          data-testid=${`set-kind-${idx}`}
          value=${kind}
          onChange=${(/** @type {any} */ e) => changeSetKind(store, name, e.currentTarget.value)}
        >
          <option value="table" selected=${kind === "table"}>Table (wind-tunnel derivatives)</option>
          <option value="theodorsen" selected=${kind === "theodorsen"}>Theodorsen flat plate</option>
          <option value="quasi_steady" selected=${kind === "quasi_steady"}>Quasi-steady (static coefficients)</option>
        </select>
      </div>
      <button
        type="button"
        class="mini danger"
        data-testid=${`set-remove-${idx}`}
        aria-label=${`Remove set ${name}`}
        title=${used ? "Used by the structure or an angle of incidence" : "Remove this set"}
        onClick=${() => removeSet(store, name)}
      >
        Remove
      </button>
    </div>
    <${Messages} host=${renameKey} />
    ${
      store.state.notes[`remove:${name}`]
        ? html`<p class="field-msg" role="status" data-testid="set-note">${store.state.notes[`remove:${name}`]}</p>`
        : null
    }
    <${Messages} host=${base} />
    <div class="set-body">
      ${
        kind === "table"
          ? html`<${TableSet} pk=${pk} name=${name} base=${base} table=${spec.table} idx=${idx} />`
          : kind === "quasi_steady"
            ? html`<${QuasiSteady} base=${base} />`
            : html`<p class="hint">
                Theodorsen's exact flat-plate derivatives (elastic axis at mid-chord). Plotted below over the reduced
                velocities of the wind range.
              </p>`
      }
    </div>
    <${DerivativePlots} pk=${pk} name=${name} open=${!many} />
  </div>`;
}

/** @param {{pk: any, name: string, base: string, table: any, idx: number}} props */
function TableSet({ pk, name, base, table, idx }) {
  const store = useStore();
  const tpath = `${base}/table`;
  const key = `paste:${tpath}`;
  const [text, setText] = useState(store.state.paste[key] || "");
  const mark = useAnchor(key);
  const t = table && typeof table === "object" ? table : {};
  const rv = Array.isArray(t.reduced_velocity) ? t.reduced_velocity : [];
  const cols = NAMES.filter((n) => Array.isArray(t[n]));
  const grid = `grid:${tpath}`;
  const read = (/** @type {string} */ v) => {
    readPastedTable(store, pk, name, v);
    if (!store.state.local.has(key)) setText("");
  };
  const pid = `paste-${idx}`;
  return html`<div class="table-set">
    <div class="field">
      <label for=${pid}>Paste a table for "${name}" (from a spreadsheet, CSV or TSV; header row first)</label>
      <textarea
        id=${pid}
        rows="4"
        spellcheck="false"
        class=${mark === "error" ? "paste invalid" : "paste"}
        data-path=${key}
        data-testid=${`table-paste-${idx}`}
        placeholder=${"U/NB\tH1*\tH2*\tH3*\tA1*\tA2*\tA3*\n2\t-0.67\t0\t0\t0\t0\t0\n4\t-1.50\t0\t-0.05\t0\t-0.03\t0\n…"}
        value=${text}
        onInput=${(/** @type {any} */ e) => {
          setText(e.currentTarget.value);
          store.setPaste(key, e.currentTarget.value);
        }}
        onPaste=${(/** @type {any} */ e) => {
          const el = e.currentTarget;
          setTimeout(() => read(el.value), 0);
        }}
      ></textarea>
      <${Messages} host=${key} />
    </div>
    <div class="row">
      <button type="button" data-testid=${`table-read-${idx}`} onClick=${() => read(text)}>Use pasted table</button>
      <span class="hint"
        >Pasting reads it at once. Columns: U/NB, then any of H1*…H6*, P1*…P6*, A1*…A6* in the convention chosen
        above.</span
      >
    </div>
    ${
      rv.length
        ? html`<${TableGrid} name=${name} tpath=${tpath} rv=${rv} cols=${cols} idx=${idx} grid=${grid} />`
        : html`<p class="hint" data-path=${tpath}>No rows yet: paste a table above.</p>`
    }
  </div>`;
}

/** @param {{name: string, tpath: string, rv: any[], cols: string[], idx: number, grid: string}} props */
function TableGrid({ name, tpath, rv, cols, idx, grid }) {
  const store = useStore();
  useAnchor(tpath, grid);
  const conv = store.state.case.derivative_convention;
  return html`<div class="table-wrap">
    <table class="grid" data-testid=${`table-grid-${idx}`}>
      <caption>
        Table "${name}": ${rv.length} rows, ${cols.length} derivatives (${conv || "convention not stated"})
      </caption>
      <thead>
        <tr>
          <th scope="col">U/(NB)</th>
          ${cols.map((c) => html`<th scope="col" key=${c}>${c}*</th>`)}
        </tr>
      </thead>
      <tbody>
        ${rv.map(
          (u, i) =>
            html`<tr key=${i}>
              <td>
                <${Input}
                  path=${`${tpath}/reduced_velocity/${i}`}
                  name=${`U/(NB) in row ${i + 1}`}
                  label=${`U/(NB) in row ${i + 1}`}
                  cls="cell"
                  host=${grid}
                  testid=${`cell-${idx}-${i}-0`}
                />
              </td>
              ${cols.map(
                (c, j) =>
                  html`<td key=${c}>
                    <${Input}
                      path=${`${tpath}/${c}/${i}`}
                      name=${`${c}* at row ${i + 1} (U/NB = ${u})`}
                      label=${`${c}* at row ${i + 1} (U/NB = ${u})`}
                      cls="cell"
                      host=${grid}
                      testid=${`cell-${idx}-${i}-${j + 1}`}
                    />
                  </td>`,
              )}
            </tr>`,
        )}
      </tbody>
    </table>
    <${Messages} host=${grid} />
  </div>`;
}

/** @param {{base: string}} props */
function QuasiSteady({ base }) {
  const p = `${base}/quasi_steady`;
  return html`<div class="grid4">
    <${NumberField} path=${`${p}/cl`} label="CL" />
    <${NumberField} path=${`${p}/cd`} label="CD" />
    <${NumberField} path=${`${p}/cm`} label="CM (to B²)" />
    <${NumberField} path=${`${p}/dcl_dalpha`} label="dCL/dα (per rad)" />
    <${NumberField} path=${`${p}/dcd_dalpha`} label="dCD/dα (per rad)" />
    <${NumberField} path=${`${p}/dcm_dalpha`} label="dCM/dα (per rad)" />
    <${NumberField}
      path=${`${p}/rotation_lag`}
      label="Rotation lag (fraction of B, optional)"
      optional
      placeholder="0"
    />
  </div>`;
}
