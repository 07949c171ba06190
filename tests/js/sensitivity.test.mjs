// sensitivity(case) through the package (docs/results.md, `sensitivity`): the
// result document with `sensitivity` (exact dU_f and df_f per input, dU_f per
// derivative curve), the same from a case object, its JSON text and a worker
// pool; null with a warning when nothing flutters.
import assert from "node:assert/strict";
import { after, test } from "node:test";
import { createPool } from "pkflutter/worker";
import { EXAMPLES, pk, readCase, smallCase, throwsPk } from "./helpers.mjs";

test("every example: the analysis plus sorted, finite sensitivities", () => {
  for (const file of EXAMPLES) {
    const c = readCase(file);
    const r = pk.sensitivity(c);
    const { sensitivity, warnings, ...rest } = r;
    const { warnings: w0, ...plain } = pk.analyze(c);
    assert.deepEqual(rest, plain, `${file}: the analysis is the same`);
    assert.deepEqual(warnings, w0, `${file}: no warning added`);
    assert.ok(sensitivity, file);
    assert.ok(sensitivity.inputs.length > 0 && sensitivity.curves.length > 0, file);
    for (const x of sensitivity.inputs) {
      for (const k of ["value", "d_velocity", "d_frequency", "elasticity"]) {
        assert.ok(Number.isFinite(x[k]), `${file} ${x.path} ${k}`);
      }
      assert.ok(x.path.startsWith("/"), x.path);
    }
    const e = sensitivity.inputs.map((x) => Math.abs(x.elasticity));
    assert.ok(
      e.every((v, i) => i === 0 || e[i - 1] >= v),
      `${file}: sorted by |elasticity|`,
    );
    assert.deepEqual(pk.sensitivity(JSON.stringify(c)), r, `${file}: object and JSON text agree`);
  }
});

test("no flutter in the range: sensitivity null and a warning", () => {
  const c = smallCase();
  c.wind.u_max = 10;
  const r = pk.sensitivity(c);
  assert.equal(r.sensitivity, null);
  assert.ok(r.warnings.some((w) => w.code === "sensitivity_unavailable"));
  throwsPk(() => pk.sensitivity({ ...c, deck_width: -1 }), { code: "invalid_input", path: "/deck_width" });
});

const pools = [];
after(() => pools.forEach((p) => p.terminate()));

test("a worker pool computes the same document", async () => {
  const p = createPool({ size: 1 });
  pools.push(p);
  const c = smallCase();
  assert.deepEqual(await p.call("sensitivity", [c]), pk.sensitivity(c));
});
