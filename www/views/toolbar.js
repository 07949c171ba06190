// The header: examples, import (file or drop), export, share link, print,
// undo and redo.

import { html, useState } from "../ui/html.js";
import { useStore } from "../ui/fields.js";
import { exportCase } from "./exports.js";
import { shareLink } from "../state/persist.js";
import { isOutline } from "../state/large.js";

/** A link longer than this is refused: browsers and mail programs cut long URLs. */
const MAX_LINK = 2_000_000;

/** @param {{onLoadExample: (file: string) => void, onImport: (file: File) => void}} props */
export function Toolbar({ onLoadExample, onImport }) {
  const store = useStore();
  const s = store.state;
  const [file, setFile] = useState("");
  const [link, setLink] = useState(/** @type {string | null} */ (null));
  const chosen = file || (s.examples[0] && s.examples[0].file) || "";
  const share = () => {
    if (isOutline(s.caseText) || s.caseText.length > MAX_LINK) {
      setLink(null);
      store.note("share", "This case is too large for a share link: use Export case (JSON) and send the file.");
      return;
    }
    if (s.notes.share) store.note("share", "");
    const l = shareLink(s.caseText);
    setLink(l);
    store.setStatus(`Share link ready (${l.length} characters).`);
    requestAnimationFrame(() => {
      const inp = /** @type {HTMLInputElement | null} */ (document.getElementById("share-link"));
      inp?.focus();
      inp?.select();
    });
  };
  const copy = async () => {
    try {
      await navigator.clipboard.writeText(link || "");
      store.setStatus("Link copied.");
    } catch {
      store.setStatus("Select the link and copy it (Ctrl+C).");
    }
  };
  return html`<header class="top">
      <div class="brand">
        <h1>pkflutter</h1>
        <p class="tagline">
          Flutter velocity of bridge decks by the pK-F method (Namini, Albrecht & Bosch 1992), computed in your browser.
          Nothing is sent anywhere.
        </p>
      </div>
      <nav class="toolbar" aria-label="Case">
        <label for="example-select">Example</label>
        <select
          id="example-select"
          data-testid="example-select"
          value=${chosen}
          onChange=${(/** @type {any} */ e) => setFile(e.currentTarget.value)}
        >
          ${s.examples.map((e) => html`<option key=${e.file} value=${e.file} selected=${e.file === chosen}>${e.name}</option>`)}
        </select>
        <button
          type="button"
          id="example-load"
          data-testid="example-load"
          onClick=${() => chosen && onLoadExample(chosen)}
        >
          Load example
        </button>
        <span class="sep" aria-hidden="true"></span>
        <input
          type="file"
          id="import-file"
          data-testid="import-file"
          accept=".json,application/json"
          class="visually-hidden-file"
          onChange=${(/** @type {any} */ e) => {
            const f = e.currentTarget.files && e.currentTarget.files[0];
            if (f) onImport(f);
            e.currentTarget.value = "";
          }}
        />
        <label class="file-button" for="import-file"
          >Import case… <span class="hint-inline">(or drop a file)</span></label
        >
        <button type="button" id="export-case" data-testid="export-json" onClick=${() => exportCase(store)}>
          Export case (JSON)
        </button>
        <button type="button" id="share" data-testid="share" onClick=${share}>Share link</button>
        <button type="button" id="print" onClick=${() => window.print()}>Print report</button>
        <span class="sep" aria-hidden="true"></span>
        <button
          type="button"
          id="undo"
          data-testid="undo"
          disabled=${!s.undo.length}
          title="Undo the last change of the case (Ctrl+Z)"
          onClick=${() => store.undo()}
        >
          Undo
        </button>
        <button
          type="button"
          id="redo"
          data-testid="redo"
          disabled=${!s.redo.length}
          title="Redo (Ctrl+Shift+Z or Ctrl+Y)"
          onClick=${() => store.redo()}
        >
          Redo
        </button>
      </nav>
    </header>
    ${s.notes.share ? html`<p class="hint" id="share-msg" data-testid="share-msg" role="status">${s.notes.share}</p>` : null}
    <div id="share-box" class="share-box" hidden=${link === null}>
      <label for="share-link">Share link (the whole case is in the link; nothing is uploaded)</label>
      <input id="share-link" data-testid="share-link" readonly value=${link || ""} />
      <button type="button" id="share-copy" onClick=${copy}>Copy</button>
      <button
        type="button"
        id="share-close"
        onClick=${() => {
          setLink(null);
          document.getElementById("share")?.focus();
        }}
      >
        Close
      </button>
    </div>`;
}
