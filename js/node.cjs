"use strict";
// pkflutter under Node, for `require` (and, through js/node.mjs, `import`:
// both load this one file, so there is one WebAssembly instance and one
// PkflutterError class per process): the public API of js/api.mjs (as its
// generated CommonJS twin js/api.cjs) over the Node glue
// (../pkg-node/pkflutter.js, wasm-pack --target nodejs), which loads the
// .wasm synchronously. Nothing to call first; init and initSync exist so that
// code written for browsers runs unchanged.
const raw = require("../pkg-node/pkflutter.js");
const { createApi, PkflutterError } = require("./api.cjs");

const api = createApi(raw);

/** Nothing to do under Node (the module is loaded synchronously). */
async function init() {}

/** Nothing to do under Node (the module is loaded synchronously). */
function initSync() {}

module.exports = {
  ...api,
  PkflutterError,
  init,
  initSync,
  default: init,
};
