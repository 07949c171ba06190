// Inputs bound to a case path. A field shows, in order: what is being typed
// (until it is committed on change or Enter, or dropped on a blur without a
// change: typed back to what it was), the text that did not parse
// (kept with its error), or the case's value. Focus stays where the user is:
// Preact patches the existing element instead of rebuilding the form.

import { html, useState, useContext, createContext } from "./html.js";
import { useAnchor, useHostMessages } from "./messages.js";
import { ptrGet, ptrParent } from "../state/pointer.js";

export const StoreContext = createContext(/** @type {any} */ (null));

/** @returns {import('../state/store.js').Store} */
export function useStore() {
  return useContext(StoreContext);
}

/** @param {unknown} v */
function shown(v) {
  return v === undefined || v === null ? "" : String(v);
}

/**
 * A text or number input editing the case at `path`.
 * @param {{path: string, type?: 'number' | 'string', name: string, optional?: boolean, id?: string,
 *   host?: string, cls?: string, testid?: string, placeholder?: string, label?: string}} props
 */
export function Input({ path, type = "number", name, optional = false, id, host, cls, testid, placeholder, label }) {
  const store = useStore();
  const [draft, setDraft] = useState(/** @type {string | null} */ (null));
  const mark = useAnchor(path, host);
  const local = store.state.local.get(path);
  const value = draft ?? (local && local.raw !== undefined ? local.raw : shown(ptrGet(store.state.case, path)));
  // the case this input was drawn for: a change event that arrives after another edit
  // removed the input's object (a set switched to another source, before the page is drawn
  // again) is the old input's, and must not recreate the object
  const drawnFor = store.state.caseText;
  const commit = (/** @type {string} */ raw) => {
    setDraft(null);
    if (store.state.caseText !== drawnFor && ptrGet(store.state.case, ptrParent(path) ?? "") === undefined) return;
    store.editField(path, raw, { type, optional, name });
  };
  return html`<input
    id=${id}
    class=${[cls, mark === "error" ? "invalid" : mark === "warning" ? "warned" : ""].filter(Boolean).join(" ") || undefined}
    value=${value}
    data-path=${path}
    data-testid=${testid}
    aria-label=${label}
    aria-invalid=${mark === "error" ? "true" : undefined}
    inputmode=${type === "number" ? "decimal" : undefined}
    autocomplete="off"
    placeholder=${placeholder}
    onInput=${(/** @type {any} */ e) => setDraft(e.currentTarget.value)}
    onChange=${(/** @type {any} */ e) => commit(e.currentTarget.value)}
    onBlur=${() => setDraft(null)}
    onKeyDown=${(/** @type {KeyboardEvent} */ e) => {
      if (e.key === "Enter") commit(/** @type {HTMLInputElement} */ (e.currentTarget).value);
    }}
  />`;
}

/**
 * A select editing a string at `path`.
 * @param {{path: string, name: string, options: {value: string, label: string}[], optional?: boolean,
 *   id?: string, host?: string, label?: string, testid?: string}} props
 */
export function Select({ path, name, options, optional = false, id, host, label, testid }) {
  const store = useStore();
  const mark = useAnchor(path, host);
  const current = shown(ptrGet(store.state.case, path));
  const list = options.some((o) => o.value === current)
    ? options
    : [...options, { value: current, label: `${current} (not defined)` }];
  return html`<select
    id=${id}
    data-path=${path}
    data-testid=${testid}
    aria-label=${label}
    class=${mark === "error" ? "invalid" : mark === "warning" ? "warned" : undefined}
    aria-invalid=${mark === "error" ? "true" : undefined}
    value=${current}
    onChange=${(/** @type {any} */ e) => store.editField(path, e.currentTarget.value, { type: "string", optional, name })}
  >
    ${list.map((o) => html`<option key=${o.value} value=${o.value} selected=${o.value === current}>${o.label}</option>`)}
  </select>`;
}

/** The set names of the case, as select options. @param {any} c @param {boolean} [allowEmpty] */
export function setOptions(c, allowEmpty = false) {
  const names = Object.keys((c && c.derivatives) || {});
  const list = names.map((n) => ({ value: n, label: n }));
  return allowEmpty ? [{ value: "", label: "(none: every member names its set)" }, ...list] : list;
}

/** Messages placed in `host` (errors first). @param {{host: string}} props */
export function Messages({ host }) {
  const items = useHostMessages(host);
  return items.map(
    (m, i) =>
      html`<p
        key=${i}
        class=${`field-msg ${m.kind}`}
        data-testid=${m.kind === "error" ? "field-error" : "field-warning"}
      >
        ${m.kind === "warning" ? "Warning: " : ""}${m.message}
      </p>`,
  );
}

/**
 * A labelled number field with its messages.
 * @param {{path: string, label: string, optional?: boolean, placeholder?: string, testid?: string, id?: string}} props
 */
export function NumberField({ path, label, optional, placeholder, testid, id }) {
  const fid = id || `f${path.replace(/[^a-zA-Z0-9]+/g, "-")}`;
  return html`<div class="field">
    <label for=${fid}>${label}</label>
    <${Input} path=${path} name=${label} optional=${optional} placeholder=${placeholder} testid=${testid} id=${fid} />
    <${Messages} host=${path} />
  </div>`;
}

/**
 * A hint that also anchors messages for `path` (e.g. "No stations yet").
 * @param {{path: string, children?: any, cls?: string}} props
 */
export function AnchoredHint({ path, children, cls = "hint" }) {
  useAnchor(path);
  return html`<div class=${cls} data-path=${path}>${children}<${Messages} host=${path} /></div>`;
}
