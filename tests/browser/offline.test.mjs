// The page as an offline app (www/sw.js, www/offline.js, scripts/offline.mjs):
// after one visit it loads and computes with the network off, Chromium finds
// it installable, and a newer version of the page is offered, not forced.
// The page is served from a copy of www/ (prepared by start.sh), so that the
// "newer version" written here touches no other test's files.

import { test, after } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { chromium } from "playwright-core";
import { root, servePage } from "./harness.mjs";

// prepares www/ (start.sh); this test serves its own copy, in a browser of its own
servePage();

/**
 * A browser profile on disk: Chromium does not install apps from an incognito
 * profile (what a new context is), so the installability check needs a real one.
 */
async function persistentBrowser() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "pkflutter-profile-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"],
    viewport: { width: 1440, height: 900 },
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  return { context, page, errors };
}

/** A copy of the prepared www/ served by scripts/serve.mjs: {base, dir, stop}. */
async function serveCopy() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "pkflutter-offline-"));
  fs.cpSync(path.join(root, "www"), dir, { recursive: true });
  const server = spawn("node", [path.join(root, "scripts", "serve.mjs"), "--root", dir], {
    env: { ...process.env, PORT: "0" },
    stdio: ["ignore", "pipe", "inherit"],
  });
  const base = await new Promise((resolve, reject) => {
    let out = "";
    server.stdout.on("data", (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(out);
      if (m) resolve(m[0]);
    });
    server.on("exit", (code) => reject(new Error(`serve.mjs exited with ${code}`)));
  });
  return { base, dir, stop: () => server.kill("SIGTERM") };
}

/** The flutter speed shown once a run is done (the page runs its case on load). */
async function waitResult(page, timeout = 30000) {
  await page.waitForFunction(
    () => {
      const el = document.querySelector('[data-testid="flutter-velocity"]');
      const st = document.querySelector('[data-testid="status"]');
      return el && /m\/s/.test(el.textContent ?? "") && st && /Done/.test(st.textContent ?? "");
    },
    null,
    { timeout },
  );
  return page.textContent('[data-testid="flutter-velocity"]');
}

let copy;
after(() => copy?.stop());

test(
  "after one visit the page loads and computes offline, is installable, and offers a newer version",
  { timeout: 180000 },
  async () => {
    copy = await serveCopy();
    const { context, page, errors } = await persistentBrowser();
    await page.goto(copy.base);
    const online = await waitResult(page);
    // the service worker has cached every file and controls the page
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 60000 });
    const cached = await page.evaluate(async () => {
      const keys = await caches.keys();
      const cache = await caches.open(keys.find((k) => k.startsWith("pkflutter-")) ?? "");
      return (await cache.keys()).map((r) => new URL(r.url).pathname);
    });
    for (const f of ["/", "/index.html", "/app.js", "/examples/index.json", "/manifest.webmanifest"])
      assert.ok(cached.includes(f), `${f} is not cached: ${cached.join(" ")}`);
    assert.ok(
      cached.some((f) => f.endsWith(".wasm")),
      "no .wasm cached",
    );
    const cdp = await context.newCDPSession(page);
    const { installabilityErrors } = await cdp.send("Page.getInstallabilityErrors");
    assert.deepEqual(installabilityErrors, [], JSON.stringify(installabilityErrors));

    // offline: reload, compute the page's case, then open another example and compute it
    await context.setOffline(true);
    await page.reload();
    assert.equal(await waitResult(page), online);
    await page.selectOption('[data-testid="example-select"]', "table3-box-luling.json");
    await page.click('[data-testid="example-load"]');
    await page
      .waitForFunction(
        (before) => {
          const el = document.querySelector('[data-testid="flutter-velocity"]');
          const st = document.querySelector('[data-testid="status"]');
          return el && el.textContent !== before && /Done/.test(st?.textContent ?? "");
        },
        online,
        { timeout: 30000 },
      )
      .catch(async (e) => {
        const shown = await page.evaluate(() =>
          ["status", "flutter-velocity", "error"].map(
            (id) => `${id}: ${document.querySelector(`[data-testid="${id}"]`)?.textContent}`,
          ),
        );
        throw new Error(`${e.message}; the page shows ${shown.join(" | ")}; errors ${errors.join(" | ")}`);
      });
    assert.deepEqual(errors, []);
    await context.setOffline(false);

    // a newer version: another offline-files.js (as a redeployment writes); it installs beside
    // the running one, the page says so and switches only when asked
    const list = path.join(copy.dir, "offline-files.js");
    fs.writeFileSync(list, fs.readFileSync(list, "utf8").replace(/"version": "([0-9a-f]+)"/, '"version": "newer$1"'));
    await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.update());
    await page.waitForSelector('[data-testid="update"]', { timeout: 60000 });
    assert.match(await page.textContent('[data-testid="update"]'), /newer version/);
    await Promise.all([page.waitForEvent("load", { timeout: 60000 }), page.click('[data-testid="update"] button')]);
    await waitResult(page);
    assert.equal(await page.$('[data-testid="update"]'), null);
    const names = await page.evaluate(() => caches.keys());
    assert.ok(names.length === 1 && names[0].startsWith("pkflutter-newer"), names.join(" "));
    await context.close();
  },
);
