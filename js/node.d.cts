// Declarations of js/node.cjs ("pkflutter" and "pkflutter/node" under Node, require).
export * from "./types.js";

/** Nothing to do under Node (the module loads synchronously); for code shared with browsers. */
export declare function init(options?: unknown): Promise<void>;
/** Nothing to do under Node (the module loads synchronously). */
export declare function initSync(options?: unknown): void;
export { init as default };
