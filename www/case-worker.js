// The page's worker for large cases (state/large.js starts it): everything a
// case of megabytes costs happens here, off the main thread. It reads the
// case's text (JSON.parse), cuts its long arrays (a frame's nodes, members
// and mode shapes, a modal model's stations and shapes) out into "parts",
// and gives the page the rest, the case's "outline", in which each part is
// a small placeholder {"pkflutter_part": id, "items": n}. The page edits,
// shows, undoes and autosaves the outline like any case; the parts never
// change (a new file brings new ones), so the whole case is always the
// outline with its parts put back (`full`), done here by splicing their
// texts in. Validation of the whole case (the core's validate) runs here,
// and the parts are kept in IndexedDB (database "pkflutter", store "parts"),
// so a reload restores a large case from the outline saved in localStorage.
//
// Messages in: {id, type: "init", module} | {id, type: "open", text, current}
// | {id, type: "check", text} | {id, type: "full", text} | {id, type: "keep",
// ids}. Out: {id, phase} while working, then {id, out} or {id, error}.

import { initSync, importFrame, validate } from "./pkflutter/js/web.mjs";

/** Arrays longer than this go into parts (a derivative table has at most 1000 rows: never cut). */
const PART_MIN = 1000;
const KEY = "pkflutter_part";

/** id -> the JSON text of the array */
const parts = new Map();
let counter = 0;

/** @param {number} id @param {string} phase */
const say = (id, phase) => self.postMessage({ id, phase });

self.onmessage = async (/** @type {MessageEvent} */ e) => {
  const m = e.data;
  try {
    self.postMessage({ id: m.id, out: await handle(m) });
  } catch (err) {
    self.postMessage({ id: m.id, error: err instanceof Error ? err.message : String(err) });
  }
};

/** @param {any} m */
async function handle(m) {
  switch (m.type) {
    case "init":
      initSync({ module: m.module });
      return null;
    case "open":
      return open(m.id, m.text, m.current, m.name, m.asFrame);
    case "check": {
      say(m.id, "Checking the case");
      const full = await fullText(m.text);
      return { problems: validate(full) };
    }
    case "full":
      say(m.id, "Preparing the case");
      return fullText(m.text);
    case "keep":
      return keepOnly(new Set(m.ids));
    default:
      throw new Error(`case worker: unknown message ${String(m.type)}`);
  }
}

/**
 * A file's (or a pasted) text: a whole case, or a frame model (read by the
 * core's importFrame and put into the current case).
 * @param {number} id @param {string} text @param {string} current the current case's text (an outline or a case) @param {string} name
 * @param {boolean} asFrame a frame model whatever its form (the structure card's import)
 */
async function open(id, text, current, name, asFrame) {
  say(id, "Reading the case");
  // a UTF-8 byte-order mark (as some editors write) is not content; the core skips it too
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  let v;
  try {
    v = JSON.parse(text);
  } catch (e) {
    throw new Error(`${name} is not a JSON case (${e instanceof Error ? e.message : e}); nothing changed.`, {
      cause: e,
    });
  }
  if (!v || typeof v !== "object" || Array.isArray(v))
    throw new Error(`${name}: expected a JSON object (a case); nothing changed.`);
  let frame = false;
  if (asFrame || Array.isArray(v.nodes) || (v.frame && !v.structure)) {
    say(id, "Reading the frame model");
    let f;
    try {
      f = importFrame(text).frame;
    } catch (e) {
      throw new Error(`${name}: ${e instanceof Error ? e.message : e} Nothing changed.`, { cause: e });
    }
    v = JSON.parse(await fullText(current));
    v.structure = { frame: f };
    text = JSON.stringify(v);
    frame = true;
  }
  /** @type {Map<string, string>} */
  const fresh = new Map();
  const outline = cut(v, fresh);
  for (const [k, t] of fresh) parts.set(k, t);
  say(id, "Checking the case");
  const problems = validate(text);
  say(id, "Saving in this browser");
  let saved = null;
  try {
    await idbPut(fresh);
  } catch (e) {
    saved = e instanceof Error ? e.message || e.name : String(e);
  }
  return { outline: JSON.stringify(outline), problems, chars: text.length, frame, notSaved: saved };
}

/** The value with its long arrays replaced by placeholders; their texts into `out`. @param {any} v @param {Map<string, string>} out */
function cut(v, out) {
  if (Array.isArray(v)) {
    if (v.length > PART_MIN) {
      const id = `${Date.now().toString(36)}-${(counter++).toString(36)}`;
      out.set(id, JSON.stringify(v));
      return { [KEY]: id, items: v.length };
    }
    return v.map((x) => cut(x, out));
  }
  if (v && typeof v === "object") {
    /** @type {Record<string, any>} */
    const o = {};
    for (const [k, x] of Object.entries(v)) o[k] = cut(x, out);
    return o;
  }
  return v;
}

/** Is `v` a placeholder of a part? @param {any} v */
const isPart = (v) => v && typeof v === "object" && !Array.isArray(v) && typeof v[KEY] === "string";

/**
 * The whole case's text: the outline with its parts' texts put back (from
 * memory, else from IndexedDB). A text without placeholders is returned as it is.
 * @param {string} text
 */
async function fullText(text) {
  if (!text.includes(`"${KEY}"`)) return text;
  const v = JSON.parse(text);
  /** @type {string[]} */
  const ids = [];
  const mark = (/** @type {any} */ x) => {
    if (isPart(x)) {
      ids.push(x[KEY]);
      return `\u0000part:${ids.length - 1}`;
    }
    if (Array.isArray(x)) return x.map(mark);
    if (x && typeof x === "object") {
      /** @type {Record<string, any>} */
      const o = {};
      for (const [k, y] of Object.entries(x)) o[k] = mark(y);
      return o;
    }
    return x;
  };
  const marked = JSON.stringify(mark(v));
  const missing = ids.filter((k) => !parts.has(k));
  if (missing.length) {
    const found = await idbGet(missing);
    for (const [k, t] of found) parts.set(k, t);
  }
  const gone = ids.filter((k) => !parts.has(k));
  if (gone.length)
    throw new Error(
      `the case refers to ${gone.length} stored part${gone.length === 1 ? "" : "s"} (long arrays such as ${gone[0]}) that this browser no longer holds; open the case's file again`,
    );
  return marked.replace(/"\\u0000part:(\d+)"/g, (_, i) => /** @type {string} */ (parts.get(ids[Number(i)])));
}

// IndexedDB: the parts, by id.

/** @returns {Promise<IDBDatabase>} */
function db() {
  return new Promise((resolve, reject) => {
    const r = indexedDB.open("pkflutter", 1);
    r.onupgradeneeded = () => r.result.createObjectStore("parts");
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error);
    r.onblocked = () => reject(new Error("the browser's storage is busy"));
  });
}

/** @param {IDBDatabase} d @param {IDBTransactionMode} mode @param {(s: IDBObjectStore) => void} fn */
function tx(d, mode, fn) {
  return new Promise((resolve, reject) => {
    const t = d.transaction("parts", mode);
    fn(t.objectStore("parts"));
    t.oncomplete = () => resolve(undefined);
    t.onerror = () => reject(t.error);
    t.onabort = () => reject(t.error || new Error("the browser refused to store the case (storage full?)"));
  });
}

/** @param {Map<string, string>} fresh */
async function idbPut(fresh) {
  if (!fresh.size) return;
  const d = await db();
  try {
    await tx(d, "readwrite", (s) => {
      for (const [k, t] of fresh) s.put(t, k);
    });
  } finally {
    d.close();
  }
}

/** @param {string[]} ids @returns {Promise<Map<string, string>>} */
async function idbGet(ids) {
  const out = new Map();
  let d;
  try {
    d = await db();
  } catch {
    return out;
  }
  try {
    await tx(d, "readonly", (s) => {
      for (const k of ids) {
        const r = s.get(k);
        r.onsuccess = () => {
          if (typeof r.result === "string") out.set(k, r.result);
        };
      }
    });
  } catch {
    /* what was read is kept */
  } finally {
    d.close();
  }
  return out;
}

/** Forget the parts (in memory and stored) that no case of the page refers to any more. @param {Set<string>} ids */
async function keepOnly(ids) {
  for (const k of [...parts.keys()]) if (!ids.has(k)) parts.delete(k);
  let d;
  try {
    d = await db();
  } catch {
    return null;
  }
  try {
    await tx(d, "readwrite", (s) => {
      const r = s.getAllKeys();
      r.onsuccess = () => {
        for (const k of r.result) if (!ids.has(String(k))) s.delete(k);
      };
    });
  } catch {
    /* left for the next time */
  } finally {
    d.close();
  }
  return null;
}
