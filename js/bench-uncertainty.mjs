// Monte Carlo timing in Node (BENCHMARKS.md, "Monte Carlo"): 1000 samples of
// examples/flat-plate-section.json (default CoVs) through the built package
// (pkg-node/): on this thread, then split over a pool of 1 and 2 workers
// ("pkflutter/worker", worker_threads), each chunk one uncertaintySamples
// call, summarized by uncertaintySummary. Wall time (the pool runs on other
// threads), median of 5 runs after one warm-up run. Checks on the way that
// every split gives the summary analyze gives, bit for bit.
//   npm run build && node js/bench-uncertainty.mjs
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";
import { cpus } from "node:os";

const root = fileURLToPath(new URL("..", import.meta.url));
const require = createRequire(import.meta.url);
const pk = require("./node.cjs");
const { createPool } = await import("./worker-node.mjs");

const SAMPLES = 1000;
const RUNS = 5;
const base = JSON.parse(readFileSync(`${root}examples/flat-plate-section.json`, "utf8"));
const kase = { ...base, uncertainty: { samples: SAMPLES } };

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

async function time(run) {
  await run();
  const ms = [];
  for (let i = 0; i < RUNS; i++) {
    const t = performance.now();
    await run();
    ms.push(performance.now() - t);
  }
  return median(ms);
}

const reference = JSON.stringify(pk.analyze(kase).uncertainty.monte_carlo);
const check = (summary, what) => {
  if (JSON.stringify(summary) !== reference) throw new Error(`${what}: the summary differs from analyze's`);
};

const single = await time(() => {
  const s = pk.uncertaintySamples(kase, 0, SAMPLES).samples;
  check(pk.uncertaintySummary(kase, s), "one thread");
});
console.log(`1000 samples, this thread:          ${single.toFixed(0)} ms`);

const results = { single_thread_ms: single };
for (const size of [1, 2]) {
  const pool = createPool({ size });
  // chunks of 125: enough to keep every worker busy, few enough that
  // the per-call JSON is not what is timed
  const chunks = Array.from({ length: SAMPLES / 125 }, (_, i) => [i * 125, 125]);
  const ms = await time(async () => {
    const parts = await Promise.all(chunks.map(([s, n]) => pool.call("uncertaintySamples", [kase, s, n])));
    check(
      pk.uncertaintySummary(
        kase,
        parts.flatMap((p) => p.samples),
      ),
      `pool of ${size}`,
    );
  });
  pool.terminate();
  results[`pool_${size}_ms`] = ms;
  console.log(`1000 samples, pool of ${size} worker${size > 1 ? "s" : " "}:   ${ms.toFixed(0)} ms`);
}
const efficiency = results.pool_1_ms / (2 * results.pool_2_ms);
console.log(
  `scaling efficiency 1 → 2 workers:   ${efficiency.toFixed(2)} (target ≥ 0.8); target 1000 samples ≤ 2000 ms`,
);
console.log(`machine: ${cpus()[0]?.model}, ${cpus().length} CPUs, Node ${process.version}`);
