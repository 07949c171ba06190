// Every input that needs attention, listed above the inputs: entries typed
// but not applied, the core's validate() problems, and a failed run's
// problems. Each links to its field.

import { html } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { anchorFor } from "../ui/messages.js";

/** @param {any} store @returns {{path: string, message: string, kind: 'error'}[]} */
export function errorItems(store) {
  const s = store.state;
  /** @type {{path: string, message: string, kind: 'error'}[]} */
  const out = [];
  for (const [path, e] of s.local) out.push({ path, message: e.message, kind: "error" });
  for (const p of s.problems) out.push({ path: p.path || "", message: p.message, kind: "error" });
  if (s.runError) {
    for (const p of s.runError.problems || [{ path: "", message: s.runError.message }])
      out.push({ path: p.path || "", message: p.message, kind: "error" });
  }
  return out;
}

/** Scroll to and focus the input for `path` (or its nearest parent). @param {string} path */
export function focusPath(path) {
  const a = anchorFor(path);
  if (a === null) return;
  const el = document.querySelector(`[data-path="${CSS.escape(a)}"]`);
  if (!el) return;
  const details = el.closest("details");
  if (details) details.open = true;
  const target = el.matches("input, select, textarea, button")
    ? el
    : el.querySelector("input, select, textarea, button") || el;
  target.scrollIntoView({ block: "center" });
  if (target instanceof HTMLElement) target.focus();
}

export function ErrorBox() {
  const store = useStore();
  const errors = errorItems(store);
  return html`<div
    id="error"
    data-testid="error"
    class="error-box"
    role="alert"
    aria-live="assertive"
    hidden=${!errors.length}
  >
    ${
      errors.length
        ? html`<p class="error-title">
              ${errors.length === 1 ? "One input needs attention:" : `${errors.length} inputs need attention:`}
            </p>
            <ul>
              ${errors.map(
                (e, i) =>
                  html`<li key=${i}>
                    <button type="button" class="linkish" onClick=${() => focusPath(e.path)}>
                      ${e.path && !e.path.includes(":") ? e.path : "show"}</button
                    >${" "}${e.message}
                  </li>`,
              )}
            </ul>`
        : null
    }
  </div>`;
}
