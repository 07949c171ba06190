// Where a case lives outside the page: localStorage (autosave, with the
// inputs that did not parse, so a reload loses nothing) and the share link
// (#case=<base64url of the UTF-8 case JSON>).

const CASE_KEY = "pkflutter.case.v1";
const DRAFTS_KEY = "pkflutter.drafts.v1";

/** @returns {object | null} */
export function loadSavedCase() {
  try {
    const t = localStorage.getItem(CASE_KEY);
    const v = t ? JSON.parse(t) : null;
    return v && typeof v === "object" && !Array.isArray(v) ? v : null;
  } catch {
    return null;
  }
}

/**
 * Inputs typed but not applied (they did not parse) and pasted texts, saved
 * beside the case.
 * @returns {{local: [string, {message: string, raw?: string}][], paste: Record<string, string>}}
 */
export function loadSavedDrafts() {
  try {
    const v = JSON.parse(localStorage.getItem(DRAFTS_KEY) || "null");
    if (v && Array.isArray(v.local) && v.paste && typeof v.paste === "object") return v;
  } catch {
    /* damaged or absent: no drafts */
  }
  return { local: [], paste: {} };
}

/**
 * Autosave; returns null, or why the case could not be saved (storage full
 * or disabled: the case stays in the page, and the page says so).
 * @param {string} caseText @param {{local: [string, object][], paste: Record<string, string>}} drafts
 * @returns {string | null}
 */
export function save(caseText, drafts) {
  try {
    localStorage.setItem(CASE_KEY, caseText);
    localStorage.setItem(DRAFTS_KEY, JSON.stringify(drafts));
    return null;
  } catch (e) {
    return e instanceof Error ? e.message || e.name : String(e);
  }
}

/** @param {string} text */
export function b64urlEncode(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

/** @param {string} s */
export function b64urlDecode(s) {
  const b64 = s.replace(/-/g, "+").replace(/_/g, "/") + "===".slice((s.length + 3) % 4);
  const bin = atob(b64);
  const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
  return new TextDecoder("utf-8", { fatal: true }).decode(bytes);
}

/** @param {string} caseText */
export function shareLink(caseText) {
  return `${location.origin}${location.pathname}#case=${b64urlEncode(caseText)}`;
}

/**
 * The case in the page's fragment, if any.
 * @returns {{case?: object, error?: string} | null}
 */
export function caseFromHash() {
  const m = /^#case=(.*)$/.exec(location.hash);
  if (!m) return null;
  try {
    const v = JSON.parse(b64urlDecode(decodeURIComponent(m[1])));
    if (!v || typeof v !== "object" || Array.isArray(v)) throw new Error("not a JSON object");
    return { case: v };
  } catch (e) {
    const why = e instanceof Error ? e.message : String(e);
    return { error: `The share link is damaged and was not opened (${why}); your last case is shown instead.` };
  }
}

export function dropHash() {
  if (location.hash) history.replaceState(null, "", location.pathname + location.search);
}
