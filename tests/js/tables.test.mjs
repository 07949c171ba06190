// theodorsenTable, convertTable, parseTable, scanlanCriterion, version.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { assertClose, assertPlainJson, pk, readCase, throwsPk } from "./helpers.mjs";

test("version is the package's and the crate's version", () => {
  const pkg = JSON.parse(readFileSync(new URL("../../package.json", import.meta.url), "utf8"));
  const cargo = readFileSync(new URL("../../Cargo.toml", import.meta.url), "utf8");
  assert.equal(pk.version(), pkg.version);
  assert.equal(pk.version(), cargo.match(/^version = "(.*)"/m)[1]);
});

test("theodorsenTable: the flat plate's derivatives, in both conventions", () => {
  const rv = [2, 4, 8, 16];
  const ss = pk.theodorsenTable(rv, "simiu-scanlan");
  const nm = pk.theodorsenTable(rv, "namini1992");
  assertPlainJson(ss);
  assert.deepEqual(ss.reduced_velocity, rv);
  assert.deepEqual(Object.keys(nm).sort(), ["A1", "A2", "A3", "H1", "H2", "H3", "reduced_velocity"]);
  assert.ok("H4" in ss && "A4" in ss, "simiu-scanlan has H4* and A4*");
  // namini1992 references forces to ½ρU²(2B): every value is half.
  for (const k of ["H1", "H2", "H3", "A1", "A2", "A3"]) {
    nm[k].forEach((x, i) => assert.ok(Math.abs(x - ss[k][i] / 2) <= 1e-15 * Math.abs(ss[k][i]), k));
  }
  // Theodorsen's H1* = −2πF/K at K → 0 (quasi-steady lift slope 2π): H1* < 0, growing with U/(NB).
  assert.ok(ss.H1.every((x, i) => x < 0 && (i === 0 || x < ss.H1[i - 1])));
  assert.deepEqual(pk.theodorsenTable(new Float64Array(rv), "namini1992"), nm);
  assert.deepEqual(pk.theodorsenTable(JSON.stringify(rv), "namini1992"), nm);
});

test("theodorsenTable errors name the argument", () => {
  throwsPk(() => pk.theodorsenTable([2, 4], "scanlan"), { code: "invalid_input", path: "/convention" });
  throwsPk(() => pk.theodorsenTable([2, 4], undefined), { code: "invalid_input", path: "/convention" });
  throwsPk(() => pk.theodorsenTable([2, 4], 1992), { code: "invalid_input", path: "/convention" });
  throwsPk(() => pk.theodorsenTable(undefined, "namini1992"), { code: "invalid_input", path: "/reduced_velocities" });
  throwsPk(() => pk.theodorsenTable(4, "namini1992"), { code: "invalid_input", path: "/reduced_velocities" });
  throwsPk(() => pk.theodorsenTable({ 0: 2 }, "namini1992"), { code: "invalid_input", path: "/reduced_velocities" });
  throwsPk(() => pk.theodorsenTable([2, "4"], "namini1992"), { code: "invalid_input", path: "/reduced_velocities/1" });
  throwsPk(() => pk.theodorsenTable([2, NaN], "namini1992"), { code: "invalid_input", path: "/reduced_velocities/1" });
  throwsPk(() => pk.theodorsenTable([2, 0], "namini1992"), { code: "invalid_input", path: "/reduced_velocities/1" });
  throwsPk(() => pk.theodorsenTable("[2, 4", "namini1992"), { code: "invalid_json", path: "/reduced_velocities" });
});

test("convertTable round-trips and never drops a derivative silently", () => {
  const ss = pk.theodorsenTable([2, 4, 8], "simiu-scanlan");
  const { H4, A4, ...nine } = ss;
  const nm = pk.convertTable(nine, "simiu-scanlan", "namini1992");
  assertPlainJson(nm);
  const back = pk.convertTable(nm, "namini1992", "simiu-scanlan");
  for (const [k, col] of Object.entries(nine)) {
    col.forEach((x, i) => assert.ok(Math.abs(back[k][i] - x) <= 1e-15 * Math.abs(x), `${k}/${i}`));
  }
  assertClose(pk.convertTable(JSON.stringify(nine), "simiu-scanlan", "namini1992"), nm);
  throwsPk(() => pk.convertTable(ss, "simiu-scanlan", "namini1992"), { code: "invalid_input", path: "/H4" });
});

test("convertTable takes convention objects: directions, the Polimi form, any abscissa", () => {
  const ss = pk.theodorsenTable([2, 4, 8], "simiu-scanlan");
  // heave up: the derivatives that couple heave with twist change sign (docs/method.md §1)
  const up = pk.convertTable(ss, "simiu-scanlan", { form: "scanlan", heave: "up" });
  for (const k of ["H1", "H4", "A2", "A3"]) assert.deepEqual(up[k], ss[k], k);
  for (const k of ["H2", "H3", "A1", "A4"])
    assert.deepEqual(
      up[k],
      ss[k].map((x) => -x),
      k,
    );
  // Polimi: lower-case columns, H4 = (π/2)·h4, exact back within one rounding
  const polimi = pk.convertTable(ss, "simiu-scanlan", { form: "polimi", heave: "up" });
  assert.deepEqual(Object.keys(polimi).sort(), ["a1", "a2", "a3", "a4", "h1", "h2", "h3", "h4", "reduced_velocity"]);
  polimi.h4.forEach((x, i) => assert.ok(Math.abs((Math.PI / 2) * x - ss.H4[i]) <= 2e-16 * Math.abs(ss.H4[i])));
  const back = pk.convertTable(polimi, { form: "polimi", heave: "up" }, "simiu-scanlan");
  for (const [k, col] of Object.entries(ss)) {
    col.forEach((x, i) => assert.ok(Math.abs(back[k][i] - x) <= 4.5e-16 * Math.abs(x), `${k}/${i}`));
  }
  // the abscissa is kept as given: K, rows falling
  const k = { reduced_frequency: [Math.PI, Math.PI / 2], H1: [-1, -2] };
  assert.deepEqual(pk.convertTable(k, "namini1992", "simiu-scanlan"), {
    reduced_frequency: k.reduced_frequency,
    H1: [-2, -4],
  });
  throwsPk(() => pk.convertTable(ss, "simiu-scanlan", { form: "zasso" }), { code: "invalid_input", path: "/to/form" });
  throwsPk(() => pk.convertTable(ss, { form: "scanlan", heave: "upward" }, "namini1992"), {
    code: "invalid_input",
    path: "/from/heave",
  });
});

test("convertTable errors name the argument or the column", () => {
  const t = { reduced_velocity: [2, 4], H1: [-1, -2] };
  throwsPk(() => pk.convertTable(t, "simiu", "namini1992"), { code: "invalid_input", path: "/from" });
  throwsPk(() => pk.convertTable(t, "namini1992", null), { code: "invalid_input", path: "/to" });
  throwsPk(() => pk.convertTable(undefined, "namini1992", "simiu-scanlan"), { code: "invalid_input", path: "" });
  throwsPk(() => pk.convertTable([t], "namini1992", "simiu-scanlan"), { code: "invalid_input", path: "" });
  throwsPk(() => pk.convertTable("{", "namini1992", "simiu-scanlan"), { code: "invalid_json", path: "" });
  throwsPk(() => pk.convertTable({ H1: [-1, -2] }, "namini1992", "simiu-scanlan"), {
    code: "invalid_input",
    path: "/reduced_velocity",
  });
  throwsPk(() => pk.convertTable({ ...t, H1: [-1] }, "namini1992", "simiu-scanlan"), {
    code: "invalid_input",
    path: "/H1",
  });
  throwsPk(() => pk.convertTable({ ...t, H7: [0, 0] }, "namini1992", "simiu-scanlan"), {
    code: "unknown_field",
    path: "/H7",
  });
  throwsPk(() => pk.convertTable({ ...t, H1: [-1, undefined] }, "namini1992", "simiu-scanlan"), {
    code: "invalid_input",
    path: "/H1/1",
  });
});

test("scanlanCriterion gives the analysis's per-mode Scanlan speeds", () => {
  for (const file of ["tests/data/validation/single-torsion.json", "examples/flat-plate-section.json"]) {
    const c = readCase(file);
    const s = pk.scanlanCriterion(c);
    assertPlainJson(s);
    assert.equal(s.length, c.structure.section.modes.length);
    assert.deepEqual(s, pk.analyze(c).scanlan, file);
    assert.deepEqual(pk.scanlanCriterion(JSON.stringify(c)), s);
  }
  const torsion = pk.scanlanCriterion(readCase("tests/data/validation/single-torsion.json"))[0];
  assert.deepEqual(Object.keys(torsion).sort(), ["frequency_hz", "mode", "velocity_km_h", "velocity_m_s"]);
  assert.ok(Math.abs(torsion.velocity_km_h - 3.6 * torsion.velocity_m_s) < 1e-9);
});

const TSV =
  "U/NB\tH1*\tH2*\tH3*\tA1*\tA2*\tA3*\n2\t-0.5\t-0.36\t-0.18\t0.13\t-0.036\t0.07\n4\t-1.1\t-0.63\t-0.77\t0.28\t-0.093\t0.22\n8\t-2.5\t-0.78\t-3.4\t0.63\t-0.30\t0.86\n";

test("parseTable reads spreadsheet text into a case-format table", () => {
  const r = pk.parseTable(TSV);
  assertPlainJson(r);
  assert.deepEqual(Object.keys(r).sort(), ["abscissa", "decimalComma", "delimiter", "table", "warnings"]);
  assert.equal(r.abscissa, "reduced_velocity");
  assert.equal(r.delimiter, "\t");
  assert.equal(r.decimalComma, false);
  assert.deepEqual(r.warnings, []);
  assert.deepEqual(r.table.reduced_velocity, [2, 4, 8]);
  assert.deepEqual(r.table.A2, [-0.036, -0.093, -0.3]);
  // Same table from a semicolon file with decimal commas, and from CSV.
  const semi = TSV.replaceAll("\t", ";").replaceAll(".", ",");
  const rs = pk.parseTable(semi, { decimalComma: true });
  assert.equal(rs.delimiter, ";");
  assert.equal(rs.decimalComma, true);
  assert.deepEqual(rs.table, r.table);
  assert.deepEqual(pk.parseTable(semi).table, r.table, "decimal comma detected");
  assert.deepEqual(pk.parseTable(TSV.replaceAll("\t", ","), {}).table, r.table);
  assert.deepEqual(pk.parseTable(TSV, { decimalComma: null }).table, r.table);
  assert.deepEqual(pk.parseTable(TSV, null).table, r.table);
});

test("parseTable: every abscissa header, rows as given, the polimi names", () => {
  for (const [h, key] of [
    ["U/NB", "reduced_velocity"],
    ["U/(fB)", "reduced_velocity"],
    ["U/(ωB)", "reduced_velocity_omega"],
    ["U/(wB)", "reduced_velocity_omega"],
    ["1/K", "reduced_velocity_omega"],
    ["K", "reduced_frequency"],
  ]) {
    const r = pk.parseTable(`${h}\tH1*\n3\t-1\n2\t-0.5\n`);
    assert.equal(r.abscissa, key, h);
    assert.deepEqual(r.table, { [key]: [3, 2], H1: [-1, -0.5] }, h);
  }
  const p = pk.parseTable("K;h1*;a2*\n1,2;-0,5;-0,1\n0,4;-1,6;-0,3\n", { form: "polimi" });
  assert.deepEqual(p.table, { reduced_frequency: [1.2, 0.4], h1: [-0.5, -1.6], a2: [-0.1, -0.3] });
  assert.deepEqual(pk.parseTable("K\th1\n1\t2\n2\t3\n", { form: "scanlan" }).table.H1, [2, 3]);
  assert.deepEqual(pk.parseTable("K\th1\n1\t2\n2\t3\n", { form: null }).table.H1, [2, 3]);
  throwsPk(() => pk.parseTable("k\tH1\n1\t2\n2\t3\n"), { code: "invalid_table", path: "/header/0" });
  throwsPk(() => pk.parseTable("U/NB\tK\tH1\n1\t2\t3\n2\t3\t4\n"), { code: "invalid_table", path: "/header/1" });
  throwsPk(() => pk.parseTable("K\tH1\n1\t2\n2\t3\n", { form: "simiu-scanlan" }), {
    code: "invalid_input",
    path: "/options/form",
  });
});

test("a parsed table runs in a case", () => {
  const c = readCase("tests/data/validation/single-torsion.json");
  const text = [
    "U/NB;A1;A2;A3",
    ...c.derivatives.deck.table.reduced_velocity.map((u, i) =>
      [u, c.derivatives.deck.table.A1[i], c.derivatives.deck.table.A2[i], c.derivatives.deck.table.A3[i]].join(";"),
    ),
  ].join("\n");
  const { table } = pk.parseTable(text);
  const r = pk.analyze({ ...c, derivatives: { deck: { table } } });
  assert.deepEqual(r, pk.analyze(c));
});

test("parseTable errors: bad text, bad options", () => {
  throwsPk(() => pk.parseTable(""), { code: "invalid_table" });
  throwsPk(() => pk.parseTable("U/NB\tH1\n2\tx\n4\t-1\n"), { code: "invalid_table" });
  throwsPk(() => pk.parseTable("speed\tH1\n2\t-1\n4\t-2\n"), { code: "invalid_table" });
  throwsPk(() => pk.parseTable(undefined), { code: "invalid_input", path: "/text" });
  throwsPk(() => pk.parseTable(42), { code: "invalid_input", path: "/text" });
  throwsPk(() => pk.parseTable(["U/NB", "H1"]), { code: "invalid_input", path: "/text" });
  throwsPk(() => pk.parseTable(TSV, "decimalComma"), { code: "invalid_input", path: "/options" });
  throwsPk(() => pk.parseTable(TSV, []), { code: "invalid_input", path: "/options" });
  throwsPk(() => pk.parseTable(TSV, { decimalComma: "yes" }), { code: "invalid_input", path: "/options/decimalComma" });
  throwsPk(() => pk.parseTable(TSV, { decimal_comma: true }), {
    code: "unknown_field",
    path: "/options/decimal_comma",
  });
  throwsPk(() => pk.parseTable(TSV.replaceAll("\t", ","), { decimalComma: true }), { code: "invalid_table" });
});
