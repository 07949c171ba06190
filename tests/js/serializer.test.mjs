// The JS layer's strict serializer (js/api.mjs, toJsonText): every kind of
// value JSON cannot hold is refused with its code and the JSON pointer of the
// value (RFC 6901), all problems in one pass; what it accepts becomes the
// same text as JSON.stringify's, so an object reads exactly as its JSON text.
import assert from "node:assert/strict";
import { test } from "node:test";
import vm from "node:vm";
import { jsonProblems, PkflutterError as EsmError, toJsonText } from "../../js/api.mjs";
import { assertPkError, pk, smallCase, throwsPk } from "./helpers.mjs";

class Point {
  constructor() {
    this.x = 1;
  }
}

// [what, value, code, message words]; each is put at /a/b~1c/0/d~0e below
const REFUSED = [
  ["NaN", NaN, "invalid_input", ["NaN", "finite number"]],
  ["Infinity", Infinity, "invalid_input", ["Infinity"]],
  ["-Infinity", -Infinity, "invalid_input", ["-Infinity"]],
  ["a function", () => 1, "invalid_input", ["a function"]],
  ["a symbol", Symbol("s"), "invalid_input", ["a symbol"]],
  ["a BigInt", 5n, "invalid_input", ["a BigInt"]],
  ["a Map", new Map([["a", 1]]), "invalid_input", ["a Map", "Object.fromEntries"]],
  ["a Set", new Set([1]), "invalid_input", ["a Set"]],
  ["a Date", new Date(0), "invalid_input", ["a Date"]],
  ["a RegExp", /x/, "invalid_input", ["a RegExp"]],
  ["a Promise", Promise.resolve(1), "invalid_input", ["a Promise", "await"]],
  ["an Error", new TypeError("x"), "invalid_input", ["an Error"]],
  ["a WeakMap", new WeakMap(), "invalid_input", ["WeakMap"]],
  ["a WeakSet", new WeakSet(), "invalid_input", ["WeakSet"]],
  ["an ArrayBuffer", new ArrayBuffer(8), "invalid_input", ["binary data"]],
  ["a DataView", new DataView(new ArrayBuffer(8)), "invalid_input", ["binary data"]],
  ["a BigInt64Array", new BigInt64Array(2), "invalid_input", ["binary data"]],
  ["a BigUint64Array", new BigUint64Array(2), "invalid_input", ["binary data"]],
  ["a class instance", new Point(), "invalid_input", ["an instance of Point", "plain object"]],
  ["a boxed string", new String("x"), "invalid_input", ["an instance of String"]],
  ["a PkflutterError", new EsmError([]), "invalid_input", ["an Error"]],
];

const at = "/a/b~1c/0/d~0e";
const wrap = (v) => ({ a: { "b/c": [{ "d~e": v }] } });

for (const [what, value, code, words] of REFUSED) {
  test(`serializer refuses ${what} with its path`, () => {
    const problems = jsonProblems(wrap(value));
    assert.equal(problems.length, 1, JSON.stringify(problems));
    assert.deepEqual([problems[0].code, problems[0].path], [code, at]);
    for (const w of words) assert.ok(problems[0].message.includes(w), `${problems[0].message} lacks ${w}`);
    assert.ok(problems[0].message.startsWith('"d~e" is'), problems[0].message);
    const err = assertPkError(
      (() => {
        try {
          toJsonText(wrap(value));
        } catch (e) {
          return e;
        }
      })(),
      { code, path: at, Class: EsmError },
    );
    assert.match(err.message, new RegExp(`^${code} at /a/b~1c/0/d~0e: `));
    // through the package: analyze throws it, validate lists it
    throwsPk(() => pk.analyze({ ...smallCase(), name: wrap(value) }), { code, path: `/name${at}` });
    assert.deepEqual(
      pk.validate({ ...smallCase(), name: wrap(value) }).map((p) => [p.code, p.path]),
      [[code, `/name${at}`]],
    );
  });
}

test("undefined: absent as a property, refused as the argument of toJsonText, in an array, as an empty slot", () => {
  assert.equal(toJsonText({ a: undefined, b: 1 }), '{"b":1}');
  assert.deepEqual(
    jsonProblems(undefined).map((p) => p.path),
    [""],
  );
  const [u] = jsonProblems({ list: [1, undefined] });
  assert.equal(u.path, "/list/1");
  assert.match(u.message, /^element 1 of "list" is undefined/);
  const [h] = jsonProblems({ list: [1, , 3] }); // eslint-disable-line no-sparse-arrays
  assert.equal(h.path, "/list/1");
  assert.match(h.message, /empty slot/);
  const [t] = jsonProblems([NaN]);
  assert.equal(t.message.slice(0, 30), "element 0 of the argument is N");
});

test("cycles and deep nesting are too_large, named where they occur", () => {
  const c = { a: { b: [] } };
  c.a.b.push(c.a);
  const [p] = jsonProblems(c);
  assert.deepEqual([p.code, p.path], ["too_large", "/a/b/0"]);
  assert.match(p.message, /circular reference .*"\/a"/);
  const self = [];
  self.push(self);
  assert.match(jsonProblems(self)[0].message, /refers back to the argument itself/);
  let deep = 1;
  for (let i = 0; i < 64; i++) deep = [deep];
  assert.deepEqual(jsonProblems(deep), []);
  deep = [deep];
  const [d] = jsonProblems(deep);
  assert.equal(d.code, "too_large");
  assert.equal(d.path, "/0".repeat(64));
  assert.match(d.message, /nested more than 64 levels/);
  // the same object twice, not nested in itself, is no cycle
  const shared = { x: 1 };
  assert.equal(toJsonText({ a: shared, b: [shared, shared] }), '{"a":{"x":1},"b":[{"x":1},{"x":1}]}');
});

test("every problem is collected in one pass, in document order", () => {
  const problems = jsonProblems({ a: NaN, b: [1, Infinity, () => 0], c: { d: new Map() } });
  assert.deepEqual(
    problems.map((p) => p.path),
    ["/a", "/b/1", "/b/2", "/c/d"],
  );
  const err = throwsPk(() => pk.analyze({ a: NaN, b: [1, Infinity] }), { code: "invalid_input", path: "/a" });
  assert.equal(err.problems.length, 2);
  assert.match(err.message, /\(and 1 more problem, see error\.problems\)$/);
  assert.equal(jsonProblems(new Array(500).fill(NaN)).length, 100, "at most 100");
});

test("accepted values give JSON.stringify's text: integers as integers, -0 as 0, typed arrays as arrays", () => {
  const v = { i: 3, f: 0.1, z: -0, big: 2 ** 60, e: 1e-300, s: "x\u2028/~", b: [true, false, null], n: {} };
  assert.equal(toJsonText(v), JSON.stringify(v));
  assert.equal(toJsonText({ t: new Float64Array([1, 0.5]), u: new Uint8Array([7]) }), '{"t":[1,0.5],"u":[7]}');
  assert.deepEqual(
    jsonProblems({ t: new Float32Array([1, NaN]) }).map((p) => p.path),
    ["/t/1"],
  );
  assert.equal(toJsonText(Object.assign(Object.create(null), { a: 1 })), '{"a":1}');
  // a plain object or array from another realm is plain
  assert.equal(toJsonText(vm.runInNewContext("({ a: [1, 2], b: { c: 'd' } })")), '{"a":[1,2],"b":{"c":"d"}}');
  // symbol keys and non-enumerable properties are not part of JSON
  const o = { a: 1, [Symbol("s")]: 2 };
  Object.defineProperty(o, "hidden", { value: NaN, enumerable: false });
  assert.equal(toJsonText(o), '{"a":1}');
});

test("a getter that throws is reported, not propagated", () => {
  const o = {
    get a() {
      throw new Error("boom");
    },
  };
  const [p] = jsonProblems(o);
  assert.equal(p.path, "/a");
  assert.match(p.message, /threw an exception \(boom\)/);
});

test("a Proxy that throws, or a revoked one, is reported, not propagated", () => {
  const hostile = new Proxy(
    {},
    {
      ownKeys() {
        throw new Error("no keys");
      },
    },
  );
  const { proxy, revoke } = Proxy.revocable({}, {});
  revoke();
  assert.deepEqual(
    jsonProblems({ a: hostile, b: [proxy] }).map((p) => [p.path, p.message]),
    [
      ["/a", 'reading "a" threw an exception (no keys)'],
      [
        "/b/0",
        `reading element 0 of "b" threw an exception (${(() => {
          try {
            Array.isArray(proxy);
          } catch (e) {
            return e.message;
          }
        })()})`,
      ],
    ],
  );
  // the walk's stack is left consistent: a later sibling is still checked
  assert.deepEqual(
    jsonProblems([hostile, { x: NaN }]).map((p) => p.path),
    ["/0", "/1/x"],
  );
});

test("a case object reads exactly as its JSON text, and typed arrays as arrays", () => {
  const c = smallCase();
  assert.equal(toJsonText(c), JSON.stringify(c));
  const t = pk.theodorsenTable(new Float64Array([2, 4, 8]), "namini1992");
  assert.deepEqual(t, pk.theodorsenTable([2, 4, 8], "namini1992"));
});

test("arguments are located where the core locates them", () => {
  throwsPk(() => pk.theodorsenTable([2, NaN], "namini1992"), { path: "/reduced_velocities/1" });
  throwsPk(() => pk.theodorsenTable([2, 4], Symbol("c")), { path: "/convention" });
  throwsPk(() => pk.parseTable("U/NB,H1\n2,-1\n4,-2\n", { decimalComma: NaN }), { path: "/options/decimalComma" });
  throwsPk(() => pk.parseTable(() => "text"), { path: "/text" });
  throwsPk(() => pk.convertTable({ reduced_velocity: [2, 4], H1: [0, new Date()] }, "namini1992", "simiu-scanlan"), {
    path: "/H1/1",
  });
  // problems of several arguments together
  const e = throwsPk(() => pk.convertTable({ H1: [NaN] }, 1n, "namini1992"), { path: "/H1/0" });
  assert.deepEqual(
    e.problems.map((p) => p.path),
    ["/H1/0", "/from"],
  );
});

test("PkflutterError: name, code, path, problems, message", () => {
  const e = new pk.PkflutterError([
    { code: "missing_field", path: "/wind", message: "wind is missing" },
    { code: "invalid_input", path: "", message: "two" },
    { code: "invalid_input", path: "", message: "three" },
  ]);
  assert.ok(e instanceof Error);
  assert.equal(e.name, "PkflutterError");
  assert.equal(e.message, "missing_field at /wind: wind is missing (and 2 more problems, see error.problems)");
  assert.equal(String(e).split(":")[0], "PkflutterError");
  assert.deepEqual([e.code, e.path, e.problems.length], ["missing_field", "/wind", 3]);
  assert.equal(new pk.PkflutterError([]).message, "invalid_input at /: the input is invalid");
  const esm = new EsmError([{ code: "invalid_input", path: "", message: "x" }]);
  assert.equal(esm.message, "invalid_input at /: x");
});

test("a WebAssembly trap is not relabelled as a PkflutterError", async () => {
  const { callRaw } = await import("../../js/api.mjs");
  const raw = {
    analyzeText() {
      throw new WebAssembly.RuntimeError("unreachable");
    },
  };
  assert.throws(
    () => callRaw(raw, "analyze", [{}]),
    (e) => e instanceof WebAssembly.RuntimeError && !(e instanceof EsmError),
  );
});
