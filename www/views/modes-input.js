// The modes of a structure as an editable table: name, (section model) the
// degree of freedom, frequency, damping ratio, (modal and frame) generalized
// mass and which shape components are given.

import { html } from "../ui/html.js";
import { Input, Messages, Select, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { pushAt, removeAt } from "../state/edits.js";
import { ptrSet } from "../state/pointer.js";

const DOFS = ["heave", "sway", "torsion"].map((d) => ({ value: d, label: d }));

/** @param {{base: string, modes: any, kind: 'section' | 'modal' | 'frame'}} props */
export function ModesTable({ base, modes, kind }) {
  const store = useStore();
  const list = Array.isArray(modes) ? modes : [];
  const mp = `${base}/modes`;
  const host = `grid:${mp}`;
  useAnchor(mp, host);
  const add = () => {
    const used = new Set(list.map((m) => m && m.dof));
    const dof = ["heave", "torsion", "sway"].find((d) => !used.has(d)) || "heave";
    const name = `${dof}${used.has(dof) ? " " + (list.length + 1) : ""}`;
    // ptrSet creates /structure/section on the way (a case from the JSON editor may lack it)
    if (!Array.isArray(modes))
      store.commit((c) => ptrSet(c, mp, [{ name, dof, frequency_hz: 0.2, damping_ratio: 0.005 }]));
    else pushAt(store, mp, { name, dof, frequency_hz: 0.2, damping_ratio: 0.005 });
  };
  return html`<div class="modes-edit">
    <div class="table-wrap" data-path=${mp}>
      <table class="grid" data-testid="modes-input">
        <caption>
          Modes (${list.length}); damping ζ as a fraction of critical (0.005 = 0.5 %)
        </caption>
        <thead>
          <tr>
            <th scope="col">Mode name</th>
            ${kind === "section" ? html`<th scope="col">DOF</th>` : null}
            <th scope="col">Frequency (Hz)</th>
            <th scope="col" title="mechanical damping ratio as a fraction of critical: 0.005 = 0.5 %">Damping ζ</th>
            ${kind !== "section" ? html`<th scope="col">${kind === "modal" ? "Gen. mass (blank: computed)" : "Generalized mass"}</th>` : null}
            ${kind === "modal" ? html`<th scope="col">Shape</th>` : null}
            <th scope="col"><span class="visually-hidden">Actions</span></th>
          </tr>
        </thead>
        <tbody>
          ${list.map((m, i) => html`<${ModeRow} key=${i} m=${m} i=${i} mp=${mp} kind=${kind} host=${host} />`)}
        </tbody>
      </table>
      <${Messages} host=${host} />
    </div>
    ${kind === "section" ? html`<button type="button" data-testid="add-mode" onClick=${add}>Add mode</button>` : null}
  </div>`;
}

/** @param {{m: any, i: number, mp: string, kind: string, host: string}} props */
function ModeRow({ m, i, mp, kind, host }) {
  const store = useStore();
  const p = `${mp}/${i}`;
  const nm = (m && m.name) || `mode ${i + 1}`;
  useAnchor(p, host);
  return html`<tr data-path=${p}>
    <td>
      <${Input}
        path=${`${p}/name`}
        type="string"
        name=${`Name of mode ${i + 1}`}
        label=${`Name of mode ${i + 1}`}
        cls="cell"
        host=${host}
      />
    </td>
    ${
      kind === "section"
        ? html`<td>
            <${Select}
              path=${`${p}/dof`}
              name=${`DOF of mode ${nm}`}
              label=${`DOF of mode ${nm}`}
              options=${DOFS}
              host=${host}
            />
          </td>`
        : null
    }
    <td>
      <${Input}
        path=${`${p}/frequency_hz`}
        name=${`Frequency of mode ${nm} in Hz`}
        label=${`Frequency of mode ${nm} in Hz`}
        cls="cell"
        host=${host}
      />
    </td>
    <td>
      <${Input}
        path=${`${p}/damping_ratio`}
        name=${`Damping ratio of mode ${nm}`}
        label=${`Damping ratio of mode ${nm}`}
        cls="cell"
        host=${host}
      />
    </td>
    ${
      kind !== "section"
        ? html`<td>
            <${Input}
              path=${`${p}/generalized_mass`}
              name=${`Generalized mass of mode ${nm}`}
              label=${`Generalized mass of mode ${nm}`}
              optional=${kind === "modal"}
              cls="cell"
              host=${host}
            />
          </td>`
        : null
    }
    ${kind === "modal" ? html`<td class="hint">${["heave", "sway", "torsion"].filter((k) => Array.isArray(m && m[k])).join(", ") || "none"}</td>` : null}
    <td>
      <button
        type="button"
        class="mini danger"
        aria-label=${`Remove mode ${nm}`}
        data-testid=${`remove-mode-${i}`}
        onClick=${() => removeAt(store, mp, i)}
      >
        Remove
      </button>
    </td>
  </tr>`;
}
