// A worker of the browser pool (js/worker.mjs starts it as a module Web
// Worker): the web glue, reached by a relative path that holds in the
// package layout (js/ beside pkg/), loaded once (fetching
// pkg/pkflutter_bg.wasm unless the pool passes the module or its bytes).
import init, * as raw from "../pkg/pkflutter.js";
import { serve } from "./pool-serve.mjs";

const onMessage = serve(
  async (wasm) => {
    await init(wasm === undefined ? undefined : { module_or_path: wasm });
    return raw;
  },
  (m) => self.postMessage(m),
);
self.onmessage = (e) => onMessage(e.data);
