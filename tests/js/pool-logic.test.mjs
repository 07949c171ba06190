// js/pool.mjs with fake workers: what a real pool cannot be made to do on
// demand (a WebAssembly trap in a worker, a worker that dies), and that the
// protocol carries the raw exports' text unchanged. The fake raw exports take
// what the real ones take: each text as UTF-8 bytes (a Uint8Array).
import assert from "node:assert/strict";
import { test } from "node:test";
import * as codec from "../../js/api.mjs";
import { poolFactory } from "../../js/pool.mjs";
import { serve } from "../../js/pool-serve.mjs";

/** The text of a raw export's argument: UTF-8 bytes (checked), or undefined. */
function text(bytes) {
  if (bytes === undefined) return undefined;
  assert.ok(bytes instanceof Uint8Array, `a raw export got ${typeof bytes}, not bytes`);
  return new TextDecoder("utf-8", { fatal: true }).decode(bytes);
}

/** Fake workers running `serve` over `raw` in this thread; `log` records
 * starts and terminations. */
function fakes(raw, log) {
  let n = 0;
  return () => {
    const me = ++n;
    log.push(`start ${me}`);
    let onMessage, onError;
    const handle = serve(
      async () => raw,
      (m) => queueMicrotask(() => onMessage?.(m)),
    );
    return {
      post: (m) => {
        if (m.type === "call" && m.raw === "dieText") queueMicrotask(() => onError(new Error(`worker ${me} died`)));
        else handle(m);
      },
      listen(a, b) {
        onMessage = a;
        onError = b;
      },
      terminate: () => log.push(`terminate ${me}`),
    };
  };
}

test("a trap in a worker rejects with a WebAssembly.RuntimeError and replaces the worker", async () => {
  const log = [];
  const raw = {
    analyzeText(bytes) {
      const t = text(bytes);
      if (t.includes("trap")) throw new WebAssembly.RuntimeError("unreachable");
      return `{"ok":${t}}`;
    },
    validateText: () => "[]",
  };
  const createPool = poolFactory(codec, fakes(raw, log), () => 1);
  const pool = createPool();
  assert.deepEqual(await pool.analyze({ a: 1 }), { ok: { a: 1 } });
  await assert.rejects(
    pool.analyze({ trap: true }),
    (e) => e instanceof WebAssembly.RuntimeError && e.message === "unreachable",
  );
  assert.deepEqual(log, ["start 1", "terminate 1", "start 2"]);
  assert.deepEqual(await pool.analyze({ b: 2 }), { ok: { b: 2 } });
  pool.terminate();
});

test("problems thrown in a worker arrive as the codec's PkflutterError", async () => {
  const raw = {
    analyzeText() {
      throw JSON.stringify([
        { code: "missing_field", path: "/wind", message: "wind is missing" },
        { code: "invalid_input", path: "/deck_width", message: "deck width is -1" },
      ]);
    },
  };
  const pool = poolFactory(codec, fakes(raw, []), () => 2)();
  await assert.rejects(
    pool.analyze({}),
    (e) =>
      e instanceof codec.PkflutterError &&
      e.code === "missing_field" &&
      e.path === "/wind" &&
      e.problems.length === 2 &&
      e.message === "missing_field at /wind: wind is missing (and 1 more problem, see error.problems)",
  );
  pool.terminate();
});

test("a worker that dies rejects its call; the next call gets a new worker", async () => {
  const log = [];
  const raw = { analyzeText: (bytes) => text(bytes) };
  const spawn = fakes(raw, log);
  const createPool = poolFactory(
    {
      ...codec,
      prepareCall: (name, args) => (name === "die" ? { raw: "dieText", texts: [] } : codec.prepareCall(name, args)),
    },
    spawn,
    () => 1,
  );
  const pool = createPool({ size: 1 });
  await assert.rejects(pool.call("die", []), /worker 1 died/);
  assert.deepEqual(await pool.analyze({ x: 1 }), { x: 1 });
  assert.deepEqual(log, ["start 1", "terminate 1", "start 2"]);
  pool.terminate();
});

test("texts cross unchanged: what the raw export gets is what the synchronous layer passes", async () => {
  const seen = [];
  const raw = {
    theodorsenTableText: (...bytes) => {
      seen.push(bytes.map(text));
      return "{}";
    },
  };
  const pool = poolFactory(codec, fakes(raw, []), () => 1)();
  await pool.call("theodorsenTable", [new Float64Array([2, 4]), "namini1992"]);
  await pool.call("theodorsenTable", ["[2,4]", undefined]);
  codec.createApi(raw).theodorsenTable([2, 4], "namini1992");
  assert.deepEqual(seen, [
    ["[2,4]", '"namini1992"'],
    ["[2,4]", undefined],
    ["[2,4]", '"namini1992"'],
  ]);
  pool.terminate();
});
