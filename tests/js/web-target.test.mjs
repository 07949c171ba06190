// The browser entry (js/web.mjs over pkg/, wasm-pack --target web) is an ES
// module with an init function; under Node it needs the bytes: initSync({
// module }) or await init({ module_or_path }). Same answers as the Node
// entry, same kind of errors.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { pk, smallCase, throwsPk } from "./helpers.mjs";

const bytes = readFileSync(new URL("../../pkg/pkflutter_bg.wasm", import.meta.url));

// first: this process has not loaded the web glue yet
test("before init, a call says to call init first", async () => {
  const web = await import("pkflutter/web");
  assert.throws(() => web.analyze(smallCase()), /call `await init\(\)`/);
});

test("pkflutter/web loads with await init({ module_or_path }) and matches the Node entry", async () => {
  const web = await import("pkflutter/web");
  assert.equal(await web.default({ module_or_path: bytes }), undefined);
  assert.equal(web.init, web.default);
  assert.equal(web.version(), pk.version());
  const c = smallCase();
  assert.deepEqual(web.analyze(c), pk.analyze(c));
  assert.deepEqual(web.analyze(JSON.stringify(c)), pk.analyze(c));
  assert.deepEqual(web.validate({}), pk.validate({}));
  assert.deepEqual(web.validate({ deck_width: NaN }), pk.validate({ deck_width: NaN }));
  const Class = web.PkflutterError; // the web entry's own class
  throwsPk(() => web.analyze(undefined), { code: "invalid_input", path: "", Class });
  throwsPk(() => web.analyze({ ...c, name: new Map() }), { code: "invalid_input", path: "/name", Class });
  assert.deepEqual(web.parseTable("U/NB,H1\n2,-1\n4,-2\n"), pk.parseTable("U/NB,H1\n2,-1\n4,-2\n"));
  const r = pk.analyze(c);
  assert.equal(web.curvesCsv(r), pk.curvesCsv(r));
});

test("pkflutter/web also exports initSync", async () => {
  const web = await import("../../js/web.mjs?sync");
  web.initSync({ module: new WebAssembly.Module(bytes) });
  assert.deepEqual(web.theodorsenTable([2, 4], "namini1992"), pk.theodorsenTable([2, 4], "namini1992"));
});

test("the browser entry reaches the glue by a relative path of the package layout", () => {
  for (const f of ["web.mjs", "pool-worker.mjs"]) {
    const src = readFileSync(new URL(`../../js/${f}`, import.meta.url), "utf8");
    assert.match(src, /from "\.\.\/pkg\/pkflutter\.js"/, f);
  }
});
