// Shared by the browser tests (tests/browser/*.test.mjs): the page started
// with scripts/start.sh on a free port (which builds pkg/ first when it is
// missing or older than src/; PKFLUTTER_SKIP_BUILD=1 uses it as it is),
// Debian's chromium through playwright-core (CHROMIUM overrides
// /usr/bin/chromium), pages that record their errors and every URL they ask
// for, the command-line program, and downloads into test-artifacts/browser/.

import { spawn, execFile } from "node:child_process";
import { promisify } from "node:util";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { before, after } from "node:test";
import { chromium } from "playwright-core";

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
export const artifacts = path.join(root, "test-artifacts", "browser");
fs.mkdirSync(artifacts, { recursive: true });

/** Headless, and quiet on a machine without a network (docs/toolchain.md). */
const ARGS = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

const run = promisify(execFile);

/** The command-line program of the same source. @param {string[]} args */
export function cli(args) {
  return run("cargo", ["run", "--release", "-q", "--", ...args], {
    cwd: root,
    maxBuffer: 64 << 20,
    timeout: 20 * 60 * 1000,
  });
}

/** Start scripts/start.sh on a free port; resolves with the page's URL. */
function startServer() {
  const server = spawn("sh", [path.join(root, "scripts", "start.sh")], {
    cwd: root,
    env: { ...process.env, PORT: "0" },
    stdio: ["ignore", "pipe", "pipe"],
  });
  let stderr = "";
  server.stderr.on("data", (d) => {
    stderr += d;
  });
  const base = new Promise((resolve, reject) => {
    let out = "";
    const timer = setTimeout(() => reject(new Error(`server did not start within 15 min:\n${stderr}`)), 15 * 60 * 1000);
    server.stdout.on("data", (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve(m[0]);
      }
    });
    server.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`start.sh exited with ${code}:\n${stderr}`));
    });
  });
  return { server, base };
}

/**
 * The page served and a browser. `url`: test a page already served instead
 * (for debugging). Call `stop()` in `after`.
 * @param {{url?: string}} [opts]
 */
export async function startPage({ url } = {}) {
  const started = url ? null : startServer();
  const base = url || (await started.base);
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args: ARGS });
  const stop = async () => {
    await browser.close();
    if (started && started.server.exitCode === null) started.server.kill("SIGTERM");
  };
  return { base, browser, stop };
}

/**
 * The before/after pair every page test needs: `before` serves the page and
 * starts the browser (16 min: start.sh may build pkg/ first), `after` stops
 * both. The returned object's `base` and `browser` are set once `before` has
 * run. `alongside`: started at the same time (e.g. the command-line result).
 * @param {{url?: string, alongside?: () => void}} [opts]
 * @returns {{base: string, browser: import("playwright-core").Browser}}
 */
export function servePage({ url, alongside } = {}) {
  const served = /** @type {{base: string, browser: any}} */ ({ base: "", browser: null });
  /** @type {(() => Promise<void>) | undefined} */
  let stop;
  before(
    async () => {
      if (alongside) alongside();
      const started = await startPage({ url });
      served.base = started.base;
      served.browser = started.browser;
      stop = started.stop;
    },
    { timeout: 16 * 60 * 1000 },
  );
  after(async () => {
    if (stop) await stop();
  });
  return served;
}

/**
 * A new context and page; `page.errors` collects uncaught errors and console
 * errors, `requests` (if given) every URL asked for.
 * @param {import("playwright-core").Browser} browser
 * @param {{requests?: string[]} & Record<string, unknown>} [opts]
 */
export async function newPage(browser, { requests, ...opts } = {}) {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, acceptDownloads: true, ...opts });
  if (requests) context.on("request", (r) => requests.push(r.url()));
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.errors = errors;
  return { context, page };
}

/** Click `selector` and save the download it starts. */
export async function download(page, selector) {
  const [d] = await Promise.all([page.waitForEvent("download"), page.click(selector)]);
  const file = path.join(artifacts, d.suggestedFilename());
  await d.saveAs(file);
  return { name: d.suggestedFilename(), data: fs.readFileSync(file) };
}
