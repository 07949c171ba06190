// analyze() and validate(): results as plain objects equal to the native
// CLI's, JSON text accepted, and the error shape for every kind of bad input.
import assert from "node:assert/strict";
import { test } from "node:test";
import { nativeCli } from "../../js/native-results.mjs";
import {
  ACCENTED,
  accentedCase,
  assertClose,
  assertPlainJson,
  assertProblemShape,
  pk,
  readCase,
  smallCase,
  throwsPk,
} from "./helpers.mjs";

test("analyze gives the native CLI's result for every example", () => {
  const run = nativeCli();
  for (const file of ["examples/flat-plate-section.json"]) {
    const native = JSON.parse(run(file).stdout);
    const got = pk.analyze(readCase(file));
    assertPlainJson(got);
    assert.deepEqual(Object.keys(got).sort(), Object.keys(native).sort());
    const rel = Math.abs(got.flutter.velocity_m_s - native.flutter.velocity_m_s) / native.flutter.velocity_m_s;
    assert.ok(rel <= 1e-12, `flutter speed differs by ${rel}`);
    assert.equal(got.flutter.mode, native.flutter.mode);
    assert.equal(got.version, pk.version());
  }
});

test("analyze accepts the case as JSON text", () => {
  const c = smallCase();
  assertClose(pk.analyze(JSON.stringify(c)), pk.analyze(c), 1e-12);
});

test("non-ASCII names round-trip intact, from an object and from JSON text", () => {
  const c = accentedCase();
  for (const input of [c, JSON.stringify(c), JSON.stringify(c, null, 2)]) {
    const r = pk.analyze(input);
    assert.equal(r.name, ACCENTED.case);
    assert.deepEqual(
      r.modes.map((m) => m.name),
      ["heave", ACCENTED.mode],
    );
    assert.equal(r.flutter.mode, ACCENTED.mode);
  }
  assert.deepEqual(pk.validate(c), []);
});

test("a lone surrogate reads as U+FFFD (TextEncoder, as wasm-bindgen's string glue did)", () => {
  const c = smallCase();
  c.structure.section.modes[1].name = "T@x";
  // the lone surrogate itself in JSON text (JSON.stringify of an object would escape it)
  const text = JSON.stringify(c).replace("T@x", "T\uD800x");
  assert.ok(text.includes("T\uD800x"));
  const r = pk.analyze(text);
  assert.equal(r.modes[1].name, "T\uFFFDx");
  assert.equal(r.flutter.mode, "T\uFFFDx");
  // in a scalar argument: shown as U+FFFD in the message
  const table = pk.theodorsenTable([2, 4], "namini1992");
  const e = throwsPk(() => pk.convertTable(table, "a\uD800", "namini1992"), { code: "invalid_input", path: "/from" });
  assert.ok(e.message.includes('"a\uFFFD"'), e.message);
});

test("a property set to undefined counts as absent", () => {
  const c = smallCase();
  assert.deepEqual(
    pk.analyze({ ...c, design_speed: undefined, name: undefined }),
    pk.analyze({ ...c, name: undefined }),
  );
});

test("typed arrays are read as arrays of numbers", () => {
  const c = readCase("tests/data/validation/single-torsion.json");
  const t = c.derivatives.deck.table;
  const typed = { ...c, derivatives: { deck: { table: { ...t, A2: Float64Array.from(t.A2) } } } };
  assert.deepEqual(pk.analyze(typed), pk.analyze(c));
});

test("a design speed gives margins; the results never hold NaN", () => {
  const r = pk.analyze({ ...smallCase(), design_speed: 50 });
  assertPlainJson(r);
  assert.equal(r.design_speed_m_s, 50);
  assert.ok(Math.abs(r.margin - r.flutter.velocity_m_s / 50) < 1e-12);
});

// [what, input, expected code, expected path]
const badCases = () => {
  const c = smallCase();
  const circular = smallCase();
  circular.structure.section.self = circular;
  const holey = new Array(2); // [, mode]
  holey[1] = c.structure.section.modes[0];
  return [
    ["undefined", undefined, "invalid_input", ""],
    ["null", null, "invalid_input", ""],
    ["a number", 31, "invalid_input", ""],
    ["a boolean", true, "invalid_input", ""],
    ["an array for the case object", [c], "invalid_input", ""],
    ["a function", () => c, "invalid_input", ""],
    ["a symbol", Symbol("case"), "invalid_input", ""],
    ["a BigInt", 31n, "invalid_input", ""],
    ["a Map", new Map(Object.entries(c)), "invalid_input", ""],
    ["invalid JSON text", '{"deck_width": 31,', "invalid_json", ""],
    ["an empty string", "", "invalid_json", ""],
    ["JSON text of an array", "[1, 2]", "invalid_input", ""],
    ["a missing field", { ...c, wind: undefined }, "missing_field", "/wind"],
    ["a missing nested field", { ...c, wind: { u_min: 1, u_max: 80 } }, "missing_field", "/wind/u_step"],
    ["a string for a number", { ...c, deck_width: "31 m" }, "invalid_input", "/deck_width"],
    ["NaN", { ...c, deck_width: NaN }, "invalid_input", "/deck_width"],
    ["Infinity", { ...c, air_density: Infinity }, "invalid_input", "/air_density"],
    ["a BigInt field", { ...c, deck_width: 31n }, "invalid_input", "/deck_width"],
    ["a function field", { ...c, deck_width: () => 31 }, "invalid_input", "/deck_width"],
    ["a Date field", { ...c, name: new Date() }, "invalid_input", "/name"],
    ["an array for an object", { ...c, wind: [1, 80, 2] }, "invalid_input", "/wind"],
    [
      "an object for an array",
      { ...c, structure: { section: { ...c.structure.section, modes: { 0: c.structure.section.modes[0] } } } },
      "invalid_input",
      "/structure/section/modes",
    ],
    [
      "undefined in an array",
      { ...c, structure: { section: { ...c.structure.section, modes: [c.structure.section.modes[0], undefined] } } },
      "invalid_input",
      "/structure/section/modes/1",
    ],
    [
      "a hole in an array",
      { ...c, structure: { section: { ...c.structure.section, modes: holey } } },
      "invalid_input",
      "/structure/section/modes/0",
    ],
    ["an unknown field", { ...c, air_densty: 1.2 }, "unknown_field", "/air_densty"],
    [
      "an unknown reference",
      { ...c, structure: { section: { ...c.structure.section, derivatives: "plat" } } },
      "unknown_reference",
      "/structure/section/derivatives",
    ],
    ["out of range", { ...c, wind: { ...c.wind, u_min: -5 } }, "invalid_input", "/wind/u_min"],
    ["too large", { ...c, wind: { u_min: 1, u_max: 1e5, u_step: 1e-3 } }, "too_large", "/wind/u_step"],
    ["a circular reference", circular, "too_large", undefined],
  ];
};

for (const [what, input, code, path] of badCases()) {
  test(`analyze throws a structured error for ${what}`, () => {
    const err = throwsPk(() => pk.analyze(input), { code, path });
    if (what === "a circular reference") assert.match(err.message, /circular/);
  });
  test(`scanlanCriterion throws a structured error for ${what}`, () => {
    throwsPk(() => pk.scanlanCriterion(input), { code, path });
  });
  test(`validate returns the problem for ${what} instead of throwing`, () => {
    const list = pk.validate(input);
    assert.ok(Array.isArray(list) && list.length >= 1);
    list.forEach(assertProblemShape);
    assert.equal(list[0].code, code);
    if (path !== undefined) assert.equal(list[0].path, path);
  });
}

test("all problems are reported together, in message and in problems", () => {
  const c = smallCase();
  const err = throwsPk(() => pk.analyze({ ...c, deck_width: -1, wind: { ...c.wind, u_step: 0 } }));
  assert.ok(err.problems.length >= 2);
  assert.match(err.message, /more problem/);
  assert.deepEqual(err.problems.map((p) => p.path).sort(), ["/deck_width", "/wind/u_step"]);
});

test("validate returns [] for every valid example and case", () => {
  for (const file of [
    "examples/flat-plate-section.json",
    "tests/js/cases/frame-profile.json",
    "tests/js/cases/modal-segments-stages.json",
  ]) {
    assert.deepEqual(pk.validate(readCase(file)), [], file);
    assert.deepEqual(pk.validate(JSON.stringify(readCase(file))), [], file);
  }
});

test("validate lists every problem of an invalid case", () => {
  const list = pk.validate(readCase("tests/js/cases/invalid-wind.json"));
  assert.deepEqual(
    list.map((p) => [p.code, p.path]),
    [
      ["unknown_reference", "/structure/section/derivatives"],
      ["invalid_input", "/wind/u_max"],
    ],
  );
});

test("validate and analyze agree with the CLI on an invalid case", () => {
  const run = nativeCli();
  const r = run("tests/js/cases/invalid-wind.json");
  assert.equal(r.status, 2);
  const cli = r.stderr
    .split("\n")
    .filter((l) => l.startsWith("  "))
    .map((l) => l.trim());
  const err = throwsPk(() => pk.analyze(readCase("tests/js/cases/invalid-wind.json")));
  assert.deepEqual(
    err.problems.map((p) => `${p.code} at ${p.path || "/"}: ${p.message}`),
    cli,
  );
});

test("run options: the time guard refuses only under a limit, the method option replaces the case's", () => {
  const dir = "tests/data/run-guard";
  for (const file of ["run-too-long.json", "run-too-long-eigen.json"]) {
    const entry = readCase(`${dir}/${file}`);
    // valid input: only a run under a time limit refuses it
    assert.deepEqual(pk.validate(entry.case), [], file);
    const err = throwsPk(() => pk.analyze(entry.case, { max_run_seconds: 60 }), {
      code: "too_large",
      path: entry.expect.path,
    });
    for (const w of entry.expect.message_contains) assert.ok(err.problems[0].message.includes(w), w);
  }
  const c = smallCase();
  throwsPk(() => pk.analyze(c, { max_run_seconds: 1e-9 }), { code: "too_large", path: "/wind/u_step" });
  assert.deepEqual(pk.analyze(c, { max_run_seconds: 60 }), pk.analyze(c));
  assert.deepEqual(pk.analyze(c, { method: "eigen" }), pk.analyze({ ...c, method: "eigen" }));
  assert.deepEqual(pk.sensitivity(c, { method: "eigen" }), pk.sensitivity({ ...c, method: "eigen" }));
  throwsPk(() => pk.analyze(c, { method: "newton" }), { code: "invalid_input", path: "/options/method" });
  throwsPk(() => pk.analyze(c, { max_run_secs: 5 }), { code: "unknown_field", path: "/options/max_run_secs" });
  throwsPk(() => pk.analyze(c, { threads: 0 }), { code: "invalid_input", path: "/options/threads" });
});
