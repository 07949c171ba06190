// Edits of the case that are more than one field: derivative sets (add,
// rename with their references, remove, switch source), structure kinds,
// pasted tables and mode shapes (read by the core), wind units, conversion
// between conventions (by the core). Each is one commit, so one undo step.

import { clone, ptrGet, ptrJoin } from "./pointer.js";
import { ABSCISSAS, PKFLUTTER, caseValue, describe, same, spell } from "./convention.js";

/** @typedef {import('./store.js').Store} Store */

/** @param {any} spec @returns {'table' | 'theodorsen' | 'quasi_steady'} */
export function setKind(spec) {
  if (!spec || typeof spec !== "object") return "theodorsen";
  if ("table" in spec) return "table";
  if ("quasi_steady" in spec) return "quasi_steady";
  return "theodorsen";
}

/** @param {any} c @returns {string[]} */
export function setNames(c) {
  return Object.keys((c && c.derivatives) || {});
}

/** @param {any} c @returns {'section' | 'modal' | 'frame' | 'suspension_bridge'} */
export function structureKind(c) {
  const s = (c && c.structure) || {};
  return "modal" in s ? "modal" : "frame" in s ? "frame" : "suspension_bridge" in s ? "suspension_bridge" : "section";
}

/** Calls fn(holder, 'derivatives') for every string set reference outside /derivatives. @param {any} c @param {(h: any, k: string) => void} fn */
function walkRefs(c, fn) {
  const walk = (/** @type {any} */ v) => {
    if (Array.isArray(v)) v.forEach(walk);
    else if (v && typeof v === "object") {
      for (const [k, x] of Object.entries(v)) {
        if (k === "derivatives" && typeof x === "string") fn(v, k);
        else walk(x);
      }
    }
  };
  for (const [k, v] of Object.entries(c || {})) if (k !== "derivatives") walk(v);
}

/** @param {any} c @param {string} name */
export function isSetReferenced(c, name) {
  let found = false;
  walkRefs(c, (holder, key) => {
    if (holder[key] === name) found = true;
  });
  return found;
}

/** @param {Store} store @param {string} oldName @param {string} newName */
export function renameSet(store, oldName, newName) {
  const key = `rename:${oldName}`;
  const names = setNames(store.state.case);
  // already renamed: Enter renames, then the change event that follows comes too
  if (!names.includes(oldName)) return;
  if (newName === oldName) return store.clearLocal(key);
  if (!newName) return store.setLocal(key, "A set needs a name.", newName);
  if (names.includes(newName)) return store.setLocal(key, `There is already a set named "${newName}".`, newName);
  store.clearLocalUnder(key);
  store.moveLocalUnder(ptrJoin("/derivatives", oldName), ptrJoin("/derivatives", newName));
  store.commit((c) => {
    /** @type {Record<string, any>} */
    const d = {};
    for (const [k, v] of Object.entries(c.derivatives)) d[k === oldName ? newName : k] = v;
    c.derivatives = d;
    walkRefs(c, (holder, k) => {
      if (holder[k] === oldName) holder[k] = newName;
    });
  });
}

/** @param {Store} store @param {string} name */
export function removeSet(store, name) {
  // a refusal, not an input error: shown at the set (views/derivatives.js) without blocking Run
  if (isSetReferenced(store.state.case, name)) {
    return store.note(
      `remove:${name}`,
      `Set "${name}" is used by the structure or an angle of incidence; point those to another set first.`,
    );
  }
  store.note(`remove:${name}`, "");
  store.clearLocalUnder(ptrJoin("/derivatives", name));
  store.clearLocalUnder(`rename:${name}`);
  store.commit((c) => {
    delete c.derivatives[name];
  });
}

/** @param {Store} store @param {string} typed @returns {string | null} the new set's name */
export function addSet(store, typed) {
  const names = setNames(store.state.case);
  let name = typed.trim();
  if (!name) {
    let i = names.length + 1;
    while (names.includes(`set ${i}`)) i++;
    name = `set ${i}`;
  }
  if (names.includes(name)) {
    store.setLocal("newset", `There is already a set named "${name}".`, typed);
    return null;
  }
  store.clearLocalUnder("newset");
  store.commit((c) => {
    c.derivatives = c.derivatives || {};
    c.derivatives[name] = { table: { reduced_velocity: [] } };
  });
  return name;
}

/** Starting values of a set's source; quasi-steady ones are a thin airfoil's (CL' = 2π, CM' = π/2). */
const NEW_SET = {
  theodorsen: () => ({ theodorsen: {} }),
  quasi_steady: () => ({
    quasi_steady: {
      cl: 0,
      cd: 0.1,
      cm: 0,
      dcl_dalpha: 6.283185,
      dcd_dalpha: 0,
      dcm_dalpha: 1.570796,
      rotation_lag: 0.25,
    },
  }),
  table: () => ({ table: { reduced_velocity: [] } }),
};

/** @param {Store} store @param {string} name @param {'table' | 'theodorsen' | 'quasi_steady'} kind */
export function changeSetKind(store, name, kind) {
  const cur = store.state.case.derivatives[name];
  store.stash(`set:${name}:${setKind(cur)}`, cur);
  const next = store.state.stash[`set:${name}:${kind}`] || NEW_SET[kind]();
  store.clearLocalUnder(ptrJoin("/derivatives", name));
  store.commit((c) => {
    c.derivatives[name] = clone(next);
  });
}

/** @param {Store} store @param {'section' | 'modal' | 'frame' | 'suspension_bridge'} kind */
export function changeStructureKind(store, kind) {
  const c0 = store.state.case;
  const cur = structureKind(c0);
  if (cur === kind) return;
  store.stash(`structure:${cur}`, c0.structure);
  let next = store.state.stash[`structure:${kind}`];
  if (!next) {
    const first = setNames(c0)[0] || "";
    if (kind === "modal")
      next = {
        modal: { stations: [], derivatives: first, mass_per_length: 20000, inertia_per_length: 2e6, modes: [] },
      };
    else if (kind === "frame") next = { frame: { nodes: [], members: [], modes: [] } };
    else if (kind === "suspension_bridge")
      // illustrative parameters (examples/suspension-bridge-parameters.json)
      next = {
        suspension_bridge: {
          span: 853.4,
          sag: 70.7,
          hanger_length_mid: 2.0,
          cable_spacing: 11.9,
          cable: { area: 0.124, modulus: 1.9e11, mass_per_length: 975 },
          deck: { mass_per_length: 4300, inertia_per_length: 5.6e4, ei_vertical: 3e10, ei_lateral: 1e12, gj: 1e9 },
          modes: { vertical: 4, torsional: 2, lateral: 2 },
          damping_ratio: 0.005,
          derivatives: first,
        },
      };
    else {
      next = {
        section: {
          mass: 20000,
          inertia: 2e6,
          derivatives: first,
          modes: [
            { name: "heave", dof: "heave", frequency_hz: 0.1, damping_ratio: 0.005 },
            { name: "torsion", dof: "torsion", frequency_hz: 0.3, damping_ratio: 0.005 },
          ],
        },
      };
    }
  }
  store.clearLocalUnder("/structure");
  store.commit((c) => {
    c.structure = clone(next);
  });
}

/** @param {Store} store @param {string} to 'm/s' or 'km/h' */
export function changeUnit(store, to) {
  const c0 = store.state.case;
  const from = (c0.wind && c0.wind.unit) || "m/s";
  if (to === from) return;
  const f = to === "km/h" ? 3.6 : 1 / 3.6; // a unit conversion, not physics
  const conv = (/** @type {unknown} */ x) => (typeof x === "number" ? Number((x * f).toPrecision(6)) : x);
  const speeds = [...["u_min", "u_max", "u_step"].map((k) => c0.wind && c0.wind[k]), c0.design_speed];
  if (speeds.some((x) => typeof x === "number" && !Number.isFinite(conv(x)))) {
    store.setStatus(`Wind speeds not converted to ${to}: a speed would be too large.`);
    return store.emit(); // the unit select shows the case's unit again
  }
  store.commit((c) => {
    c.wind = c.wind || {};
    for (const k of ["u_min", "u_max", "u_step"]) if (c.wind[k] !== undefined) c.wind[k] = conv(c.wind[k]);
    if (c.design_speed !== undefined) c.design_speed = conv(c.design_speed);
    c.wind.unit = to;
  });
  store.setStatus(`Wind speeds converted to ${to}.`);
}

/** @param {unknown} e */
function problemsText(e) {
  const err = /** @type {any} */ (e);
  const list =
    err && Array.isArray(err.problems) && err.problems.length
      ? err.problems
      : [{ message: String(err && err.message) }];
  return list.map((/** @type {{message: string}} */ p) => p.message).join(" · ");
}

/** The paste-box keys of a set's table: its text, and the convention chosen for it. @param {string} name */
export function pasteKeys(name) {
  const tpath = `${ptrJoin("/derivatives", name)}/table`;
  return {
    tpath,
    text: `paste:${tpath}`,
    /** @param {'form' | 'heave' | 'sway' | 'twist'} k */
    conv: (k) => `conv:${tpath}/${k}`,
    choice: `choice:${tpath}`,
  };
}

/**
 * The convention chosen for the table pasted into set `name` (the four
 * selects beside the paste box), or the list of what is still to choose.
 * @param {Store} store @param {string} name
 * @returns {{spelled: import('./convention.js').Spelled | null, missing: string[]}}
 */
export function pastedConvention(store, name) {
  const keys = pasteKeys(name);
  /** @type {any} */
  const chosen = {};
  const missing = [];
  for (const k of /** @type {const} */ (["form", "heave", "sway", "twist"])) {
    const v = store.state.paste[keys.conv(k)] || "";
    if (!v) missing.push(k);
    chosen[k] = v;
  }
  return { spelled: missing.length ? null : spell(chosen), missing };
}

/** Choose the form or a direction of the table pasted into set `name`. @param {Store} store @param {string} name @param {'form' | 'heave' | 'sway' | 'twist'} k @param {string} value */
export function choosePastedConvention(store, name, k, value) {
  const keys = pasteKeys(name);
  store.setPaste(keys.conv(k), value);
  store.note(keys.choice, ""); // a choice offered for another convention is void
}

/** Choose the case's convention for the table pasted into set `name` (a click: the user confirms it). @param {Store} store @param {string} name */
export function pasteInCaseConvention(store, name) {
  const s = spell(store.state.case.derivative_convention);
  if (!s) return;
  const keys = pasteKeys(name);
  for (const k of /** @type {const} */ (["form", "heave", "sway", "twist"])) store.setPaste(keys.conv(k), s[k]);
  store.note(keys.choice, "");
}

/** The other sets that are tables with rows. @param {any} c @param {string} name */
function otherTables(c, name) {
  return setNames(c).filter(
    (n) => n !== name && setKind(c.derivatives[n]) === "table" && hasRows(c.derivatives[n].table),
  );
}

/** @param {any} t */
function hasRows(t) {
  return !!t && typeof t === "object" && ABSCISSAS.some((a) => Array.isArray(t[a.key]) && t[a.key].length > 0);
}

/**
 * Read a pasted derivative table with the core's table reader, in the
 * convention the user chose for it (never the case's by default). When the
 * case states another convention, nothing is applied: the user is offered
 * (`choice:` note) to convert the table to the case's convention
 * (`resolve: "convert"`) or to make the table's convention the case's,
 * converting the other tables (`"adopt"`); both conversions are the core's
 * convertTable. Each is one commit.
 * @param {Store} store @param {any} pk @param {string} name @param {string} text
 * @param {'convert' | 'adopt'} [resolve]
 */
export function readPastedTable(store, pk, name, text, resolve) {
  const base = ptrJoin("/derivatives", name);
  const keys = pasteKeys(name);
  const key = keys.text;
  store.note(keys.choice, "");
  if (!text.trim()) return store.setLocal(key, `Table "${name}": nothing pasted.`);
  const { spelled, missing } = pastedConvention(store, name);
  if (!spelled)
    return store.setLocal(
      key,
      `Table "${name}" was not used: state the convention it is in (${missing.join(", ")} not chosen yet, beside the pasted text).`,
    );
  let parsed;
  try {
    parsed = pk.parseTable(text, { form: spelled.form });
  } catch (e) {
    return store.setLocal(key, `Table "${name}" was not used: ${problemsText(e)}`);
  }
  const c0 = store.state.case;
  const stated = c0.derivative_convention;
  const ours = spell(stated);
  const theirs = caseValue(spelled);
  const others = otherTables(c0, name);
  /** @type {Record<string, any>} */
  const tables = { [name]: parsed.table };
  let convention = stated === undefined ? theirs : stated;
  let said = "";
  if (stated !== undefined && !same(ours, spelled)) {
    if (!resolve) {
      store.clearLocal(key);
      return store.note(
        keys.choice,
        `This table is in ${describe(theirs)}; the case states ${describe(stated)}. Convert this table to the case's convention, or make its convention the case's (converting ${others.length ? `the other tables: ${others.map((n) => `"${n}"`).join(", ")}` : "no other table"}).`,
      );
    }
    try {
      if (resolve === "convert") {
        tables[name] = pk.convertTable(parsed.table, theirs, stated);
        said = ` Converted from ${describe(theirs)} to the case's ${describe(stated)}.`;
      } else {
        for (const n of others) tables[n] = pk.convertTable(c0.derivatives[n].table, stated, theirs);
        convention = theirs;
        said = ` The case's convention is now ${describe(theirs)}${others.length ? `; converted ${others.map((n) => `"${n}"`).join(", ")} to it` : ""}.`;
      }
    } catch (e) {
      return store.setLocal(key, `Table "${name}" was not used (nothing changed): ${problemsText(e)}`);
    }
  } else if (stated === undefined) {
    said = ` The case's convention is now ${describe(theirs)}${others.length ? ` (also for ${others.map((n) => `"${n}"`).join(", ")}, which stated none)` : ""}.`;
  }
  store.clearLocalUnder(base);
  store.setPaste(key, "");
  // the next paste is asked its convention again
  for (const k of /** @type {const} */ (["form", "heave", "sway", "twist"])) store.setPaste(keys.conv(k), "");
  store.commit((c) => {
    for (const [n, t] of Object.entries(tables)) c.derivatives[n] = { table: t };
    c.derivative_convention = convention;
  });
  const n = parsed.table[parsed.abscissa].length;
  const at = ABSCISSAS.find((a) => a.key === parsed.abscissa);
  const warn = parsed.warnings.length ? " " + parsed.warnings.join(" ") : "";
  store.setStatus(`Table "${name}" read: ${n} rows at ${at ? at.what : parsed.abscissa}.${said}${warn}`);
}

/**
 * State the case's convention: a form ("" for none) or a direction, from
 * the selects of the Deck card. The tables are not converted (they are
 * stated to be in it); conversion is convertAll.
 * @param {Store} store @param {'form' | 'heave' | 'sway' | 'twist'} k @param {string} value
 */
export function setCaseConvention(store, k, value) {
  const cur = spell(store.state.case.derivative_convention);
  store.clearLocalUnder("/derivative_convention");
  if (k === "form" && !value) {
    return store.commit((c) => {
      delete c.derivative_convention;
    });
  }
  const next = { ...(cur || { form: "scanlan", ...PKFLUTTER }), [k]: value };
  if (!next.form) return;
  store.commit((c) => {
    c.derivative_convention = caseValue(next);
  });
}

/** Read pasted mode shapes with the core's table reader. @param {Store} store @param {any} pk @param {string} text */
export function readShapes(store, pk, text) {
  const key = "paste:/structure/modal/stations";
  let parsed;
  try {
    parsed = pk.parseShapes(text, {});
  } catch (e) {
    return store.setLocal(key, `Mode shapes not used: ${problemsText(e)}`);
  }
  store.clearLocalUnder("/structure/modal");
  store.clearLocalUnder(key);
  store.setPaste(key, "");
  store.commit((c) => {
    const mm = c.structure.modal;
    const old = Array.isArray(mm.modes) ? mm.modes : [];
    mm.stations = parsed.stations;
    mm.modes = parsed.modes.map((/** @type {any} */ pm) => {
      const prev = old.find((/** @type {any} */ o) => o && o.name === pm.name) || {};
      /** @type {any} */
      const o = { name: pm.name };
      for (const k of ["frequency_hz", "damping_ratio", "generalized_mass"]) if (prev[k] !== undefined) o[k] = prev[k];
      if (o.damping_ratio === undefined) o.damping_ratio = 0.005;
      for (const k of ["heave", "sway", "torsion"]) if (pm[k]) o[k] = pm[k];
      return o;
    });
    if (Array.isArray(mm.mass_per_length)) delete mm.mass_per_length;
    if (Array.isArray(mm.inertia_per_length)) delete mm.inertia_per_length;
  });
  store.setStatus(
    `Mode shapes read: ${parsed.stations.length} stations, ${parsed.modes.length} modes. Give each mode its frequency.`,
  );
}

/** A frame model from a JSON file, through the core's importFrame. @param {Store} store @param {any} pk @param {string} text @param {string} filename */
export function importFrame(store, pk, text, filename) {
  let frame;
  try {
    frame = pk.importFrame(text).frame;
  } catch (e) {
    return store.setLocal("/structure/frame", `${filename}: ${problemsText(e)} Nothing changed.`);
  }
  store.clearLocalUnder("/structure");
  store.stash(`structure:${structureKind(store.state.case)}`, store.state.case.structure);
  store.commit((c) => {
    c.structure = { frame };
  });
  store.setStatus(`Frame model imported from ${filename}.`);
}

/**
 * Convert every table between conventions with the core's convertTable:
 * from the case's convention to `to` (a name or a spelled-out convention).
 * @param {Store} store @param {any} pk @param {import('./convention.js').Spelled} to
 */
export function convertAll(store, pk, to) {
  const c0 = store.state.case;
  const from = c0.derivative_convention;
  if (from === undefined) return store.note("convert", "First state the convention your tables are in (above).");
  const target = caseValue(to);
  if (same(spell(from), to)) return store.note("convert", `The tables are already in ${describe(from)}.`);
  const tables = setNames(c0).filter((n) => setKind(c0.derivatives[n]) === "table");
  /** @type {Record<string, any>} */
  const converted = {};
  for (const n of tables) {
    try {
      converted[n] = pk.convertTable(c0.derivatives[n].table, from, target);
    } catch (e) {
      const msg = e instanceof Error ? e.message : String(e);
      return store.note("convert", `Not converted (nothing changed): set "${n}": ${msg}`);
    }
  }
  store.commit((c) => {
    for (const [n, t] of Object.entries(converted)) c.derivatives[n] = { table: t };
    c.derivative_convention = target;
  });
  store.note(
    "convert",
    tables.length
      ? `Converted ${tables.length} table(s) from ${describe(from)} to ${describe(target)}.`
      : `No tables; the convention is now ${describe(target)}.`,
  );
}

/** Add or remove an element of an array in the case. @param {Store} store @param {string} path @param {any} item */
export function pushAt(store, path, item) {
  store.commit((c) => {
    const arr = ptrGet(c, path);
    if (Array.isArray(arr)) arr.push(item);
  });
}

/** @param {Store} store @param {string} path @param {number} i @param {boolean} [dropEmpty] delete the array when it becomes empty */
export function removeAt(store, path, i, dropEmpty = false) {
  store.clearLocalUnder(`${path}/`);
  store.commit((c) => {
    const arr = ptrGet(c, path);
    if (!Array.isArray(arr)) return;
    arr.splice(i, 1);
    if (dropEmpty && !arr.length) {
      const parent = path.slice(0, path.lastIndexOf("/"));
      const key = path.slice(path.lastIndexOf("/") + 1);
      delete (parent ? ptrGet(c, parent) : c)[key];
    }
  });
}
