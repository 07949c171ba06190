// Browser tests of the "Flutter mode" card (www/views/mechanism.js, issue
// 11): the card shows for every example with the core's numbers, the
// cross-section animation runs and pauses, the controls work, and the
// exports download. Starts the page like page.test.mjs (scripts/start.sh on
// a free port; PKFLUTTER_SKIP_BUILD=1 uses pkg/ as it is).

import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { artifacts, download, newPage, root, servePage } from "./harness.mjs";

const EXAMPLES = [
  "flat-plate-section.json",
  "frame-deck-stages.json",
  "luling-like-profile.json",
  "quasi-steady-box.json",
  "table3-box-luling.json",
];

const served = servePage();

/** Open `file` of examples/ through a share link and wait for its result. */
async function openExample(file) {
  const { context, page } = await newPage(served.browser);
  const errors = page.errors;
  const c = fs.readFileSync(path.join(root, "examples", file), "utf8");
  const hash = Buffer.from(c, "utf8").toString("base64url");
  await page.goto(`${served.base}#case=${hash}`);
  await page.waitForFunction(
    (name) => {
      const r = window.pkflutterPage && window.pkflutterPage.store.state.result;
      const st = document.querySelector('[data-testid="status"]');
      return r && r.name === name && st && !/Running/.test(st.textContent);
    },
    JSON.parse(c).name,
    { timeout: 60000 },
  );
  return { context, page, errors };
}

const frame = (page) => page.$eval('[data-testid="mechanism-canvas"]', (el) => Number(el.dataset.frame || 0));

test("the flutter-mode card shows the core's mechanism for every example", { timeout: 10 * 60 * 1000 }, async () => {
  for (const file of EXAMPLES) {
    const { context, page, errors } = await openExample(file);
    const fl = await page.evaluate(() => window.pkflutterPage.store.state.result.flutter);
    assert.ok(fl && fl.participation, `${file}: a flutter point with its mechanism`);
    await page.waitForSelector('[data-testid="mechanism-card"]', { state: "visible" });
    const rows = await page.$$eval('[data-testid="mechanism-participation"] tbody tr', (r) => r.length);
    assert.equal(rows, fl.participation.length, `${file}: one participation row per mode`);
    const terms = await page.$$eval('[data-testid="mechanism-energy"] tbody tr th', (r) => r.map((x) => x.textContent));
    assert.deepEqual(
      terms,
      fl.energy.terms.map((t) => `${t.derivative}*`),
      `${file}: the core's terms, in its order`,
    );
    const shares = await page.textContent('[data-testid="mechanism-shares"]');
    assert.match(shares, /Heave/);
    assert.match(shares, /Twist/);
    const stations = fl.deck_motion.x.length;
    assert.equal(
      (await page.$('[data-testid="mechanism-station"]')) !== null,
      stations > 1,
      `${file}: station selector`,
    );
    assert.equal((await page.$('[data-chart="mechanism-envelope"]')) !== null, stations > 1, `${file}: envelope chart`);
    // every control has a label
    for (const id of ["mechanism-amplitude", ...(stations > 1 ? ["mechanism-station"] : [])])
      assert.ok(await page.$(`label[for="${id}"]`), `${file}: ${id} labelled`);
    assert.deepEqual(errors, [], `${file}: no page errors`);
    await context.close();
  }
});

test("the animation runs, pauses and follows the controls", { timeout: 5 * 60 * 1000 }, async () => {
  const { context, page, errors } = await openExample("frame-deck-stages.json");
  await page.waitForSelector('[data-testid="mechanism-canvas"]');
  const f0 = await frame(page);
  await page.waitForTimeout(600);
  const f1 = await frame(page);
  assert.ok(f1 > f0 + 3, `frames advance while playing (${f0} → ${f1})`);
  assert.equal(await page.textContent('[data-testid="mechanism-play"]'), "Pause");
  await page.click('[data-testid="mechanism-play"]');
  assert.equal((await page.textContent('[data-testid="mechanism-play"]')).trim(), "Play");
  const p0 = await frame(page);
  await page.waitForTimeout(600);
  assert.equal(await frame(page), p0, "no frame drawn while paused");
  // paused: the picture changes only when a control does
  const before = await page.$eval('[data-testid="mechanism-canvas"]', (c) => c.toDataURL());
  await page.fill('[data-testid="mechanism-amplitude"]', "90");
  await page.waitForFunction(
    (n) => Number(document.querySelector('[data-testid="mechanism-canvas"]').dataset.frame) > n,
    p0,
  );
  const after = await page.$eval('[data-testid="mechanism-canvas"]', (c) => c.toDataURL());
  assert.notEqual(after, before, "a larger exaggeration draws a different frame");
  // the station selector starts at the station of largest motion and moves
  const sel = await page.inputValue('[data-testid="mechanism-station"]');
  const options = await page.$$eval('[data-testid="mechanism-station"] option', (o) => o.map((x) => x.textContent));
  assert.match(options[Number(sel)], /largest motion/);
  await page.selectOption('[data-testid="mechanism-station"]', "0");
  assert.equal(await page.inputValue('[data-testid="mechanism-station"]'), "0");
  await page.click('[data-testid="mechanism-play"]');
  const q0 = await frame(page);
  await page.waitForTimeout(400);
  assert.ok((await frame(page)) > q0 + 2, "plays again");
  await page.screenshot({ path: path.join(artifacts, "mechanism-card.png"), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test("the mechanism exports download", { timeout: 5 * 60 * 1000 }, async () => {
  const { context, page, errors } = await openExample("frame-deck-stages.json");
  const fl = await page.evaluate(() => window.pkflutterPage.store.state.result.flutter);
  const json = await download(page, '[data-testid="export-mechanism"]');
  assert.match(json.name, /flutter-mode\.json$/);
  const doc = JSON.parse(json.data.toString("utf8"));
  assert.deepEqual(doc.flutter.participation, fl.participation);
  assert.deepEqual(doc.flutter.energy, fl.energy);
  assert.deepEqual(doc.flutter.deck_motion, fl.deck_motion);
  const csv = await download(page, '[data-testid="export-mechanism-csv"]');
  assert.match(csv.name, /flutter-mode\.csv$/);
  const text = csv.data.toString("utf8");
  assert.ok(text.startsWith("structure,angle_deg,quantity,set,name,x_m,value,phase_deg,share\n"));
  assert.equal(
    text.split("\n").filter((l) => l.startsWith("main,,work,")).length,
    fl.energy.terms.length,
    "one work row per term of the main flutter point",
  );
  const png = await download(page, '[data-testid="png-mechanism-frame"]');
  assert.equal(png.data.subarray(1, 4).toString("latin1"), "PNG");
  const env = await download(page, '[data-testid="png-mechanism-envelope"]');
  assert.equal(env.data.subarray(1, 4).toString("latin1"), "PNG");
  const svg = await download(page, '[data-testid="svg-mechanism-envelope"]');
  assert.match(svg.data.toString("utf8"), /<svg/);
  // the printed report keeps the card (its controls are left out)
  await page.emulateMedia({ media: "print" });
  assert.ok(await page.isVisible('[data-testid="mechanism-card"]'), "printed");
  assert.ok(!(await page.isVisible('[data-testid="mechanism-play"]')), "no controls in print");
  assert.deepEqual(errors, []);
  await context.close();
});
