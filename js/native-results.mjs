// Native reference numbers for the wasm tests (tests/wasm.rs) and JS tests.
//
// Runs the native command-line program (`cargo run --release --bin pkflutter`)
// on every examples/*.json, tests/data/validation/*.json (the validation
// cases) and tests/js/cases/*.json (cases for the bindings), and writes
// target/native-results.json:
//   { "generated_by": ..., "entries": [ { "file", "case" (the file's text),
//     "result" (stdout JSON) | "error" (stderr, for an invalid case) } ] }
// tests/wasm.rs embeds that file with include_str!, so cargo rebuilds the
// wasm test whenever it changes, and `npm run test:wasm` always regenerates
// it first: the wasm numbers are compared with the native build of the same
// source, never with numbers frozen at some earlier commit.
import { execFileSync, spawnSync } from "node:child_process";
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("..", import.meta.url));
const out = join(root, "target", "native-results.json");

export function caseFiles() {
  const list = (dir) =>
    (existsSync(join(root, dir)) ? readdirSync(join(root, dir)) : [])
      .filter((f) => f.endsWith(".json"))
      .sort()
      .map((f) => `${dir}/${f}`);
  return [...list("examples"), ...list("tests/data/validation"), ...list("tests/js/cases")];
}

/** Build the native CLI once and return a function running it on a file
 * (with flags before it, e.g. ["--csv"]). */
export function nativeCli() {
  execFileSync("cargo", ["build", "--release", "-q", "--bin", "pkflutter"], { cwd: root, stdio: "inherit" });
  const meta = JSON.parse(
    execFileSync("cargo", ["metadata", "--format-version", "1", "--no-deps"], { cwd: root, encoding: "utf8" }),
  );
  const exe = join(meta.target_directory, "release", process.platform === "win32" ? "pkflutter.exe" : "pkflutter");
  return (file, flags = []) => spawnSync(exe, [...flags, file], { cwd: root, encoding: "utf8", maxBuffer: 1 << 28 });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const run = nativeCli();
  const entries = caseFiles().map((file) => {
    const r = run(file);
    const entry = { file, case: readFileSync(join(root, file), "utf8") };
    if (r.status === 0) entry.result = JSON.parse(r.stdout);
    else if (r.status === 2) entry.error = r.stderr;
    else throw new Error(`pkflutter ${file} failed (status ${r.status}): ${r.stderr}`);
    return entry;
  });
  mkdirSync(join(root, "target"), { recursive: true });
  writeFileSync(out, JSON.stringify({ generated_by: "js/native-results.mjs", entries }, null, 1) + "\n");
  console.log(`native results of ${entries.length} cases written to ${out}`);
}
