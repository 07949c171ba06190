// Declarations of js/web.mjs (browsers and bundlers; "pkflutter" outside Node and "pkflutter/web").
export * from "./types.js";

/** What init can load the WebAssembly module from. */
export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;
export type SyncInitInput = BufferSource | WebAssembly.Module;

/** Load the WebAssembly module once, before any other call: with no argument
 * it fetches pkflutter_bg.wasm next to pkg/pkflutter.js. */
export default function init(options?: { module_or_path?: InitInput | Promise<InitInput> }): Promise<void>;
export { init };
/** Load the WebAssembly module synchronously (workers; this build under Node). */
export function initSync(options: { module: SyncInitInput }): void;
