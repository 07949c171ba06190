// The structure: a section model, a modal model (modal.js), a frame model
// imported from JSON (read by the core's importFrame) or a suspension bridge
// by its parameters (bridge.js).

import { html } from "../ui/html.js";
import { Messages, NumberField, Select, setOptions, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { changeStructureKind, importFrame, structureKind } from "../state/edits.js";
import { LARGE, itemCount, openLargeCase } from "../state/large.js";
import { run } from "../runner.js";
import { ModesTable } from "./modes-input.js";
import { ModalModel } from "./modal.js";
import { BridgeModel } from "./bridge.js";

const KINDS = [
  { value: "section", label: "Section model" },
  { value: "modal", label: "Modal model (mode shapes at stations)" },
  { value: "frame", label: "Frame model (import JSON)" },
  { value: "suspension_bridge", label: "Suspension bridge (parameters)" },
];

/** @param {{pk: any}} props */
export function StructureCard({ pk }) {
  const store = useStore();
  const c = store.state.case;
  const kind = structureKind(c);
  const inner = (c.structure || {})[kind] || {};
  const base = `/structure/${kind}`;
  useAnchor("/structure");
  return html`<fieldset class="card" id="sec-structure">
    <legend>Structure</legend>
    <div class="kind" role="radiogroup" aria-label="Structure model">
      ${KINDS.map(
        (k) =>
          html`<label key=${k.value}>
            <input
              type="radio"
              name="structure-kind"
              value=${k.value}
              checked=${kind === k.value}
              onChange=${() => changeStructureKind(store, /** @type {any} */ (k.value))}
            />
            ${" "}${k.label}
          </label>`,
      )}
    </div>
    <div id="structure" data-path="/structure">
      <${Messages} host="/structure" />
      ${
        kind === "section"
          ? html`<${SectionModel} base=${base} modes=${inner.modes} />`
          : kind === "modal"
            ? html`<${ModalModel} pk=${pk} base=${base} m=${inner} />`
            : kind === "suspension_bridge"
              ? html`<${BridgeModel} pk=${pk} base=${base} />`
              : html`<${FrameModel} pk=${pk} base=${base} f=${inner} />`
      }
    </div>
  </fieldset>`;
}

/** @param {{base: string, modes: any}} props */
function SectionModel({ base, modes }) {
  const store = useStore();
  return html`<div class="grid3">
      <${NumberField} path=${`${base}/mass`} label="Mass m (kg/m)" testid="mass" />
      <${NumberField} path=${`${base}/inertia`} label="Mass moment of inertia I (kg·m²/m)" testid="inertia" />
      <div class="field">
        <label for="section-derivatives">Derivative set</label>
        <${Select}
          path=${`${base}/derivatives`}
          name="Derivative set"
          id="section-derivatives"
          options=${setOptions(store.state.case)}
        />
        <${Messages} host=${`${base}/derivatives`} />
      </div>
    </div>
    <${ModesTable} base=${base} modes=${modes} kind="section" />`;
}

/** @param {{pk: any, base: string, f: any}} props */
function FrameModel({ pk, base, f }) {
  const store = useStore();
  // a large case's outline holds placeholders of its long arrays (state/large.js)
  const nodes = itemCount(f.nodes) || 0;
  const members = itemCount(f.members) || 0;
  useAnchor(base);
  const onFile = async (/** @type {any} */ e) => {
    const input = e.currentTarget;
    const file = input.files && input.files[0];
    if (!file) return;
    input.value = "";
    const text = await file.text();
    if (text.length <= LARGE) return importFrame(store, pk, text, file.name);
    if (await openLargeCase(store, text, file.name, true)) {
      store.setStatus(`Frame model imported from ${file.name}.`);
      run(store);
    }
  };
  return html`<div class="row">
      <input
        type="file"
        id="frame-file"
        accept=".json,application/json"
        class="visually-hidden-file"
        data-testid="frame-import"
        onChange=${onFile}
      />
      <label class="file-button" for="frame-file">Import frame model (JSON)…</label>
      <span class="hint" data-path=${base}>
        ${
          nodes
            ? `${nodes} nodes, ${members} deck members, ${(f.modes || []).length} modes.`
            : "No frame model yet: import one (nodes, members, modes with shapes; see docs/case-format.md)."
        }
      </span>
    </div>
    <${Messages} host=${base} />
    <p class="hint">
      Accepted: {"nodes", "members", "modes"}, {"frame": {…}} or a whole case with structure.frame. Node coordinates and
      shapes are in global axes: x along the span, y up, z downwind.
    </p>
    <div class="field">
      <label for="frame-derivatives">Derivative set of members that do not name one</label>
      <${Select}
        path=${`${base}/derivatives`}
        name="Derivative set"
        id="frame-derivatives"
        optional
        options=${setOptions(store.state.case, true)}
      />
      <${Messages} host=${`${base}/derivatives`} />
    </div>
    <${ModesTable} base=${base} modes=${f.modes} kind="frame" />`;
}
