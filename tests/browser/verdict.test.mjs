// Browser tests of the verdict (issue 25): the page's headline is the core's
// `governing` object in words (www/ui/verdict.js), the main structure's speed
// follows it, and the printed report begins with the same sentence. Starts
// the page like page.test.mjs (scripts/start.sh on a free port;
// PKFLUTTER_SKIP_BUILD=1 uses pkg/ as it is).

import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { artifacts, newPage, root, servePage } from "./harness.mjs";

const served = servePage();

/** Open a case through a share link and wait for its result. @param {any} c the case */
async function openCase(c) {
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
  const result = await page.evaluate(() => window.pkflutterPage.store.state.result);
  return { context, page, result };
}

const example = (file) => JSON.parse(fs.readFileSync(path.join(root, "examples", file), "utf8"));
const text = async (page, testid) => (await page.textContent(`[data-testid="${testid}"]`)).replace(/\s+/g, " ").trim();

test(
  "the Luling profile fails at +6°: the verdict leads, on the page and in print",
  { timeout: 5 * 60 * 1000 },
  async () => {
    const { context, page, result } = await openCase(example("luling-like-profile.json"));
    const g = result.governing;
    // the core's verdict, against the profile point it names (not a number of the page's)
    assert.equal(g.verdict, "fails");
    assert.equal(g.angle_deg, 6);
    const at6 = result.profile.find((p) => p.angle_deg === 6).flutter;
    assert.equal(g.velocity_m_s, at6.velocity_m_s);
    const v = await text(page, "verdict");
    assert.equal(await page.getAttribute('[data-testid="verdict"]', "data-verdict"), "fails");
    assert.match(
      v,
      /^Fails: flutter at \+6\.00° at 38\.73 m\/s = 139\.4 km\/h, below the design speed 241 km\/h \(margin 0\.58\)$/,
    );
    assert.ok(v.includes(`${at6.velocity_m_s.toFixed(2)} m/s`), v);
    // the main structure's speed follows the verdict, labelled as such
    const main = await text(page, "flutter-velocity");
    assert.ok(main.includes(`${result.flutter.velocity_m_s.toFixed(2)} m/s`), main);
    const order = await page.evaluate(() => {
      const a = document.querySelector('[data-testid="verdict"]');
      const b = document.querySelector('[data-testid="flutter-velocity"]');
      return a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_FOLLOWING;
    });
    assert.ok(order, "the verdict comes before the main structure's speed");
    assert.match(await text(page, "main-speed-label"), /Main structure/);
    await (await page.$("#summary")).screenshot({ path: path.join(artifacts, "verdict-luling.png") });

    // the printed report begins with the same sentence, once
    await page.emulateMedia({ media: "print" });
    assert.ok(await page.isVisible('[data-testid="print-verdict"]'));
    assert.ok(!(await page.isVisible('[data-testid="verdict"]')), "the summary's copy is left out of print");
    const printed = (await page.evaluate(() => document.body.innerText)).replace(/\s+/g, " ").trim();
    assert.ok(printed.startsWith(v), `the report begins with the verdict: ${printed.slice(0, 160)}`);
    assert.match(printed, /^Fails: flutter at \+6\.00°/);
    await page.pdf({ path: path.join(artifacts, "verdict-luling.pdf"), format: "A4" });
    await page.emulateMedia({ media: "screen" });
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

test("a case without a design speed says so", { timeout: 5 * 60 * 1000 }, async () => {
  const c = example("flat-plate-section.json");
  assert.equal(c.design_speed, undefined);
  const { context, page, result } = await openCase(c);
  assert.equal(result.governing.verdict, "no_design_speed");
  assert.equal(await page.getAttribute('[data-testid="verdict"]', "data-verdict"), "no_design_speed");
  const v = await text(page, "verdict");
  assert.match(v, /^No design speed: the lowest flutter speed is 76\.69 m\/s = 276\.1 km\/h; give a design speed/);
  assert.match(await text(page, "main-speed-label"), /Flutter speed/);
  assert.deepEqual(page.errors, []);
  await context.close();
});

test("a governing stage is named as text, never as HTML", { timeout: 5 * 60 * 1000 }, async () => {
  const c = example("frame-deck-stages.json");
  const name = '<b id="injected">deck</b> & "co"';
  c.stages[0].name = name;
  const { context, page, result } = await openCase(c);
  assert.equal(result.governing.stage, name);
  const v = await text(page, "verdict");
  assert.ok(v.includes(`in stage "${name}"`), v);
  assert.equal(await page.$("#injected"), null, "no element from the name");
  assert.deepEqual(page.errors, []);
  await context.close();
});
