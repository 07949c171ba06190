// The static server alone (no browser): 127.0.0.1 only, www/ only, MIME types.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import http from "node:http";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
let server;
let port;
let dir;

function get(p, method = "GET") {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: "127.0.0.1", port, path: p, method }, (res) => {
      let body = "";
      res.on("data", (d) => {
        body += d;
      });
      res.on("end", () => resolve({ status: res.statusCode, type: res.headers["content-type"], body }));
    });
    req.on("error", reject);
    req.end();
  });
}

before(async () => {
  // a scratch root with one file of each kind, and a secret next to it
  dir = fs.mkdtempSync(path.join(os.tmpdir(), "pkflutter-serve-"));
  fs.mkdirSync(path.join(dir, "www", "pkg"), { recursive: true });
  fs.writeFileSync(path.join(dir, "secret.txt"), "secret");
  fs.writeFileSync(path.join(dir, "www", "index.html"), "<!doctype html><title>t</title>");
  fs.writeFileSync(path.join(dir, "www", "pkg", "x_bg.wasm"), Buffer.from([0, 0x61, 0x73, 0x6d, 1, 0, 0, 0]));
  fs.writeFileSync(path.join(dir, "www", "app.js"), "export {};");
  server = spawn(process.execPath, [path.join(root, "scripts", "serve.mjs"), "--root", path.join(dir, "www")], {
    env: { ...process.env, PORT: "0" },
    stdio: ["ignore", "pipe", "inherit"],
  });
  port = await new Promise((resolve, reject) => {
    let out = "";
    server.stdout.on("data", (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) resolve(Number(m[1]));
    });
    server.on("exit", (c) => reject(new Error(`serve.mjs exited with ${c}`)));
  });
});

after(() => {
  server.kill("SIGTERM");
  fs.rmSync(dir, { recursive: true, force: true });
});

test("serves index.html, JS and wasm with their MIME types", async () => {
  const index = await get("/");
  assert.equal(index.status, 200);
  assert.match(index.type, /^text\/html/);
  assert.match((await get("/app.js")).type, /^text\/javascript/);
  const wasm = await get("/pkg/x_bg.wasm");
  assert.equal(wasm.status, 200);
  assert.equal(wasm.type, "application/wasm");
  assert.equal((await get("/pkg/x_bg.wasm", "HEAD")).status, 200);
});

test("serves nothing outside its root", async () => {
  assert.equal((await get("/nope.js")).status, 404);
  for (const p of ["/../secret.txt", "/%2e%2e/secret.txt", "/pkg/..%2f..%2fsecret.txt", "/%2e%2e%2fsecret.txt"]) {
    const r = await get(p);
    assert.ok(r.status === 403 || r.status === 404, `${p}: ${r.status}`);
    assert.ok(!r.body.includes("secret"), p);
  }
  assert.equal((await get("/", "POST")).status, 405);
});
