// Long arrays of numbers in a case object (mode shapes, derivative columns):
// the JS layer's serializer (js/api.mjs) checks rows of numbers whole and
// then writes the case with one JSON.stringify. These tests hold that path to
// the element-by-element reading: the same values as the case's JSON text,
// and errors naming the element.
import assert from "node:assert/strict";
import { test } from "node:test";
import { pk, readCase, throwsPk } from "./helpers.mjs";

/** The frame example: 3 modes, each shape 21 rows of 6 numbers (one is -0). */
function frame() {
  const c = readCase("examples/frame-deck-stages.json");
  c.wind = { u_min: 5, u_max: 60, u_step: 5 };
  delete c.stages;
  return c;
}

const shapePath = (row, col) => `/structure/frame/modes/1/shape/${row}${col === undefined ? "" : `/${col}`}`;

test("a long array of numbers reads as its JSON text does, -0 included", () => {
  const c = frame();
  assert.ok(c.structure.frame.modes[1].shape.length >= 16);
  assert.ok(Object.is(c.structure.frame.modes[0].shape[0][1], -0));
  assert.deepEqual(pk.analyze(c), pk.analyze(JSON.stringify(c)));
});

test("long rows of a derivative table read as their text does", () => {
  const c = frame();
  const t = c.derivatives.box.table;
  // 21 reduced velocities, each column interpolated onto them
  const rv = Array.from({ length: 21 }, (_, i) => 2 + i * 0.5);
  const interp = (col) =>
    rv.map((x) => {
      const j = Math.min(Math.floor((x - 2) / 2), 4);
      const s = (x - t.reduced_velocity[j]) / 2;
      return col[j] * (1 - s) + col[j + 1] * s;
    });
  for (const k of Object.keys(t)) if (k !== "reduced_velocity") t[k] = interp(t[k]);
  t.reduced_velocity = rv;
  assert.deepEqual(pk.analyze(c), pk.analyze(JSON.stringify(c)));
});

// the message says what the value is (JSON.stringify would have made most of
// them null, which must not be what is reported)
for (const [what, bad, said] of [
  ["NaN", NaN, "NaN"],
  ["Infinity", Infinity, "Infinity"],
  ["undefined", undefined, "undefined"],
  ["a numeric string", "0.5", "string"],
  ["null", null, "null"],
  ["a BigInt", 3n, "BigInt"],
  ["a function", () => 1, "function"],
]) {
  test(`${what} inside a long array of rows is named by its path`, () => {
    const c = frame();
    c.structure.frame.modes[1].shape[17][2] = bad;
    const e = throwsPk(() => pk.analyze(c), { path: shapePath(17, 2) });
    assert.ok(e.message.includes(said), e.message);
  });
}

test("a hole in a long array is named by its path", () => {
  const c = frame();
  const holed = new Array(20);
  for (let i = 0; i < 20; i++) if (i !== 12) holed[i] = i;
  c.derivatives.box.table.H1 = holed;
  c.derivatives.box.table.reduced_velocity = Array.from({ length: 20 }, (_, i) => i + 1);
  const e = throwsPk(() => pk.analyze(c), { code: "invalid_input", path: "/derivatives/box/table/H1/12" });
  assert.ok(e.message.includes("empty slot"), e.message);
});

test("a typed-array row inside a long array reads as numbers", () => {
  const c = frame();
  const want = pk.analyze(c);
  c.structure.frame.modes[1].shape[5] = Float64Array.from(c.structure.frame.modes[1].shape[5]);
  assert.deepEqual(pk.analyze(c), want);
});

test("a long array that contains itself is an error, not a hang", () => {
  const c = frame();
  const a = Array.from({ length: 20 }, (_, i) => i + 1);
  a.push(a);
  c.derivatives.box.table.reduced_velocity = a;
  throwsPk(() => pk.analyze(c), { code: "too_large" });
});

test("long arrays nested too deep are refused as element by element", () => {
  const c = frame();
  let deep = Array.from({ length: 16 }, () => 1);
  for (let i = 0; i < 70; i++) deep = [deep, ...Array.from({ length: 15 }, () => [1])];
  c.derivatives.box.table.A1 = deep;
  throwsPk(() => pk.analyze(c), { code: "too_large" });
});
