// The functions the page needs so that it computes nothing itself:
// derivativeCurves, curvesCsv, summaryCsv, sensitivityCsv, the Monte Carlo
// CSVs, parseShapes, importFrame, and the per-mode onset in the result. CSVs
// are the CLI's byte for byte.
import assert from "node:assert/strict";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { nativeCli } from "../../js/native-results.mjs";
import { EXAMPLES, assertPlainJson, pk, readCase, root, smallCase, throwsPk } from "./helpers.mjs";

test("every mode has its onset; the critical mode's is the flutter point", () => {
  for (const file of EXAMPLES) {
    const r = pk.analyze(readCase(file));
    for (const m of r.modes) {
      assert.ok("onset" in m, `${file} ${m.name}`);
      if (m.onset !== null) {
        assert.deepEqual(Object.keys(m.onset).sort(), ["frequency_hz", "velocity_km_h", "velocity_m_s"]);
        assert.ok(m.onset.velocity_m_s >= r.wind_m_s[0] && m.onset.velocity_m_s <= r.wind_m_s[1]);
      }
    }
    if (r.flutter) {
      const critical = r.modes.find((m) => m.name === r.flutter.mode);
      assert.equal(critical.onset.velocity_m_s, r.flutter.velocity_m_s, file);
      assert.equal(critical.onset.frequency_hz, r.flutter.frequency_hz, file);
    }
  }
});

test("curvesCsv and summaryCsv are the CLI's --csv and --summary-csv, byte for byte", () => {
  const run = nativeCli();
  for (const file of EXAMPLES) {
    const r = pk.analyze(readFileSync(file, "utf8"));
    for (const [flag, f] of [
      ["--csv", pk.curvesCsv],
      ["--summary-csv", pk.summaryCsv],
    ]) {
      const cli = run(file, [flag]);
      assert.equal(cli.status, 0, cli.stderr);
      assert.equal(f(r), cli.stdout, `${flag} ${file}`);
      assert.equal(f(JSON.stringify(r)), cli.stdout, `${flag} ${file} from JSON text`);
    }
  }
});

test("sensitivityCsv is the CLI's --sensitivity-csv, byte for byte", () => {
  const run = nativeCli();
  for (const file of EXAMPLES) {
    const cli = run(file, ["--sensitivity-csv"]);
    assert.equal(cli.status, 0, cli.stderr);
    // of the program's own document (as an object and as its text); the
    // package's own sensitivities may differ from the native ones in the last
    // bits (libm), so only their rows are compared
    const native = run(file, ["--sensitivity"]);
    assert.equal(pk.sensitivityCsv(native.stdout), cli.stdout, file);
    assert.equal(pk.sensitivityCsv(JSON.parse(native.stdout)), cli.stdout, `${file} as an object`);
    const r = pk.sensitivity(readFileSync(file, "utf8"));
    const rows = pk.sensitivityCsv(r).split("\n");
    assert.equal(rows.length - 2, r.sensitivity.inputs.length + r.sensitivity.curves.length);
    assert.deepEqual(
      rows.map((l) => l.split(",").slice(0, 4).join(",")),
      cli.stdout.split("\n").map((l) => l.split(",").slice(0, 4).join(",")),
      `${file}: the same inputs and curves in the same order`,
    );
  }
  throwsPk(() => pk.sensitivityCsv(pk.analyze(smallCase())), { code: "missing_field", path: "/sensitivity" });
});

test("uncertaintySamplesCsv and uncertaintyHistogramCsv are the CLI's --samples-csv and --histogram-csv", () => {
  const run = nativeCli();
  // the flat plate with a range ending just above its flutter speed: some samples do not flutter in it
  const dir = join(root, "target", "js-cases");
  mkdirSync(dir, { recursive: true });
  const narrow = join(dir, "flat-plate-narrow-uncertainty.json");
  const plate = readCase("examples/flat-plate-section.json");
  const block = { frequency_cov: 0.05, samples: 60, seed: 3 };
  writeFileSync(narrow, JSON.stringify({ ...plate, wind: { ...plate.wind, u_max: 78 }, uncertainty: block }));
  const files = ["examples/luling-like-uncertainty.json", narrow];
  for (const f of files) {
    const c = readFileSync(f, "utf8");
    const n = JSON.parse(c).uncertainty.samples;
    const samples = [
      ...pk.uncertaintySamples(c, 0, Math.floor(n / 2)).samples,
      ...pk.uncertaintySamples(c, Math.floor(n / 2), n - Math.floor(n / 2)).samples,
    ];
    const rows = run(f, ["--samples-csv"]);
    assert.equal(rows.status, 0, rows.stderr);
    assert.equal(pk.uncertaintySamplesCsv(samples), rows.stdout, f);
    assert.equal(pk.uncertaintySamplesCsv(JSON.stringify(samples)), rows.stdout, `${f} from JSON text`);
    const summary = pk.uncertaintySummary(c, samples);
    const hist = run(f, ["--histogram-csv"]);
    assert.equal(hist.status, 0, hist.stderr);
    assert.equal(pk.uncertaintyHistogramCsv(summary), hist.stdout, f);
    assert.equal(hist.stdout.split("\n")[0], "bin_low_m_s,bin_high_m_s,count");
    if (f === narrow) assert.ok(summary.no_flutter > 0 && summary.no_flutter < n, "some samples without flutter");
  }
  throwsPk(() => pk.uncertaintySamplesCsv([{ outcome: "flutter" }]), { code: "invalid_input", path: "/0" });
  throwsPk(() => pk.uncertaintyHistogramCsv({}), { code: "missing_field", path: "/histogram" });
});

test("the CSV functions refuse what is not a result document", () => {
  throwsPk(() => pk.curvesCsv(undefined), { code: "invalid_input", path: "" });
  throwsPk(() => pk.curvesCsv({}), { code: "missing_field", path: "/modes" });
  throwsPk(() => pk.summaryCsv("{"), { code: "invalid_json", path: "" });
  throwsPk(() => pk.curvesCsv({ modes: [NaN] }), { code: "invalid_input", path: "/modes/0" });
});

test("derivativeCurves: Theodorsen sets as theodorsenTable gives them", () => {
  const c = smallCase();
  const rv = [1, 2, 4, 8, 16];
  const d = pk.derivativeCurves(c, { reduced_velocities: rv });
  assertPlainJson(d);
  assert.deepEqual(Object.keys(d).sort(), ["convention", "reached", "sets"]);
  assert.equal(d.sets.length, 1);
  const s = d.sets[0];
  assert.deepEqual(
    Object.keys(s).sort(),
    [
      "convention",
      "derivatives",
      "directions",
      "form",
      "kind",
      "reduced_velocity",
      "set",
      "table_range",
      "tabulated",
    ].sort(),
  );
  assert.equal(s.kind, "theodorsen");
  assert.equal(s.form, null);
  assert.deepEqual(s.directions, { heave: "down", sway: "downwind", twist: "nose-up" });
  assert.equal(s.table_range, null);
  assert.equal(s.tabulated, null);
  assert.deepEqual(s.reduced_velocity, rv);
  const table = pk.theodorsenTable(rv, s.convention);
  for (const curve of s.derivatives) {
    assert.deepEqual(Object.keys(curve).sort(), ["extrapolated", "name", "values"]);
    assert.equal(curve.values.length, rv.length);
    if (table[curve.name]) assert.deepEqual(curve.values, table[curve.name], curve.name);
  }
  assert.ok(d.reached[0] < d.reached[1]);
  assert.deepEqual(pk.derivativeCurves(c, { reduced_velocities: new Float64Array(rv) }), d);
  assert.deepEqual(pk.derivativeCurves(JSON.stringify(c), { reduced_velocities: rv }), d);
});

test("derivativeCurves: a table's curve passes through its points, flags extrapolation", () => {
  const c = readCase("tests/data/validation/single-torsion.json");
  const t = c.derivatives.deck.table;
  const lo = t.reduced_velocity[0];
  const hi = t.reduced_velocity[t.reduced_velocity.length - 1];
  const rv = [lo / 2, ...t.reduced_velocity, hi * 2];
  const d = pk.derivativeCurves(c, { set: "deck", reduced_velocities: rv });
  const s = d.sets[0];
  assert.equal(s.kind, "table");
  assert.deepEqual(s.table_range, [lo, hi]);
  assert.deepEqual(s.tabulated.reduced_velocity, t.reduced_velocity);
  for (const curve of s.derivatives) {
    assert.deepEqual(curve.values.slice(1, -1), t[curve.name], curve.name);
    assert.deepEqual(
      curve.extrapolated,
      rv.map((x) => x < lo || x > hi),
    );
  }
  // the default grid: at most `points` plus the table's own points and the reached range
  const grid = pk.derivativeCurves(c, { points: 20 }).sets[0];
  assert.ok(grid.reduced_velocity.length >= 20, `${grid.reduced_velocity.length}`);
  assert.ok(
    grid.reduced_velocity.every((x, i, a) => i === 0 || x > a[i - 1]),
    "increasing",
  );
});

test("derivativeCurves errors name the option", () => {
  const c = smallCase();
  throwsPk(() => pk.derivativeCurves(c, { set: "nope" }), { code: "unknown_reference", path: "/options/set" });
  throwsPk(() => pk.derivativeCurves(c, { points: "many" }), { code: "invalid_input", path: "/options/points" });
  throwsPk(() => pk.derivativeCurves(c, { pointz: 3 }), { code: "unknown_field", path: "/options/pointz" });
  throwsPk(() => pk.derivativeCurves(c, { reduced_velocities: [1, NaN] }), {
    code: "invalid_input",
    path: "/options/reduced_velocities/1",
  });
  throwsPk(() => pk.derivativeCurves(c, []), { code: "invalid_input", path: "/options" });
  throwsPk(() => pk.derivativeCurves(undefined), { code: "invalid_input", path: "" });
});

test("parseShapes reads stations and shape columns", () => {
  const text = "x\tT1:torsion\tB1:heave\n0\t0\t0\n100\t1\t0,5\n200\t0\t0\n";
  const r = pk.parseShapes(text);
  assertPlainJson(r);
  assert.deepEqual(Object.keys(r).sort(), ["decimalComma", "delimiter", "modes", "stations", "warnings"]);
  assert.deepEqual(r.stations, [0, 100, 200]);
  assert.deepEqual(r.modes, [
    { name: "T1", torsion: [0, 1, 0] },
    { name: "B1", heave: [0, 0.5, 0] },
  ]);
  assert.equal(r.decimalComma, true);
  assert.equal(r.delimiter, "\t");
  assert.deepEqual(pk.parseShapes(text, { decimalComma: true }).modes, r.modes);
  throwsPk(() => pk.parseShapes(42), { code: "invalid_input", path: "/text" });
  throwsPk(() => pk.parseShapes(text, { decimalComma: 1 }), { code: "invalid_input", path: "/options/decimalComma" });
  throwsPk(() => pk.parseShapes(text, { decimal_comma: true }), {
    code: "unknown_field",
    path: "/options/decimal_comma",
  });
  throwsPk(() => pk.parseShapes(""));
});

test("importFrame reads a frame model from a file's text, or the frame of a whole case", () => {
  const text = readFileSync("examples/frame-deck-stages.json", "utf8");
  // compared through JSON text (the example's -0.0s may come back as -0 or 0)
  const json = (v) => JSON.parse(JSON.stringify(v));
  const frame = JSON.parse(text).structure.frame;
  assert.deepEqual(json(pk.importFrame(text)), json({ frame }));
  assert.deepEqual(json(pk.importFrame(JSON.stringify(frame))), json({ frame }));
  assert.deepEqual(json(pk.importFrame(JSON.stringify({ frame }))), json({ frame }));
  throwsPk(() => pk.importFrame("{}"), { code: "invalid_input" });
  throwsPk(() => pk.importFrame("{"), { code: "invalid_json" });
  throwsPk(() => pk.importFrame(frame), { code: "invalid_input", path: "/text" });
});
