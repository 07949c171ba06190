// Errors and warnings shown at the input they concern.
//
// Every input (or hint, or table) that can carry a message for a case path
// registers that path as an *anchor* while it renders, naming the *host*
// where the message text appears (its own field, or the table around a
// cell). After each render the App places every message at the nearest
// anchor up its JSON pointer (an error at /structure/section/modes/3/name
// with no such input lands on the modes table), and renders again if the
// placement changed. Paths with a prefix ("paste:/derivatives/deck/table",
// "rename:deck") fall back to the path after the prefix.

import { createContext, useContext } from "./html.js";
import { ptrParent } from "../state/pointer.js";

/** @typedef {{path: string, message: string, kind: 'error' | 'warning'}} Item */
/** @typedef {{byAnchor: Map<string, 'error' | 'warning'>, byHost: Map<string, Item[]>}} Placement */

/** path -> host, for the render under way */
const anchors = new Map();

export function resetAnchors() {
  anchors.clear();
}

/** @type {Placement} */
export const EMPTY = { byAnchor: new Map(), byHost: new Map() };
export const PlacementContext = createContext(EMPTY);

/** The nearest registered anchor of `path`, or null. @param {string} path @returns {string | null} */
export function anchorFor(path) {
  /** @type {string | null} */
  let p = path;
  while (p !== null) {
    if (anchors.has(p)) return p;
    const colon = /^[a-z]+:/.exec(p);
    if (colon) return anchorFor(p.slice(colon[0].length));
    p = ptrParent(p);
  }
  return null;
}

/** @param {Item[]} items @returns {Placement} */
export function place(items) {
  /** @type {Placement} */
  const out = { byAnchor: new Map(), byHost: new Map() };
  for (const item of items) {
    const a = anchorFor(item.path);
    if (a === null) continue;
    if (item.kind === "error" || !out.byAnchor.has(a)) out.byAnchor.set(a, item.kind);
    const host = anchors.get(a);
    const list = out.byHost.get(host) || [];
    list.push(item);
    out.byHost.set(host, list);
  }
  return out;
}

/** @param {Placement} a @param {Placement} b */
export function samePlacement(a, b) {
  const key = (/** @type {Placement} */ p) => JSON.stringify([[...p.byAnchor], [...p.byHost]]);
  return key(a) === key(b);
}

/**
 * Register `path` as an anchor (messages shown in `host`, default the path
 * itself) and return its state: 'error', 'warning' or null.
 * @param {string} path @param {string} [host]
 */
export function useAnchor(path, host) {
  anchors.set(path, host ?? path);
  return useContext(PlacementContext).byAnchor.get(path) || null;
}

/** The messages placed in `host`. @param {string} host */
export function useHostMessages(host) {
  return useContext(PlacementContext).byHost.get(host) || [];
}
