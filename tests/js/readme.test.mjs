// The package README's examples are tests: every ```js node block of
// js/README.md runs as an ES module that imports the package by its name
// (Node resolves "pkflutter" to this package through its "exports"), and the
// comment after each console.log(...) is checked against the output.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { root } from "./helpers.mjs";

const readme = readFileSync(join(root, "js", "README.md"), "utf8");
const blocks = [...readme.matchAll(/```js node\n([\s\S]*?)```/g)].map((m) => m[1]);

test("the README has runnable Node examples", () => {
  assert.ok(blocks.length >= 3, `found ${blocks.length} blocks`);
});

blocks.forEach((code, i) => {
  test(`README example ${i + 1} runs and prints what it says`, () => {
    const dir = join(root, "target", "readme-examples");
    mkdirSync(dir, { recursive: true });
    const file = join(dir, `example-${i + 1}.mjs`);
    writeFileSync(file, code);
    const out = execFileSync(process.execPath, [file], { cwd: root, encoding: "utf8" });
    // `console.log(...); // TEXT` promises that TEXT is printed.
    const printed = out.replace(/\s+/g, " ");
    for (const m of code.matchAll(/console\.log\(.*\);\s*\/\/ (.+)$/gm)) {
      assert.ok(printed.includes(m[1].replace(/\s+/g, " ")), `example ${i + 1} should print ${m[1]}; printed:\n${out}`);
    }
  });
});
