// Display helpers for results: speeds in the unit of the case (a unit
// conversion, not physics) and the lowest of Scanlan's per-mode speeds.

/** @param {string} unit @returns {(u: number) => number} m/s to `unit` */
export function speedIn(unit) {
  return (u) => (unit === "km/h" ? u * 3.6 : u);
}

/** The lowest Scanlan speed of a list (null entries: no flutter of that mode). @param {any[]} list */
export function minScanlan(list) {
  let best = null;
  for (const s of list || []) if (s && (!best || s.velocity_m_s < best.velocity_m_s)) best = s;
  return best;
}
