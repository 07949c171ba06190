// Fail early, with the fix, when the package has not been built.
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";

const missing = ["pkg/pkflutter.js", "pkg/pkflutter_bg.wasm", "pkg-node/pkflutter.js", "pkg-node/pkflutter_bg.wasm"]
  .filter((f) => !existsSync(fileURLToPath(new URL(`../${f}`, import.meta.url))));
if (missing.length) {
  console.error(`not built: ${missing.join(", ")} missing; run \`npm run build\` first`);
  process.exit(1);
}
