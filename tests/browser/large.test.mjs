// Browser test of a large case in the page (www/README.md, "Large cases": a
// frame of 20 000 members and 24 modes loads in the page without freezing the
// main thread): the frame of tests/browser/large-case.mjs (the twin of
// `cargo bench --bench flutter -- --large`, generated here, 17 MB of JSON)
// opened as a file. No timings: the analysis is held in flight by holding
// the pool's message that starts it (an init script wraps
// Worker.prototype.postMessage; js/pool.mjs's {type: "call"} protocol), so
// that "while the analysis runs" is a state, not a duration. Checked: a
// progress indicator with what is under way (reading, checking, analysing);
// the page handles typing and clicks meanwhile; the main thread never parses
// or writes the case's text (JSON.parse and JSON.stringify are watched); the
// result equals the package's under Node for the same case; a reload
// restores the whole case (outline in localStorage, long arrays in
// IndexedDB).

import { test } from "node:test";
import assert from "node:assert/strict";
import { createHash } from "node:crypto";
import * as node from "../../js/node.mjs";
import { createPool } from "../../js/worker-node.mjs";
import { newPage, servePage } from "./harness.mjs";
import { largeFrame } from "./large-case.mjs";

const served = servePage();

/** Before the page's scripts: hold the pool's analysis calls while `__hold`, and watch JSON's sizes. */
function instrument() {
  const w = /** @type {any} */ (window);
  w.__hold = false;
  w.__held = [];
  w.__json = { parse: 0, stringify: 0 };
  const post = Worker.prototype.postMessage;
  Worker.prototype.postMessage = function (m, ...rest) {
    if (w.__hold && m && m.type === "call" && (m.raw === "sensitivityText" || m.raw === "analyzeText")) {
      w.__held.push(() => post.call(this, m, ...rest));
      return;
    }
    return post.call(this, m, ...rest);
  };
  w.__release = () => {
    w.__hold = false;
    for (const go of w.__held.splice(0)) go();
  };
  const parse = JSON.parse;
  JSON.parse = function (text, ...rest) {
    if (typeof text === "string") w.__json.parse = Math.max(w.__json.parse, text.length);
    return parse.call(this, text, ...rest);
  };
  const stringify = JSON.stringify;
  JSON.stringify = function (...args) {
    const out = stringify.apply(this, /** @type {any} */ (args));
    if (typeof out === "string") w.__json.stringify = Math.max(w.__json.stringify, out.length);
    return out;
  };
}

/** In the page: has the case named `name` its result? @param {string} name */
function done(name) {
  const s = window.pkflutterPage && window.pkflutterPage.store.state;
  return !!(s && s.result && s.result.name === name && !s.running && !s.checking);
}

test(
  "a 20 000-member, 24-mode frame opens and runs in workers: progress, a responsive page, the package's result",
  { timeout: 30 * 60 * 1000 },
  async () => {
    const c = largeFrame(node);
    const text = JSON.stringify(c);
    assert.ok(text.length > 10e6, `a large case (${text.length} characters)`);
    // the package's result for the same case, in a Node worker while the page works
    const pool = createPool({ size: 1 });
    const expected = pool.call("sensitivity", [text]);
    expected.catch(() => {});

    const { context, page } = await newPage(served.browser);
    await page.addInitScript(instrument);
    await page.goto(served.base);
    await page.waitForFunction(() => {
      const s = window.pkflutterPage && window.pkflutterPage.store.state;
      return s && s.result && !s.running;
    });
    // every phase the page shows from now on
    await page.evaluate(() => {
      const store = window.pkflutterPage.store;
      window.__phases = [];
      store.subscribe(() => {
        const s = store.state;
        const p = (s.loading || s.busy || { phase: s.checking ? "checking" : "" }).phase;
        if (p && window.__phases[window.__phases.length - 1] !== p) window.__phases.push(p);
      });
      window.__hold = true;
    });

    await page.setInputFiles('[data-testid="import-file"]', {
      name: "large-frame.json",
      mimeType: "application/json",
      buffer: Buffer.from(text, "utf8"),
    });
    // the analysis is in flight: its call waits (held) and the progress bar says so
    await page.waitForFunction(() => window.__held.length === 1, null, { timeout: 20 * 60 * 1000 });
    await page.waitForSelector('[data-testid="run-progress"] progress', { state: "visible" });
    assert.match(await page.textContent('[data-testid="run-phase"]'), /^Analysing/);
    assert.equal(await page.evaluate(() => window.pkflutterPage.store.state.running), true);

    // the page answers meanwhile: typing in the Case JSON (an outline: placeholders for the long arrays)
    assert.ok(await page.isVisible('[data-testid="case-json-outline"]'));
    const shown = await page.inputValue('[data-testid="case-json"]');
    assert.ok(shown.length < 100000, `the editor holds the outline (${shown.length} characters)`);
    assert.match(shown, /"pkflutter_part"/);
    await page.focus('[data-testid="case-json"]');
    await page.keyboard.press("End");
    await page.keyboard.type(" ");
    await page.waitForFunction(() => /Edited/.test(document.getElementById("json-msg").textContent));
    await page.click('[data-testid="json-revert"]');
    await page.waitForFunction(() => document.getElementById("json-msg").textContent === "");
    // and a click: the share link is refused for a case this size, and said why
    await page.click('[data-testid="share"]');
    await page.waitForSelector('[data-testid="share-msg"]:has-text("too large for a share link")');
    // all of that while the analysis was still held
    assert.deepEqual(await page.evaluate(() => [window.__held.length, window.pkflutterPage.store.state.running]), [
      1,
      true,
    ]);
    const frame = await page.textContent("#structure .hint");
    assert.match(frame, /20001 nodes, 20000 deck members, 24 modes/);

    await page.evaluate(() => window.__release());
    await page.waitForFunction(done, c.name, { timeout: 20 * 60 * 1000, polling: 500 });
    const phases = await page.evaluate(() => window.__phases);
    for (const want of [/^Reading the file/, /^Reading the case/, /^Checking the case/, /^Analysing/])
      assert.ok(
        phases.some((p) => want.test(p)),
        `phase ${want} shown: ${JSON.stringify(phases)}`,
      );

    // the main thread never parsed nor wrote the case's text (the worker did)
    const json = await page.evaluate(() => window.__json);
    assert.ok(json.parse < text.length / 2, `largest JSON.parse on the main thread: ${json.parse} characters`);
    assert.ok(json.stringify < text.length / 2, `largest JSON.stringify on the main thread: ${json.stringify}`);

    // the result is the package's, number for number
    const mine = await page.evaluate(() => window.pkflutterPage.store.state.result);
    assert.deepEqual(mine, await expected);
    pool.terminate();
    const speed = mine.flutter.velocity_m_s;
    const shownSpeed = /(-?\d+(?:\.(\d+))?)\s*m\/s/.exec(await page.textContent('[data-testid="flutter-velocity"]'));
    assert.ok(shownSpeed, "the flutter speed is shown");
    assert.ok(
      Math.abs(Number(shownSpeed[1]) - speed) <= 0.5 * 10 ** -(shownSpeed[2] || "").length + 1e-9,
      `${shownSpeed[0]} is ${speed} m/s rounded`,
    );
    assert.equal(await page.$('[data-testid="storage-note"]'), null, "the case is kept in this browser");

    // a reload restores the whole case: its outline from localStorage, its long arrays from IndexedDB
    const sha = createHash("sha256").update(text).digest("hex");
    await page.reload();
    await page.waitForFunction(() => {
      const s = window.pkflutterPage && window.pkflutterPage.store.state;
      return s && /"pkflutter_part"/.test(s.caseText) && !s.checking;
    });
    const restored = await page.evaluate(async () => {
      const { fullText } = await import("./state/large.js");
      const whole = await fullText(window.pkflutterPage.store.state.caseText);
      const digest = await crypto.subtle.digest("SHA-256", new TextEncoder().encode(whole));
      return {
        sha: [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, "0")).join(""),
        problems: window.pkflutterPage.store.state.problems,
      };
    });
    assert.equal(restored.sha, sha, "the restored case is the opened one, byte for byte");
    assert.deepEqual(restored.problems, []);
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);
