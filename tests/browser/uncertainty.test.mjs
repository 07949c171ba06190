// Browser tests of the Uncertainty and Sensitivity cards (www/views/
// uncertainty.js, views/tornado.js, www/mc-runner.js): a Monte
// Carlo run of examples/flat-plate-section.json spread over the page's
// workers shows its progress and gives, number for number, what the package
// gives under Node for the same case and seed; Cancel stops it and leaves the
// page usable; the tornado's links focus their fields; every export
// downloads, the CSVs byte for byte the package's (the core's writers);
// the printed report holds both cards. Starts the page like
// page.test.mjs (scripts/start.sh on a free port; PKFLUTTER_SKIP_BUILD=1
// uses pkg/ as it is).

import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { artifacts, download, newPage, root, servePage } from "./harness.mjs";
import * as node from "../../js/node.mjs";

const FILE = "flat-plate-section.json";
const example = JSON.parse(fs.readFileSync(path.join(root, "examples", FILE), "utf8"));
/** The example with a design speed (so that P(U_f < design speed) is a number), a wind range that
 * holds every sample's flutter speed (so that every quantile is one), and a small run. */
const SAMPLES = 120;
const deterministic = { ...example, design_speed: 70, wind: { ...example.wind, u_max: 110 } };
const withBlock = {
  ...deterministic,
  uncertainty: { derivatives_cov: 0.1, frequency_cov: 0.03, damping_cov: 0.3, samples: SAMPLES, seed: 7 },
};

const served = servePage();

/** Open a case through a share link and wait for its (deterministic) result. @param {any} c */
async function open(c) {
  const { context, page } = await newPage(served.browser);
  const hash = Buffer.from(JSON.stringify(c), "utf8").toString("base64url");
  await page.goto(`${served.base}#case=${hash}`);
  await page.waitForFunction(
    (name) => {
      const r = window.pkflutterPage && window.pkflutterPage.store.state.result;
      const st = document.querySelector('[data-testid="status"]');
      return r && r.name === name && st && !/Running/.test(st.textContent);
    },
    c.name,
    { timeout: 60000 },
  );
  return { context, page };
}

/** Record every `mc.done` the store goes through, from now on. */
function recordProgress(page) {
  return page.evaluate(() => {
    const store = window.pkflutterPage.store;
    window.mcSeen = [];
    store.subscribe(() => {
      const mc = store.state.mc;
      const seen = window.mcSeen;
      if (mc && (!seen.length || seen[seen.length - 1] !== mc.done)) seen.push(mc.done);
    });
  });
}

const mcDone = (page, timeout = 120000) =>
  page.waitForFunction(
    () => {
      const mc = window.pkflutterPage.store.state.mc;
      return mc && !mc.running && (mc.summary || mc.error);
    },
    null,
    { timeout },
  );

test(
  "Monte Carlo in the page: progress, and the numbers of the package under Node",
  { timeout: 10 * 60 * 1000 },
  async () => {
    const { context, page } = await open(withBlock);
    const workers = await page.evaluate(() => navigator.hardwareConcurrency);
    // the CoV fields show the case's block, bound to its JSON pointers
    assert.equal(await page.inputValue('[data-testid="mc-samples"]'), String(SAMPLES));
    assert.equal(await page.inputValue('[data-testid="mc-seed"]'), "7");
    assert.equal(await page.getAttribute('[data-testid="mc-damping_cov"]', "data-path"), "/uncertainty/damping_cov");
    // the main run is deterministic: the block is not part of it
    assert.equal(await page.evaluate(() => window.pkflutterPage.store.state.result.uncertainty), undefined);

    await recordProgress(page);
    await page.click('[data-testid="mc-run"]');
    await mcDone(page);
    const mc = await page.evaluate(() => window.pkflutterPage.store.state.mc);
    assert.equal(mc.error, null, `the run failed: ${mc.error}`);
    assert.equal(mc.workers, workers, "one worker per logical core");
    const seen = await page.evaluate(() => window.mcSeen);
    assert.equal(seen[seen.length - 1], SAMPLES, `progress ends at every sample: ${seen}`);
    assert.ok(
      seen.some((d) => d > 0 && d < SAMPLES),
      `progress went through intermediate counts: ${seen}`,
    );
    for (let i = 1; i < seen.length; i++) assert.ok(seen[i] > seen[i - 1], `progress only grows: ${seen}`);

    // the same case and seed in Node: analyze's own Monte Carlo, and the samples one by one
    const expected = node.analyze(withBlock).uncertainty;
    assert.deepEqual(mc.summary, expected.monte_carlo, "the page's summary is the package's, bit for bit");
    assert.deepEqual(mc.fosm, expected.fosm, "the first-order estimate is the package's");
    assert.deepEqual(mc.samples, node.uncertaintySamples(withBlock, 0, SAMPLES).samples, "every sample");
    const plain = node.analyze(deterministic);
    assert.equal(mc.flutterSpeed, plain.flutter.velocity_m_s, "the deterministic U_f");
    assert.equal(mc.designSpeed, 70);
    assert.equal(typeof mc.summary.p_below_design, "number");

    // what the card shows is those numbers
    const text = (id) => page.textContent(`[data-testid="${id}"]`);
    const m = expected.monte_carlo;
    assert.match(await text("mc-count"), new RegExp(`^${SAMPLES} \\(seed 7;`));
    assert.ok((await text("mc-mean")).includes(`${m.mean_m_s.toFixed(2)} m/s ± ${m.std_m_s.toFixed(2)}`));
    const q = await text("mc-quantiles");
    for (const k of ["p05", "p50", "p95"]) assert.ok(q.includes(m.quantiles[k].toFixed(2)), `${k} in ${q}`);
    assert.ok((await text("mc-p-below")).includes(String(Number(m.p_below_design.toPrecision(4)))));
    assert.ok((await text("mc-deterministic")).includes(plain.flutter.velocity_m_s.toFixed(2)));
    // approximations are said where the numbers are
    assert.match(await page.textContent("#uncertainty-card"), /sampling error/);
    assert.match(await page.textContent("#uncertainty-card"), /first order/);
    // the histogram: one bar per bin with the core's counts, the two marks
    const bars = await page.$$eval('[data-chart="uncertainty-histogram"] rect[data-count]', (r) =>
      r.map((x) => Number(x.getAttribute("data-count"))),
    );
    assert.deepEqual(bars, m.histogram.counts);
    const marks = await page.$$eval('[data-chart="uncertainty-histogram"] [data-mark]', (g) =>
      g.map((x) => x.getAttribute("data-mark")),
    );
    assert.equal(marks.length, 2, `deterministic U_f and design speed marked: ${marks}`);

    // exports
    const json = JSON.parse((await download(page, '[data-testid="export-mc-json"]')).data.toString());
    assert.deepEqual(json.uncertainty.monte_carlo, m);
    const samplesText = (await download(page, '[data-testid="export-mc-samples"]')).data.toString();
    const samplesCsv = node.uncertaintySamplesCsv(node.uncertaintySamples(withBlock, 0, SAMPLES).samples);
    assert.equal(samplesText, samplesCsv, "the samples CSV is the package's, byte for byte");
    const csv = samplesText.trim().split("\n");
    assert.equal(csv[0], "sample,outcome,velocity_m_s");
    assert.equal(csv.length, SAMPLES + 1);
    const first = mc.samples[0];
    assert.equal(csv[1], `0,${first.outcome},${first.velocity_m_s ?? ""}`);
    const histText = (await download(page, '[data-testid="export-mc-histogram"]')).data.toString();
    assert.equal(histText, node.uncertaintyHistogramCsv(m), "the histogram CSV is the package's, byte for byte");
    const hist = histText.trim().split("\n");
    assert.equal(hist[0], "bin_low_m_s,bin_high_m_s,count");
    assert.equal(hist.length, m.histogram.counts.length + 1);
    const png = await download(page, '[data-testid="png-uncertainty-histogram"]');
    assert.equal(png.data.subarray(1, 4).toString(), "PNG");
    assert.ok(png.data.length > 2000, "a PNG with a picture in it");
    const svg = (await download(page, '[data-testid="svg-uncertainty-histogram"]')).data.toString();
    assert.match(svg, /^<\?xml/);
    assert.match(svg, /<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);

    // an edit makes the run stale, undo makes it current again
    await page.fill('[data-testid="mc-seed"]', "8");
    await page.press('[data-testid="mc-seed"]', "Enter");
    await page.waitForSelector(".mc-result.stale");
    // the analysis leaves the block out: its result is not stale
    assert.equal(await page.evaluate(() => window.pkflutterPage.store.resultIsStale()), false);
    assert.equal((await page.textContent("#result-note")).trim(), "");
    assert.equal(await page.evaluate(() => JSON.parse(window.pkflutterPage.store.state.caseText).uncertainty.seed), 8);
    await page.click('[data-testid="undo"]');
    await page.waitForSelector(".mc-result:not(.stale)");

    // the printed report holds the card with its chart and numbers, not its buttons
    await page.emulateMedia({ media: "print" });
    assert.ok(await page.isVisible('[data-chart="uncertainty-histogram"] svg'));
    assert.ok(await page.isVisible('[data-testid="mc-quantiles"]'));
    assert.ok(!(await page.isVisible('[data-testid="mc-run"]')));
    await page.pdf({ path: path.join(artifacts, "uncertainty-report.pdf") }).catch(() => {});
    await page.emulateMedia({ media: "screen" });
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

test(
  "Cancel stops a Monte Carlo run, keeps the samples done as a partial summary, and leaves the page usable",
  { timeout: 10 * 60 * 1000 },
  async () => {
    const big = { ...withBlock, uncertainty: { ...withBlock.uncertainty, samples: 20000 } };
    const { context, page } = await open(big);
    await page.click('[data-testid="mc-run"]');
    await page.waitForFunction(() => {
      const mc = window.pkflutterPage.store.state.mc;
      return mc && mc.running && mc.done >= 500;
    });
    assert.ok(await page.isVisible('[data-testid="mc-progress"]'));
    await page.click('[data-testid="mc-cancel"]');
    const mc = await page.evaluate(() => window.pkflutterPage.store.state.mc);
    assert.equal(mc.running, false);
    assert.equal(mc.cancelled, true);
    assert.ok(mc.done < 20000, `cancelled before the end (${mc.done})`);
    assert.match(await page.textContent('[data-testid="mc-progress-text"]'), /cancelled/);
    // the samples done are kept: the core's summary of samples 0 .. N-1, marked partial
    await page.waitForSelector('[data-testid="mc-partial"]', { timeout: 60000 });
    const kept = await page.evaluate(() => window.pkflutterPage.store.state.mc);
    const n = kept.summary.samples;
    assert.ok(n > 0 && n <= mc.done, `${n} samples kept of ${mc.done} done`);
    assert.equal(kept.samples.length, n);
    assert.deepEqual(kept.summary, node.uncertaintySummary(big, node.uncertaintySamples(big, 0, n).samples));
    assert.match(await page.textContent('[data-testid="mc-partial"]'), new RegExp(`samples 0 to ${n - 1}`));
    assert.ok(await page.isDisabled('[data-testid="mc-cancel"]'));
    // no chunk of the cancelled run arrives later
    const done = mc.done;
    await page.waitForTimeout(1500);
    assert.equal(await page.evaluate(() => window.pkflutterPage.store.state.mc.done), done);
    // the analysis still runs, and so does a smaller Monte Carlo run
    await page.click('[data-testid="run"]');
    await page.waitForFunction(() => /Done/.test(document.querySelector('[data-testid="status"]').textContent));
    await page.fill('[data-testid="mc-samples"]', "40");
    await page.press('[data-testid="mc-samples"]', "Enter");
    await page.click('[data-testid="mc-run"]');
    await mcDone(page);
    const again = await page.evaluate(() => window.pkflutterPage.store.state.mc);
    const small = { ...big, uncertainty: { ...big.uncertainty, samples: 40 } };
    assert.deepEqual(again.summary, node.analyze(small).uncertainty.monte_carlo);
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

test(
  "the tornado of elasticities: the core's numbers, links to the fields, exports",
  { timeout: 10 * 60 * 1000 },
  async () => {
    const { context, page } = await open(example);
    const sens = await page.evaluate(() => window.pkflutterPage.store.state.result.sensitivity);
    assert.ok(sens && Array.isArray(sens.inputs) && sens.inputs.length, "the run's result has the sensitivities");
    assert.deepEqual(sens, node.sensitivity(example).sensitivity, "the package's sensitivities under Node");
    const rows = await page.$$eval('[data-testid="sensitivity-link"]', (b) =>
      b.map((x) => x.getAttribute("data-target")),
    );
    const all = [...sens.inputs.map((x) => [x.path, x.elasticity]), ...sens.curves.map((x) => [null, x.elasticity])];
    all.sort((a, b) => Math.abs(b[1]) - Math.abs(a[1]));
    assert.equal(rows.length, Math.min(12, all.length));
    const bars = await page.$$eval('[data-chart="tornado"] [data-bar]', (g) => g.length);
    assert.equal(bars, rows.length);
    // each input's link focuses the input with its path
    const inputs = rows.filter((p) => !p.includes("/table/") && sens.inputs.some((x) => x.path === p));
    assert.ok(inputs.length, "some inputs among the largest");
    for (const p of inputs) {
      await page.click(`[data-testid="sensitivity-link"][data-target="${p}"]`);
      const focused = await page.evaluate(() => document.activeElement && document.activeElement.dataset.path);
      assert.equal(focused, p, `the link of ${p} focuses its field`);
    }
    // exports
    const csvText = (await download(page, '[data-testid="export-sensitivity-csv"]')).data.toString();
    assert.equal(csvText, node.sensitivityCsv(node.sensitivity(example)), "the package's CSV, byte for byte");
    const csv = csvText.trim().split("\n");
    assert.equal(csv[0], "kind,path,set,derivative,value,d_velocity_m_s,d_frequency_hz,elasticity");
    assert.equal(csv.length, 1 + sens.inputs.length + sens.curves.length);
    const json = JSON.parse((await download(page, '[data-testid="export-sensitivity-json"]')).data.toString());
    assert.deepEqual(json.sensitivity, sens);
    const png = await download(page, '[data-testid="png-tornado"]');
    assert.equal(png.data.subarray(1, 4).toString(), "PNG");
    assert.match((await download(page, '[data-testid="svg-tornado"]')).data.toString(), /<svg/);
    await page.emulateMedia({ media: "print" });
    assert.ok(await page.isVisible('[data-chart="tornado"] svg'));
    await page.emulateMedia({ media: "screen" });
    await page.screenshot({ path: path.join(artifacts, "sensitivity.png"), fullPage: true });
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

/**
 * Every row's link, with every row shown: an input's focuses the field of
 * its path, a curve's a field of its set (the column's first cell in a table).
 */
async function links(page, c) {
  if (await page.$('[data-testid="sensitivity-all"]')) await page.click('[data-testid="sensitivity-all"]');
  const sens = await page.evaluate(() => window.pkflutterPage.store.state.result.sensitivity);
  const targets = await page.$$eval('[data-testid="sensitivity-link"]', (b) => b.map((x) => x.dataset.target));
  assert.equal(targets.length, sens.inputs.length + sens.curves.length, `${c.name}: every row shown`);
  for (const [i, p] of targets.entries()) {
    await page.locator('[data-testid="sensitivity-link"]').nth(i).click();
    // the focused element's path, or that of the nearest element around it with one (a set's name field)
    const focused = await page.evaluate(() => {
      const el = document.activeElement && document.activeElement.closest("[data-path]");
      return el ? el.getAttribute("data-path") : null;
    });
    const input = sens.inputs.find((x) => x.path === p);
    if (input) assert.equal(focused, p, `${c.name}: the link of ${p} focuses its field`);
    else {
      const set = /^\/derivatives\/[^/]+/.exec(p);
      assert.ok(set && focused && focused.startsWith(set[0]), `${c.name}: the link ${p} focuses ${focused}`);
      if (p.includes("/table/")) assert.equal(focused, p, `${c.name}: a table curve's link focuses its first cell`);
    }
  }
}

test("every example's sensitivity links go to their fields", { timeout: 10 * 60 * 1000 }, async () => {
  for (const file of fs.readdirSync(path.join(root, "examples")).filter((f) => f.endsWith(".json"))) {
    const c = JSON.parse(fs.readFileSync(path.join(root, "examples", file), "utf8"));
    const { context, page } = await open(c);
    await links(page, c);
    assert.deepEqual(page.errors, [], file);
    await context.close();
  }
});
