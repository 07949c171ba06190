// uncertaintySamples / uncertaintySummary / uncertaintyFosm (docs/api.md):
// chunks computed on this thread or in a pool of workers summarize to what
// analyze reports, bit for bit, and the first-order estimate alone is
// analyze's; errors keep their code and path.
import assert from "node:assert/strict";
import { after, test } from "node:test";
import { createPool } from "pkflutter/worker";
import { pk, readCase, throwsPk } from "./helpers.mjs";

const uncertain = () => ({
  ...readCase("examples/flat-plate-section.json"),
  design_speed: 75,
  uncertainty: { samples: 24, seed: 4, per_derivative: { A2: 0.25 } },
});

const pools = [];
after(() => pools.forEach((p) => p.terminate()));

test("chunks on this thread and in a pool of two give analyze's summary", async () => {
  const c = uncertain();
  const want = pk.analyze(c).uncertainty;
  // the first-order estimate is the core's, at analyze's own flutter speed
  assert.equal(want.fosm.mean_m_s, pk.analyze({ ...c, uncertainty: undefined }).flutter.velocity_m_s);
  assert.ok(want.fosm.std_m_s > 0);
  const one = pk.uncertaintySamples(c, 0, 24);
  assert.deepEqual([one.start, one.count, one.seed, one.samples.length], [0, 24, 4, 24]);
  assert.deepEqual(pk.uncertaintySummary(c, one.samples), want.monte_carlo);
  const pool = createPool({ size: 2 });
  pools.push(pool);
  const parts = await Promise.all(
    [
      [0, 5],
      [5, 11],
      [16, 8],
    ].map(([s, n]) => pool.call("uncertaintySamples", [c, s, n])),
  );
  const samples = parts.flatMap((p) => p.samples);
  assert.deepEqual(samples, one.samples);
  assert.deepEqual(pk.uncertaintySummary(JSON.stringify(c), JSON.stringify(samples.reverse())), want.monte_carlo);
  const m = want.monte_carlo;
  const flutter = one.samples.filter((s) => s.outcome === "flutter").map((s) => s.velocity_m_s);
  const below = one.samples.filter((s) => s.outcome === "below_range").length;
  assert.equal(m.p_below_design, (flutter.filter((u) => u < 75).length + below) / 24);
});

test("uncertaintyFosm is analyze's first-order estimate, flutter speed and design speed", async () => {
  const c = uncertain();
  const r = pk.analyze(c);
  const want = { flutter_velocity_m_s: r.flutter.velocity_m_s, design_speed_m_s: 75, fosm: r.uncertainty.fosm };
  assert.deepEqual(pk.uncertaintyFosm(c), want);
  assert.deepEqual(pk.uncertaintyFosm(JSON.stringify(c)), want);
  const kmh = { ...c, wind: { u_min: 36, u_max: 360, u_step: 3.6, unit: "km/h" }, design_speed: 270 };
  const got = pk.uncertaintyFosm(kmh);
  assert.equal(got.design_speed_m_s, pk.analyze(kmh).design_speed_m_s, "m/s, as analyze gives it");
  assert.deepEqual(got.fosm, pk.analyze(kmh).uncertainty.fosm);
  const pool = createPool({ size: 1 });
  pools.push(pool);
  assert.deepEqual(await pool.call("uncertaintyFosm", [c]), want);
  // no flutter in the range: nothing to estimate
  const calm = { ...c, wind: { u_min: 1, u_max: 20, u_step: 1 } };
  delete calm.design_speed;
  assert.deepEqual(pk.uncertaintyFosm(calm), { flutter_velocity_m_s: null, design_speed_m_s: null, fosm: null });
  throwsPk(() => pk.uncertaintyFosm(readCase("examples/flat-plate-section.json")), {
    code: "missing_field",
    path: "/uncertainty",
  });
});

test("bad arguments are PkflutterErrors at their paths", () => {
  const c = uncertain();
  throwsPk(() => pk.uncertaintySamples(readCase("examples/flat-plate-section.json"), 0, 1), {
    code: "missing_field",
    path: "/uncertainty",
  });
  throwsPk(() => pk.uncertaintySamples(c, 24, 1), { code: "invalid_input", path: "/start" });
  throwsPk(() => pk.uncertaintySamples(c, 0, 25), { code: "invalid_input", path: "/count" });
  throwsPk(() => pk.uncertaintySamples(c, "0", 1), { code: "invalid_input", path: "/start" });
  throwsPk(() => pk.uncertaintySummary(c, [{ outcome: "flutter" }]), { code: "invalid_input", path: "/samples/0" });
  throwsPk(() => pk.uncertaintySummary(c, []), { code: "invalid_input", path: "/samples" });
  throwsPk(() => pk.analyze({ ...c, uncertainty: { samples: 0 } }), {
    code: "invalid_input",
    path: "/uncertainty/samples",
  });
});
