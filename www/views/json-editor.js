// The whole case as JSON text: edit and apply (Ctrl+Enter), or revert.
// Text that is not a JSON object is not applied; the case stays as it was.
// A large case is shown as its outline (state/large.js): its long arrays as
// placeholders, which Apply keeps; a large text pasted here is read in the
// case worker.

import { html, useEffect, useMemo, useRef, useState } from "../ui/html.js";
import { Messages, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { LARGE, isOutline, openLargeCase } from "../state/large.js";

export function JsonCard() {
  const store = useStore();
  const [draft, setDraft] = useState(/** @type {string | null} */ (null));
  const ref = useRef(/** @type {HTMLTextAreaElement | null} */ (null));
  const mark = useAnchor("");
  const caseText = store.state.caseText;
  // a case changed elsewhere replaces an edit that is not being typed
  useEffect(() => {
    if (ref.current !== document.activeElement) setDraft(null);
  }, [caseText]);
  // once per case, not on every render of the page (a frame case is megabytes)
  const pretty = useMemo(() => JSON.stringify(store.state.case, null, 2), [caseText]);
  // text that was not applied stays in the editor with its error (also across a reload)
  const local = store.state.local.get("");
  const shown = draft ?? (local && local.raw !== undefined ? local.raw : pretty);
  const outline = isOutline(caseText);
  const apply = () => {
    const text = shown;
    if (text.length > LARGE) {
      setDraft(null);
      openLargeCase(store, text, "the Case JSON").then((ok) => ok && store.note("json", "Applied."));
      return;
    }
    let v;
    try {
      v = JSON.parse(text);
    } catch (e) {
      return store.setLocal(
        "",
        `Case JSON not applied (the case is unchanged): ${e instanceof Error ? e.message : e}`,
        text,
      );
    }
    if (!v || typeof v !== "object" || Array.isArray(v))
      return store.setLocal("", "Case JSON not applied: expected a JSON object.", text);
    setDraft(null);
    store.setCase(v);
    store.note("json", "Applied.");
  };
  const revert = () => {
    setDraft(null);
    store.clearLocal("");
    store.note("json", "");
  };
  return html`<fieldset class="card" id="sec-json">
    <legend>Case JSON</legend>
    <label for="case-json">The whole case (edit and apply; Ctrl+Enter applies)</label>
    ${
      outline
        ? html`<p class="hint" data-testid="case-json-outline">
            A large case: each long array (nodes, members, mode shapes, stations) is shown as a placeholder
            {"pkflutter_part": …, "items": n} and kept as it is when you apply. Export case (JSON) writes the whole
            file.
          </p>`
        : null
    }
    <textarea
      id="case-json"
      ref=${ref}
      data-testid="case-json"
      spellcheck=${false}
      rows="14"
      data-path=""
      class=${mark === "error" ? "invalid" : undefined}
      value=${shown}
      onInput=${(/** @type {any} */ e) => {
        setDraft(e.currentTarget.value);
        if (store.state.notes.json !== "Edited: Apply JSON to use it.")
          store.note("json", "Edited: Apply JSON to use it.");
      }}
      onKeyDown=${(/** @type {KeyboardEvent} */ e) => {
        if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) {
          e.preventDefault();
          e.stopPropagation();
          apply();
        }
      }}
    ></textarea>
    <div class="row">
      <button type="button" id="json-apply" data-testid="json-apply" onClick=${apply}>Apply JSON</button>
      <button type="button" id="json-revert" data-testid="json-revert" onClick=${revert}>Revert to current case</button>
      <span class="field-msg" id="json-msg" aria-live="polite">${store.state.notes.json || ""}</span>
    </div>
    <${Messages} host="" />
  </fieldset>`;
}
