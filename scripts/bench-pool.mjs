// Scaling of the package's worker pool (createPool, js/worker-node.mjs) from
// 1 to 2 workers on independent analyses of benchmark (a): N analyses of
// target/bench-cases/a-luling-profile.json submitted at once, wall time until
// the last result, median of R rounds after one warm-up call per worker.
// Every result must be the same JSON text as the first one of 1 worker.
//   npm run build && cargo bench --bench flutter -- --write-cases
//   node scripts/bench-pool.mjs [N=40] [R=5]
// Prints a Markdown table: workers, median ms, analyses per s, efficiency
// t1 / (workers · t_workers).
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { performance } from "node:perf_hooks";
import { createPool } from "../js/worker-node.mjs";

const root = fileURLToPath(new URL("..", import.meta.url));
const n = Number(process.argv[2] ?? 40);
const rounds = Number(process.argv[3] ?? 5);
const text = readFileSync(`${root}target/bench-cases/a-luling-profile.json`, "utf8");
const caseA = JSON.parse(text);

let reference;
const rows = [];
for (const size of [1, 2]) {
  const pool = createPool({ size });
  await Promise.all(Array.from({ length: size }, () => pool.analyze(caseA)));
  const times = [];
  for (let r = 0; r < rounds; r++) {
    const t0 = performance.now();
    const results = await Promise.all(Array.from({ length: n }, () => pool.analyze(caseA)));
    times.push(performance.now() - t0);
    for (const res of results) {
      const s = JSON.stringify(res);
      reference ??= s;
      if (s !== reference) throw new Error(`a result on ${size} workers differs from the first`);
    }
  }
  pool.terminate();
  times.sort((a, b) => a - b);
  rows.push({ size, median: times[Math.floor(times.length / 2)], min: times[0] });
}
console.log(`| workers | median ms (${n} analyses) | fastest ms | analyses/s | efficiency |`);
console.log("|---:|---:|---:|---:|---:|");
for (const { size, median, min } of rows) {
  const eff = rows[0].median / (size * median);
  console.log(
    `| ${size} | ${median.toFixed(1)} | ${min.toFixed(1)} | ${((1000 * n) / median).toFixed(1)} | ${eff.toFixed(2)} |`,
  );
}
console.log(`every result identical to the first (${n * rounds * 2} results compared)`);
