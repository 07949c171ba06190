// Outlines of large cases (state/large.js, ../case-worker.js): a case whose
// long arrays are placeholders {"pkflutter_part": id, "items": n}.

const KEY = "pkflutter_part";

/** Is this case text an outline (it has placeholders of parts)? @param {string} text */
export function isOutline(text) {
  return text.includes(`"${KEY}"`);
}

/** A placeholder's item count, an array's length, else null. @param {unknown} v */
export function itemCount(v) {
  if (Array.isArray(v)) return v.length;
  const p = /** @type {any} */ (v);
  return p && typeof p === "object" && typeof p[KEY] === "string" && Number.isInteger(p.items) ? p.items : null;
}
