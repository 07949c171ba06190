#!/usr/bin/env node
// Static server for the pkflutter page: serves www/ only, on 127.0.0.1.
// No dependencies. Port: $PORT, else 8080; PORT=0 picks a free port.
// Prints "pkflutter page: http://127.0.0.1:PORT/" once listening.
//
// Usage: node scripts/serve.mjs [--root DIR]
// (scripts/start.sh prepares www/pkg, www/examples and www/vendor first.)

import http from "node:http";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
let root = path.resolve(here, "..", "www");
const argRoot = process.argv.indexOf("--root");
if (argRoot > 0 && process.argv[argRoot + 1]) root = path.resolve(process.argv[argRoot + 1]);

const HOST = "127.0.0.1";
const PORT = process.env.PORT === undefined || process.env.PORT === "" ? 8080 : Number(process.env.PORT);

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".webmanifest": "application/manifest+json; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ico": "image/x-icon",
  ".txt": "text/plain; charset=utf-8",
  ".md": "text/plain; charset=utf-8",
  ".ts": "text/plain; charset=utf-8",
  ".map": "application/json; charset=utf-8",
};

function send(res, status, body, headers = {}) {
  res.writeHead(status, { "Content-Type": "text/plain; charset=utf-8", ...headers });
  res.end(body);
}

const server = http.createServer((req, res) => {
  if (req.method !== "GET" && req.method !== "HEAD") {
    send(res, 405, "method not allowed\n", { Allow: "GET, HEAD" });
    return;
  }
  let pathname;
  try {
    pathname = decodeURIComponent(new URL(req.url, "http://localhost").pathname);
  } catch {
    send(res, 400, "bad request\n");
    return;
  }
  if (pathname.includes("\0")) {
    send(res, 400, "bad request\n");
    return;
  }
  let file = path.resolve(root, "." + pathname);
  if (file !== root && !file.startsWith(root + path.sep)) {
    send(res, 403, "forbidden\n");
    return;
  }
  fs.stat(file, (err, st) => {
    if (!err && st.isDirectory()) {
      if (!pathname.endsWith("/")) {
        res.writeHead(301, { Location: pathname + "/" });
        res.end();
        return;
      }
      file = path.join(file, "index.html");
    }
    fs.stat(file, (err2, st2) => {
      if (err2 || !st2.isFile()) {
        send(res, 404, "not found\n");
        return;
      }
      const type = MIME[path.extname(file).toLowerCase()] || "application/octet-stream";
      res.writeHead(200, {
        "Content-Type": type,
        "Content-Length": st2.size,
        "Cache-Control": "no-cache",
        "X-Content-Type-Options": "nosniff",
      });
      if (req.method === "HEAD") {
        res.end();
        return;
      }
      fs.createReadStream(file).pipe(res);
    });
  });
});

server.on("error", (e) => {
  console.error(`pkflutter page: cannot listen on ${HOST}:${PORT}: ${e.message}`);
  process.exit(1);
});

server.listen(PORT, HOST, () => {
  const { port } = server.address();
  console.log(`pkflutter page: http://${HOST}:${port}/`);
});

for (const sig of ["SIGINT", "SIGTERM"]) {
  process.on(sig, () => process.exit(0));
}
