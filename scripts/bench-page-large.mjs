// A large case in the page (BENCHMARKS.md, "Large model"): the 20 000-member,
// 24-mode frame of tests/browser/large-case.mjs (the twin of
// `cargo bench --bench flutter -- --large`, 17 MB of JSON) opened as a file in
// headless chromium, each run in a fresh context. Measured in the page: the time from
// the file's handler to the result shown, every chart drawn (reading,
// checking, the analysis with sensitivities, all in workers), and the main
// thread's long tasks (PerformanceObserver "longtask": every task over 50 ms)
// from the file's arrival to the result: their count, the longest and their
// sum, which is what the page spends frozen (the first example's flutter-mode
// animation is paused first: its frames are not the case's). Median of 3 runs
// (RUNS=n to change). The clock starts at the file input's change event, so a
// page served elsewhere (PKFLUTTER_PAGE_URL, e.g. an older www/ served with
// scripts/serve.mjs --root) is measured the same way.
//   npm run build && PKFLUTTER_SKIP_BUILD=1 node scripts/bench-page-large.mjs
import os from "node:os";
import { newPage, startPage } from "../tests/browser/harness.mjs";
import * as node from "../js/node.mjs";
import { largeFrame } from "../tests/browser/large-case.mjs";

const RUNS = Number(process.env.RUNS || 3);
const c = largeFrame(node);
const buffer = Buffer.from(JSON.stringify(c), "utf8");

const { base, browser, stop } = await startPage({ url: process.env.PKFLUTTER_PAGE_URL });
try {
  const rows = [];
  for (let run = 0; run < RUNS; run++) {
    const { context, page } = await newPage(browser);
    await page.addInitScript(() => {
      const w = /** @type {any} */ (globalThis);
      w.__long = [];
      w.__t0 = null;
      globalThis.document.addEventListener(
        "change",
        (e) => {
          if (e.target && /** @type {any} */ (e.target).type === "file" && w.__t0 === null) w.__t0 = performance.now();
        },
        true,
      );
      new PerformanceObserver((l) => {
        for (const e of l.getEntries()) w.__long.push([e.startTime, e.duration]);
      }).observe({ type: "longtask", buffered: true });
    });
    await page.goto(base);
    await page.waitForFunction(() => {
      const s = globalThis.pkflutterPage && globalThis.pkflutterPage.store.state;
      return s && s.result && !s.running;
    });
    // the flutter-mode animation of the first example would draw (and count) its frames all along
    if ((await page.getAttribute('[data-testid="mechanism-play"]', "aria-pressed")) === "true")
      await page.click('[data-testid="mechanism-play"]');
    await page.evaluate(() => {
      const w = /** @type {any} */ (globalThis);
      const store = w.pkflutterPage.store;
      w.__t1 = null;
      store.subscribe(() => {
        const s = store.state;
        if (w.__t0 !== null && w.__t1 === null && s.result && /^large frame/.test(s.result.name) && !s.running)
          // after the result's render and the last chart drawn (ui/chart.js draws them a few per frame)
          globalThis.requestAnimationFrame(function done() {
            if (w.pkflutterPage.chartsWaiting?.()) globalThis.requestAnimationFrame(done);
            else setTimeout(() => (w.__t1 = performance.now()));
          });
      });
    });
    await page.setInputFiles('[data-testid="import-file"]', {
      name: "large.json",
      mimeType: "application/json",
      buffer,
    });
    await page.waitForFunction(() => /** @type {any} */ (globalThis).__t1 !== null, null, {
      timeout: 20 * 60 * 1000,
      polling: 250,
    });
    const r = await page.evaluate(() => {
      const w = /** @type {any} */ (globalThis);
      const during = w.__long.filter(([t]) => t >= w.__t0 && t <= w.__t1).map(([, d]) => d);
      return {
        seconds: (w.__t1 - w.__t0) / 1000,
        count: during.length,
        longest: Math.max(0, ...during),
        sum: during.reduce((a, b) => a + b, 0),
      };
    });
    rows.push(r);
    console.log(
      `run ${run + 1}: ${r.seconds.toFixed(2)} s to the result; main-thread long tasks: ${r.count}, longest ${r.longest.toFixed(0)} ms, sum ${r.sum.toFixed(0)} ms`,
    );
    await context.close();
  }
  const median = (/** @type {number[]} */ v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  console.log(
    `median of ${RUNS}: ${median(rows.map((r) => r.seconds)).toFixed(2)} s to the result; longest main-thread task ${median(rows.map((r) => r.longest)).toFixed(0)} ms; long tasks in all ${median(rows.map((r) => r.sum)).toFixed(0)} ms`,
  );
  console.log(
    `case: ${(buffer.length / 1e6).toFixed(1)} MB; machine: ${os.cpus().length} × ${os.cpus()[0]?.model ?? "cpu"}, load ${os.loadavg()[0].toFixed(1)}, chromium ${browser.version()}`,
  );
} finally {
  await stop();
}
