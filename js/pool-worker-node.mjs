// A worker of the Node pool (js/worker-node.mjs starts it with
// worker_threads): the Node glue, loaded synchronously.
import { createRequire } from "node:module";
import { parentPort } from "node:worker_threads";
import { serve } from "./pool-serve.mjs";

const require = createRequire(import.meta.url);
const onMessage = serve(
  async () => require("../pkg-node/pkflutter.js"),
  (m) => parentPort.postMessage(m),
);
parentPort.on("message", onMessage);
