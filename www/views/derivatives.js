// Flutter-derivative sets: name, source (pasted table, Theodorsen, quasi-
// steady coefficients), the table grid, and each set's curves (plots.js).

import { html, useState } from "../ui/html.js";
import { Input, Messages, NumberField, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { ptrJoin } from "../state/pointer.js";
import {
  addSet,
  changeSetKind,
  choosePastedConvention,
  isSetReferenced,
  pasteInCaseConvention,
  pastedConvention,
  pasteKeys,
  readPastedTable,
  removeSet,
  renameSet,
  setKind,
  setNames,
} from "../state/edits.js";
import { abscissaOf, derivativeColumns, describe, spell } from "../state/convention.js";
import { ConventionPicker } from "./convention-picker.js";
import { DerivativePlots } from "./plots.js";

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
      H1*, A2*, … or K, H1*, …; one row per reduced velocity or frequency) and say which convention it is in, or use
      Theodorsen's flat plate or quasi-steady coefficients.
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
          ? html`<${TableSet} pk=${pk} name=${name} table=${spec.table} idx=${idx} />`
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

/** @param {{pk: any, name: string, table: any, idx: number}} props */
function TableSet({ pk, name, table, idx }) {
  const store = useStore();
  const keys = pasteKeys(name);
  const tpath = keys.tpath;
  const key = keys.text;
  const [text, setText] = useState(store.state.paste[key] || "");
  const mark = useAnchor(key);
  const t = table && typeof table === "object" ? table : {};
  const ab = abscissaOf(t);
  const rv = Array.isArray(t[ab.key]) ? t[ab.key] : [];
  const cols = derivativeColumns(t);
  const grid = `grid:${tpath}`;
  /** @param {string} v @param {'convert' | 'adopt'} [resolve] */
  const read = (v, resolve) => {
    readPastedTable(store, pk, name, v, resolve);
    if (!store.state.local.has(key) && !store.state.notes[keys.choice]) setText("");
  };
  const pid = `paste-${idx}`;
  const chosen = {
    form: store.state.paste[keys.conv("form")] || "",
    heave: store.state.paste[keys.conv("heave")] || "",
    sway: store.state.paste[keys.conv("sway")] || "",
    twist: store.state.paste[keys.conv("twist")] || "",
  };
  const caseConv = store.state.case.derivative_convention;
  const caseSpelled = spell(caseConv);
  const choice = store.state.notes[keys.choice];
  const width = store.state.case.deck_width;
  const b = typeof width === "number" ? `B = ${width} m` : "B";
  return html`<div class="table-set">
    <div class="field">
      <label for=${pid}>Paste a table for "${name}" (from a spreadsheet, CSV or TSV; header row first)</label>
      <textarea
        id=${pid}
        rows="4"
        spellcheck=${false}
        class=${mark === "error" ? "paste invalid" : "paste"}
        data-path=${key}
        data-testid=${`table-paste-${idx}`}
        placeholder=${"U/NB\tH1*\tH2*\tH3*\tA1*\tA2*\tA3*\n2\t-0.67\t0\t0\t0\t0\t0\n4\t-1.50\t0\t-0.05\t0\t-0.03\t0\n…"}
        value=${text}
        onInput=${(/** @type {any} */ e) => {
          setText(e.currentTarget.value);
          store.setPaste(key, e.currentTarget.value);
          if (choice) store.note(keys.choice, "");
        }}
        onPaste=${(/** @type {any} */ e) => {
          const el = e.currentTarget;
          // read at once when its convention is chosen; else wait for Use
          setTimeout(() => (pastedConvention(store, name).spelled ? read(el.value) : store.setPaste(key, el.value)), 0);
        }}
      ></textarea>
      <${Messages} host=${key} />
    </div>
    <fieldset class="paste-conv" data-testid=${`table-conv-${idx}`}>
      <legend>Convention of this pasted table (asked for every paste)</legend>
      <${ConventionPicker}
        value=${chosen}
        id=${`${pid}-form`}
        testid=${`table-conv-${idx}`}
        path=${(/** @type {any} */ k) => keys.conv(k)}
        choose
        directions
        onChange=${(/** @type {any} */ k, /** @type {string} */ v) => choosePastedConvention(store, name, k, v)}
      />
      ${
        caseSpelled
          ? html`<button
              type="button"
              class="mini"
              data-testid=${`table-conv-case-${idx}`}
              onClick=${() => pasteInCaseConvention(store, name)}
            >
              Same as the case: ${describe(caseConv)}
            </button>`
          : null
      }
    </fieldset>
    ${
      choice
        ? html`<div class="conv-choice" role="alert" data-testid=${`table-choice-${idx}`}>
            <p>${choice}</p>
            <button type="button" data-testid=${`table-convert-${idx}`} onClick=${() => read(text, "convert")}>
              Convert this table to the case's convention
            </button>
            <button type="button" data-testid=${`table-adopt-${idx}`} onClick=${() => read(text, "adopt")}>
              Make its convention the case's
            </button>
            <button
              type="button"
              class="mini"
              data-testid=${`table-choice-cancel-${idx}`}
              onClick=${() => store.note(keys.choice, "")}
            >
              Cancel
            </button>
          </div>`
        : null
    }
    <div class="row">
      <button type="button" data-testid=${`table-read-${idx}`} onClick=${() => read(text)}>Use pasted table</button>
      <span class="hint"
        >The first column is the abscissa: U/NB or U/(fB) for U/(NB), N in Hz; U/(ωB) or 1/K for U/(ωB); or K for the
        reduced frequency K = Bω/U, with ${b} the full deck width and ω the circular frequency in rad/s (not k = ωb/U
        with the half width b). Rows rising or falling. Then any of H1*…H6*, P1*…P6*, A1*…A6* (h1…h6, a1…a6, p1…p6 in
        the polimi form).</span
      >
    </div>
    ${
      rv.length
        ? html`<${TableGrid}
            name=${name}
            tpath=${tpath}
            rv=${rv}
            ab=${ab}
            cols=${cols}
            idx=${idx}
            grid=${grid}
            b=${b}
          />`
        : html`<p class="hint" data-path=${tpath}>No rows yet: paste a table above.</p>`
    }
  </div>`;
}

/** @param {{name: string, tpath: string, rv: any[], ab: {key: string, head: string, what: string}, cols: string[], idx: number, grid: string, b: string}} props */
function TableGrid({ name, tpath, rv, ab, cols, idx, grid, b }) {
  const store = useStore();
  useAnchor(tpath, grid);
  const conv = store.state.case.derivative_convention;
  return html`<div class="table-wrap">
    <table class="grid" data-testid=${`table-grid-${idx}`} data-abscissa=${ab.key}>
      <caption>
        Table "${name}": ${rv.length} rows, ${cols.length} derivatives (${describe(conv)}); abscissa
        <span data-testid=${`table-abscissa-${idx}`}>${ab.what}${ab.key === "reduced_velocity" ? "" : `, ${b}`}</span>
      </caption>
      <thead>
        <tr>
          <th scope="col" title=${ab.what}>${ab.head}</th>
          ${cols.map((c) => html`<th scope="col" key=${c}>${c}*</th>`)}
        </tr>
      </thead>
      <tbody>
        ${rv.map(
          (u, i) =>
            html`<tr key=${i}>
              <td>
                <${Input}
                  path=${`${tpath}/${ab.key}/${i}`}
                  name=${`${ab.head} in row ${i + 1}`}
                  label=${`${ab.head} in row ${i + 1}`}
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
                      name=${`${c}* at row ${i + 1} (${ab.head} = ${u})`}
                      label=${`${c}* at row ${i + 1} (${ab.head} = ${u})`}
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
