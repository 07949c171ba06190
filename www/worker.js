// Module worker: runs analyze() off the main thread so the page never
// freezes. The page cancels a run by terminating this worker.
// Messages in:  {id, case}
// Messages out: {ready: true, version} once, then {id, ok: true, result, ms}
//               or {id, ok: false, error: {message, code, path, problems}}.

import init, { analyze, version } from './pkg/pkflutter.js';

function plain(v) {
  // The package returns plain objects; convert Maps defensively.
  if (v instanceof Map) return Object.fromEntries(Array.from(v, ([k, x]) => [k, plain(x)]));
  if (Array.isArray(v)) return v.map(plain);
  if (v && typeof v === 'object') {
    const o = {};
    for (const [k, x] of Object.entries(v)) o[k] = plain(x);
    return o;
  }
  return v;
}

function errorInfo(e) {
  return {
    message: String((e && e.message) || e),
    code: e && e.code,
    path: e && e.path,
    problems: e && e.problems ? plain(e.problems) : undefined,
  };
}

const ready = init().then(
  () => {
    self.postMessage({ ready: true, version: version() });
  },
  (e) => {
    self.postMessage({ ready: false, error: errorInfo(e) });
    throw e;
  },
);

self.onmessage = async (ev) => {
  const { id } = ev.data;
  try {
    await ready;
  } catch (e) {
    self.postMessage({ id, ok: false, error: errorInfo(e) });
    return;
  }
  const t0 = performance.now();
  try {
    const result = plain(analyze(ev.data.case));
    self.postMessage({ id, ok: true, result, ms: performance.now() - t0 });
  } catch (e) {
    self.postMessage({ id, ok: false, error: errorInfo(e) });
  }
};
