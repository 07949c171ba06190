// A seeded run of random user actions on the real page (www/), in Debian's
// chromium through playwright-core: edits of fields and table cells with good
// and bad values, pasted tables, sets, modes, structure kinds, angles, the
// unit, the Case JSON editor, undo/redo, run, cancel, examples and reloads.
// After every step it asserts:
//   - no uncaught page error and no console error;
//   - every input marked invalid shows an error message in its host (its
//     .field, the .table-wrap around a cell), and every listed error is shown
//     at the input (or container) nearest up its JSON pointer, that input
//     being marked; the error list holds exactly the store's errors;
//   - no "NaN" or "undefined" in the page's text;
//   - the store's undo/redo history equals the test's own record of the Case
//     JSON texts; an undo (redo) restores exactly the earlier (later) text;
//   - after a reload, every input, select and textarea with a data-path and
//     the Case JSON are what they were.
//
//   PKFLUTTER_SKIP_BUILD=1 node --test tests/browser/robustness.test.mjs
//
// Environment: PKFLUTTER_UI_SEED (default below; printed), PKFLUTTER_UI_STEPS
// (default 300), CHROMIUM, PKFLUTTER_SKIP_BUILD=1 (passed to start.sh),
// PKFLUTTER_UI_URL (test a page already served, e.g. by npm start). On a
// failure: the seed, the step, the last 10 actions, and a screenshot in
// test-artifacts/browser/.

import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { artifacts, root, servePage } from "./harness.mjs";

const SEED = process.env.PKFLUTTER_UI_SEED ? Number(process.env.PKFLUTTER_UI_SEED) >>> 0 : 20261215;
const STEPS = process.env.PKFLUTTER_UI_STEPS ? Math.max(1, Number(process.env.PKFLUTTER_UI_STEPS) | 0) : 300;
const HISTORY = 200; // the store's undo depth (www/state/store.js)

const served = servePage({
  // PKFLUTTER_UI_URL: a page already served (npm start), for debugging
  url: process.env.PKFLUTTER_UI_URL,
});

/** mulberry32: a small seeded PRNG, uniform in [0, 1). */
function mulberry32(a) {
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A CSS attribute selector for data-path = p (CSS strings take JSON's \" and \\). */
const byPath = (p, tag = "") => `${tag}[data-path=${JSON.stringify(p)}]`;

const GOOD_NUMBERS = [
  "0",
  "1",
  "2.5",
  "0,3",
  "-1",
  "-0.25",
  "12",
  "+4",
  ".5",
  "5.",
  "1e3",
  "3E-2",
  "\u22123",
  " 7 ",
  "1e308",
  "123456789012345678901234567890",
];
const BAD_NUMBERS = ["", "abc", "1.2.3", "2x8", "1e309", "0x10", "1,2,3", "--1", "e5", "1 000", "½", "12abc", ","];
const STRINGS = [
  "heave",
  "torsion",
  "deck 2°",
  'ünïcode ✓ "quotes"',
  "<b>not html</b>",
  "",
  "   ",
  "x".repeat(200),
  "a/b~c",
];
const SET_NAMES = ["", "deck 2°", 'set "q"', "a/b", "tilde~x", "ünï", "deck", "plate", "box", " padded "];
const FORMS = ["scanlan", "namini1992", "polimi"];
const AXES = ["form", "heave", "sway", "twist"];
const DIRS = { heave: ["down", "up"], sway: ["downwind", "upwind"], twist: ["nose-up", "nose-down"] };
const CONVERT_TO = ["scanlan", "namini1992", "polimi"];
const BAD_TABLES = [
  "K\tH1*\n0.5\t1\n0.5\t2\n",
  "k\tH1*\n1\t2\n2\t3\n",
  "U/NB\tK\tH1*\n1\t2\t3\n2\t3\t4\n",
  "",
  "hello",
  "U/NB\tA2*\n2\t-0.1\n4\toops\n",
  "U/NB\tH1*",
  "U/NB\tH1*\n2\t1\n1\t2\n",
  "U/NB\tH1*\tH1*\n1\t2\t3\n",
  "U/NB\tH9*\n1\t2\n",
  "U/NB\tH1*\n1\t2\t3\n4\n",
  "x,y\n1,2\n",
  "1\t2\n3\t4\n",
];
const GOOD_SHAPES = [
  "x\tbend1:heave\ttors1:torsion\n0\t0\t0\n50\t0.71\t0.012\n100\t1.00\t0.017\n150\t0.71\t0.012\n200\t0\t0\n",
  "x,heave 1:heave,torsion 1:torsion,sway 1:sway\n0,0,0,0\n100,1,0.02,0.5\n200,0,0,0\n",
];
const BAD_SHAPES = ["", "x\tbend1:heave\n0\t0\n50\tabc\n", "x\tbend1\n0\t0\n", "x\tm:heave\n50\t1\n0\t0\n", "nonsense"];
const BAD_JSON = ['{ "deck_width": ', "[1, 2]", "null", '"text"', "", "42", '{"a":1}{', '{name: "x"}'];

test(`a seeded run of random user actions (seed ${SEED}, ${STEPS} steps)`, { timeout: 15 * 60 * 1000 }, async (t) => {
  console.log(`robustness: seed ${SEED} (PKFLUTTER_UI_SEED), ${STEPS} steps (PKFLUTTER_UI_STEPS)`);
  t.diagnostic(`seed ${SEED}, ${STEPS} steps`);
  const rnd = mulberry32(SEED);
  const pick = (list) => list[Math.floor(rnd() * list.length)];
  const chance = (p) => rnd() < p;

  const context = await served.browser.newContext({ viewport: { width: 1440, height: 900 }, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(`pageerror: ${e.message}`));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(`console error: ${m.text()}`);
  });

  const log = [];
  let step = 0;
  /** The test's own record of the undo history: JSON texts of the case. */
  let undo = [];
  let redo = [];
  const t0 = Date.now();

  const settle = () =>
    page.evaluate(
      () =>
        new Promise((r) =>
          requestAnimationFrame(() => setTimeout(() => requestAnimationFrame(() => setTimeout(r, 0)), 0)),
        ),
    );
  const caseText = () => page.evaluate(() => window.pkflutterPage.store.state.caseText);
  const status = () => page.textContent('[data-testid="status"]');
  const waitIdle = async (ms) => {
    try {
      await page.waitForFunction(
        () => !/Running/.test(document.querySelector('[data-testid="status"]').textContent),
        null,
        { timeout: ms },
      );
      return true;
    } catch {
      return false;
    }
  };
  const waitStarted = () =>
    page.waitForFunction(
      () =>
        window.pkflutterPage &&
        document.querySelector('[data-testid="status"]') &&
        document.querySelector('[data-testid="status"]').textContent !== "",
      null,
      { timeout: 30000 },
    );

  await page.goto(served.base);
  await waitStarted();
  await waitIdle(20000);
  await settle();

  // good tables from the core's Theodorsen functions (as in page.test.mjs)
  const goodTables = await page.evaluate(async () => {
    const pk = await import("./pkflutter/js/web.mjs");
    await pk.default();
    const make = (rv, conv, cols, sep, star, head = "U/NB", x = (u) => u) => {
      const tt = pk.theodorsenTable(rv, conv);
      const have = cols.filter((c) => tt[c]);
      return [
        [head, ...have.map((c) => c + (star ? "*" : ""))].join(sep),
        ...rv.map((u, i) => [x(u), ...have.map((c) => tt[c][i])].join(sep)),
      ].join("\n");
    };
    const all = ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"];
    return [
      make(
        Array.from({ length: 40 }, (_, i) => 0.5 + i),
        "simiu-scanlan",
        all,
        "\t",
        true,
      ),
      make(
        Array.from({ length: 12 }, (_, i) => 1 + 1.5 * i),
        "namini1992",
        ["H1", "H2", "H3", "A1", "A2", "A3"],
        ",",
        true,
      ),
      make([2, 4, 6, 8, 10, 12], "simiu-scanlan", ["H1", "A2", "A3"], "\t", false),
      make([1, 3], "namini1992", ["A2"], "\t", true),
      // as other labs send them: K = Bω/U (rows falling), 1/K = U/(ωB)
      make([2, 4, 6, 8, 10, 12], "simiu-scanlan", ["H1", "H3", "A1", "A2"], "\t", true, "K", (u) => (2 * Math.PI) / u),
      make([12, 10, 8, 6, 4, 2], "simiu-scanlan", ["H1", "A2", "A3"], ";", false, "1/K", (u) => u / (2 * Math.PI)),
    ];
  });
  // Examples of more than 30 000 characters (the IABSE 2a bridge: 12 modes at
  // 71 stations) are left out of the random walk: they take no other path
  // through the page, and every later "apply good JSON" would then fill the
  // Case JSON editor with that much text, which Playwright's fill takes
  // seconds per step to insert in headless Chromium. page.test.mjs computes
  // every example.
  const examples = (await page.$$eval('[data-testid="example-select"] option', (os) => os.map((o) => o.value))).filter(
    (f) => fs.readFileSync(path.join(root, "www", "examples", f), "utf8").length <= 30000,
  );
  const exampleText = Object.fromEntries(
    examples.map((f) => [
      f,
      JSON.stringify(JSON.parse(fs.readFileSync(path.join(root, "www", "examples", f), "utf8"))),
    ]),
  );

  /** What can be done now: the elements that exist and are enabled. */
  const snapshot = () =>
    page.evaluate(() => {
      const q = (s) => [...document.querySelectorAll(s)];
      const shown = (el) => !!(el.offsetWidth || el.offsetHeight || el.getClientRects().length);
      const usable = (el) => shown(el) && !el.disabled;
      const ids = (prefix) =>
        q(`[data-testid^="${prefix}"]`)
          .filter(usable)
          .map((el) => el.dataset.testid);
      return {
        fields: q("input[data-path], select[data-path]")
          .filter((el) => usable(el) && !el.closest("td") && el.type !== "file")
          .map((el) => ({
            path: el.dataset.path,
            select: el.tagName === "SELECT",
            numeric: el.inputMode === "decimal",
            options: el.tagName === "SELECT" ? [...el.options].map((o) => o.value) : null,
          })),
        rowFields: q("td input[data-path], td select[data-path]")
          .filter((el) => usable(el) && !(el.dataset.testid || "").startsWith("cell-"))
          .map((el) => ({
            path: el.dataset.path,
            select: el.tagName === "SELECT",
            numeric: el.inputMode === "decimal",
            options: el.tagName === "SELECT" ? [...el.options].map((o) => o.value) : null,
          })),
        cells: ids("cell-"),
        pastes: ids("table-paste-").map((s) => s.slice("table-paste-".length)),
        setKinds: ids("set-kind-"),
        setRemoves: ids("set-remove-"),
        setNames: ids("set-name-"),
        removeModes: ids("remove-mode-"),
        removeAngles: ids("remove-angle-"),
        addMode: ids("add-mode").length > 0,
        undo: ids("undo").length > 0,
        redo: ids("redo").length > 0,
        cancel: ids("cancel").length > 0,
        run: ids("run").length > 0,
        kinds: q('input[name="structure-kind"]')
          .filter(usable)
          .map((el) => el.value),
        shapes: ids("shapes-paste").length > 0,
        modalSets: q('input[name="modal-sets"]')
          .filter(usable)
          .map((el) => el.value),
        addSegment: q("button").filter((el) => usable(el) && el.textContent.trim() === "Add segment").length > 0,
        convert: ids("convert").length > 0,
      };
    });

  /** Type `value` into the element and commit it (Tab, Enter or a click elsewhere). */
  const typeInto = async (sel, value) => {
    await page.fill(sel, value);
    const how = pick(["Tab", "Tab", "Enter", "blur"]);
    if (how === "blur") await page.evaluate(() => document.activeElement && document.activeElement.blur());
    else await page.press(sel, how);
    return how;
  };
  const numberValue = () => (chance(0.6) ? pick(GOOD_NUMBERS) : pick(BAD_NUMBERS));
  const editField = async (f) => {
    const sel = byPath(f.path);
    if (f.select) {
      const v = pick(f.options);
      await page.selectOption(sel, v);
      return `select ${f.path} = ${JSON.stringify(v)}`;
    }
    const v = f.numeric ? numberValue() : pick(STRINGS);
    const how = await typeInto(sel, v);
    return `type ${JSON.stringify(v)} into ${f.path} (${how})`;
  };

  const mutateCase = (c) => {
    const what = pick([
      "name",
      "width",
      "string-width",
      "no-structure",
      "bad-set-ref",
      "no-modes",
      "unknown-field",
      "wind",
      "incidence",
      "bad-derivs",
      "as-is",
    ]);
    switch (what) {
      case "name":
        c.name = pick(STRINGS);
        break;
      case "width":
        c.deck_width = pick([10, 31.4, -2, 0, 1e6]);
        break;
      case "string-width":
        c.deck_width = "30";
        break;
      case "no-structure":
        delete c.structure;
        break;
      case "bad-set-ref":
        for (const k of Object.keys(c.structure || {}))
          if (c.structure[k] && typeof c.structure[k] === "object") c.structure[k].derivatives = "nowhere";
        break;
      case "no-modes":
        for (const k of Object.keys(c.structure || {}))
          if (c.structure[k] && typeof c.structure[k] === "object") c.structure[k].modes = [];
        break;
      case "unknown-field":
        c.colour = "blue";
        break;
      case "wind":
        c.wind = { u_min: pick([1, 50, -5]), u_max: pick([100, 20, 200]), u_step: pick([1, 0, 0.5]) };
        break;
      case "incidence":
        c.incidence = [
          { angle_deg: pick([0, 3, -3, 100]), derivatives: pick([...Object.keys(c.derivatives || {}), "missing"]) },
        ];
        break;
      case "bad-derivs":
        c.derivatives = { deck: { table: { reduced_velocity: [1, 2], H1: [1] } } };
        break;
      default:
        break;
    }
    return what;
  };

  const actions = [
    { w: 14, name: "edit field", ok: (s) => s.fields.length, run: async (s) => editField(pick(s.fields)) },
    { w: 8, name: "edit row field", ok: (s) => s.rowFields.length, run: async (s) => editField(pick(s.rowFields)) },
    {
      w: 8,
      name: "edit cell",
      ok: (s) => s.cells.length,
      run: async (s) => {
        const id = pick(s.cells);
        const v = numberValue();
        const how = await typeInto(`[data-testid="${id}"]`, v);
        return `type ${JSON.stringify(v)} into ${id} (${how})`;
      },
    },
    {
      w: 6,
      name: "paste table",
      ok: (s) => s.pastes.length,
      run: async (s) => {
        const n = pick(s.pastes);
        const good = chance(0.5);
        const text = good ? pick(goodTables) : pick(BAD_TABLES);
        await page.fill(`[data-testid="table-paste-${n}"]`, text);
        // the convention of the paste: the case's (a click), one chosen, or left incomplete
        const sameButton = await page.$(`[data-testid="table-conv-case-${n}"]`);
        const how = pick(sameButton ? ["case", "case", "chosen", "chosen", "partly"] : ["chosen", "chosen", "partly"]);
        let conv = how;
        if (how === "case") await sameButton.click();
        else {
          const keys = how === "partly" ? ["form", "heave"].slice(0, 1 + (rnd() < 0.5 ? 1 : 0)) : AXES;
          const chosen = keys.map((k) => [k, k === "form" ? pick(FORMS) : pick(DIRS[k])]);
          for (const [k, v] of chosen) await page.selectOption(`[data-testid="table-conv-${n}-${k}"]`, v);
          conv = chosen.map(([k, v]) => `${k} ${v}`).join(", ");
        }
        await page.click(`[data-testid="table-read-${n}"]`);
        // a convention other than the case's: the user converts the table, adopts its
        // convention for the case, or cancels
        let choice = "";
        if (await page.$(`[data-testid="table-choice-${n}"]`)) {
          choice = pick(["convert", "adopt", "choice-cancel"]);
          await page.click(`[data-testid="table-${choice}-${n}"]`);
        }
        // a good table in a stated convention is read, unless the user cancelled or the
        // core refused the conversion (said at the paste)
        const refused = await page
          .$eval(`[data-testid="table-paste-${n}"]`, (el) =>
            el.closest(".table-set").textContent.includes("nothing changed"),
          )
          .catch(() => false);
        const read = good && how !== "partly" && choice !== "choice-cancel" && !refused;
        return {
          text: `paste a ${good ? "good" : "bad"} table (${text.split("\n").length} lines: ${JSON.stringify(text.slice(0, 30))}) into set ${n}, convention ${conv}${choice ? `, then ${choice}` : ""}`,
          goodPaste: read ? n : null,
        };
      },
    },
    {
      w: 3,
      name: "add set",
      ok: () => true,
      run: async () => {
        const name = pick(SET_NAMES);
        await page.fill("#new-set-name", name);
        if (chance(0.5)) await page.click('[data-testid="add-set"]');
        else await page.press("#new-set-name", "Enter");
        return `add set ${JSON.stringify(name)}`;
      },
    },
    {
      w: 2,
      name: "remove set",
      ok: (s) => s.setRemoves.length,
      run: async (s) => {
        const id = pick(s.setRemoves);
        await page.click(`[data-testid="${id}"]`);
        return `click ${id}`;
      },
    },
    {
      w: 2,
      name: "rename set",
      ok: (s) => s.setNames.length,
      run: async (s) => {
        const id = pick(s.setNames);
        const name = pick(SET_NAMES);
        const how = await typeInto(`[data-testid="${id}"]`, name);
        return `rename ${id} to ${JSON.stringify(name)} (${how})`;
      },
    },
    {
      w: 4,
      name: "set kind",
      ok: (s) => s.setKinds.length,
      run: async (s) => {
        const id = pick(s.setKinds);
        const kind = pick(["table", "theodorsen", "quasi_steady"]);
        await page.selectOption(`[data-testid="${id}"]`, kind);
        return `${id} = ${kind}`;
      },
    },
    {
      w: 3,
      name: "add mode",
      ok: (s) => s.addMode,
      run: async () => {
        await page.click('[data-testid="add-mode"]');
        return "add mode";
      },
    },
    {
      w: 3,
      name: "remove mode",
      ok: (s) => s.removeModes.length,
      run: async (s) => {
        const id = pick(s.removeModes);
        await page.click(`[data-testid="${id}"]`);
        return `click ${id}`;
      },
    },
    {
      w: 4,
      name: "structure kind",
      ok: (s) => s.kinds.length,
      run: async (s) => {
        const k = pick(s.kinds);
        await page.check(`input[name="structure-kind"][value="${k}"]`);
        return `structure kind ${k}`;
      },
    },
    {
      w: 3,
      name: "add angle",
      ok: () => true,
      run: async () => {
        await page.click('[data-testid="add-angle"]');
        return "add angle";
      },
    },
    {
      w: 2,
      name: "remove angle",
      ok: (s) => s.removeAngles.length,
      run: async (s) => {
        const id = pick(s.removeAngles);
        await page.click(`[data-testid="${id}"]`);
        return `click ${id}`;
      },
    },
    {
      w: 2,
      name: "unit",
      ok: () => true,
      run: async () => {
        const u = pick(["m/s", "km/h"]);
        await page.selectOption("#f-unit", u);
        return `unit ${u}`;
      },
    },
    {
      w: 3,
      name: "apply good JSON",
      ok: () => true,
      run: async () => {
        const c = JSON.parse(await caseText());
        const what = mutateCase(c);
        await page.fill('[data-testid="case-json"]', JSON.stringify(c, null, chance(0.5) ? 2 : 0));
        await page.click('[data-testid="json-apply"]');
        return `apply Case JSON (${what})`;
      },
    },
    {
      w: 2,
      name: "apply bad JSON",
      ok: () => true,
      run: async () => {
        const text = pick(BAD_JSON);
        await page.fill('[data-testid="case-json"]', text);
        if (chance(0.7)) await page.click('[data-testid="json-apply"]');
        else await page.press('[data-testid="case-json"]', "Control+Enter");
        return `apply bad Case JSON ${JSON.stringify(text)}`;
      },
    },
    {
      w: 2,
      name: "revert JSON",
      ok: () => true,
      run: async () => {
        await page.click('[data-testid="json-revert"]');
        return "revert Case JSON";
      },
    },
    {
      w: 7,
      name: "undo",
      ok: (s) => s.undo,
      run: async () => {
        if (chance(0.2)) {
          await page.focus('[data-testid="run"]');
          await page.keyboard.press("Control+z");
          return { text: "undo (Ctrl+Z)", undo: true };
        }
        await page.click('[data-testid="undo"]');
        return { text: "undo", undo: true };
      },
    },
    {
      w: 8,
      name: "redo",
      ok: (s) => s.redo,
      run: async () => {
        await page.click('[data-testid="redo"]');
        return { text: "redo", redo: true };
      },
    },
    {
      w: 4,
      name: "run",
      ok: (s) => s.run,
      run: async () => {
        await page.click('[data-testid="run"]');
        const wait = chance(0.5);
        if (wait) await waitIdle(5000);
        return `run${wait ? " and wait" : ""}: ${await status()}`;
      },
    },
    {
      w: 2,
      name: "run and cancel",
      ok: (s) => s.run,
      run: async () => {
        await page.click('[data-testid="run"]');
        await page.waitForTimeout(Math.floor(rnd() * 40));
        const can = await page.isEnabled('[data-testid="cancel"]');
        if (can) await page.click('[data-testid="cancel"]');
        return `run, then ${can ? "cancel" : "nothing to cancel"}: ${await status()}`;
      },
    },
    {
      w: 1,
      name: "cancel",
      ok: (s) => s.cancel,
      run: async () => {
        await page.click('[data-testid="cancel"]');
        return "cancel";
      },
    },
    {
      w: 2,
      name: "load example",
      ok: () => examples.length,
      run: async () => {
        const f = pick(examples);
        await page.selectOption('[data-testid="example-select"]', f);
        await page.click('[data-testid="example-load"]');
        await page.waitForFunction((text) => window.pkflutterPage.store.state.caseText === text, exampleText[f], {
          timeout: 10000,
        });
        await waitIdle(10000);
        return `load example ${f}`;
      },
    },
    {
      w: 3,
      name: "paste mode shapes",
      ok: (s) => s.shapes,
      run: async () => {
        const good = chance(0.5);
        const text = good ? pick(GOOD_SHAPES) : pick(BAD_SHAPES);
        await page.fill('[data-testid="shapes-paste"]', text);
        await page.click('[data-testid="shapes-read"]');
        return `paste ${good ? "good" : "bad"} mode shapes ${JSON.stringify(text.slice(0, 30))}`;
      },
    },
    {
      w: 2,
      name: "modal sets",
      ok: (s) => s.modalSets.length,
      run: async (s) => {
        const v = pick(s.modalSets);
        await page.check(`input[name="modal-sets"][value="${v}"]`);
        return `modal derivative sets: ${v}`;
      },
    },
    {
      w: 1,
      name: "add segment",
      ok: (s) => s.addSegment,
      run: async () => {
        await page.click('button:text-is("Add segment")');
        return "add segment";
      },
    },
    {
      w: 1,
      name: "convert",
      ok: (s) => s.convert,
      run: async () => {
        const to = pick(CONVERT_TO);
        await page.selectOption("#convert-to", to);
        const dirs = [];
        for (const k of ["heave", "sway", "twist"]) {
          const v = pick(DIRS[k]);
          await page.selectOption(`#convert-to-${k}`, v);
          dirs.push(v);
        }
        await page.click('[data-testid="convert"]');
        return `convert tables to ${to} ${dirs.join(" ")}: ${await page.textContent("#convert-msg")}`;
      },
    },
    {
      w: 1,
      name: "Ctrl+Enter in a field",
      ok: (s) => s.fields.some((f) => !f.select),
      run: async (s) => {
        const f = pick(s.fields.filter((x) => !x.select));
        const v = f.numeric ? numberValue() : pick(STRINGS);
        await page.fill(byPath(f.path), v);
        await page.press(byPath(f.path), "Control+Enter");
        return `type ${JSON.stringify(v)} into ${f.path}, Ctrl+Enter (run)`;
      },
    },
    { w: 3, name: "reload", ok: () => true, run: async () => ({ text: "reload", reload: true }) },
  ];

  /** The invariants after every step; returns a list of failures. */
  const check = () =>
    page.evaluate(() => {
      const out = [];
      const app = document.getElementById("app");
      const shown = (el) => !!(el.offsetWidth || el.offsetHeight || el.getClientRects().length);
      const describe = (el) =>
        `${el.tagName.toLowerCase()}${el.id ? "#" + el.id : ""}${el.dataset.testid ? `[data-testid="${el.dataset.testid}"]` : ""}${el.dataset.path !== undefined ? `[data-path="${el.dataset.path}"]` : ""}`;
      const messagesIn = (host, deep = false) =>
        host
          ? [
              ...host.querySelectorAll(
                host.matches(".set") && !deep ? ':scope > [data-testid="field-error"]' : '[data-testid="field-error"]',
              ),
            ]
              .filter(shown)
              .map((e) => e.textContent.replace(/\s+/g, " ").trim())
          : [];
      const norm = (s) => String(s).replace(/\s+/g, " ").trim();
      const isInput = (el) => ["INPUT", "SELECT", "TEXTAREA"].includes(el.tagName);
      const marked = (el) => el.getAttribute("aria-invalid") === "true" || el.classList.contains("invalid");
      // where a message of this input appears (ui/fields.js, views/*.js)
      const hostOf = (el) => {
        if (el.closest("td")) return el.closest(".table-wrap");
        if (el.id === "case-json") return el.closest("fieldset");
        if (el.id === "new-set-name") return el.closest(".add-row");
        // a set's name: its messages right under the set's head row (views/derivatives.js)
        if ((el.dataset.testid || "").startsWith("set-name-")) return el.closest(".set");
        return el.closest(".field");
      };
      // 1. every marked input shows a message in its host
      for (const el of app.querySelectorAll('[aria-invalid="true"], .invalid')) {
        if (!shown(el)) continue;
        const host = hostOf(el);
        if (!host) out.push(`${describe(el)} is marked invalid but has no host for its message`);
        else if (!messagesIn(host).length)
          out.push(`${describe(el)} is marked invalid but no error message is shown at it`);
      }
      // 2. the error list holds the store's errors (views/error-box.js), each shown at its place
      const s = window.pkflutterPage.store.state;
      const items = [...[...s.local].map(([p, e]) => ({ path: p, message: e.message }))];
      for (const p of s.problems) items.push({ path: p.path || "", message: p.message });
      if (s.runError)
        for (const p of s.runError.problems || [{ path: "", message: s.runError.message }])
          items.push({ path: p.path || "", message: p.message });
      const box = document.querySelector('[data-testid="error"]');
      const listed = box ? box.querySelectorAll("li").length : 0;
      if (listed !== items.length) out.push(`the error list shows ${listed} entries, the store has ${items.length}`);
      if (items.length && !(box && shown(box))) out.push("errors exist but the error list is hidden");
      const everywhere = messagesIn(app);
      const parent = (p) => (p === "" ? null : p.lastIndexOf("/") <= 0 ? "" : p.slice(0, p.lastIndexOf("/")));
      const esc = (p) => `[data-path="${CSS.escape(p)}"]`;
      // anchors with no data-path element: the new-set field, set names, the wind card
      const special = (p) => {
        if (p === "newset") return document.getElementById("new-set-name");
        if (p.startsWith("rename:")) {
          const name = p.slice("rename:".length);
          const ptr = "/derivatives/" + name.replace(/~/g, "~0").replace(/\//g, "~1");
          const set = [...app.querySelectorAll(".set")].find((x) => x.dataset.path === ptr);
          return set ? set.querySelector('input[data-testid^="set-name-"]') : null;
        }
        if (p === "/wind") return document.getElementById("sec-wind");
        return null;
      };
      for (const it of items) {
        const m = norm(it.message);
        if (!everywhere.some((x) => x.includes(m))) {
          out.push(`error at ${JSON.stringify(it.path)} "${m}" is listed but shown at no field`);
          continue;
        }
        let p = it.path;
        let el = null;
        while (p !== null) {
          el = special(p) || app.querySelector(esc(p));
          if (el) break;
          const colon = /^[a-z]+:/.exec(p);
          p = colon ? p.slice(colon[0].length) : parent(p);
        }
        if (!el) {
          out.push(`error at ${JSON.stringify(it.path)} "${m}": no element for it or a parent`);
          continue;
        }
        if (isInput(el)) {
          if (!marked(el))
            out.push(`error at ${JSON.stringify(it.path)} "${m}": ${describe(el)} is not marked invalid`);
          const host = hostOf(el);
          if (!messagesIn(host).some((x) => x.includes(m)))
            out.push(`error at ${JSON.stringify(it.path)} "${m}" is not shown at ${describe(el)}`);
        } else {
          const host = el.closest(".table-wrap, .set, .card") || el;
          if (!messagesIn(host, true).some((x) => x.includes(m)))
            out.push(
              `error at ${JSON.stringify(it.path)} "${m}" is not shown in ${describe(host)} (for ${describe(el)})`,
            );
        }
      }
      // 3. what was typed and not applied stays in its field (README: input rules)
      for (const [p, e] of s.local) {
        if (e.raw === undefined) continue;
        const el = special(p) || app.querySelector(`input${esc(p)}, textarea${esc(p)}`);
        if (!el)
          out.push(
            `the text ${JSON.stringify(e.raw)} typed at ${JSON.stringify(p)} is kept with its error "${norm(e.message)}" but no field shows it`,
          );
        else if (el.value !== e.raw)
          out.push(
            `${describe(el)} shows ${JSON.stringify(el.value)}, not the text typed ${JSON.stringify(e.raw)} (error "${norm(e.message)}")`,
          );
      }
      // 4. no NaN or undefined as text
      const text = document.body.innerText;
      const bad = /\bNaN\b|\bundefined\b/.exec(text);
      if (bad)
        out.push(
          `the page shows "${bad[0]}": …${text.slice(Math.max(0, bad.index - 80), bad.index + 40).replace(/\s+/g, " ")}…`,
        );
      for (const el of document.querySelectorAll("input, select"))
        if (/^(NaN|undefined)$/.test(el.value)) out.push(`${describe(el)} holds ${el.value}`);
      // 5. undo and redo enabled exactly when there is something to undo/redo
      const u = document.querySelector('[data-testid="undo"]');
      const r = document.querySelector('[data-testid="redo"]');
      if (!u || u.disabled !== !s.undo.length)
        out.push(`undo button ${u && u.disabled ? "disabled" : "enabled"} with ${s.undo.length} undo steps`);
      if (!r || r.disabled !== !s.redo.length)
        out.push(`redo button ${r && r.disabled ? "disabled" : "enabled"} with ${s.redo.length} redo steps`);
      return {
        failures: out,
        caseText: s.caseText,
        undo: s.undo,
        redo: s.redo,
        json: document.querySelector('[data-testid="case-json"]').value,
        jsonFocused: document.activeElement && document.activeElement.id === "case-json",
      };
    });

  const inputsNow = () =>
    page.evaluate(() => {
      const out = {};
      for (const el of document.querySelectorAll("input[data-path], select[data-path], textarea[data-path]")) {
        const k = el.dataset.path;
        out[k] = k in out ? `${out[k]} | ${el.value}` : el.value;
      }
      return out;
    });

  const fail = async (message) => {
    const shot = path.join(artifacts, `robustness-seed${SEED}-step${step}.png`);
    await page.screenshot({ path: shot, fullPage: true }).catch(() => {});
    const last = log
      .slice(-10)
      .map((l) => `  ${l}`)
      .join("\n");
    const err = new assert.AssertionError({
      message: `robustness: seed ${SEED} (rerun with PKFLUTTER_UI_SEED=${SEED}), step ${step}: ${message}\nlast actions:\n${last}\nstatus: ${await status().catch(() => "?")}\nscreenshot: ${shot}`,
    });
    err.robustness = true;
    throw err;
  };
  /** Run fn; anything it throws (a timeout, a closed page) becomes an informative failure. */
  const guard = async (what, fn) => {
    try {
      return await fn();
    } catch (e) {
      if (e.robustness) throw e;
      const text = await page.evaluate(() => document.body.innerText.slice(0, 600)).catch(() => "?");
      return fail(`${what}: ${e.message.split("\n")[0]}\n${errors.join("\n")}\npage text: ${text}`);
    }
  };

  const counts = {};
  let prev = await caseText();
  for (step = 1; step <= STEPS; step++) {
    const snap = await snapshot();
    const possible = actions.filter((a) => a.ok(snap));
    let x = rnd() * possible.reduce((a, b) => a + b.w, 0);
    let action = possible[possible.length - 1];
    for (const a of possible) {
      x -= a.w;
      if (x < 0) {
        action = a;
        break;
      }
    }
    counts[action.name] = (counts[action.name] || 0) + 1;
    log.push(`${step}: ${action.name} …`);
    const res = await guard(`the action "${action.name}" failed`, () => action.run(snap));
    log.pop();
    const r = typeof res === "string" ? { text: res } : res;
    log.push(`${step}: ${r.text}`);

    if (r.reload) {
      await page.evaluate(() => document.activeElement && document.activeElement.blur && document.activeElement.blur());
      await settle();
      const before = await inputsNow();
      const json = await page.inputValue('[data-testid="case-json"]');
      const text = await caseText();
      await guard("the page did not start again after the reload", async () => {
        await page.reload();
        await waitStarted();
      });
      if (!(await waitIdle(8000))) {
        log.push(`${step}: (still running after the reload: cancel)`);
        await guard("cancel after the reload", () => page.click('[data-testid="cancel"]'));
      }
      await settle();
      const afterInputs = await inputsNow();
      if (errors.length) await fail(errors.join("\n"));
      if ((await caseText()) !== text) await fail(`after the reload the case differs:\n${text}\n${await caseText()}`);
      if ((await page.inputValue('[data-testid="case-json"]')) !== json)
        await fail(
          `after the reload the Case JSON editor differs:\nbefore: ${json.slice(0, 400)}\nafter: ${(await page.inputValue('[data-testid="case-json"]')).slice(0, 400)}`,
        );
      const diff = [...new Set([...Object.keys(before), ...Object.keys(afterInputs)])]
        .filter((k) => before[k] !== afterInputs[k])
        .map((k) => `  ${k}: ${JSON.stringify(before[k])} before, ${JSON.stringify(afterInputs[k])} after`);
      if (diff.length) await fail(`after the reload the inputs differ:\n${diff.join("\n")}`);
      undo = [];
      redo = [];
    } else {
      await settle();
    }

    const c = await guard("the checks failed to run", check);
    if (errors.length) await fail(errors.join("\n"));
    if (c.failures.length) await fail(c.failures.join("\n"));
    // the undo history, against the test's own record
    const cur = c.caseText;
    if (r.undo) {
      const expected = undo.pop();
      if (cur !== expected) await fail(`undo gave\n${cur}\nexpected the earlier case\n${expected}`);
      redo.push(prev);
    } else if (r.redo) {
      const expected = redo.pop();
      if (cur !== expected) await fail(`redo gave\n${cur}\nexpected the later case\n${expected}`);
      undo.push(prev);
    } else if (!r.reload && cur !== prev) {
      undo = [...undo, prev].slice(-HISTORY);
      redo = [];
    }
    if (JSON.stringify(c.undo) !== JSON.stringify(undo))
      await fail(`the store's undo history (${c.undo.length}) differs from the record (${undo.length})`);
    if (JSON.stringify(c.redo) !== JSON.stringify(redo))
      await fail(`the store's redo history (${c.redo.length}) differs from the record (${redo.length})`);
    if ((r.undo || r.redo) && !c.jsonFocused && c.json !== JSON.stringify(JSON.parse(cur), null, 2))
      await fail(`after ${r.text} the Case JSON editor shows\n${c.json.slice(0, 400)}`);
    if (r.goodPaste !== undefined && r.goodPaste !== null) {
      const sel = `[data-testid="table-paste-${r.goodPaste}"]`;
      const still = await page
        .$eval(sel, (el) => el.value !== "" || el.classList.contains("invalid"))
        .catch(() => true);
      if (still)
        await fail(
          `a good table was not read into set ${r.goodPaste}: ${await page.textContent('[data-testid="error"]')}`,
        );
    }
    prev = cur;
  }
  const seconds = ((Date.now() - t0) / 1000).toFixed(1);
  console.log(`robustness: seed ${SEED}: ${STEPS} steps in ${seconds} s; actions: ${JSON.stringify(counts)}`);
  t.diagnostic(`${STEPS} steps in ${seconds} s`);
  await page.screenshot({ path: path.join(artifacts, "robustness.png"), fullPage: true });
  await context.close();
});
