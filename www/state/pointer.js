// JSON pointers (RFC 6901) into plain case objects, and a deep copy.

/** @param {unknown} v */
export function clone(v) {
  return v === undefined ? undefined : JSON.parse(JSON.stringify(v));
}

/** @param {string | number} s */
export function ptrEscape(s) {
  return String(s).replace(/~/g, "~0").replace(/\//g, "~1");
}

/** @param {string} base @param {...(string | number)} parts */
export function ptrJoin(base, ...parts) {
  return base + parts.map((p) => "/" + ptrEscape(p)).join("");
}

/** @param {string} ptr @returns {string[]} */
export function ptrParts(ptr) {
  if (!ptr) return [];
  return ptr
    .slice(1)
    .split("/")
    .map((s) => s.replace(/~1/g, "/").replace(/~0/g, "~"));
}

/** The parent of a pointer ("" for a top-level field, null for ""). @param {string} ptr */
export function ptrParent(ptr) {
  if (ptr === "") return null;
  const i = ptr.lastIndexOf("/");
  return i <= 0 ? "" : ptr.slice(0, i);
}

/** @param {any} obj @param {string} ptr @returns {any} */
export function ptrGet(obj, ptr) {
  let cur = obj;
  for (const p of ptrParts(ptr)) {
    if (cur === null || typeof cur !== "object") return undefined;
    cur = cur[p];
  }
  return cur;
}

/**
 * Set (value !== undefined) or delete (value === undefined) at ptr, creating
 * objects on the way.
 * @param {any} obj @param {string} ptr @param {unknown} value
 */
export function ptrSet(obj, ptr, value) {
  const parts = ptrParts(ptr);
  let cur = obj;
  for (let i = 0; i < parts.length - 1; i++) {
    const p = parts[i];
    if (cur[p] === null || typeof cur[p] !== "object") cur[p] = /^\d+$/.test(parts[i + 1]) ? [] : {};
    cur = cur[p];
  }
  const last = parts[parts.length - 1];
  if (value === undefined) {
    if (Array.isArray(cur)) cur[Number(last)] = null;
    else delete cur[last];
  } else {
    cur[Array.isArray(cur) ? Number(last) : last] = value;
  }
}
