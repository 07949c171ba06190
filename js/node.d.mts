// Declarations of js/node.mjs ("pkflutter" and "pkflutter/node" under Node, import).
export * from "./types.js";

/** Nothing to do under Node (the module loads synchronously); for code shared with browsers. */
export default function init(options?: unknown): Promise<void>;
export { init };
/** Nothing to do under Node (the module loads synchronously). */
export function initSync(options?: unknown): void;
