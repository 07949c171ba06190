// Size of the shipped .wasm, raw and gzip -9: `npm run size` (after a build).
// Same numbers as `wc -c pkg/pkflutter_bg.wasm; gzip -9c pkg/pkflutter_bg.wasm | wc -c`.
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";

export function report(file) {
  const bytes = readFileSync(file);
  const gz = gzipSync(bytes, { level: 9 }).length;
  const kb = (n) => `${(n / 1024).toFixed(1)} KiB`;
  console.log(`${file}: ${bytes.length} bytes raw (${kb(bytes.length)}), ${gz} bytes gzip -9 (${kb(gz)})`);
  return { raw: bytes.length, gzip: gz };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  report(fileURLToPath(new URL("../pkg/pkflutter_bg.wasm", import.meta.url)));
}
