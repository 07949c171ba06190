// Shared by the node --test files: the package's Node entry (the JS layer,
// js/node.cjs over pkg-node/, loaded by the package's own name as a user's
// `require("pkflutter")` loads it), the examples, and the check that a
// thrown value has the documented error shape.
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

export const root = fileURLToPath(new URL("../..", import.meta.url));
const require = createRequire(import.meta.url);

/** The Node entry, loaded synchronously (CommonJS), as a user's `require`. */
export const pk = require("pkflutter");

export const CODES = [
  "invalid_json",
  "invalid_input",
  "missing_field",
  "unknown_field",
  "unknown_reference",
  "too_large",
  "no_convergence",
  "invalid_table",
];

/** Every shipped example, as `examples/NAME.json` (a new one is picked up without editing a test). */
export const EXAMPLES = readdirSync(new URL("../../examples/", import.meta.url))
  .filter((f) => f.endsWith(".json"))
  .sort()
  .map((f) => `examples/${f}`);

export function readCase(file) {
  return JSON.parse(readFileSync(new URL(`../../${file}`, import.meta.url), "utf8"));
}

/** The flat-plate example with a coarser sweep (fast). */
export function smallCase() {
  const c = readCase("examples/flat-plate-section.json");
  c.wind = { u_min: 1, u_max: 80, u_step: 2 };
  return c;
}

/** The names of accentedCase: 2-, 3- and 4-byte UTF-8 (a surrogate pair in JS). */
export const ACCENTED = Object.freeze({ case: "Brücke – 橋 🌉", mode: "Tórsion 1 – ž" });

/** smallCase with non-ASCII names (the texts cross into wasm as UTF-8 bytes). */
export function accentedCase() {
  const c = smallCase();
  c.name = ACCENTED.case;
  c.structure.section.modes[1].name = ACCENTED.mode;
  return c;
}

/** A modal case that takes about a second (16-24 modes, a fine sweep). */
export function slowCase(modes = 24, step = 0.05) {
  const stations = Array.from({ length: 101 }, (_, i) => i * 10);
  const list = [];
  for (let k = 1; k <= modes; k++) {
    const shape = stations.map((x) => Math.sin((Math.ceil(k / 2) * Math.PI * x) / 1000));
    list.push(
      k % 2
        ? { name: `H${k}`, frequency_hz: 0.1 + 0.02 * k, damping_ratio: 0.005, heave: shape }
        : { name: `T${k}`, frequency_hz: 0.25 + 0.03 * k, damping_ratio: 0.005, torsion: shape },
    );
  }
  return {
    deck_width: 31,
    derivatives: { plate: { theodorsen: {} } },
    structure: {
      modal: { stations, derivatives: "plate", mass_per_length: 22740, inertia_per_length: 2.47e6, modes: list },
    },
    wind: { u_min: 1, u_max: 150, u_step: step },
  };
}

/** Assert `err` is a documented PkflutterError; returns it. */
export function assertProblemShape(p) {
  assert.equal(typeof p, "object");
  assert.deepEqual(Object.keys(p).sort(), ["code", "message", "path"]);
  assert.ok(CODES.includes(p.code), `unknown code ${p.code}`);
  assert.equal(typeof p.path, "string");
  assert.ok(p.path === "" || p.path.startsWith("/"), `not a JSON pointer: ${p.path}`);
  assert.equal(typeof p.message, "string");
  assert.ok(p.message.length > 10, `message too short: ${p.message}`);
}

export function assertPkError(err, { code, path, Class = pk.PkflutterError } = {}) {
  assert.ok(err instanceof Error, `thrown value is not an Error: ${String(err)}`);
  assert.ok(err instanceof Class, `not a PkflutterError: ${err.name}: ${err.message}`);
  assert.equal(err.name, "PkflutterError");
  assert.ok(!(err instanceof WebAssembly.RuntimeError), `a trap: ${err.message}`);
  assert.ok(CODES.includes(err.code), `unknown code ${err.code}`);
  assert.equal(typeof err.path, "string");
  assert.equal(typeof err.message, "string");
  assert.ok(Array.isArray(err.problems) && err.problems.length >= 1);
  err.problems.forEach(assertProblemShape);
  assert.equal(err.problems[0].code, err.code);
  assert.equal(err.problems[0].path, err.path);
  assert.ok(err.message.includes(err.problems[0].message), "message names the first problem");
  if (code !== undefined) assert.equal(err.code, code, err.message);
  if (path !== undefined) assert.equal(err.path, path, err.message);
  return err;
}

/** Call `f` and assert it throws a PkflutterError with the given code/path. */
export function throwsPk(f, expected) {
  let thrown;
  try {
    f();
  } catch (e) {
    thrown = e;
  }
  assert.ok(thrown !== undefined, "expected a throw");
  return assertPkError(thrown, expected);
}

/** Every value in a result is plain JSON data: objects with Object.prototype,
 * arrays, finite numbers, strings, booleans, null. */
export function assertPlainJson(v, path = "") {
  if (v === null || typeof v === "string" || typeof v === "boolean") return;
  if (typeof v === "number") {
    assert.ok(Number.isFinite(v), `${path} is ${v}`);
    return;
  }
  if (Array.isArray(v)) {
    v.forEach((x, i) => assertPlainJson(x, `${path}/${i}`));
    return;
  }
  assert.equal(typeof v, "object", `${path} is a ${typeof v}`);
  assert.equal(Object.getPrototypeOf(v), Object.prototype, `${path} is not a plain object`);
  for (const [k, x] of Object.entries(v)) {
    assert.notEqual(x, undefined, `${path}/${k} is undefined`);
    assertPlainJson(x, `${path}/${k}`);
  }
}

/** Deep equality with numbers to `rel` relative. (The JSON-text path reads
 * numbers with serde_json, which may round the last bit differently from
 * JSON.parse unless its `float_roundtrip` feature is on.) */
export function assertClose(got, want, rel = 1e-15, path = "") {
  if (typeof want === "number") {
    assert.equal(typeof got, "number", path);
    const scale = Math.max(Math.abs(got), Math.abs(want));
    assert.ok(got === want || Math.abs(got - want) <= rel * scale, `${path}: ${got} vs ${want}`);
  } else if (Array.isArray(want)) {
    assert.ok(Array.isArray(got) && got.length === want.length, `${path}: length`);
    want.forEach((w, i) => assertClose(got[i], w, rel, `${path}/${i}`));
  } else if (want !== null && typeof want === "object") {
    assert.deepEqual(Object.keys(got).sort(), Object.keys(want).sort(), path);
    for (const k of Object.keys(want)) assertClose(got[k], want[k], rel, `${path}/${k}`);
  } else {
    assert.equal(got, want, path);
  }
}
