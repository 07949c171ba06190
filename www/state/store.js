// The page's one store. The case (a plain case object, docs/case-format.md)
// is the single source of truth: the form, the Case JSON editor, localStorage
// and the share link are views of it. Every change goes through commit() or
// setCase(), which keep an undo history of exact earlier cases (their JSON
// text), save, and revalidate with the core's validate().
//
// Inputs that do not parse (a number field holding "2x8", a bad pasted table,
// invalid JSON) are never committed: they live in `local` (path -> the text
// typed and the message), show at their field, block Run, and are saved too,
// so a reload loses nothing.
//
// A large case (state/large.js) is held as its outline: the case with its
// long arrays as placeholders. It is edited, undone and saved like any case;
// the core's validation of the whole case comes back from the case worker
// (`check`), and `checking` says it is under way.

import { clone, ptrGet, ptrSet } from "./pointer.js";
import { loadSavedDrafts, save } from "./persist.js";
import { parseNumber } from "../ui/dom.js";
import { isOutline } from "./outline.js";

const HISTORY = 200;
/** At most this many characters of earlier cases in undo (and in redo): the oldest go first. */
const HISTORY_CHARS = 40_000_000;

/** The last entries of `list` that fit in HISTORY entries and HISTORY_CHARS characters. @param {string[]} list */
function bounded(list) {
  let chars = 0;
  let i = list.length;
  while (i > 0 && list.length - i < HISTORY && chars + list[i - 1].length <= HISTORY_CHARS) chars += list[--i].length;
  return i === 0 ? list : list.slice(i);
}

/** @type {[string, string] | null} the last case text and its form without `uncertainty` */
let lastStripped = null;

/**
 * The case's JSON text without its `uncertainty` block: what the analysis
 * is run on (runner.js), so that a change of the block alone does not make
 * the result stale. Remembers the last text it was given.
 * @param {string} caseText
 */
export function withoutUncertainty(caseText) {
  if (lastStripped && lastStripped[0] === caseText) return lastStripped[1];
  const c = JSON.parse(caseText);
  let out = caseText;
  if (c && typeof c === "object" && "uncertainty" in c) {
    delete c.uncertainty;
    out = JSON.stringify(c);
  }
  lastStripped = [caseText, out];
  return out;
}

/**
 * @typedef {{code?: string, path: string, message: string}} Problem
 * @typedef {{message: string, raw?: string}} LocalEntry
 * @typedef {{
 *   case: any, caseText: string, local: Map<string, LocalEntry>, paste: Record<string, string>,
 *   stash: Record<string, any>, problems: Problem[], result: any, resultCaseText: string | null,
 *   resultUnit: string, runError: {message: string, problems?: Problem[]} | null, running: boolean,
 *   examples: {file: string, name: string}[], undo: string[], redo: string[], version: string,
 *   notes: Record<string, string>, sensitivityError: string | null, mc: McState | null,
 *   checking: boolean, busy: {phase: string} | null, loading: {phase: string} | null, storage: string | null
 * }} State
 * (`busy`: what a run waits for, runner.js; `loading`: a file or a large case being read, state/large.js)
 * @typedef {{
 *   running: boolean, done: number, total: number, workers: number, error: string | null, cancelled: boolean,
 *   caseText?: string, unit?: string, samples?: any[], summary?: any, fosm?: any,
 *   flutterSpeed?: number | null, designSpeed?: number | null, seconds?: number, partial?: boolean
 * }} McState the Uncertainty card's Monte Carlo run (mc-runner.js): the run under way, and the last one finished
 */

export class Store {
  /**
   * @param {{validate: (caseText: string) => Problem[], check?: (outline: string) => Promise<Problem[]>}} deps
   * the core's validate, given the case's JSON text; `check`: the same of a large case's outline, in a worker
   */
  constructor({ validate, check }) {
    this.validate = validate;
    this.check = check;
    /** @type {State} */
    this.state = {
      case: {},
      caseText: "{}",
      local: new Map(),
      paste: {},
      stash: {},
      problems: [],
      result: null,
      resultCaseText: null,
      resultUnit: "m/s",
      runError: null,
      running: false,
      examples: [],
      undo: [],
      redo: [],
      version: "",
      notes: {},
      sensitivityError: null,
      mc: null,
      checking: false,
      busy: null,
      loading: null,
      storage: null,
    };
    this.status = "";
    /** @type {string | null} why the long arrays of the large case could not be stored */
    this.partsNotSaved = null;
    /** @type {Set<() => void>} */
    this.listeners = new Set();
    /** @type {Set<() => void>} */
    this.statusListeners = new Set();
  }

  /** @param {() => void} fn */
  subscribe(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** @param {() => void} fn */
  subscribeStatus(fn) {
    this.statusListeners.add(fn);
    return () => this.statusListeners.delete(fn);
  }

  emit() {
    for (const fn of this.listeners) fn();
  }

  /** @param {string} text */
  setStatus(text) {
    this.status = text || "";
    for (const fn of this.statusListeners) fn();
  }

  /** @param {Partial<State>} patch */
  set(patch) {
    Object.assign(this.state, patch);
    this.emit();
  }

  /** A short message shown beside a control (e.g. "convert", "json"). @param {string} key @param {string} text */
  note(key, text) {
    this.state.notes = { ...this.state.notes, [key]: text };
    this.emit();
  }

  /** Restore inputs that did not parse, as saved with the case. */
  restoreDrafts() {
    const d = loadSavedDrafts();
    this.state.local = new Map(d.local);
    this.state.paste = { ...d.paste };
  }

  /**
   * Replace the case. `history: false` for the first case of a session;
   * `problems`: the core's problems of this case when they are known already
   * (a large case checked by the worker as it was read).
   * @param {any} c @param {{history?: boolean, keepLocal?: boolean, problems?: Problem[]}} [opts]
   */
  setCase(c, { history = true, keepLocal = false, problems } = {}) {
    const text = JSON.stringify(c);
    const s = this.state;
    if (history && text !== s.caseText) {
      s.undo = bounded([...s.undo, s.caseText]);
      s.redo = [];
    }
    // the case is exactly what its text says (JSON has no Infinity: 1e400 is
    // read as Infinity and written as null), as it is after a reload or undo
    this.#replace(JSON.parse(text), text, keepLocal, problems);
  }

  /** Apply a change to a copy of the case. @param {(c: any) => void} mutate */
  commit(mutate) {
    const next = JSON.parse(this.state.caseText); // a copy: the case is its text, parsed
    mutate(next);
    this.setCase(next, { keepLocal: true });
  }

  undo() {
    this.#step("undo", "redo");
  }

  redo() {
    this.#step("redo", "undo");
  }

  /** Go back (or forward) one case: take it from one history, keep the current one in the other. @param {'undo' | 'redo'} from @param {'undo' | 'redo'} to */
  #step(from, to) {
    const s = this.state;
    const text = s[from][s[from].length - 1];
    if (text === undefined) return;
    s[from] = s[from].slice(0, -1);
    s[to] = bounded([...s[to], s.caseText]);
    this.#replace(JSON.parse(text), text, false);
  }

  /** @param {any} c @param {string} text @param {boolean} keepLocal @param {Problem[]} [problems] */
  #replace(c, text, keepLocal, problems) {
    const s = this.state;
    s.case = c;
    s.caseText = text;
    if (!keepLocal) s.local = new Map();
    if (problems) {
      s.problems = problems;
      s.checking = false;
    } else this.#revalidate();
    this.#save();
    this.emit();
  }

  #revalidate() {
    const text = this.state.caseText;
    if (this.check && isOutline(text)) {
      // the whole case is in the worker: its problems arrive later
      this.state.problems = [];
      this.state.checking = true;
      this.check(text).then(
        (problems) => this.#checked(text, problems),
        (e) => this.#checked(text, [{ code: "error", path: "", message: String(e instanceof Error ? e.message : e) }]),
      );
      return;
    }
    this.state.checking = false;
    try {
      // the text the store already holds: the package reads it as is, without
      // serialising the case object again
      this.state.problems = this.validate(this.state.caseText);
    } catch (e) {
      const err = /** @type {any} */ (e);
      this.state.problems = [{ code: err.code || "error", path: err.path || "", message: String(err.message || e) }];
    }
  }

  /** @param {string} text @param {Problem[]} problems */
  #checked(text, problems) {
    if (this.state.caseText !== text) return; // a later case is being checked
    this.state.problems = problems;
    this.state.checking = false;
    this.emit();
  }

  #save() {
    const text = this.state.caseText;
    const why = save(text, { local: [...this.state.local], paste: this.state.paste });
    this.state.storage = why ?? (isOutline(text) ? this.partsNotSaved : null);
  }

  /**
   * The long arrays of the large case just opened could not be stored (IndexedDB): said beside
   * the case while an outline is shown. @param {string | null} why
   */
  setPartsNotSaved(why) {
    this.partsNotSaved = why;
    this.#save();
    this.emit();
  }

  /** An input that did not parse: shown at `path`, not applied. @param {string} path @param {string} message @param {string} [raw] */
  setLocal(path, message, raw) {
    const local = new Map(this.state.local);
    local.set(path, raw === undefined ? { message } : { message, raw });
    this.state.local = local;
    this.#save();
    this.emit();
  }

  /** @param {string} path */
  clearLocal(path) {
    if (!this.state.local.has(path)) return;
    const local = new Map(this.state.local);
    local.delete(path);
    this.state.local = local;
    this.#save();
    this.emit();
  }

  /**
   * Forget local entries at or under a path (e.g. the cells of a replaced table), also those
   * of the path's prefixed keys ("paste:/derivatives/deck/table" goes with "/derivatives/deck").
   * @param {string} prefix
   */
  clearLocalUnder(prefix) {
    const under = (/** @type {string} */ k) =>
      k === prefix || k.startsWith(prefix.endsWith("/") ? prefix : `${prefix}/`);
    const local = new Map([...this.state.local].filter(([k]) => !under(k) && !under(k.replace(/^[a-z]+:/, ""))));
    this.state.local = local;
  }

  /**
   * Carry local entries and paste texts at or under a path (also prefixed ones) to another
   * path: the cells and paste box of a renamed set keep what was typed there.
   * @param {string} from @param {string} to
   */
  moveLocalUnder(from, to) {
    const move = (/** @type {string} */ k) => {
      const pre = /^[a-z]+:/.exec(k)?.[0] ?? "";
      const rest = k.slice(pre.length);
      return rest === from || rest.startsWith(`${from}/`) ? pre + to + rest.slice(from.length) : k;
    };
    this.state.local = new Map([...this.state.local].map(([k, v]) => [move(k), v]));
    this.state.paste = Object.fromEntries(Object.entries(this.state.paste).map(([k, v]) => [move(k), v]));
  }

  /** Text typed into a paste box, kept (and saved) until it is read. @param {string} key @param {string} text */
  setPaste(key, text) {
    this.state.paste = { ...this.state.paste, [key]: text };
    this.#save();
  }

  /**
   * A field was edited: parse what was typed and commit it, or keep it as a
   * local error at the field.
   * @param {string} path
   * @param {string} raw
   * @param {{type: 'number' | 'string', optional?: boolean, name: string}} how
   */
  editField(path, raw, { type, optional = false, name }) {
    /** @type {unknown} */
    let value;
    if (type === "number") {
      if (raw.trim() === "") {
        if (!optional) return this.setLocal(path, `${name}: a number is needed here.`, raw);
        value = undefined;
      } else {
        const x = parseNumber(raw);
        if (x === null) return this.setLocal(path, `${name}: "${raw}" is not a number.`, raw);
        value = x;
      }
    } else {
      value = raw === "" && optional ? undefined : raw;
    }
    const hadLocal = this.state.local.has(path);
    if (hadLocal) {
      const local = new Map(this.state.local);
      local.delete(path);
      this.state.local = local;
    }
    if (ptrGet(this.state.case, path) === value) {
      if (hadLocal) {
        this.#save();
        this.emit();
      }
      return;
    }
    this.commit((c) => ptrSet(c, path, value));
  }

  /** Keep a value aside (a structure or set kind switched away from) to switch back to. @param {string} key @param {any} v */
  stash(key, v) {
    this.state.stash[key] = clone(v);
  }

  /** Has the case changed since the result, other than in its `uncertainty` block (which the analysis leaves out)? */
  resultIsStale() {
    const s = this.state;
    if (!s.result || s.resultCaseText === s.caseText) return false;
    return s.resultCaseText === null || withoutUncertainty(s.resultCaseText) !== withoutUncertainty(s.caseText);
  }
}
