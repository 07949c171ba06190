// pkflutter/worker: createPool() under Node (worker_threads). Results equal
// the synchronous functions' and do not depend on the pool's size; calls
// queue; an AbortSignal cancels a queued or running call (the running
// worker is ended and replaced); errors arrive as PkflutterErrors with code,
// path and problems intact.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { after, test } from "node:test";
import { createPool, PkflutterError } from "pkflutter/worker";
import { ACCENTED, accentedCase, assertPkError, pk, readCase, root, slowCase, smallCase } from "./helpers.mjs";

function cases() {
  const list = [
    smallCase(),
    readCase("tests/data/validation/single-torsion.json"),
    readCase("tests/js/cases/frame-profile.json"),
    readCase("tests/js/cases/modal-segments-stages.json"),
    readCase("tests/js/cases/quasi-steady-section.json"),
    readCase("tests/js/cases/section-eigen-kmh.json"),
  ];
  return [...list, ...list.map((c) => JSON.stringify(c))];
}

const pools = [];
function pool(options) {
  const p = createPool(options);
  pools.push(p);
  return p;
}
after(() => pools.forEach((p) => p.terminate()));

test("the same cases through pools of size 1 and 2 give the synchronous results", async () => {
  const list = cases();
  const want = list.map((c) => pk.analyze(c));
  const one = pool({ size: 1 });
  const two = pool({ size: 2 });
  assert.equal(one.size, 1);
  assert.equal(two.size, 2);
  const [a, b] = await Promise.all([
    Promise.all(list.map((c) => one.analyze(c))),
    Promise.all(list.map((c) => two.analyze(c))),
  ]);
  assert.deepEqual(a, want);
  assert.deepEqual(b, want);
});

test("non-ASCII names reach the worker's export and come back intact", async () => {
  const p = pool({ size: 1 });
  const c = accentedCase();
  for (const input of [c, JSON.stringify(c)]) {
    const r = await p.analyze(input);
    assert.equal(r.name, ACCENTED.case);
    assert.equal(r.flutter.mode, ACCENTED.mode);
  }
});

test("call runs any function of the package", async () => {
  const p = pool({ size: 2 });
  const c = smallCase();
  assert.equal(await p.call("version", []), pk.version());
  assert.deepEqual(await p.call("validate", [c]), []);
  assert.deepEqual(await p.call("validate", [{ ...c, deck_width: NaN }]), pk.validate({ ...c, deck_width: NaN }));
  assert.deepEqual(await p.call("scanlanCriterion", [c]), pk.scanlanCriterion(c));
  assert.deepEqual(await p.call("theodorsenTable", [[2, 4], "namini1992"]), pk.theodorsenTable([2, 4], "namini1992"));
  const text = "U/NB;H1\n2;-0,5\n4;-1,1\n";
  assert.deepEqual(
    await p.call("parseTable", [text, { decimalComma: true }]),
    pk.parseTable(text, { decimalComma: true }),
  );
  const r = pk.analyze(c);
  assert.equal(await p.call("curvesCsv", [r]), pk.curvesCsv(r));
  assert.equal(await p.call("summaryCsv", [JSON.stringify(r)]), pk.summaryCsv(r));
  const opts = { reduced_velocities: new Float64Array([2, 4, 8]) };
  assert.deepEqual(await p.call("derivativeCurves", [c, opts]), pk.derivativeCurves(c, opts));
  const shapes = "x;T1:torsion\n0;0\n100;1\n200;0\n";
  assert.deepEqual(await p.call("parseShapes", [shapes]), pk.parseShapes(shapes));
  const frame = JSON.stringify(readCase("examples/frame-deck-stages.json"));
  assert.deepEqual(await p.call("importFrame", [frame]), pk.importFrame(frame));
});

test("errors arrive as PkflutterErrors with code, path and problems", async () => {
  const p = pool({ size: 1 });
  assert.equal(PkflutterError, pk.PkflutterError, "the same class as require('pkflutter')'s");
  const bad = readCase("tests/js/cases/invalid-wind.json");
  let want;
  try {
    pk.analyze(bad);
  } catch (e) {
    want = e;
  }
  const got = await p.analyze(bad).then(
    () => assert.fail("should reject"),
    (e) => e,
  );
  assertPkError(got, { code: want.code, path: want.path });
  assert.deepEqual(got.problems, want.problems);
  assert.equal(got.message, want.message);
  // refused by the serializer on this thread, before any worker
  await assert.rejects(p.analyze({ ...smallCase(), deck_width: NaN }), (e) =>
    Boolean(assertPkError(e, { code: "invalid_input", path: "/deck_width" })),
  );
  await assert.rejects(p.call("theodorsenTable", [[2, 4], "scanlan"]), (e) =>
    Boolean(assertPkError(e, { code: "invalid_input", path: "/convention" })),
  );
  await assert.rejects(p.call("analyse", [{}]), (e) => Boolean(assertPkError(e, { path: "/name" })));
  await assert.rejects(p.call("analyze", {}), (e) => Boolean(assertPkError(e, { path: "/args" })));
  assert.ok((await p.analyze(smallCase())).flutter, "still works");
});

test("a bad size is a PkflutterError", () => {
  for (const size of [0, -1, 1.5, "2", 65, NaN]) {
    assert.throws(
      () => createPool({ size }),
      (e) => Boolean(assertPkError(e, { code: "invalid_input", path: "/options/size" })),
    );
  }
});

test("calls queue when every worker is busy", async () => {
  const p = pool({ size: 1 });
  const list = [slowCase(16, 0.5), smallCase(), slowCase(8, 0.5), smallCase()];
  const got = await Promise.all(list.map((c) => p.analyze(c)));
  assert.deepEqual(
    got,
    list.map((c) => pk.analyze(c)),
  );
});

test("abort: a running call rejects at once with an AbortError, its worker is replaced", async () => {
  const p = pool({ size: 1 });
  const slow = slowCase();
  const controller = new AbortController();
  const running = p.analyze(slow, { signal: controller.signal });
  const queued = p.analyze(smallCase());
  await new Promise((r) => setTimeout(r, 150));
  const t0 = performance.now();
  controller.abort();
  await assert.rejects(running, (e) => e instanceof DOMException && e.name === "AbortError");
  assert.ok(performance.now() - t0 < 100, "rejected without waiting for the computation");
  assert.deepEqual(await queued, pk.analyze(smallCase()), "the queue goes on in the new worker");
  assert.ok((await p.analyze(smallCase())).flutter);
});

test("abort: the signal's reason; a queued call; an aborted signal", async () => {
  const p = pool({ size: 1 });
  const first = p.analyze(slowCase(16, 0.25));
  const c2 = new AbortController();
  const queued = p.analyze(smallCase(), { signal: c2.signal });
  const reason = new Error("user cancelled");
  c2.abort(reason);
  await assert.rejects(queued, (e) => e === reason);
  assert.ok((await first).modes.length === 16, "the running call was not disturbed");
  await assert.rejects(p.analyze(smallCase(), { signal: AbortSignal.abort() }), { name: "AbortError" });
  const c3 = new AbortController();
  const done = await p.analyze(smallCase(), { signal: c3.signal });
  c3.abort(); // after completion: nothing happens
  assert.ok(done.flutter);
});

test("terminate rejects pending calls and later ones", async () => {
  const p = createPool({ size: 1 });
  const running = p.analyze(slowCase());
  const queued = p.analyze(smallCase());
  p.terminate();
  await assert.rejects(running, { name: "AbortError" });
  await assert.rejects(queued, { name: "AbortError" });
  await assert.rejects(p.analyze(smallCase()), { name: "AbortError" });
});

test("idle workers do not keep Node running", () => {
  const code = `import { createPool } from "pkflutter/worker";
const p = createPool({ size: 2 });
const r = await p.call("version", []);
console.log("done", r);`;
  const r = spawnSync(process.execPath, ["--input-type=module", "-e", code], {
    cwd: root,
    encoding: "utf8",
    timeout: 20000,
  });
  assert.equal(r.status, 0, r.stderr);
  assert.match(r.stdout, /^done \d/);
});
