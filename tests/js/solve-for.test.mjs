// solveFor(case, pointer, target): the package's form of `pkflutter
// --solve-for` (docs/solve-for.md), the same answer as the program's, and a
// value that, written into the case, gives the target to 1e-9.
import assert from "node:assert/strict";
import { test } from "node:test";
import { nativeCli } from "../../js/native-results.mjs";
import { pk, readCase, throwsPk } from "./helpers.mjs";

test("solveFor gives the program's value, and the case with it meets the target", () => {
  const c = readCase("examples/flat-plate-section.json");
  const pointer = "/structure/section/modes/1/frequency_hz";
  const target = pk.analyze(c).governing.velocity_m_s * 0.9; // in m/s (the example's unit), inside its wind range
  assert.equal(c.wind.unit ?? "m/s", "m/s");
  const got = pk.solveFor(c, pointer, { targetSpeed: target });
  assert.equal(got.parameter, pointer);
  assert.ok(Array.isArray(got.notes));
  const again = structuredClone(c);
  again.structure.section.modes[1].frequency_hz = got.value;
  const u = pk.analyze(again).governing.velocity_m_s;
  assert.ok(Math.abs(u - target) <= 1e-9 * target, `${u} vs ${target}`);
  const run = nativeCli();
  const cli = JSON.parse(
    run("examples/flat-plate-section.json", ["--solve-for", pointer, "--target-speed", String(target)]).stdout,
  );
  assert.equal(got.value, cli.value);
  assert.equal(got.iterations, cli.iterations);
});

test("solveFor's bad arguments are PkflutterErrors at their paths", () => {
  const c = readCase("examples/flat-plate-section.json");
  throwsPk(() => pk.solveFor(c, 5, { margin: 1 }), { code: "invalid_input", path: "/pointer" });
  throwsPk(() => pk.solveFor(c, "/deck_width", {}), { code: "invalid_input", path: "/target" });
  throwsPk(() => pk.solveFor(c, "/deck_width", { margin: 1, targetSpeed: 3 }), {
    code: "invalid_input",
    path: "/target",
  });
  throwsPk(() => pk.solveFor(c, "/deck_width", { margin: "x" }), { code: "invalid_input", path: "/target/margin" });
  throwsPk(() => pk.solveFor(c, "/nothing/here", { targetSpeed: 50 }), { code: "invalid_input" });
});
