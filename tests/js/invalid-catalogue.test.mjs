// Every entry of the bad-input catalogue (tests/data/invalid/) through the
// JS API: analyze() throws a PkflutterError with the catalogue's code and path and a
// message containing the expected words; validate() lists the same problem.
// String entries are raw text (not JSON), passed as a JSON string.
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { assertPkError, pk, root } from "./helpers.mjs";

const dir = join(root, "tests/data/invalid");
const files = readdirSync(dir)
  .filter((f) => f.endsWith(".json"))
  .sort();

test("the catalogue has entries", () => {
  assert.ok(files.length >= 100, `${files.length} entries`);
});

for (const file of files) {
  const entry = JSON.parse(readFileSync(join(dir, file), "utf8"));
  test(`catalogue ${file}: ${entry.description}`, () => {
    const { code, path, message_contains: words = [] } = entry.expect;
    let thrown;
    try {
      pk.analyze(entry.case);
    } catch (e) {
      thrown = e;
    }
    assert.ok(thrown !== undefined, "analyze must throw");
    assertPkError(thrown, { code, path });
    for (const w of words)
      assert.ok(thrown.message.includes(w), `message ${JSON.stringify(thrown.message)} lacks ${JSON.stringify(w)}`);
    const problems = pk.validate(entry.case);
    assert.ok(problems.length >= 1);
    assert.equal(problems[0].code, code);
    assert.equal(problems[0].path, path);
  });
}
