// bridgeModes: the equivalent modal case of a suspension_bridge, as
// `pkflutter --modes` prints it (tests/suspension.rs checks the mechanics).
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertPlainJson, pk, readCase, throwsPk } from "./helpers.mjs";

const bridge = readCase("examples/suspension-bridge-parameters.json");

test("bridgeModes gives a modal case that analyses to the same flutter point", () => {
  const modal = pk.bridgeModes(bridge);
  assertPlainJson(modal);
  const m = modal.structure.modal;
  assert.equal(m.stations.length, 101);
  assert.deepEqual(
    m.modes.map((x) => x.name),
    ["V1", "V2", "V3", "V4", "T1", "T2", "L1", "L2"],
  );
  assert.deepEqual(pk.bridgeModes(JSON.stringify(bridge)), modal);
  const a = pk.analyze(bridge);
  const b = pk.analyze(modal);
  assert.equal(a.flutter.velocity_m_s, b.flutter.velocity_m_s);
  assert.equal(a.structure_modes.modes[0].name, "V1");
  assert.equal(b.structure_modes, undefined);
});

test("bridgeModes refuses a case without a suspension bridge, and bad parameters, with path", () => {
  throwsPk(() => pk.bridgeModes(readCase("examples/flat-plate-section.json")), {
    code: "invalid_input",
    path: "/structure",
  });
  const bad = structuredClone(bridge);
  bad.structure.suspension_bridge.sag = 500;
  throwsPk(() => pk.bridgeModes(bad), { code: "invalid_input", path: "/structure/suspension_bridge/sag" });
});
