// The case's name, the deck width and air density, and the convention of
// the derivative tables (with conversion by the core).

import { html, useState } from "../ui/html.js";
import { Input, Messages, NumberField, Select, useStore } from "../ui/fields.js";
import { convertAll } from "../state/edits.js";

export function CaseCard() {
  const store = useStore();
  const d = store.state.case.description;
  return html`<fieldset class="card" id="sec-case">
    <legend>Case</legend>
    <div class="field">
      <label for="f-name">Name</label>
      <${Input} path="/name" type="string" name="Name" id="f-name" />
      <${Messages} host="/name" />
    </div>
    <p class="hint description" id="case-description">${typeof d === "string" ? d : ""}</p>
  </fieldset>`;
}

const CONVENTIONS = [
  { value: "", label: "not stated (only Theodorsen or quasi-steady sets)" },
  { value: "namini1992", label: "namini1992: the paper, ½ρU²(2B), 9 derivatives" },
  { value: "simiu-scanlan", label: "simiu-scanlan: modern, ½ρU²B, 18 derivatives" },
];

/** @param {{pk: any}} props */
export function DeckCard({ pk }) {
  const store = useStore();
  const [to, setTo] = useState("simiu-scanlan");
  return html`<fieldset class="card" id="sec-deck">
    <legend>Deck and air</legend>
    <div class="grid2">
      <${NumberField} path="/deck_width" label="Deck width B (m)" id="f-deck_width" />
      <${NumberField}
        path="/air_density"
        label="Air density ρ (kg/m³)"
        id="f-air_density"
        optional
        placeholder="1.25"
      />
    </div>
    <div class="field">
      <label for="f-convention">Convention of the derivative tables</label>
      <${Select} path="/derivative_convention" name="Convention" id="f-convention" optional options=${CONVENTIONS} />
      <${Messages} host="/derivative_convention" />
    </div>
    <details class="explain">
      <summary>Which convention are my derivatives in?</summary>
      <p>
        <strong>namini1992</strong> (the paper, eqs. 1-3): L = ½ρU²(2B)[K H1* ḣ/U + K H2* Bα̇/U + K² H3* α], the same for
        drag (P1*-P3*) and moment (½ρU²(2B²), A1*-A3*). Nine derivatives; heave and lift positive <em>downward</em>.
      </p>
      <p>
        <strong>simiu-scanlan</strong> (Simiu & Scanlan 1996): L = ½ρU²B[K H1* ḣ/U + K H2* Bα̇/U + K² H3* α + K² H4* h/B
        + K H5* ṗ/U + K² H6* p/B], likewise P1*-P6*, A1*-A6*. Eighteen derivatives.
      </p>
      <p>
        For the same forces a namini1992 derivative is <em>half</em> the simiu-scanlan one. If your tables take heave
        and lift positive upward, the signs of H2*, H3*, A1*, A4* (and of the other heave cross terms) flip: change them
        before use. The program never guesses the convention.
      </p>
    </details>
    <div class="converter" id="converter">
      <label for="convert-to">Convert every table to</label>
      <select id="convert-to" value=${to} onChange=${(/** @type {any} */ e) => setTo(e.currentTarget.value)}>
        <option value="simiu-scanlan">simiu-scanlan</option>
        <option value="namini1992">namini1992</option>
      </select>
      <button type="button" id="convert-run" data-testid="convert" onClick=${() => convertAll(store, pk, to)}>
        Convert
      </button>
      <span class="hint" id="convert-msg" aria-live="polite">${store.state.notes.convert || ""}</span>
    </div>
  </fieldset>`;
}
