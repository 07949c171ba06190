// importModes: modes from a finite-element export, the same as
// `pkflutter --import-modes` (tests/import_modes.rs checks the conversion).
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { nativeCli } from "../../js/native-results.mjs";
import { pk, root, throwsPk } from "./helpers.mjs";

const dir = join(root, "tests/data/import/iabse-2a");
const options = JSON.parse(readFileSync(join(dir, "options.json"), "utf8"));
const files = {
  modal: readFileSync(join(dir, "modal.json"), "utf8"),
  element: readFileSync(join(dir, "element.json"), "utf8"),
};

test("importModes gives the CLI's modal block and the IABSE 2a example's", () => {
  const got = pk.importModes(files, options);
  const example = JSON.parse(readFileSync(join(root, "examples/iabse-2a-bb3.json"), "utf8"));
  assert.deepEqual(got.modal, example.structure.modal);
  assert.equal(got.report.nodes, 71);
  assert.deepEqual(got.report.modes, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
  const cli = nativeCli()(join(dir, "options.json"), ["--import-modes"]);
  assert.equal(cli.status, 0, cli.stderr);
  assert.deepEqual(JSON.parse(cli.stdout), { modal: got.modal });
});

test("importModes reads tables and names the file, line and column of a bad cell", () => {
  const table = {
    nodes: "node,x,y,z\n1,0,0,0\n2,10,0,0\n",
    shapes: "node,mode,uy,uz,rx\n1,1,0,0.5,0\n2,1,0,1,0.01\n",
    modes: "mode,frequency_hz\n1,0.2\n",
  };
  const o = {
    format: "table",
    files: { nodes: "nodes.csv", shapes: "shapes.csv", modes: "modes.csv" },
    axes: { span: "+x", wind: "+y", up: "+z" },
    damping_ratio: 0.005,
    mass_normalized: true,
  };
  const got = pk.importModes(table, o);
  assert.deepEqual(got.modal.modes[0].heave, [-0.5, -1]);
  assert.deepEqual(got.modal.modes[0].torsion, [0, -0.01]);
  throwsPk(() => pk.importModes({ ...table, shapes: table.shapes.replace("0.5", "NaN") }, o), {
    code: "invalid_input",
    path: "/files/shapes/2/uz",
  });
  throwsPk(() => pk.importModes(table, { ...o, axes: { span: "+x", wind: "+y", up: "-z" } }), {
    code: "invalid_input",
    path: "/axes",
  });
  throwsPk(() => pk.importModes(table, { ...o, damping_ratio: NaN }), { path: "/damping_ratio" });
  throwsPk(() => pk.importModes({ ...table, modes: 3 }, o), { code: "invalid_input", path: "/files/modes" });
});
