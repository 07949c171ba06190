// Loaded by tests/js/browser.test.mjs under the page's CSP: the browser entry
// and the worker entry from a copy of the package in its layout
// (./pkflutter/js/, ./pkflutter/pkg/), exposed for the test to drive.
import init, * as pk from "./pkflutter/js/web.mjs";
import { createPool, PkflutterError } from "./pkflutter/js/worker.mjs";

window.pkflutterPage = init().then(() => ({ pk, createPool, PkflutterError }));
