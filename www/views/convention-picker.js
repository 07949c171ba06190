// The four selects of a derivative convention: the form and the heave,
// sway and twist directions (state/convention.js). Used where a table is
// pasted (views/derivatives.js), for the case's convention and for the
// converter's target (views/case-deck.js).

import { html } from "../ui/html.js";
import { AXES, DIRECTIONS, FORMS } from "../state/convention.js";

/**
 * @param {{value: {form: string, heave: string, sway: string, twist: string}, onChange: (k: 'form' | 'heave' | 'sway' | 'twist', v: string) => void,
 *   id: string, testid?: string, path?: (k: string) => string, none?: string, choose?: boolean, invalid?: (k: string) => boolean,
 *   directions?: boolean}} props
 * `none`: the label of an empty form (the convention not stated); `choose`: every select starts empty ("choose…")
 * until the user picks; `directions`: show the three directions (default: once a form is chosen).
 */
export function ConventionPicker({ value, onChange, id, testid, path, none, choose = false, invalid, directions }) {
  const showDirections = directions ?? !!value.form;
  /** @param {'form' | 'heave' | 'sway' | 'twist'} k @param {{value: string, label: string}[]} options @param {string} label */
  const select = (k, options, label) => {
    const empty = k === "form" ? (none ?? (choose ? "choose the form…" : null)) : choose ? `choose ${k}…` : null;
    const list = empty === null ? options : [{ value: "", label: empty }, ...options];
    const bad = invalid ? invalid(k) : false;
    const sid = k === "form" ? id : `${id}-${k}`;
    return html`<label class="conv-pick" for=${sid}>
      <span>${label}</span>
      <select
        id=${sid}
        data-testid=${testid ? `${testid}-${k}` : undefined}
        data-path=${path ? path(k) : undefined}
        class=${bad ? "invalid" : undefined}
        aria-invalid=${bad ? "true" : undefined}
        value=${value[k]}
        onChange=${(/** @type {any} */ e) => onChange(k, e.currentTarget.value)}
      >
        ${list.map((o) => html`<option key=${o.value} value=${o.value} selected=${o.value === value[k]}>${o.label}</option>`)}
      </select>
    </label>`;
  };
  return html`<div class="conv-picker">
    ${select("form", FORMS, "Form")}
    ${showDirections ? AXES.map((k) => select(k, DIRECTIONS[k], k[0].toUpperCase() + k.slice(1))) : null}
  </div>`;
}
