// Browser test of the "Suspension bridge (parameters)" structure kind
// (www/views/bridge.js): the example's computed frequencies and mode-shape
// charts, equal to the command-line program's `structure_modes`, the
// analysis of the bridge, an invalid parameter reported at its field, and
// the kind chosen from another structure. Starts the page as
// tests/browser/page.test.mjs does (PKFLUTTER_SKIP_BUILD=1: use pkg/ as it is).

import { test } from "node:test";
import assert from "node:assert/strict";
import path from "node:path";
import { artifacts, cli as runCli, newPage as openPage, servePage } from "./harness.mjs";

const EXAMPLE = "suspension-bridge-parameters.json";

let cli;

const served = servePage({
  alongside: () => {
    cli = runCli([`examples/${EXAMPLE}`]).then((r) => JSON.parse(r.stdout));
    cli.catch(() => {});
  },
});

const newPage = () => openPage(served.browser);

async function waitDone(page) {
  await page.waitForFunction(
    () => /Done|stopped|Fix|errors/.test(document.querySelector('[data-testid="status"]')?.textContent ?? ""),
    null,
    { timeout: 60000 },
  );
}

const field = (p) => `#f-structure-suspension-bridge-${p.replace(/[^a-zA-Z0-9]+/g, "-")}`;

test(
  "the bridge example: frequencies, shapes and flutter as the command line computes them",
  { timeout: 180000 },
  async () => {
    const { context, page } = await newPage();
    await page.goto(served.base);
    await waitDone(page);
    await page.selectOption('[data-testid="example-select"]', EXAMPLE);
    await page.click('[data-testid="example-load"]');
    await page.waitForSelector('[data-testid="bridge-frequencies"] tbody tr');
    await waitDone(page);
    const want = await cli;
    const rows = await page.$$eval('[data-testid="bridge-frequencies"] tbody tr', (trs) =>
      trs.map((tr) => [...tr.querySelectorAll("td")].map((td) => td.textContent.trim())),
    );
    const modes = want.structure_modes.modes;
    assert.equal(rows.length, modes.length);
    rows.forEach(([name, f], i) => {
      assert.equal(name, modes[i].name);
      // shown to 5 significant digits
      assert.ok(Math.abs(Number(f) - modes[i].frequency_hz) <= 5e-5 * modes[i].frequency_hz, `${name}: ${f}`);
    });
    for (const fam of ["heave", "torsion", "sway"]) await page.waitForSelector(`[data-chart="bridge-${fam}"] canvas`);
    const v = await page.textContent('[data-testid="flutter-velocity"]');
    const shown = Number(/(-?\d+(?:\.\d+)?)\s*m\/s/.exec(v)[1]);
    assert.ok(Math.abs(shown - want.flutter.velocity_m_s) < 0.1, `${v} vs ${want.flutter.velocity_m_s}`);
    await page.screenshot({ path: path.join(artifacts, "bridge.png"), fullPage: true });

    // an invalid parameter: reported at its field, the modes say why they are missing
    await page.fill(field("span"), "5");
    await page.press(field("span"), "Tab");
    await page.waitForSelector('[data-testid="bridge-modes-error"]');
    const at = await page.$eval(field("span"), (el) => el.closest(".field").textContent);
    assert.match(at, /span L between the towers in m is 5, expected a number from 10 to 10000/);
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

test("choosing the kind gives parameters that compute", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitDone(page);
  await page.check('input[name="structure-kind"][value="suspension_bridge"]');
  await page.waitForSelector('[data-testid="bridge-frequencies"] tbody tr');
  assert.equal((await page.$$('[data-testid="bridge-frequencies"] tbody tr')).length, 8);
  assert.equal(await page.inputValue(field("span")), "853.4");
  assert.deepEqual(page.errors, []);
  await context.close();
});
