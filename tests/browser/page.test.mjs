// Browser tests of the static page (www/), run with `node --test tests/browser/`
// (npm run test:browser). They start the page with scripts/start.sh on a free
// port (which builds pkg/ first when it is missing or older than src/), drive
// Debian's chromium through playwright-core, and compare with the command-line
// program. Artifacts (screenshot, downloads) go to test-artifacts/browser/.
//
// Environment: CHROMIUM (default /usr/bin/chromium), PKFLUTTER_SKIP_BUILD=1
// (passed to start.sh: use pkg/ as it is).

import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { artifacts, cli, download, newPage as openPage, root, servePage } from "./harness.mjs";

const requests = []; // every URL any page of these tests asked for
const defaultExample = JSON.parse(fs.readFileSync(path.join(root, "www", "examples.json"), "utf8")).examples[0].file;
let cliPromise;

const served = servePage({
  alongside: () => {
    // the command-line result, computed while the page starts
    cliPromise = cli([`examples/${defaultExample}`]).then((r) => JSON.parse(r.stdout));
    cliPromise.catch(() => {});
  },
});

const newPage = (opts = {}) => openPage(served.browser, { requests, ...opts });

async function waitResult(page, timeout = 20000) {
  await page.waitForFunction(
    () => {
      const el = document.querySelector('[data-testid="flutter-velocity"]');
      const st = document.querySelector('[data-testid="status"]');
      return el && /m\/s/.test(el.textContent) && st && !/Running/.test(st.textContent);
    },
    null,
    { timeout },
  );
  return page.textContent('[data-testid="flutter-velocity"]');
}

function shownMs(text) {
  const m = /(-?\d+(?:\.(\d+))?)\s*m\/s/.exec(text);
  assert.ok(m, `no "<value> m/s" in ${JSON.stringify(text)}`);
  return { value: Number(m[1]), decimals: m[2] ? m[2].length : 0 };
}

async function caseJson(page) {
  return page.inputValue('[data-testid="case-json"]');
}

async function loadExample(page, file) {
  const name = JSON.parse(fs.readFileSync(path.join(root, "www", "examples", file), "utf8")).name;
  await page.selectOption('[data-testid="example-select"]', file);
  // the status of the run before this one must not satisfy the wait below: loading the
  // example already shown (the page opens on the first) leaves its name and "Done" in
  // place until the fetched case's run starts
  await page.evaluate(() => window.pkflutterPage.store.setStatus("(loading the example)"));
  await page.waitForFunction(
    () => document.querySelector('[data-testid="status"]')?.textContent === "(loading the example)",
  );
  await page.click('[data-testid="example-load"]');
  await page.waitForFunction(
    (n) =>
      document.querySelector("#f-name").value === n &&
      /Done|stopped|Fix|errors/.test(document.querySelector('[data-testid="status"]')?.textContent ?? ""),
    name,
    { timeout: 60000 },
  );
}

test(
  "the default example opens with its result, equal to the command-line program",
  { timeout: 20 * 60 * 1000 },
  async (t) => {
    const { context, page } = await newPage();
    const t0 = Date.now();
    await page.goto(served.base);
    const text = await waitResult(page, 15000);
    const ms = Date.now() - t0;
    const expected = (await cliPromise).flutter.velocity_m_s;
    const shown = shownMs(text);
    const tol = 0.5 * 10 ** -shown.decimals + 1e-9;
    assert.ok(Math.abs(shown.value - expected) <= tol, `page shows ${shown.value} m/s, CLI gives ${expected} m/s`);
    // a measurement, not a test (timings depend on the machine's load):
    // printed so a slow start shows in the log; measured on an idle machine
    // it is under a second
    t.diagnostic(`default result shown ${ms} ms after navigation`);
    assert.deepEqual(page.errors, []);
    await page.screenshot({ path: path.join(artifacts, "page.png"), fullPage: true });
    await context.close();
  },
);

test("a pasted TSV table is read and run", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  const tsv = await page.evaluate(async () => {
    const pk = await import("./pkflutter/js/web.mjs");
    await pk.default();
    const rv = Array.from({ length: 40 }, (_, i) => 0.5 + i);
    const t = pk.theodorsenTable(rv, "simiu-scanlan");
    const cols = ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"].filter((c) => t[c]);
    return [
      "U/NB\t" + cols.map((c) => c + "*").join("\t"),
      ...rv.map((u, i) => [u, ...cols.map((c) => t[c][i])].join("\t")),
    ].join("\n");
  });
  await page.selectOption('[data-testid="set-kind-0"]', "table");
  await page.fill('[data-testid="table-paste-0"]', tsv);
  await page.click('[data-testid="table-read-0"]');
  // a pasted table needs its convention, asked at the paste: nothing is used before
  assert.match(
    await page.textContent('[data-testid="error"]'),
    /state the convention it is in \(form, heave, sway, twist/,
  );
  assert.equal(await page.$('[data-testid="table-grid-0"]'), null);
  await page.selectOption('[data-testid="table-conv-0-form"]', "scanlan");
  for (const [k, v] of [
    ["heave", "down"],
    ["sway", "downwind"],
    ["twist", "nose-up"],
  ])
    await page.selectOption(`[data-testid="table-conv-0-${k}"]`, v);
  await page.click('[data-testid="table-read-0"]');
  await page.waitForSelector('[data-testid="table-grid-0"]');
  // the case had none: it now states the table's, which is the name simiu-scanlan
  assert.equal(await page.inputValue("#f-convention"), "scanlan");
  assert.equal(JSON.parse(await caseJson(page)).derivative_convention, "simiu-scanlan");
  // the next paste is asked again
  assert.equal(await page.inputValue('[data-testid="table-conv-0-form"]'), "");
  await page.click('[data-testid="run"]');
  const text = await waitResult(page);
  const v = shownMs(text).value;
  const cli = (await cliPromise).flutter.velocity_m_s;
  assert.ok(Math.abs(v - cli) / cli < 0.03, `tabulated Theodorsen gives ${v} m/s, exact ${cli} m/s`);
  const c = JSON.parse(await caseJson(page));
  assert.equal(c.derivative_convention, "simiu-scanlan");
  assert.equal(c.derivatives.plate.table.reduced_velocity.length, 40);
  // converting to namini1992 is refused (H4*, A4* are non-zero there) and changes nothing
  await page.selectOption("#convert-to", "namini1992");
  await page.click('[data-testid="convert"]');
  assert.match(await page.textContent("#convert-msg"), /Not converted.*H4/);
  assert.deepEqual(JSON.parse(await caseJson(page)), c);
  // a namini1992 table converts to simiu-scanlan: values doubled, same result
  await loadExample(page, "table3-box-luling.json");
  const before = shownMs(await page.textContent('[data-testid="flutter-velocity"]')).value;
  const t0 = JSON.parse(await caseJson(page));
  await page.selectOption("#convert-to", "scanlan");
  await page.click('[data-testid="convert"]');
  const t1 = JSON.parse(await caseJson(page));
  assert.equal(t1.derivative_convention, "simiu-scanlan");
  assert.ok(Math.abs(t1.derivatives.box.table.H1[3] - 2 * t0.derivatives.box.table.H1[3]) < 1e-12);
  await page.click('[data-testid="run"]');
  const after = shownMs(await waitResult(page)).value;
  assert.ok(Math.abs(after - before) < 0.02, `${before} m/s before, ${after} m/s after conversion`);
  assert.deepEqual(page.errors, []);
  await context.close();
});

test(
  "a K-table with heave up, pasted as the lab sends it, builds its case and computes",
  { timeout: 120000 },
  async () => {
    const { context, page } = await newPage();
    await page.goto(served.base);
    await waitResult(page);
    // Theodorsen's derivatives at U/(NB) = 0.5 … 39.5 (the core's), written as a
    // lab with heave and lift positive up sends them: against K = Bω/U = 2π/(U/NB),
    // so the rows fall, and the heave cross terms H2, H3, H5, H6, A1, A4, P5, P6
    // with the other sign. The reference: the same table as pkflutter reads it.
    const { text, reference, table } = await page.evaluate(async () => {
      const pk = await import("./pkflutter/js/web.mjs");
      await pk.default();
      const rv = Array.from({ length: 40 }, (_, i) => 0.5 + i);
      const t = pk.theodorsenTable(rv, "simiu-scanlan");
      const flip = new Set(["H2", "H3", "H5", "H6", "A1", "A4", "P5", "P6"]);
      const cols = ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"].filter((c) => t[c]);
      const up = (c, i) => (flip.has(c) ? -t[c][i] : t[c][i]);
      const lines = ["K\t" + cols.map((c) => c + "*").join("\t")];
      rv.forEach((u, i) => lines.push([(2 * Math.PI) / u, ...cols.map((c) => up(c, i))].join("\t")));
      const c = structuredClone(window.pkflutterPage.store.state.case);
      c.derivatives.plate = { table: t };
      c.derivative_convention = "simiu-scanlan";
      return { text: lines.join("\n"), reference: pk.analyze(c).flutter.velocity_m_s, table: t };
    });
    await page.selectOption('[data-testid="set-kind-0"]', "table");
    await page.fill('[data-testid="table-paste-0"]', text);
    const conv = { form: "scanlan", heave: "up", sway: "downwind", twist: "nose-up" };
    for (const [k, v] of Object.entries(conv)) await page.selectOption(`[data-testid="table-conv-0-${k}"]`, v);
    await page.click('[data-testid="table-read-0"]');
    await page.waitForSelector('[data-testid="table-grid-0"]');
    // the case the page built: the K column under its key, rows as pasted, the convention object
    const c = JSON.parse(await caseJson(page));
    assert.deepEqual(c.derivative_convention, conv);
    const t = c.derivatives.plate.table;
    assert.deepEqual(Object.keys(t).sort(), ["A1", "A2", "A3", "A4", "H1", "H2", "H3", "H4", "reduced_frequency"]);
    assert.equal(t.reduced_frequency.length, 40);
    assert.equal(t.reduced_frequency[0], (2 * Math.PI) / 0.5);
    assert.ok(t.reduced_frequency[39] < t.reduced_frequency[0], "rows kept falling, as pasted");
    assert.deepEqual(t.H1, table.H1);
    assert.deepEqual(
      t.H3,
      table.H3.map((x) => -x),
    );
    // the page says which K it is, next to the abscissa
    assert.equal(await page.getAttribute('[data-testid="table-grid-0"]', "data-abscissa"), "reduced_frequency");
    assert.match(await page.textContent('[data-testid="table-abscissa-0"]'), /K = Bω\/U: B the full deck width/);
    // it computes: the flutter speed of the same derivatives read the pkflutter way
    const problems = await page.evaluate(() =>
      window.pkflutterPage.store.state.problems.map((p) => `${p.path}: ${p.message}`),
    );
    assert.deepEqual(problems, [], "the core accepts the case the page built");
    await page.click('[data-testid="run"]');
    await waitResult(page);
    const fresh = await page.evaluate(() => !window.pkflutterPage.store.resultIsStale());
    assert.ok(fresh, `the result is of this case (status: ${await page.textContent('[data-testid="status"]')})`);
    const v = await page.evaluate(() => window.pkflutterPage.store.state.result.flutter.velocity_m_s);
    assert.ok(
      Math.abs(v - reference) / reference < 1e-9,
      `K-table heave up: ${v} m/s; U/(NB) heave down: ${reference} m/s`,
    );
    // pasted again but said to be heave down: it differs from the case's, so nothing is
    // used until the user chooses; converting it to the case's (heave up) is the core's
    await page.fill('[data-testid="table-paste-0"]', text);
    await page.selectOption('[data-testid="table-conv-0-form"]', "scanlan");
    for (const [k, v2] of [
      ["heave", "down"],
      ["sway", "downwind"],
      ["twist", "nose-up"],
    ])
      await page.selectOption(`[data-testid="table-conv-0-${k}"]`, v2);
    const unchanged = await caseJson(page);
    await page.click('[data-testid="table-read-0"]');
    assert.match(await page.textContent('[data-testid="table-choice-0"]'), /heave down.*the case states.*heave up/s);
    assert.equal(await caseJson(page), unchanged, "nothing used before the user chooses");
    await page.click('[data-testid="table-convert-0"]');
    const c2 = JSON.parse(await caseJson(page));
    assert.deepEqual(c2.derivative_convention, conv, "the case keeps its convention");
    assert.deepEqual(
      c2.derivatives.plate.table.H3,
      table.H3,
      "heave down converted to heave up: H3 takes the other sign of what was pasted",
    );
    assert.deepEqual(c2.derivatives.plate.table.H1, table.H1);
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

test("a frame model imported from JSON runs; warnings show at their inputs", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  const L = 300,
    n = 11;
  const xs = Array.from({ length: n }, (_, k) => (k * L) / (n - 1));
  const s = xs.map((x) => Math.sin((Math.PI * x) / L));
  const frame = {
    nodes: xs.map((x, k) => ({ id: k, x, y: 0, z: 0 })),
    members: xs.slice(1).map((_, k) => ({ i: k, j: k + 1 })),
    derivatives: "plate",
    modes: [
      {
        name: "heave",
        frequency_hz: 0.1,
        damping_ratio: 0.005,
        generalized_mass: (22740 * L) / 2,
        shape: s.map((v) => [0, -v, 0, 0, 0, 0]),
      },
      {
        name: "torsion",
        frequency_hz: 0.278,
        damping_ratio: 0.005,
        generalized_mass: (2470000 * L) / 2,
        shape: s.map((v) => [0, 0, 0, v, 0, 0]),
      },
    ],
  };
  await page.check('input[name="structure-kind"][value="frame"]');
  await page.setInputFiles('[data-testid="frame-import"]', {
    name: "frame.json",
    mimeType: "application/json",
    buffer: Buffer.from(JSON.stringify({ frame })),
  });
  await page.waitForFunction(
    () => JSON.parse(document.querySelector('[data-testid="case-json"]').value).structure.frame.nodes.length === 11,
  );
  await page.click('[data-testid="run"]');
  const v = shownMs(await waitResult(page)).value;
  const cli = (await cliPromise).flutter.velocity_m_s;
  assert.ok(Math.abs(v - cli) / cli < 0.01, `frame ${v} m/s, section ${cli} m/s`);
  // switching back restores the section model as it was
  await page.check('input[name="structure-kind"][value="section"]');
  assert.equal(await page.inputValue('[data-testid="mass"]'), "22740");
  // result warnings with a path appear next to that input
  await loadExample(page, "luling-like-profile.json");
  const inline = await page.$$eval('[data-testid="field-warning"]', (els) => els.map((e) => e.textContent));
  const listed = await page.$$eval('[data-testid="warnings"] li', (els) => els.length);
  assert.ok(listed > 0 && inline.length > 0, `${listed} warnings, ${inline.length} at inputs`);
  assert.deepEqual(page.errors, []);
  await context.close();
});

test("a bad table cell or field shows an error there and loses nothing", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  await loadExample(page, "table3-box-luling.json");
  await waitResult(page).catch(() => {});
  const before = await caseJson(page);
  const width = await page.inputValue("#f-deck_width");
  const cell = '[data-testid="cell-0-2-1"]';
  const cellBefore = await page.inputValue(cell);
  await page.fill(cell, "0.7x");
  await page.press(cell, "Tab");
  const err = await page.textContent('[data-testid="error"]');
  assert.match(err, /not a number/);
  assert.equal(await page.getAttribute(cell, "aria-invalid"), "true");
  assert.equal(await page.inputValue(cell), "0.7x", "the typed text stays in the cell to be corrected");
  assert.equal(await caseJson(page), before, "case JSON unchanged");
  assert.equal(await page.inputValue("#f-deck_width"), width, "other inputs unchanged");
  // the run refuses while the cell is bad, and the previous result stays
  await page.click('[data-testid="run"]');
  assert.match(await page.textContent('[data-testid="status"]'), /Fix the inputs/);
  // a bad field elsewhere: same
  await page.fill("#f-deck_width", "2x8");
  await page.press("#f-deck_width", "Tab");
  assert.match(await page.textContent('[data-testid="error"]'), /"2x8" is not a number/);
  assert.equal(await caseJson(page), before);
  // a bad paste: the table stays as it was
  await page.fill('[data-testid="table-paste-0"]', "U/NB\tA2*\n2\t-0.1\n4\toops\n");
  await page.click('[data-testid="table-conv-case-0"]');
  await page.click('[data-testid="table-read-0"]');
  assert.match(await page.textContent('[data-testid="error"]'), /oops/);
  assert.equal(await caseJson(page), before);
  // invalid JSON in the editor: not applied
  await page.fill('[data-testid="case-json"]', '{ "deck_width": ');
  await page.click('[data-testid="json-apply"]');
  assert.match(await page.textContent('[data-testid="error"]'), /Case JSON not applied/);
  await page.click("#json-revert");
  assert.equal(await caseJson(page), before);
  // fixing the cell commits it
  await page.fill(cell, cellBefore === "0.75" ? "0.8" : "0.75");
  await page.press(cell, "Tab");
  await page.fill("#f-deck_width", width);
  await page.press("#f-deck_width", "Tab");
  assert.notEqual(await caseJson(page), before);
  assert.equal(await page.getAttribute(cell, "aria-invalid"), null);
  assert.deepEqual(page.errors, []);
  await context.close();
});

test("a reload restores the inputs", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  await page.fill("#f-deck_width", "29.5");
  await page.press("#f-deck_width", "Tab");
  const freq = 'input[data-path="/structure/section/modes/1/frequency_hz"]';
  await page.fill(freq, "0.29");
  await page.press(freq, "Tab");
  await page.selectOption("#f-unit", "km/h");
  const saved = await caseJson(page);
  await page.reload();
  await page.waitForFunction(() => /Done/.test(document.querySelector('[data-testid="status"]')?.textContent ?? ""));
  assert.match(await page.textContent('[data-testid="flutter-velocity"]'), /m\/s|No flutter/);
  assert.equal(await page.inputValue("#f-deck_width"), "29.5");
  assert.equal(await page.inputValue(freq), "0.29");
  assert.equal(await page.inputValue("#f-unit"), "km/h");
  assert.equal(await page.inputValue("#f-u_max"), "288");
  assert.equal(await caseJson(page), saved);
  await context.close();
});

test(
  "undo and redo restore exact earlier cases; an edit keeps the focus where the user is",
  { timeout: 120000 },
  async () => {
    const { context, page } = await newPage();
    await page.goto(served.base);
    await waitResult(page);
    const c0 = await caseJson(page);
    await page.fill("#f-deck_width", "28.5");
    await page.press("#f-deck_width", "Tab");
    // the form re-rendered with the new value, and Tab moved on as usual
    assert.equal(await page.evaluate(() => document.activeElement && document.activeElement.id), "f-air_density");
    const c1 = await caseJson(page);
    await page.fill("#f-name", "edited");
    await page.press("#f-name", "Enter");
    assert.equal(await page.evaluate(() => document.activeElement && document.activeElement.id), "f-name");
    const c2 = await caseJson(page);
    assert.notEqual(c1, c0);
    assert.notEqual(c2, c1);
    await page.click('[data-testid="undo"]');
    assert.equal(await caseJson(page), c1);
    await page.click('[data-testid="undo"]');
    assert.equal(await caseJson(page), c0);
    assert.equal(await page.inputValue("#f-deck_width"), String(JSON.parse(c0).deck_width));
    await page.click('[data-testid="redo"]');
    assert.equal(await caseJson(page), c1);
    // Ctrl+Z outside a text field undoes too
    await page.focus('[data-testid="run"]');
    await page.keyboard.press("Control+z");
    assert.equal(await caseJson(page), c0);
    assert.deepEqual(page.errors, []);
    await context.close();
  },
);

test("the share link round-trips the whole case", { timeout: 120000 }, async () => {
  const a = await newPage();
  await a.page.goto(served.base);
  await waitResult(a.page);
  await a.page.fill("#f-name", 'Shared case: ünïcode ✓ "quotes" <b>not html</b>');
  await a.page.press("#f-name", "Tab");
  await a.page.fill("#f-deck_width", "30.25");
  await a.page.press("#f-deck_width", "Tab");
  await a.page.click('[data-testid="share"]');
  const link = await a.page.inputValue('[data-testid="share-link"]');
  assert.ok(link.startsWith(served.base + "#case="), link);
  const sent = JSON.parse(await caseJson(a.page));
  await a.context.close();
  const b = await newPage();
  await b.page.goto(link);
  const text = await waitResult(b.page);
  assert.match(text, /m\/s/);
  assert.deepEqual(JSON.parse(await caseJson(b.page)), sent);
  assert.equal(await b.page.inputValue("#f-name"), sent.name);
  assert.equal(await b.page.evaluate(() => document.querySelectorAll("b").length), 0, "user text never becomes HTML");
  assert.equal(new URL(b.page.url()).hash, "", "the fragment is dropped after loading, so a reload keeps later edits");
  await b.context.close();
});

test("exports download: CSV, JSON, PNG, SVG; import by file and by drop", { timeout: 20 * 60 * 1000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  const csv = await download(page, '[data-testid="export-csv"]');
  assert.match(csv.name, /\.csv$/);
  // the page's CSV is the core's, byte for byte the command-line program's
  const cliCsv = (await cli(["--csv", `examples/${defaultExample}`])).stdout;
  assert.ok(csv.data.toString("utf8") === cliCsv, "curves CSV differs from pkflutter --csv");
  const summary = await download(page, '[data-testid="export-summary"]');
  const cliSummary = (await cli(["--summary-csv", `examples/${defaultExample}`])).stdout;
  assert.match(summary.data.toString("utf8"), /^structure,angle_deg/);
  assert.ok(summary.data.toString("utf8") === cliSummary, "summary CSV differs from pkflutter --summary-csv");
  const json = await download(page, '[data-testid="export-json"]');
  assert.deepEqual(JSON.parse(json.data.toString("utf8")), JSON.parse(await caseJson(page)));
  const result = await download(page, '[data-testid="export-result"]');
  assert.ok(JSON.parse(result.data.toString("utf8")).flutter.velocity_m_s > 0);
  const png = await download(page, '[data-testid="png-delta"]');
  assert.deepEqual([...png.data.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const svg = await download(page, '[data-testid="svg-frequency"]');
  const svgText = svg.data.toString("utf8");
  assert.match(svgText, /<svg[^>]*xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
  assert.match(svgText, /<path /);
  assert.match(svgText, /torsion/);

  // import the exported case back, changed, through the file input
  const changed = JSON.parse(json.data.toString("utf8"));
  changed.name = "Imported";
  await page.setInputFiles('[data-testid="import-file"]', {
    name: "c.json",
    mimeType: "application/json",
    buffer: Buffer.from(JSON.stringify(changed)),
  });
  await page.waitForFunction(() => document.querySelector("#f-name").value === "Imported");
  // and by drag and drop
  changed.name = "Dropped";
  await page.evaluate((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], "d.json", { type: "application/json" }));
    for (const type of ["dragenter", "dragover", "drop"])
      document.body.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, JSON.stringify(changed));
  await page.waitForFunction(() => document.querySelector("#f-name").value === "Dropped");
  assert.equal(JSON.parse(await caseJson(page)).name, "Dropped");
  assert.deepEqual(page.errors, []);
  await context.close();
});

test("profile example: Table-2-like table, profile chart, every example runs", { timeout: 180000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  const files = await page.$$eval('[data-testid="example-select"] option', (os) => os.map((o) => o.value));
  for (const f of files) {
    await loadExample(page, f);
    const status = await page.textContent('[data-testid="status"]');
    assert.match(status, /Done/, `${f}: ${status} ${await page.textContent('[data-testid="error"]')}`);
  }
  await loadExample(page, "luling-like-profile.json");
  assert.ok(await page.isVisible("#profile-card"));
  assert.ok((await page.$$("#profile-table tbody tr")).length >= 2);
  await page.waitForSelector("#chart-profile canvas");
  await page.screenshot({ path: path.join(artifacts, "profile.png"), fullPage: true });
  assert.deepEqual(page.errors, []);
  await context.close();
});

test("a long run can be cancelled and the page stays responsive", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  await loadExample(page, "luling-like-profile.json");
  const c = JSON.parse(await caseJson(page));
  const unit = (c.wind && c.wind.unit) || "m/s";
  c.wind.u_step = (c.wind.u_max - c.wind.u_min) / 19000;
  // the eigen solver: the pK-F sweep became fast enough (under a second here)
  // to finish before the click on Cancel
  c.method = "eigen";
  await page.fill('[data-testid="case-json"]', JSON.stringify(c));
  await page.click('[data-testid="json-apply"]');
  await page.click('[data-testid="run"]');
  await page.waitForTimeout(150);
  const running = await page.textContent('[data-testid="status"]');
  assert.match(running, /Running/, `unit ${unit}`);
  // the main thread is free while the worker computes
  const t0 = Date.now();
  await page.fill("#f-name", "typed while running");
  assert.ok(Date.now() - t0 < 1000);
  await page.click('[data-testid="cancel"]');
  assert.match(await page.textContent('[data-testid="status"]'), /Cancelled/);
  // and a new run works afterwards
  await page.fill("#f-u_step", String(c.wind.u_step * 2000));
  await page.press("#f-u_step", "Tab");
  await page.click('[data-testid="run"]');
  await page.waitForFunction(
    () => /Done/.test(document.querySelector('[data-testid="status"]')?.textContent ?? ""),
    null,
    {
      timeout: 60000,
    },
  );
  await context.close();
});

test("keyboard: every input is labelled and reachable", { timeout: 60000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  const unlabelled = await page.evaluate(() =>
    Array.from(document.querySelectorAll("input:not([type=hidden]), select, textarea"))
      .filter((el) => {
        if (el.getAttribute("aria-label")) return false;
        if (el.id && document.querySelector(`label[for="${CSS.escape(el.id)}"]`)) return false;
        return !el.closest("label");
      })
      .map((el) => el.outerHTML.slice(0, 120)),
  );
  assert.deepEqual(unlabelled, []);
  // Tab from the top reaches the Run button and Enter-activates it
  await page.focus("#f-name");
  let reached = false;
  for (let i = 0; i < 400 && !reached; i++) {
    await page.keyboard.press("Tab");
    reached = await page.evaluate(() => document.activeElement && document.activeElement.dataset.testid === "run");
  }
  assert.ok(reached, "Run button reachable by Tab");
  await page.keyboard.press("Enter");
  await waitResult(page);
  await context.close();
});

test("no request leaves the page origin", () => {
  assert.ok(requests.length > 10);
  const origin = new URL(served.base).origin;
  const foreign = requests.filter(
    (u) => !(u.startsWith(origin + "/") || u.startsWith("blob:" + origin) || u.startsWith("data:")),
  );
  assert.deepEqual(foreign, []);
});

test("a bad value is outlined at its field, and no two elements share an id", { timeout: 120000 }, async () => {
  const { context, page } = await newPage();
  await page.goto(served.base);
  await waitResult(page);
  const ids = await page.evaluate(() => {
    const seen = new Map();
    for (const el of document.querySelectorAll("[id]")) seen.set(el.id, (seen.get(el.id) ?? 0) + 1);
    return [...seen].filter(([, n]) => n > 1).map(([id]) => id);
  });
  assert.deepEqual(ids, [], `ids used more than once: ${ids.join(", ")}`);
  const look = () =>
    page.$eval('[data-testid="mass"]', (el) => {
      const s = getComputedStyle(el);
      return { background: s.backgroundColor, border: s.borderTopColor, invalid: el.getAttribute("aria-invalid") };
    });
  const fine = await look();
  await page.fill('[data-testid="mass"]', "-5");
  await page.press('[data-testid="mass"]', "Tab");
  await page.waitForFunction(
    () => document.querySelector('[data-testid="mass"]')?.getAttribute("aria-invalid") === "true",
  );
  const bad = await look();
  // the .invalid rule wins over the rule for every input: the field is no longer white, its border red
  assert.notEqual(bad.background, fine.background, JSON.stringify({ fine, bad }));
  assert.notEqual(bad.border, fine.border, JSON.stringify({ fine, bad }));
  await context.close();
});
