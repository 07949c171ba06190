// The verdict as a sentence: the core's `governing` object (docs/results.md,
// "governing") put into words, speeds converted to the case's unit for
// display. Nothing is decided here: which structure governs, the margin,
// passes or fails all come from the core.

import { fmt, sig } from "./dom.js";
import { speedIn } from "./units.js";

/** "+6.00°", "−1.75°", "0.00°". @param {number} a */
function angle(a) {
  return `${a > 0 ? "+" : a < 0 ? "−" : ""}${fmt(Math.abs(a), 2)}°`;
}

/** "38.73 m/s = 139.4 km/h" from a speed in m/s (× 3.6 is the unit, no physics). @param {number} u */
function both(u) {
  return `${fmt(u, 2)} m/s = ${fmt(u * 3.6, 1)} km/h`;
}

/** Where the governing point is: " at +6.00°", ' in stage "deck"', "" for the main structure. @param {any} g */
function where(g) {
  if (g.angle_deg !== null && g.angle_deg !== undefined) return ` at ${angle(g.angle_deg)}`;
  if (g.stage !== null && g.stage !== undefined) return ` in stage "${g.stage}"`;
  return "";
}

/**
 * The verdict sentence of a result document, e.g. "Fails: flutter at +6.00°
 * at 38.73 m/s = 139.4 km/h, below the design speed 241 km/h (margin
 * 0.58)"; null without a result or a `governing` object. `unit`: the case's
 * speed unit ("m/s" or "km/h"), in which the design speed is written.
 * @param {any} r the result document @param {string} unit
 * @returns {{verdict: string, text: string} | null}
 */
export function verdictSentence(r, unit) {
  const g = r && r.governing;
  if (!g) return null;
  const sp = speedIn(unit);
  const design = r.design_speed_m_s !== undefined ? `the design speed ${sig(sp(r.design_speed_m_s))} ${unit}` : "";
  const at = where(g);
  const u = g.velocity_m_s;
  const m = g.margin;
  let text;
  switch (g.verdict) {
    case "fails":
      text = `Fails: flutter${at} at ${both(u)}, below ${design} (margin ${fmt(m, 2)})`;
      break;
    case "passes":
      text = `Passes: the lowest flutter speed${at ? "," + at + "," : ""} is ${both(u)}, at or above ${design} (margin ${fmt(m, 2)})`;
      break;
    case "no_design_speed":
      text = `No design speed: the lowest flutter speed${at ? "," + at + "," : ""} is ${both(u)}; give a design speed for a verdict`;
      break;
    case "no_flutter_in_range": {
      const to = `no flutter up to ${both(g.stable_to_m_s)}${at}`;
      text =
        g.passes === true
          ? `Passes: ${to}, at or above ${design} (margin at least ${fmt(g.margin_at_least, 2)})`
          : g.passes === false
            ? `Not shown to pass: ${to}, below ${design}; raise the highest wind speed (u_max) to the design speed`
            : `No flutter in the range: ${to}; no design speed to compare`;
      break;
    }
    case "below_range": {
      const lowest = `mode ${g.mode}${at} is already unstable at the lowest speed ${both((r.wind_m_s || [])[0])}`;
      text =
        g.passes === false
          ? `Fails: ${lowest}, below ${design}; lower the lowest wind speed (u_min) to find the flutter speed`
          : `Flutter below the range: ${lowest}; lower the lowest wind speed (u_min) to find it`;
      break;
    }
    default:
      text = `Verdict ${g.verdict}`;
  }
  return { verdict: g.verdict, text };
}
