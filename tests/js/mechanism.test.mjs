// The flutter mechanism through the package (docs/results.md, "Why it
// flutters"): the result's `flutter.participation`, `energy`, `dof_share`,
// `deck_motion`, and the core's flutter-mode CSV (`mechanismCsv`).
import assert from "node:assert/strict";
import { test } from "node:test";
import { EXAMPLES, pk, readCase, throwsPk } from "./helpers.mjs";

test("every flutter point carries its mechanism, and the works balance the damping", () => {
  for (const file of EXAMPLES) {
    const r = pk.analyze(readCase(file));
    const fl = r.flutter;
    assert.ok(fl, file);
    assert.deepEqual(
      fl.participation.map((p) => p.mode),
      r.modes.map((m) => m.name),
      `${file}: one participation per mode, in mode order`,
    );
    const ws = fl.energy.structural_damping;
    const sum = fl.energy.terms.reduce((s, t) => s + t.work, 0);
    assert.ok(Math.abs(sum - ws) <= 1e-8 * ws, `${file}: Σ W_d = ${sum}, W_s = ${ws}`);
    const s = fl.dof_share;
    assert.ok(Math.abs(s.heave + s.sway + s.torsion - 1) < 1e-12, file);
    const n = fl.deck_motion.x.length;
    for (const k of ["heave", "sway", "torsion"]) {
      assert.equal(fl.deck_motion[k].amplitude.length, n);
      assert.equal(fl.deck_motion[k].phase_deg.length, n);
    }
    assert.equal(fl.deck_motion.torsion.edge_amplitude_m.length, n);
  }
});

test("mechanismCsv: every value of every flutter point, read back exactly", () => {
  const r = pk.analyze(readCase("examples/frame-deck-stages.json"));
  const csv = pk.mechanismCsv(r);
  assert.equal(csv, pk.mechanismCsv(JSON.stringify(r)), "object and JSON text give the same CSV");
  const lines = csv.split("\n");
  assert.equal(lines[0], "structure,angle_deg,quantity,set,name,x_m,value,phase_deg,share");
  assert.equal(lines.at(-1), "", "ends with a line break");
  const rows = lines.slice(1, -1).map((l) => l.split(","));
  const main = rows.filter((c) => c[0] === "main");
  assert.deepEqual(
    main.filter((c) => c[2] === "work").map((c) => [c[3], c[4], Number(c[6]), Number(c[8])]),
    r.flutter.energy.terms.map((t) => [t.set, t.derivative, t.work, t.share]),
  );
  assert.deepEqual(
    main.filter((c) => c[2] === "participation").map((c) => [c[4], Number(c[6]), Number(c[7])]),
    r.flutter.participation.map((p) => [p.mode, p.amplitude, p.phase_deg]),
  );
  assert.deepEqual(
    main.filter((c) => c[2] === "torsion_edge").map((c) => Number(c[6])),
    r.flutter.deck_motion.torsion.edge_amplitude_m,
  );
  const stage = r.stages[0];
  assert.ok(stage.flutter);
  assert.ok(
    rows.some((c) => c[0] === stage.name && c[2] === "work"),
    "the stage's flutter point too",
  );
  throwsPk(() => pk.mechanismCsv("{"), { code: "invalid_json", path: "" });
  throwsPk(() => pk.mechanismCsv({ ...r, flutter: { ...r.flutter, energy: undefined } }), {
    code: "missing_field",
    path: "/flutter/energy",
  });
});
