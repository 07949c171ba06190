// The browser build (pkg/, wasm-pack --target web) is an ES module with an
// init function; under Node it needs the bytes: initSync({ module }) or
// await init({ module_or_path }). Same answers as the Node build.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { pk, smallCase, throwsPk } from "./helpers.mjs";

const bytes = readFileSync(new URL("../../pkg/pkflutter_bg.wasm", import.meta.url));

test("pkg/ loads with await init({ module_or_path }) and matches pkg-node/", async () => {
  const web = await import("../../pkg/pkflutter.js");
  await web.default({ module_or_path: bytes });
  assert.equal(web.version(), pk.version());
  const c = smallCase();
  assert.deepEqual(web.analyze(c), pk.analyze(c));
  assert.deepEqual(web.validate({}), pk.validate({}));
  throwsPk(() => web.analyze(undefined), { code: "invalid_input", path: "" });
  assert.deepEqual(web.parseTable("U/NB,H1\n2,-1\n4,-2\n"), pk.parseTable("U/NB,H1\n2,-1\n4,-2\n"));
});

test("pkg/ also exports initSync", async () => {
  const web = await import("../../pkg/pkflutter.js?sync");
  web.initSync({ module: new WebAssembly.Module(bytes) });
  assert.deepEqual(web.theodorsenTable([2, 4], "namini1992"), pk.theodorsenTable([2, 4], "namini1992"));
});
