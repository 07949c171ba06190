// Unpaired UTF-16 surrogates in a JS value (js/api.mjs, the walk of
// toJsonText): a string or a property key holding half of a surrogate pair
// cannot be written as UTF-8 text, so it is refused at its JSON pointer
// (a key: at its object's) as invalid_input, never passed on to the core as
// a \ud800 escape (which the core's reader refuses as invalid_json of "a
// string" that was an object). Texts given as strings keep the U+FFFD
// replacement (tests/js/analyze.test.mjs).
import assert from "node:assert/strict";
import { test } from "node:test";
import { jsonProblems, PkflutterError, toJsonText } from "../../js/api.mjs";
import { pk, smallCase, throwsPk } from "./helpers.mjs";

const HIGH = "\uD800";
const LOW = "\uDC00";
const BRIDGE = "\u{1F309}"; // 🌉, the pair \uD83C\uDF09

/** [where, string, position of the lone half] for a half at the start, middle and end. */
function placed(half) {
  return [
    ["start", `${half}orsion`, 0],
    ["middle", `Tor${half}sion`, 3],
    ["end", `Torsion${half}`, 7],
  ];
}

function checkMessage(message, half, at) {
  const unit = `\\u${half.charCodeAt(0).toString(16).toUpperCase()}`;
  assert.ok(message.includes(`unpaired UTF-16 surrogate, ${unit}, at position ${at} `), message);
  assert.ok(message.includes("cannot be written as UTF-8 text"), message);
  assert.ok(message.isWellFormed(), "the message itself holds no lone surrogate");
  assert.ok(!message.includes("JSON"), message);
}

for (const [kind, half] of [
  ["high", HIGH],
  ["low", LOW],
]) {
  for (const [where, name, at] of placed(half)) {
    test(`a lone ${kind} surrogate at the ${where} of a string is refused at its path`, () => {
      const path = "/structure/section/modes/1/name";
      const c = smallCase();
      c.structure.section.modes[1].name = name;
      const problems = jsonProblems(c);
      assert.deepEqual(
        problems.map((p) => [p.code, p.path]),
        [["invalid_input", path]],
      );
      assert.ok(problems[0].message.startsWith('"name" is a string: "'), problems[0].message);
      checkMessage(problems[0].message, half, at);
      assert.throws(
        () => toJsonText(c),
        (e) => e instanceof PkflutterError && e.path === path,
      );
      const err = throwsPk(() => pk.analyze(c), { code: "invalid_input", path });
      assert.equal(err.problems.length, 1);
      checkMessage(err.message, half, at);
      assert.deepEqual(
        pk.validate(c).map((p) => [p.code, p.path]),
        [["invalid_input", path]],
      );
      // in an array too
      assert.deepEqual(
        jsonProblems({ list: [1, "ok", name] }).map((p) => p.path),
        ["/list/2"],
      );
    });

    test(`a lone ${kind} surrogate at the ${where} of a key is refused at its object's path, the key named`, () => {
      const c = smallCase();
      c.structure.section.modes[1][name] = 1;
      const [p, ...rest] = jsonProblems(c);
      assert.deepEqual(rest, []);
      assert.deepEqual([p.code, p.path], ["invalid_input", "/structure/section/modes/1"]);
      assert.ok(p.message.startsWith('element 1 of "modes" has a key that is not well-formed: "'), p.message);
      const shown = name.replace(half, `\\u${half.charCodeAt(0).toString(16).toUpperCase()}`);
      assert.ok(p.message.includes(`"${shown}"`), p.message);
      assert.ok(p.message.endsWith("; rename the key"), p.message);
      checkMessage(p.message, half, at);
      throwsPk(() => pk.analyze(c), { code: "invalid_input", path: "/structure/section/modes/1" });
      assert.deepEqual(
        pk.validate(c).map((q) => q.path),
        ["/structure/section/modes/1"],
      );
      // a key of the argument itself
      assert.deepEqual(
        jsonProblems({ [name]: 1 }).map((q) => [q.path, q.message.slice(0, 46)]),
        [["", "the argument has a key that is not well-formed"]],
      );
    });
  }
}

test("a surrogate pair (an emoji) passes and comes back; only the unpaired half beside a pair is refused", () => {
  const c = smallCase();
  c.name = `${BRIDGE} deck ${BRIDGE}`;
  c.structure.section.modes[1].name = `T${BRIDGE}`;
  assert.deepEqual(jsonProblems(c), []);
  assert.equal(toJsonText(c), JSON.stringify(c));
  const r = pk.analyze(c);
  assert.equal(r.name, c.name);
  assert.equal(r.flutter.mode, `T${BRIDGE}`);
  assert.deepEqual(jsonProblems({ [`k${BRIDGE}`]: BRIDGE }), []);
  // a half right after or before a pair, or a pair's halves reversed
  const cases = [
    [`${BRIDGE}\uD83C`, 2],
    [`\uDF09${BRIDGE}`, 0],
    [`\uD83C\uD83C\uDF09`, 0],
    [`\uDF09\uD83C`, 0],
  ];
  for (const [s, at] of cases) {
    const problems = jsonProblems({ s });
    assert.equal(problems.length, 1, s);
    assert.ok(problems[0].message.includes(`at position ${at} `), problems[0].message);
  }
  assert.ok(jsonProblems({ s: `\uDF09\uD83C` })[0].message.includes("(in UTF-16 code units from 0; the first of 2)"));
});

test("surrogate problems are collected with the others, in document order; a bad key's value is not walked", () => {
  const problems = jsonProblems({ a: NaN, b: [`x${LOW}`], [`c${HIGH}`]: { d: NaN }, e: { f: `${HIGH}` }, g: Infinity });
  assert.deepEqual(
    problems.map((p) => p.path),
    ["/a", "/b/0", "", "/e/f", "/g"],
  );
  const err = throwsPk(() => pk.analyze({ ...smallCase(), name: `n${HIGH}`, deck_width: NaN }), {
    code: "invalid_input",
  });
  assert.deepEqual(
    err.problems.map((p) => p.path),
    ["/name", "/deck_width"],
  );
  assert.ok(err.message.isWellFormed(), err.message);
});

test("a long string is shown around the surrogate, a pair never cut in two", () => {
  const s = `${"a".repeat(100)}${BRIDGE}${"b".repeat(19)}${LOW}${"c".repeat(100)}`;
  const [p] = jsonProblems({ s });
  assert.ok(p.message.includes(`at position 121 `), p.message);
  assert.ok(p.message.includes(`"...${BRIDGE}${"b".repeat(19)}\\uDC00${"c".repeat(19)}..."`), p.message);
  assert.ok(p.message.isWellFormed());
});

/** Run `f` as on an engine without String.prototype.isWellFormed/toWellFormed
 * (Node 18, Firefox before 119), whose absence the layer checks per call. */
function withoutWellFormed(f) {
  const proto = String.prototype;
  const saved = [
    Object.getOwnPropertyDescriptor(proto, "isWellFormed"),
    Object.getOwnPropertyDescriptor(proto, "toWellFormed"),
  ];
  delete proto.isWellFormed;
  delete proto.toWellFormed;
  try {
    assert.equal(typeof "".isWellFormed, "undefined");
    return f();
  } finally {
    Object.defineProperty(proto, "isWellFormed", saved[0]);
    Object.defineProperty(proto, "toWellFormed", saved[1]);
  }
}

test("without isWellFormed/toWellFormed: the same refusals, and a string argument still reads as U+FFFD", () => {
  const withThem = jsonProblems({ a: `x${HIGH}`, b: [`${LOW}${BRIDGE}`], [`k${LOW}`]: 1, ok: BRIDGE });
  assert.equal(withThem.length, 3);
  assert.deepEqual(
    withoutWellFormed(() => jsonProblems({ a: `x${HIGH}`, b: [`${LOW}${BRIDGE}`], [`k${LOW}`]: 1, ok: BRIDGE })),
    withThem,
  );
  const table = pk.theodorsenTable([2, 4], "namini1992");
  for (const run of [(f) => f(), withoutWellFormed]) {
    const e = run(() => throwsPk(() => pk.convertTable(table, `a${HIGH}`, "namini1992"), { path: "/from" }));
    assert.equal(e.code, "invalid_input");
    assert.ok(e.message.includes('"a\uFFFD"'), e.message);
  }
});
