// The derivative convention of a case or of a pasted table as the page
// shows and compares it: the case format's `derivative_convention`, a name
// ("namini1992", "simiu-scanlan") or an object {form, heave, sway, twist}
// whose absent directions are pkflutter's (docs/case-format.md). Only names
// and words here: converting a table is the core's (convertTable).

/** @typedef {{form: string, heave: string, sway: string, twist: string}} Spelled */

/** pkflutter's own directions: heave and lift down, sway and drag downwind, twist and moment nose-up. */
export const PKFLUTTER = { heave: "down", sway: "downwind", twist: "nose-up" };

export const FORMS = [
  { value: "scanlan", label: "Scanlan (Simiu & Scanlan 1996): ½ρU²B, H1*…A6*" },
  { value: "namini1992", label: "namini1992 (the paper): ½ρU²(2B), nine derivatives" },
  { value: "polimi", label: "polimi (Politecnico di Milano, Zasso 1996): h1…h6, a1…a6, p1…p6" },
];

/** The choices of each direction, pkflutter's first. */
export const DIRECTIONS = {
  heave: [
    { value: "down", label: "heave and lift positive down (pkflutter)" },
    { value: "up", label: "heave and lift positive up" },
  ],
  sway: [
    { value: "downwind", label: "sway and drag positive downwind (pkflutter)" },
    { value: "upwind", label: "sway and drag positive upwind" },
  ],
  twist: [
    { value: "nose-up", label: "twist and moment positive nose-up (pkflutter)" },
    { value: "nose-down", label: "twist and moment positive nose-down" },
  ],
};

/** @type {Array<'heave' | 'sway' | 'twist'>} */
export const AXES = ["heave", "sway", "twist"];

/**
 * A convention spelled out, every direction given; null when `c` is none
 * (absent) or not one the page knows (the core's validation says why).
 * @param {unknown} c @returns {Spelled | null}
 */
export function spell(c) {
  if (c === "simiu-scanlan") return { form: "scanlan", ...PKFLUTTER };
  if (c === "namini1992") return { form: "namini1992", ...PKFLUTTER };
  if (!c || typeof c !== "object" || Array.isArray(c)) return null;
  const o = /** @type {Record<string, unknown>} */ (c);
  if (!FORMS.some((f) => f.value === o.form)) return null;
  /** @type {any} */
  const out = { form: o.form };
  for (const a of AXES) {
    const v = o[a] === undefined ? PKFLUTTER[a] : o[a];
    if (!DIRECTIONS[a].some((d) => d.value === v)) return null;
    out[a] = v;
  }
  return out;
}

/** Whether two conventions mean the same (both spelled out). @param {Spelled | null} a @param {Spelled | null} b */
export function same(a, b) {
  return !!a && !!b && a.form === b.form && AXES.every((k) => a[k] === b[k]);
}

/**
 * What the case states for a spelled convention: the name where there is one
 * (the two of the case format before directions), else every key.
 * @param {Spelled} s @returns {string | Spelled}
 */
export function caseValue(s) {
  const ours = AXES.every((k) => s[k] === PKFLUTTER[k]);
  if (ours && s.form === "scanlan") return "simiu-scanlan";
  if (ours && s.form === "namini1992") return "namini1992";
  return { form: s.form, heave: s.heave, sway: s.sway, twist: s.twist };
}

/** A convention in words, e.g. "scanlan, heave up, sway downwind, twist nose-up". @param {unknown} c */
export function describe(c) {
  if (c === undefined || c === null || c === "") return "convention not stated";
  const s = spell(c);
  if (!s) return typeof c === "string" ? c : JSON.stringify(c);
  const name = typeof c === "string" ? `${c}: ` : "";
  return `${name}${s.form}, heave ${s.heave}, sway ${s.sway}, twist ${s.twist}`;
}

/** The abscissa keys of a table, with what each is (B the full deck width). */
export const ABSCISSAS = [
  { key: "reduced_velocity", head: "U/(NB)", what: "U/(NB): N the frequency in Hz, B the full deck width" },
  { key: "reduced_velocity_omega", head: "U/(ωB)", what: "U/(ωB) = 1/K: ω the circular frequency in rad/s" },
  { key: "reduced_frequency", head: "K", what: "K = Bω/U: B the full deck width, ω in rad/s" },
];

/** The abscissa of a table object: its entry in ABSCISSAS (U/(NB) when it has none yet). @param {any} t */
export function abscissaOf(t) {
  const found = ABSCISSAS.find((a) => t && Array.isArray(t[a.key]));
  return found || ABSCISSAS[0];
}

/** The derivative columns of a table, in the order H, P, A (or h, p, a), 1 to 6. @param {any} t */
export function derivativeColumns(t) {
  /** @type {string[]} */
  const out = [];
  for (const letter of ["H", "P", "A", "h", "p", "a"])
    for (let i = 1; i <= 6; i++) if (t && Array.isArray(t[`${letter}${i}`])) out.push(`${letter}${i}`);
  return out;
}
