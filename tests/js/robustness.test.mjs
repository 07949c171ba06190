// Never a trap: seeded random corruptions of valid cases go through every
// export; each call must return plain JSON or throw a structured error, and
// the module must still work afterwards (a Rust panic would abort the wasm
// instance with `RuntimeError: unreachable`).
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertPkError, assertPlainJson, pk, readCase, smallCase } from "./helpers.mjs";

/** Mulberry32: a small PRNG with a fixed seed, so failures reproduce. */
function rng(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const WEIRD = [
  undefined,
  null,
  true,
  0,
  -0,
  -1,
  1e-300,
  1e300,
  5e-324,
  NaN,
  Infinity,
  -Infinity,
  2 ** 53 + 2,
  "",
  "0",
  "heave",
  "plate",
  [],
  [0],
  [1, 2, 3],
  [[1, 2, 3, 4, 5, 6]],
  {},
  { theodorsen: {} },
  31n,
];

function paths(v, prefix = []) {
  if (v === null || typeof v !== "object") return [prefix];
  return [prefix, ...Object.keys(v).flatMap((k) => paths(v[k], [...prefix, k]))];
}

function mutate(c, next) {
  const copy = structuredClone(c);
  const all = paths(copy).filter((p) => p.length > 0);
  const n = 1 + Math.floor(next() * 3);
  for (let i = 0; i < n; i++) {
    const p = all[Math.floor(next() * all.length)];
    let parent = copy;
    for (const k of p.slice(0, -1)) parent = parent?.[k];
    if (parent === null || typeof parent !== "object") continue;
    const key = p[p.length - 1];
    const r = next();
    if (r < 0.2) delete parent[key];
    else if (r < 0.3 && typeof parent[key] === "number") parent[key] *= -1;
    else if (r < 0.4 && typeof parent[key] === "number") parent[key] *= 1e6;
    else parent[key] = WEIRD[Math.floor(next() * WEIRD.length)];
  }
  return copy;
}

function call(what, f, input) {
  let out;
  try {
    out = f();
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError) {
      assert.fail(
        `${what} trapped (${e.message}) on ${JSON.stringify(input, (k, v) => (typeof v === "bigint" ? `${v}n` : v))}`,
      );
    }
    assertPkError(e);
    return;
  }
  assertPlainJson(out);
}

test("1000 corrupted cases: results or structured errors, never a trap", () => {
  const next = rng(20240611);
  const bases = [
    smallCase(),
    readCase("tests/data/validation/single-torsion.json"),
    readCase("tests/js/cases/frame-profile.json"),
    readCase("tests/js/cases/modal-segments-stages.json"),
    readCase("tests/js/cases/quasi-steady-section.json"),
  ];
  for (const b of bases) b.wind = { u_min: 1, u_max: 100, u_step: 4 };
  for (let i = 0; i < 1000; i++) {
    const c = mutate(bases[i % bases.length], next);
    call("validate", () => pk.validate(c), c);
    call("analyze", () => pk.analyze(c), c);
    if (i % 5 === 0) call("scanlanCriterion", () => pk.scanlanCriterion(c), c);
    if (i % 5 === 1) call("derivativeCurves", () => pk.derivativeCurves(c, { points: 20 }), c);
  }
  assert.ok(pk.analyze(smallCase()).flutter.velocity_m_s > 0, "still works");
});

test("corrupted tables and table text: never a trap", () => {
  const next = rng(7);
  const table = pk.theodorsenTable([1, 2, 4, 8, 16], "simiu-scanlan");
  for (let i = 0; i < 200; i++) {
    const t = mutate(table, next);
    call("convertTable", () => pk.convertTable(t, "simiu-scanlan", "simiu-scanlan"), t);
    const rv = WEIRD[i % WEIRD.length];
    call("theodorsenTable", () => pk.theodorsenTable(Array.isArray(rv) ? rv : [rv, 2], "namini1992"), rv);
  }
  const text = "U/NB\tH1*\tA2*\n2\t-1\t0.1\n4\t-2\t0.2\n";
  const junk = ["\t", "\n", ";", ",", ".", "-", "e", "#", '"', "*", "1", "\r", " ", "\u00a0", "\ufeff", "é"];
  for (let i = 0; i < 400; i++) {
    const chars = [...text];
    const k = Math.floor(next() * chars.length);
    const r = next();
    if (r < 0.4) chars.splice(k, 1);
    else if (r < 0.8) chars.splice(k, 0, junk[Math.floor(next() * junk.length)]);
    else chars.splice(k, 1, junk[Math.floor(next() * junk.length)]);
    const s = chars.join("");
    call("parseTable", () => pk.parseTable(s, { decimalComma: [true, false, null][i % 3] }), s);
  }
  assert.equal(pk.parseTable(text).table.A2[1], 0.2, "still works");
});

test("corrupted results, shape text and frame files: never a trap", () => {
  const next = rng(11);
  const result = pk.analyze(smallCase());
  for (let i = 0; i < 200; i++) {
    const r = mutate(result, next);
    call("curvesCsv", () => pk.curvesCsv(r), r);
    call("summaryCsv", () => pk.summaryCsv(r), r);
  }
  const shapes = "x\tT1:torsion\tB1:heave\n0\t0\t0\n100\t1\t0.5\n200\t0\t0\n";
  const junk = ["\t", "\n", ";", ",", ".", "-", "e", ":", "#", "1", " ", "\u00a0", "\ufeff"];
  const frame = JSON.stringify(readCase("examples/frame-deck-stages.json").structure.frame).slice(0, 4000);
  for (let i = 0; i < 300; i++) {
    for (const [name, base, f] of [
      ["parseShapes", shapes, (s) => pk.parseShapes(s, { decimalComma: [true, false, null][i % 3] })],
      ["importFrame", frame, (s) => pk.importFrame(s)],
    ]) {
      const chars = [...base];
      const k = Math.floor(next() * chars.length);
      if (next() < 0.5) chars.splice(k, 1);
      else chars.splice(k, 0, junk[Math.floor(next() * junk.length)]);
      const s = chars.join("");
      call(name, () => f(s), s);
    }
  }
  assert.deepEqual(pk.parseShapes(shapes).stations, [0, 100, 200], "still works");
});
