// The case's name, the deck width and air density, and the convention of
// the derivative tables (with conversion by the core).

import { html, useState } from "../ui/html.js";
import { Input, Messages, NumberField, useStore } from "../ui/fields.js";
import { useAnchor } from "../ui/messages.js";
import { convertAll, setCaseConvention } from "../state/edits.js";
import { PKFLUTTER, describe, spell } from "../state/convention.js";
import { ConventionPicker } from "./convention-picker.js";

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

/** @param {{pk: any}} props */
export function DeckCard({ pk }) {
  const store = useStore();
  const [to, setTo] = useState({ form: "scanlan", ...PKFLUTTER });
  const stated = store.state.case.derivative_convention;
  const spelled = spell(stated);
  /** @type {Record<string, string | null>} */
  const marks = {
    form: useAnchor("/derivative_convention"),
    heave: useAnchor("/derivative_convention/heave", "/derivative_convention"),
    sway: useAnchor("/derivative_convention/sway", "/derivative_convention"),
    twist: useAnchor("/derivative_convention/twist", "/derivative_convention"),
  };
  const current = spelled || { form: "", ...PKFLUTTER };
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
      <span class="label">Convention of the derivative tables</span>
      <${ConventionPicker}
        value=${current}
        id="f-convention"
        testid="case-conv"
        path=${(/** @type {string} */ k) => (k === "form" ? "/derivative_convention" : `/derivative_convention/${k}`)}
        none="not stated (only Theodorsen or quasi-steady sets)"
        invalid=${(/** @type {string} */ k) => marks[k] === "error"}
        onChange=${(/** @type {any} */ k, /** @type {string} */ v) => setCaseConvention(store, k, v)}
      />
      ${
        stated !== undefined && !spelled
          ? html`<p class="hint" data-testid="case-conv-raw">The case states ${describe(stated)}.</p>`
          : null
      }
      <${Messages} host="/derivative_convention" />
    </div>
    <details class="explain">
      <summary>Which convention are my derivatives in?</summary>
      <p>
        <strong>namini1992</strong> (the paper, eqs. 1-3): L = ½ρU²(2B)[K H1* ḣ/U + K H2* Bα̇/U + K² H3* α], the same for
        drag (P1*-P3*) and moment (½ρU²(2B²), A1*-A3*). Nine derivatives.
      </p>
      <p>
        <strong>scanlan</strong> (Simiu & Scanlan 1996; the name <em>simiu-scanlan</em> is this form with pkflutter's
        directions): L = ½ρU²B[K H1* ḣ/U + K H2* Bα̇/U + K² H3* α + K² H4* h/B + K H5* ṗ/U + K² H6* p/B], likewise
        P1*-P6*, A1*-A6*. Eighteen derivatives.
      </p>
      <p>
        <strong>polimi</strong> (Politecnico di Milano, Zasso 1996): the coefficients h1…h6, a1…a6, p1…p6, interpolated
        linearly in the table and held constant outside it.
      </p>
      <p>
        <strong>Directions.</strong> pkflutter takes heave and lift positive <em>down</em>, sway and drag
        <em>downwind</em>, twist and moment <em>nose-up</em>; choose the directions your lab used and the core converts.
        K = Bω/U with B the full deck width and ω in rad/s; U/(NB) with N in Hz. The program never guesses the
        convention.
      </p>
    </details>
    <div class="converter" id="converter">
      <span class="label">Convert every table to</span>
      <${ConventionPicker}
        value=${to}
        id="convert-to"
        testid="convert-to"
        onChange=${(/** @type {'form' | 'heave' | 'sway' | 'twist'} */ k, /** @type {string} */ v) =>
          setTo({ ...to, [k]: v })}
      />
      <button type="button" id="convert-run" data-testid="convert" onClick=${() => convertAll(store, pk, to)}>
        Convert
      </button>
      <span class="hint" id="convert-msg" aria-live="polite">${store.state.notes.convert || ""}</span>
    </div>
  </fieldset>`;
}
