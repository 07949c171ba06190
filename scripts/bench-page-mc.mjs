// Monte Carlo timing in the page (BENCHMARKS.md, "Monte Carlo"): 1000 samples
// of examples/flat-plate-section.json (default CoVs) run with the Uncertainty
// card's button in headless chromium, with the page's pool at 1 and at 2
// workers (navigator.hardwareConcurrency set before the page starts). The
// time is the card's own (mc-runner.js: from the click's handler to the
// summary, including the one-sample analysis that gives FOSM and the
// deterministic U_f); median of 5 runs after a warm-up run, each run on a
// fresh seed so that nothing is cached. Checks that the summary is the one
// the package gives under Node.
//   npm run build && PKFLUTTER_SKIP_BUILD=1 node scripts/bench-page-mc.mjs
import fs from "node:fs";
import path from "node:path";
import os from "node:os";
import assert from "node:assert/strict";
import { newPage, root, startPage } from "../tests/browser/harness.mjs";
import * as node from "../js/node.mjs";

const SAMPLES = 1000;
const RUNS = 5;
const example = JSON.parse(fs.readFileSync(path.join(root, "examples", "flat-plate-section.json"), "utf8"));

const { base, browser, stop } = await startPage();
try {
  for (const workers of [1, 2]) {
    const { context, page } = await newPage(browser);
    await page.addInitScript((n) => Object.defineProperty(navigator, "hardwareConcurrency", { get: () => n }), workers);
    const c = { ...example, uncertainty: { samples: SAMPLES, seed: 1 } };
    await page.goto(`${base}#case=${Buffer.from(JSON.stringify(c)).toString("base64url")}`);
    await page.waitForFunction(() => globalThis.pkflutterPage && globalThis.pkflutterPage.store.state.result, null, {
      timeout: 60000,
    });
    const seconds = [];
    for (let run = 0; run <= RUNS; run++) {
      const seed = run + 1;
      await page.evaluate((s) => globalThis.pkflutterPage.store.commit((cc) => (cc.uncertainty.seed = s)), seed);
      await page.click('[data-testid="mc-run"]');
      await page.waitForFunction(
        (s) => {
          const mc = globalThis.pkflutterPage.store.state.mc;
          return mc && !mc.running && mc.summary && mc.summary.seed === s;
        },
        seed,
        { timeout: 120000 },
      );
      const mc = await page.evaluate(() => globalThis.pkflutterPage.store.state.mc);
      assert.equal(mc.workers, workers);
      if (run === 0) {
        assert.deepEqual(
          mc.summary,
          node.analyze({ ...c, uncertainty: { samples: SAMPLES, seed } }).uncertainty.monte_carlo,
        );
        continue;
      }
      seconds.push(mc.seconds);
    }
    seconds.sort((a, b) => a - b);
    const median = seconds[Math.floor(seconds.length / 2)];
    console.log(
      `${workers} worker(s): ${SAMPLES} samples in ${median.toFixed(3)} s (median of ${RUNS}: ${seconds.map((s) => s.toFixed(3)).join(", ")})`,
    );
    await context.close();
  }
  console.log(`machine: ${os.cpus().length} × ${os.cpus()[0]?.model ?? "cpu"}, chromium ${browser.version()}`);
} finally {
  await stop();
}
