// Browser test of Monte Carlo censoring (issue 25): samples without flutter up
// to u_max are counted by the core (`fluttered`, `no_flutter`), the mean is
// labelled as of those that fluttered, and a quantile that needs samples
// above u_max is shown by the core's bound ("> x"). Starts the page like
// page.test.mjs (PKFLUTTER_SKIP_BUILD=1 uses pkg/ as it is).

import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { newPage, root, servePage } from "./harness.mjs";

const served = servePage();

test("a Monte Carlo run with samples beyond u_max counts them", { timeout: 5 * 60 * 1000 }, async () => {
  const base = JSON.parse(fs.readFileSync(path.join(root, "examples", "flat-plate-section.json"), "utf8"));
  // u_max just above the deterministic flutter speed (76.69 m/s): part of the
  // scattered samples flutter beyond it
  const c = {
    ...base,
    name: "censored Monte Carlo",
    wind: { u_min: 40, u_max: 77, u_step: 1 },
    uncertainty: { frequency_cov: 0.03, samples: 40, seed: 3 },
  };
  const { context, page } = await newPage(served.browser);
  await page.goto(`${served.base}#case=${Buffer.from(JSON.stringify(c), "utf8").toString("base64url")}`);
  await page.waitForFunction(
    (name) => {
      const r = window.pkflutterPage && window.pkflutterPage.store.state.result;
      const st = document.querySelector('[data-testid="status"]');
      return r && r.name === name && st && !/Running/.test(st.textContent);
    },
    c.name,
    { timeout: 60000 },
  );
  await page.click('[data-testid="mc-run"]');
  await page.waitForFunction(
    () => {
      const mc = window.pkflutterPage.store.state.mc;
      return mc && !mc.running && (mc.summary || mc.error);
    },
    null,
    { timeout: 120000 },
  );
  const s = await page.evaluate(() => window.pkflutterPage.store.state.mc.summary);
  assert.ok(s.no_flutter > 0 && s.fluttered > 0, JSON.stringify(s));
  assert.equal(s.fluttered + s.no_flutter + s.below_range, s.samples);
  const text = async (id) => (await page.textContent(`[data-testid="${id}"]`)).replace(/\s+/g, " ").trim();
  assert.ok((await text("mc-count")).includes(`${s.fluttered} flutter in the wind range`));
  assert.equal(await text("mc-no-flutter"), String(s.no_flutter));
  const mean = await page.$eval('[data-testid="mc-mean"]', (dd) => dd.previousElementSibling.textContent);
  assert.ok(mean.includes(`of the ${s.fluttered} that fluttered`), mean);
  assert.equal(s.quantiles.p95, null);
  assert.equal(s.quantiles_censored.p95.side, "above_u_max");
  assert.ok(
    (await text("mc-quantiles")).endsWith(`> ${s.quantiles_censored.p95.bound_m_s.toFixed(2)} m/s`),
    await text("mc-quantiles"),
  );
  assert.deepEqual(page.errors, []);
  await context.close();
});
