// The browser entry and the worker pool in a real browser (Debian's
// chromium through playwright-core; skipped when it is missing), under the
// page's Content-Security-Policy, loaded from a copy of the package in its
// layout as the page keeps it (www/pkflutter/js/, www/pkflutter/pkg/): module
// Web Workers find the glue by relative paths, results equal the Node
// entry's whatever the pool size, abort and errors work, nothing violates
// the CSP and no request leaves the origin.
import assert from "node:assert/strict";
import { existsSync, readFileSync } from "node:fs";
import { createServer } from "node:http";
import { extname, join, normalize } from "node:path";
import { after, before, test } from "node:test";
import { pk, readCase, root, slowCase, smallCase } from "./helpers.mjs";

const chromiumPath = process.env.CHROMIUM || "/usr/bin/chromium";
const skip = !existsSync(chromiumPath) && `no chromium at ${chromiumPath}`;
const CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; connect-src 'self'; worker-src 'self'";
const TYPES = {
  ".html": "text/html",
  ".mjs": "text/javascript",
  ".js": "text/javascript",
  ".wasm": "application/wasm",
};

let server, browser, page, origin;
const requests = [];
const problems = [];

function file(url) {
  const p = normalize(decodeURIComponent(new URL(url, "http://x").pathname));
  if (p.startsWith("/pkflutter/js/") || p.startsWith("/pkflutter/pkg/"))
    return join(root, p.slice("/pkflutter/".length));
  return join(root, "tests", "js", "browser-page", p === "/" ? "index.html" : p);
}

before(async () => {
  if (skip) return;
  server = createServer((req, res) => {
    if (req.url === "/favicon.ico") {
      res.writeHead(204).end();
      return;
    }
    const f = file(req.url);
    if (!f.startsWith(root) || !existsSync(f)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      "content-type": TYPES[extname(f)] ?? "application/octet-stream",
      "content-security-policy": CSP,
    });
    res.end(readFileSync(f));
  });
  await new Promise((r) => server.listen(0, "127.0.0.1", r));
  origin = `http://127.0.0.1:${server.address().port}`;
  const { chromium } = await import("playwright-core");
  browser = await chromium.launch({ executablePath: chromiumPath, args: ["--no-sandbox", "--headless=new"] });
  page = await browser.newPage();
  page.on("request", (r) => requests.push(r.url()));
  page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
  page.on("pageerror", (e) => problems.push(e.message));
  await page.goto(`${origin}/`);
  await page.evaluate(() => window.pkflutterPage);
});

after(async () => {
  await browser?.close();
  server?.close();
});

test("the browser entry computes what the Node entry does", { skip }, async () => {
  const c = smallCase();
  const got = await page.evaluate(async (c) => {
    const { pk } = await window.pkflutterPage;
    return { result: pk.analyze(c), version: pk.version(), csv: pk.curvesCsv(pk.analyze(JSON.stringify(c))) };
  }, c);
  assert.deepEqual(got.result, pk.analyze(c));
  assert.equal(got.version, pk.version());
  assert.equal(got.csv, pk.curvesCsv(pk.analyze(c)));
});

test("module-worker pools of size 1 and 2 give the synchronous results; abort; errors", { skip }, async () => {
  const cases = [
    smallCase(),
    readCase("tests/js/cases/frame-profile.json"),
    readCase("tests/js/cases/modal-segments-stages.json"),
  ];
  const got = await page.evaluate(
    async ([cases, slow]) => {
      const { pk, createPool, PkflutterError } = await window.pkflutterPage;
      const one = createPool({ size: 1 });
      const two = createPool({ size: 2 });
      const sync = cases.map((c) => pk.analyze(c));
      const [a, b] = await Promise.all([one, two].map((p) => Promise.all(cases.map((c) => p.analyze(c)))));
      const same = JSON.stringify(a) === JSON.stringify(sync) && JSON.stringify(b) === JSON.stringify(sync);
      // abort a running call: its worker is replaced and the pool goes on
      const controller = new AbortController();
      const running = one.analyze(slow, { signal: controller.signal }).catch((e) => e);
      setTimeout(() => controller.abort(), 50);
      const aborted = await running;
      const after = await one.analyze(cases[0]);
      // errors: from the core in the worker, and from the serializer here
      const coreError = await two.analyze({ ...cases[0], wind: { u_min: 80, u_max: 1, u_step: 1 } }).catch((e) => e);
      const jsError = await two.analyze({ ...cases[0], deck_width: NaN }).catch((e) => e);
      one.terminate();
      two.terminate();
      const info = (e) => ({
        pk: e instanceof PkflutterError,
        name: e.name,
        code: e.code,
        path: e.path,
        n: e.problems?.length,
      });
      return {
        same,
        aborted: { name: aborted.name, isDomException: aborted instanceof DOMException },
        after: after.flutter,
        coreError: info(coreError),
        jsError: info(jsError),
      };
    },
    [cases, slowCase()],
  );
  assert.equal(got.same, true, "results equal across pool sizes and the synchronous call");
  assert.deepEqual(got.aborted, { name: "AbortError", isDomException: true });
  assert.deepEqual(got.after, pk.analyze(cases[0]).flutter);
  assert.equal(got.coreError.pk, true);
  assert.equal(got.coreError.code, "invalid_input");
  assert.ok(got.coreError.n >= 1);
  assert.deepEqual(got.jsError, { pk: true, name: "PkflutterError", code: "invalid_input", path: "/deck_width", n: 1 });
});

test("a pool can share one compiled module with its workers (the wasm option)", { skip }, async () => {
  const c = smallCase();
  const got = await page.evaluate(async (c) => {
    const { createPool } = await window.pkflutterPage;
    const wasm = await WebAssembly.compileStreaming(fetch("./pkflutter/pkg/pkflutter_bg.wasm"));
    const pool = createPool({ size: 2, wasm });
    const r = await Promise.all([pool.analyze(c), pool.call("validate", [c])]);
    pool.terminate();
    return r;
  }, c);
  assert.deepEqual(got, [pk.analyze(c), []]);
});

test("no CSP violation, no console error, no request outside the origin", { skip }, () => {
  assert.deepEqual(problems, []);
  assert.ok(requests.length > 0);
  for (const u of requests) assert.ok(u.startsWith(origin), u);
  assert.ok(
    requests.some((u) => u.endsWith("/pkflutter/js/pool-worker.mjs")),
    "the workers' script was loaded",
  );
});
