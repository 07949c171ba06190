// Every entry of the bad-input catalogue (tests/data/invalid/, format in its
// README.md) through the JS package, with the checks tests/invalid.rs makes of
// the library: analyze() throws a PkflutterError and validate() returns the
// problem list, each with the entry's code and JSON pointer first, the words
// the entry expects in the first message, every further problem it lists
// (`also`), and for every problem a message and a path that is a JSON pointer.
// A string entry is raw text (not JSON), passed as a string (the case's text).
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { assertPkError, CODES, pk, root } from "./helpers.mjs";

const dir = join(root, "tests/data/invalid");
const files = readdirSync(dir)
  .filter((f) => f.endsWith(".json"))
  .sort();
const entries = files.map((file) => ({ file, ...JSON.parse(readFileSync(join(dir, file), "utf8")) }));

/** Why `problems` does not match `entry.expect` (none when it does), as tests/invalid.rs `check`. */
function mismatches(entry, problems, via) {
  const { code, path, message_contains: words, also = [] } = entry.expect;
  if (!Array.isArray(problems) || problems.length === 0) return [`${via} accepted the case`];
  const bad = [];
  const [first] = problems;
  if (first.code !== code || first.path !== path)
    bad.push(
      `${via}: first problem is ${first.code} at ${JSON.stringify(first.path)}, expected ${code} at ${JSON.stringify(path)}`,
    );
  for (const w of words)
    if (!first.message.includes(w))
      bad.push(`${via}: message ${JSON.stringify(first.message)} lacks ${JSON.stringify(w)}`);
  for (const a of also)
    if (!problems.some((p) => p.code === a.code && p.path === a.path))
      bad.push(`${via}: does not also report ${a.code} at ${JSON.stringify(a.path)}: ${JSON.stringify(problems)}`);
  for (const p of problems) {
    if (typeof p.message !== "string" || p.message.trim() === "")
      bad.push(`${via}: empty message for ${JSON.stringify(p)}`);
    if (typeof p.path !== "string" || (p.path !== "" && !p.path.startsWith("/")))
      bad.push(`${via}: path ${JSON.stringify(p.path)} is no pointer`);
  }
  return bad;
}

test("every catalogue entry is well formed, and every input error code is exercised", () => {
  assert.ok(entries.length >= 100, `${entries.length} entries`);
  for (const { file, description, expect } of entries) {
    assert.equal(typeof description, "string", `${file}: description`);
    assert.ok(CODES.includes(expect.code), `${file}: code ${expect.code}`);
    assert.equal(typeof expect.path, "string", `${file}: path`);
    assert.ok(
      Array.isArray(expect.message_contains) && expect.message_contains.every((w) => typeof w === "string"),
      `${file}: message_contains`,
    );
    for (const a of expect.also ?? [])
      assert.ok(typeof a.code === "string" && typeof a.path === "string", `${file}: also ${JSON.stringify(a)}`);
  }
  const codes = new Set(entries.map((e) => e.expect.code));
  for (const code of [
    "invalid_json",
    "invalid_input",
    "missing_field",
    "unknown_field",
    "unknown_reference",
    "too_large",
  ])
    assert.ok(codes.has(code), `no catalogue entry has code ${code}`);
});

for (const entry of entries) {
  test(`catalogue ${entry.file}: ${entry.description}`, () => {
    let thrown;
    try {
      pk.analyze(entry.case);
    } catch (e) {
      thrown = e;
    }
    assert.ok(thrown !== undefined, "analyze must throw");
    assertPkError(thrown);
    const bad = [
      ...mismatches(entry, thrown.problems, "analyze"),
      ...mismatches(entry, pk.validate(entry.case), "validate"),
    ];
    assert.deepEqual(bad, []);
  });
}
