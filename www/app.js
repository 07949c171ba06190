// pkflutter page: the case is the single source of truth (S.case). The form,
// the Case JSON editor, localStorage and the share link are views of it.
// Inputs that do not parse (a number field holding "abc", a bad pasted table,
// invalid JSON) are never committed: the error shows at the field and the
// case stays as it was. Analyses run in a module worker (worker.js).

import { h, clear, $, $$, download, clone, ptrGet, ptrSet, ptrJoin, ptrParts, b64urlEncode, b64urlDecode, parseNumber, fmt, sig } from './dom.js';
import { drawChart, destroyIn, resizeAll, PALETTE, slug } from './charts.js';
import { parseShapes } from './shapes.js';

const STORAGE_KEY = 'pkflutter.case.v1';
const NAMES = ['H1', 'H2', 'H3', 'H4', 'H5', 'H6', 'P1', 'P2', 'P3', 'P4', 'P5', 'P6', 'A1', 'A2', 'A3', 'A4', 'A5', 'A6'];

const S = {
  case: null,
  result: null,
  resultCaseText: null, // JSON of the case the result belongs to
  resultUnit: 'm/s',
  local: new Map(), // path -> message: inputs that did not parse (not committed)
  problems: [], // validate() of the committed case
  runError: null, // {message, problems}
  stash: {}, // structure kinds and set kinds switched away from, to switch back
  paste: {}, // pasted text per set name (kept while it has errors)
  shapesText: '',
  running: null,
  examples: [],
};

let pk = null; // the package (./pkg/pkflutter.js), initialised
let worker = null;
let workerReady = null;
let runSeq = 0;

// --- startup --------------------------------------------------------------------

startWorker();
const pkReady = import('./pkg/pkflutter.js').then(async (m) => {
  await m.default();
  pk = m;
  return m;
});

main().catch((e) => fatal(e));

async function main() {
  wireStatic();
  const [examples] = await Promise.all([loadExampleList(), pkReady]);
  S.examples = examples;
  renderExampleSelect();
  $('#version').textContent = `pkflutter ${pk.version()}`;
  const fromHash = caseFromHash();
  let initial = null;
  let note = '';
  if (fromHash && fromHash.case) {
    initial = fromHash.case;
    note = 'Opened from a share link.';
  } else {
    if (fromHash && fromHash.error) S.local.set('', fromHash.error);
    const saved = loadSaved();
    if (saved) {
      initial = saved;
      note = 'Restored from your last session (this browser).';
    }
  }
  if (!initial && examples.length) {
    initial = await fetchExample(examples[0].file);
    $('#example-select').value = examples[0].file;
    note = `Example: ${examples[0].name}.`;
  }
  if (!initial) initial = { name: 'New case', deck_width: 30, air_density: 1.25, derivatives: { deck: { theodorsen: {} } }, structure: { section: { mass: 20000, inertia: 2e6, derivatives: 'deck', modes: [] } }, wind: { u_min: 1, u_max: 100, u_step: 1 } };
  if (location.hash) history.replaceState(null, '', location.pathname + location.search);
  setCase(initial, { rerender: true, keepLocal: true });
  S.note = note;
  run();
}

function fatal(e) {
  console.error(e);
  const box = $('#error');
  box.hidden = false;
  const why = wasmSimdSupported()
    ? 'Is the WebAssembly package built (npm start builds it)?'
    : 'This browser does not support WebAssembly SIMD, which pkflutter needs (Chrome and Edge 91 or later, Firefox 89 or later, Safari 16.4 or later).';
  clear(box).appendChild(h('p', null, `The page could not start: ${e && e.message ? e.message : e}. ${why}`));
}

// A module of one function using a v128 (the test of the wasm-feature-detect
// project): valid exactly when the engine supports WebAssembly SIMD.
function wasmSimdSupported() {
  try {
    return WebAssembly.validate(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]));
  } catch {
    return false;
  }
}

async function loadExampleList() {
  let order = [];
  let all = [];
  try {
    const r = await fetch('examples.json');
    if (r.ok) order = (await r.json()).examples || [];
  } catch { /* optional */ }
  try {
    const r = await fetch('examples/index.json');
    if (r.ok) all = await r.json();
  } catch { /* optional */ }
  const seen = new Set();
  const list = [];
  for (const e of order) {
    if (seen.has(e.file)) continue;
    const found = all.find((a) => a.file === e.file);
    if (all.length && !found) continue; // listed but not shipped
    seen.add(e.file);
    list.push({ file: e.file, name: e.name || (found && found.name) || e.file });
  }
  for (const a of all) if (!seen.has(a.file)) { seen.add(a.file); list.push(a); }
  return list;
}

async function fetchExample(file) {
  const r = await fetch('examples/' + encodeURIComponent(file));
  if (!r.ok) throw new Error(`example ${file}: HTTP ${r.status}`);
  return r.json();
}

function renderExampleSelect() {
  const sel = $('#example-select');
  clear(sel);
  for (const e of S.examples) sel.appendChild(h('option', { value: e.file }, e.name));
}

function caseFromHash() {
  const m = /^#case=(.*)$/.exec(location.hash);
  if (!m) return null;
  try {
    return { case: JSON.parse(b64urlDecode(decodeURIComponent(m[1]))) };
  } catch (e) {
    return { error: `The share link is damaged and was not opened (${e.message}); your last case is shown instead.` };
  }
}

function loadSaved() {
  try {
    const t = localStorage.getItem(STORAGE_KEY);
    return t ? JSON.parse(t) : null;
  } catch {
    return null;
  }
}

function save() {
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify(S.case));
  } catch { /* storage full or disabled: the case stays in the page */ }
}

// --- committing changes ---------------------------------------------------------

function setCase(c, { rerender = true, keepLocal = false } = {}) {
  S.case = c;
  if (!keepLocal) S.local.clear();
  save();
  if (rerender) renderForm();
  else refreshDependent();
  writeJsonEditor();
  revalidate();
  markStale();
}

function commit(mutate, opts = {}) {
  const next = clone(S.case);
  mutate(next);
  setCase(next, { rerender: !!opts.rerender, keepLocal: true });
}

function setLocal(path, message) {
  S.local.set(path, message);
  renderErrors();
}

function clearLocal(path) {
  if (S.local.delete(path)) renderErrors();
}

function revalidate() {
  try {
    S.problems = pk ? Array.from(pk.validate(S.case) || []) : [];
  } catch (e) {
    S.problems = [{ code: e.code || 'error', path: e.path || '', message: e.message }];
  }
  renderErrors();
}

// --- static wiring ---------------------------------------------------------------

function wireStatic() {
  const form = $('#inputs');
  form.addEventListener('submit', (e) => e.preventDefault());
  form.addEventListener('change', (e) => {
    const el = e.target;
    if (el.dataset && el.dataset.path !== undefined && el.dataset.type) fieldChanged(el);
  });
  form.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey) && e.target.id !== 'case-json') {
      e.preventDefault();
      const el = e.target;
      if (el.dataset && el.dataset.type) fieldChanged(el);
      run();
    } else if (e.key === 'Enter' && e.target.tagName === 'INPUT' && e.target.type !== 'checkbox' && e.target.type !== 'radio') {
      e.preventDefault();
      if (e.target.dataset && e.target.dataset.type) fieldChanged(e.target);
    }
  });
  $('#run').addEventListener('click', () => run());
  $('#cancel').addEventListener('click', () => cancel());
  $('#example-load').addEventListener('click', async () => {
    const file = $('#example-select').value;
    try {
      const c = await fetchExample(file);
      setCase(c, { rerender: true });
      S.note = `Example loaded: ${c.name || file}.`;
      run();
    } catch (e) {
      setLocal('', e.message);
    }
  });
  $('#import-file').addEventListener('change', async (e) => {
    const f = e.target.files && e.target.files[0];
    if (f) importFile(f);
    e.target.value = '';
  });
  for (const id of ['#export-case', '#export-case-2']) $(id).addEventListener('click', exportCase);
  $('#export-csv').addEventListener('click', exportCurvesCsv);
  $('#export-summary').addEventListener('click', exportSummaryCsv);
  $('#export-result').addEventListener('click', exportResultJson);
  $('#share').addEventListener('click', share);
  $('#share-copy').addEventListener('click', async () => {
    const inp = $('#share-link');
    inp.select();
    try { await navigator.clipboard.writeText(inp.value); setStatus('Link copied.'); } catch { setStatus('Select the link and copy it (Ctrl+C).'); }
  });
  $('#share-close').addEventListener('click', () => { $('#share-box').hidden = true; $('#share').focus(); });
  $('#print').addEventListener('click', () => window.print());
  $('#json-apply').addEventListener('click', applyJson);
  $('#json-revert').addEventListener('click', () => { clearLocal(''); writeJsonEditor(true); });
  $('#case-json').addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) { e.preventDefault(); applyJson(); }
  });
  $('#case-json').addEventListener('input', () => { $('#case-json').dataset.dirty = '1'; $('#json-msg').textContent = 'Edited: Apply JSON to use it.'; });
  $('#f-unit').addEventListener('change', unitChanged);
  $('#add-set').addEventListener('click', addSet);
  $('#add-angle').addEventListener('click', () => {
    const first = Object.keys(S.case.derivatives || {})[0] || '';
    commit((c) => { (c.incidence = c.incidence || []).push({ angle_deg: 0, derivatives: first }); }, { rerender: true });
  });
  $('#convert-run').addEventListener('click', convertAll);
  for (const r of $$('input[name="structure-kind"]')) r.addEventListener('change', () => structureKindChanged(r.value));
  // drag and drop a case anywhere
  let dragDepth = 0;
  document.addEventListener('dragenter', (e) => { if (hasFiles(e)) { dragDepth++; $('#drop-hint').hidden = false; } });
  document.addEventListener('dragleave', () => { dragDepth = Math.max(0, dragDepth - 1); if (!dragDepth) $('#drop-hint').hidden = true; });
  document.addEventListener('dragover', (e) => { if (hasFiles(e)) e.preventDefault(); });
  document.addEventListener('drop', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    dragDepth = 0;
    $('#drop-hint').hidden = true;
    const f = e.dataTransfer.files[0];
    if (f) importFile(f);
  });
  window.addEventListener('hashchange', () => {
    const r = caseFromHash();
    if (!r) return;
    history.replaceState(null, '', location.pathname + location.search);
    if (r.case) { setCase(r.case, { rerender: true }); S.note = 'Opened from a share link.'; run(); } else setLocal('', r.error);
  });
  let t = null;
  window.addEventListener('resize', () => { clearTimeout(t); t = setTimeout(resizeAll, 120); });
  window.addEventListener('beforeprint', () => { renderPrintFacts(); });
}

function hasFiles(e) {
  return e.dataTransfer && Array.from(e.dataTransfer.types || []).includes('Files');
}

// --- generic field binding -----------------------------------------------------------

function describe(el) {
  const id = el.id;
  const lab = id ? document.querySelector(`label[for="${CSS.escape(id)}"]`) : null;
  return el.getAttribute('aria-label') || (lab ? lab.textContent.trim() : 'this field');
}

function fieldChanged(el) {
  const path = el.dataset.path;
  const type = el.dataset.type;
  const optional = el.dataset.optional === '1';
  const raw = el.value;
  let value;
  if (type === 'number') {
    if (raw.trim() === '') {
      if (!optional) { setLocal(path, `${describe(el)}: a number is needed here.`); return; }
      value = undefined;
    } else {
      const x = parseNumber(raw);
      if (x === null) { setLocal(path, `${describe(el)}: "${raw}" is not a number.`); return; }
      value = x;
    }
  } else {
    value = raw === '' && optional ? undefined : raw;
  }
  if (S.local.has(path)) S.local.delete(path);
  const cur = ptrGet(S.case, path);
  if (cur === value) { renderErrors(); return; }
  commit((c) => ptrSet(c, path, value), { rerender: el.dataset.rerender === '1' });
}

function fillStatic() {
  for (const el of $$('#inputs [data-path][data-type]')) {
    if (el.closest('#sets, #structure, #incidence')) continue;
    const v = ptrGet(S.case, el.dataset.path);
    el.value = v === undefined || v === null ? '' : String(v);
  }
  $('#case-description').textContent = typeof S.case.description === 'string' ? S.case.description : '';
  const unit = (S.case.wind && S.case.wind.unit) || 'm/s';
  $('#f-unit').value = unit === 'km/h' ? 'km/h' : 'm/s';
  for (const s of $$('.unit-label')) s.textContent = unit;
}

// --- form rendering ------------------------------------------------------------

function renderForm() {
  const active = document.activeElement;
  const focusKey = active && (active.dataset.path !== undefined && active.dataset.type ? `[data-path="${CSS.escape(active.dataset.path)}"]` : active.id ? `#${CSS.escape(active.id)}` : active.dataset.focus ? `[data-focus="${CSS.escape(active.dataset.focus)}"]` : null);
  fillStatic();
  renderSets();
  renderStructure();
  renderIncidence();
  renderStagesNote();
  renderPrintFacts();
  if (focusKey) {
    const el = document.querySelector(focusKey);
    if (el && el !== document.activeElement) el.focus();
  }
}

function refreshDependent() {
  // after a single-field change: things that depend on other fields
  const unit = (S.case.wind && S.case.wind.unit) || 'm/s';
  for (const s of $$('.unit-label')) s.textContent = unit;
  for (const sel of $$('select[data-set-ref]')) fillSetOptions(sel, ptrGet(S.case, sel.dataset.path), sel.dataset.allowEmpty === '1');
  schedulePlots();
  renderPrintFacts();
}

function setNames() {
  return Object.keys(S.case.derivatives || {});
}

function fillSetOptions(sel, current, allowEmpty) {
  clear(sel);
  if (allowEmpty) sel.appendChild(h('option', { value: '' }, '(none: every member names its set)'));
  const names = setNames();
  for (const n of names) sel.appendChild(h('option', { value: n }, n));
  if (current !== undefined && current !== '' && !names.includes(current)) sel.appendChild(h('option', { value: current }, `${current} (not defined)`));
  sel.value = current === undefined ? (allowEmpty ? '' : '') : current;
}

function setRefSelect(path, id, label, allowEmpty = false) {
  const sel = h('select', { id, 'data-path': path, 'data-type': 'string', 'data-set-ref': '1', 'data-allow-empty': allowEmpty ? '1' : undefined, 'data-optional': allowEmpty ? '1' : undefined });
  fillSetOptions(sel, ptrGet(S.case, path), allowEmpty);
  return h('div', { class: 'field' }, h('label', { for: id }, label), sel);
}

let fieldSeq = 0;
function numField(path, label, opts = {}) {
  const id = opts.id || `fld-${++fieldSeq}`;
  const v = ptrGet(S.case, path);
  const input = h('input', { id, 'data-path': path, 'data-type': 'number', 'data-optional': opts.optional ? '1' : undefined, inputmode: 'decimal', autocomplete: 'off', value: v === undefined || v === null ? '' : String(v), placeholder: opts.placeholder, 'data-testid': opts.testid });
  return h('div', { class: 'field' }, h('label', { for: id }, label), input);
}

function cellInput(path, label, value, type = 'number', opts = {}) {
  return h('input', { 'data-path': path, 'data-type': type, 'data-optional': opts.optional ? '1' : undefined, 'aria-label': label, inputmode: type === 'number' ? 'decimal' : undefined, autocomplete: 'off', value: value === undefined || value === null ? '' : String(value), class: 'cell', 'data-testid': opts.testid });
}

// --- derivative sets ------------------------------------------------------------------

function setKind(spec) {
  if (!spec || typeof spec !== 'object') return 'theodorsen';
  if ('table' in spec) return 'table';
  if ('quasi_steady' in spec) return 'quasi_steady';
  return 'theodorsen';
}

function renderSets() {
  const box = $('#sets');
  destroyIn(box);
  const names = setNames();
  names.forEach((name, idx) => {
    const spec = S.case.derivatives[name];
    const base = ptrJoin('/derivatives', name);
    const kind = setKind(spec);
    const sid = `set-${idx}`;
    const nameInput = h('input', { id: `${sid}-name`, value: name, autocomplete: 'off', 'data-focus': `${sid}-name`, 'data-msgpath': `rename:${name}` });
    nameInput.addEventListener('change', () => renameSet(name, nameInput.value.trim()));
    const kindSel = h('select', { id: `${sid}-kind`, 'data-focus': `${sid}-kind`, 'data-testid': `set-kind-${idx}` },
      h('option', { value: 'table', selected: kind === 'table' }, 'Table (wind-tunnel derivatives)'),
      h('option', { value: 'theodorsen', selected: kind === 'theodorsen' }, 'Theodorsen flat plate'),
      h('option', { value: 'quasi_steady', selected: kind === 'quasi_steady' }, 'Quasi-steady (static coefficients)'));
    kindSel.addEventListener('change', () => setKindChanged(name, kindSel.value));
    const used = isSetReferenced(name);
    const remove = h('button', { type: 'button', class: 'mini danger', 'aria-label': `Remove set ${name}`, title: used ? 'Used by the structure or an angle of incidence' : 'Remove this set', 'data-focus': `${sid}-remove` }, 'Remove');
    remove.addEventListener('click', () => removeSet(name));
    const body = h('div', { class: 'set-body' });
    if (kind === 'table') body.appendChild(renderTableSet(name, base, spec.table, idx));
    else if (kind === 'quasi_steady') body.appendChild(renderQuasiSteady(base, spec.quasi_steady));
    else body.appendChild(h('p', { class: 'hint' }, "Theodorsen's exact flat-plate derivatives (elastic axis at mid-chord). Plotted below over the reduced velocities of the wind range."));
    const plots = h('div', { class: 'deriv-plots', 'data-plots-for': name });
    const det = h('details', { class: 'plots', open: names.length <= 2 }, h('summary', null, `Derivatives of "${name}" against reduced velocity U/(NB)`), plots);
    box.appendChild(h('div', { class: 'set', 'data-path': base },
      h('div', { class: 'set-head' },
        h('div', { class: 'field' }, h('label', { for: `${sid}-name` }, 'Set name'), nameInput),
        h('div', { class: 'field' }, h('label', { for: `${sid}-kind` }, 'Source'), kindSel),
        remove),
      body, det));
  });
  schedulePlots();
}

function renderTableSet(name, base, table, idx) {
  const tpath = base + '/table';
  const wrap = h('div', { class: 'table-set' });
  const pid = `paste-${idx}`;
  const ta = h('textarea', { id: pid, rows: 4, spellcheck: 'false', class: 'paste', 'data-path': `paste:${tpath}`, 'data-testid': `table-paste-${idx}`, 'data-focus': pid, placeholder: 'U/NB\tH1*\tH2*\tH3*\tA1*\tA2*\tA3*\n2\t-0.67\t0\t0\t0\t0\t0\n4\t-1.50\t0\t-0.05\t0\t-0.03\t0\n…' });
  ta.value = S.paste[name] || '';
  const read = h('button', { type: 'button', 'data-testid': `table-read-${idx}`, 'data-focus': `read-${idx}` }, 'Use pasted table');
  read.addEventListener('click', () => readPastedTable(name, ta.value));
  ta.addEventListener('input', () => { S.paste[name] = ta.value; });
  ta.addEventListener('paste', () => setTimeout(() => { S.paste[name] = ta.value; readPastedTable(name, ta.value); }, 0));
  wrap.appendChild(h('div', { class: 'field' }, h('label', { for: pid }, `Paste a table for "${name}" (from a spreadsheet, CSV or TSV; header row first)`), ta));
  wrap.appendChild(h('div', { class: 'row' }, read, h('span', { class: 'hint' }, 'Pasting reads it at once. Columns: U/NB, then any of H1*…H6*, P1*…P6*, A1*…A6* in the convention chosen above.')));
  const t = table && typeof table === 'object' ? table : {};
  const rv = Array.isArray(t.reduced_velocity) ? t.reduced_velocity : [];
  const cols = NAMES.filter((n) => Array.isArray(t[n]));
  if (rv.length) {
    const thead = h('tr', null, h('th', { scope: 'col' }, 'U/(NB)'), cols.map((c) => h('th', { scope: 'col' }, `${c}*`)));
    const rows = rv.map((u, i) =>
      h('tr', null,
        h('td', null, cellInput(`${tpath}/reduced_velocity/${i}`, `U/(NB) in row ${i + 1}`, u, 'number', { testid: `cell-${idx}-${i}-0` })),
        cols.map((c, j) => h('td', null, cellInput(`${tpath}/${c}/${i}`, `${c}* at row ${i + 1} (U/NB = ${u})`, t[c][i], 'number', { testid: `cell-${idx}-${i}-${j + 1}` })))));
    wrap.appendChild(h('div', { class: 'table-wrap', 'data-msg-host': '1' }, h('table', { class: 'grid', 'data-testid': `table-grid-${idx}` }, h('caption', null, `Table "${name}": ${rv.length} rows, ${cols.length} derivatives (${S.case.derivative_convention || 'convention not stated'})`), h('thead', null, thead), h('tbody', null, rows))));
  } else {
    wrap.appendChild(h('p', { class: 'hint', 'data-path': tpath }, 'No rows yet: paste a table above.'));
  }
  return wrap;
}

function renderQuasiSteady(base, qs) {
  const p = base + '/quasi_steady';
  return h('div', { class: 'grid4' },
    numField(p + '/cl', 'CL'), numField(p + '/cd', 'CD'), numField(p + '/cm', 'CM (to B²)'),
    numField(p + '/dcl_dalpha', "dCL/dα (per rad)"), numField(p + '/dcd_dalpha', "dCD/dα (per rad)"), numField(p + '/dcm_dalpha', "dCM/dα (per rad)"),
    numField(p + '/rotation_lag', 'Rotation lag (fraction of B, optional)', { optional: true, placeholder: '0' }));
}

function readPastedTable(name, text) {
  const key = `paste:${ptrJoin('/derivatives', name)}/table`;
  if (!text.trim()) { setLocal(key, `Table "${name}": nothing pasted.`); return; }
  let table;
  let warnings = [];
  try {
    let r = pk.parseTable(text, {});
    if (r instanceof Map) r = Object.fromEntries(r);
    if (r && r.table) { warnings = r.warnings || []; r = r.table; }
    table = r;
  } catch (e) {
    const probs = e.problems && e.problems.length ? e.problems : [{ path: e.path || '', message: e.message }];
    setLocal(key, `Table "${name}" was not used: ` + probs.map((p) => p.message).join(' · '));
    return;
  }
  S.paste[name] = '';
  S.local.delete(key);
  // clear errors of cells of the old table
  for (const k of Array.from(S.local.keys())) if (k.startsWith(ptrJoin('/derivatives', name) + '/table/')) S.local.delete(k);
  commit((c) => { c.derivatives[name] = { table }; }, { rerender: true });
  const n = table.reduced_velocity ? table.reduced_velocity.length : 0;
  setStatus(`Table "${name}" read: ${n} rows.${warnings.length ? ' ' + warnings.join(' ') : ''}${S.case.derivative_convention ? '' : ' Now state its convention.'}`);
}

function isSetReferenced(name) {
  let found = false;
  walkRefs(S.case, (holder, key) => { if (holder[key] === name) found = true; });
  return found;
}

/** Calls fn(holder, 'derivatives') for every string set reference outside /derivatives. */
function walkRefs(c, fn) {
  const walk = (v) => {
    if (Array.isArray(v)) v.forEach(walk);
    else if (v && typeof v === 'object') {
      for (const [k, x] of Object.entries(v)) {
        if (k === 'derivatives' && typeof x === 'string') fn(v, k);
        else walk(x);
      }
    }
  };
  for (const [k, v] of Object.entries(c)) if (k !== 'derivatives') walk(v);
}

function renameSet(oldName, newName) {
  const key = `rename:${oldName}`;
  if (newName === oldName) { clearLocal(key); return; }
  if (!newName) { setLocal(key, 'A set needs a name.'); return; }
  if (setNames().includes(newName)) { setLocal(key, `There is already a set named "${newName}".`); return; }
  S.local.delete(key);
  commit((c) => {
    const d = {};
    for (const [k, v] of Object.entries(c.derivatives)) d[k === oldName ? newName : k] = v;
    c.derivatives = d;
    walkRefs(c, (holder, k) => { if (holder[k] === oldName) holder[k] = newName; });
  }, { rerender: true });
  if (S.paste[oldName]) { S.paste[newName] = S.paste[oldName]; delete S.paste[oldName]; }
}

function removeSet(name) {
  if (isSetReferenced(name)) {
    setLocal(`rename:${name}`, `Set "${name}" is used by the structure or an angle of incidence; point those to another set first.`);
    return;
  }
  commit((c) => { delete c.derivatives[name]; }, { rerender: true });
  $('#new-set-name').focus();
}

function addSet() {
  const inp = $('#new-set-name');
  let name = inp.value.trim();
  if (!name) { let i = setNames().length + 1; while (setNames().includes(`set ${i}`)) i++; name = `set ${i}`; }
  if (setNames().includes(name)) { setLocal('newset', `There is already a set named "${name}".`); return; }
  S.local.delete('newset');
  inp.value = '';
  commit((c) => { c.derivatives = c.derivatives || {}; c.derivatives[name] = { table: { reduced_velocity: [] } }; }, { rerender: true });
  const idx = setNames().indexOf(name);
  const ta = document.getElementById(`paste-${idx}`);
  if (ta) ta.focus();
}

function setKindChanged(name, kind) {
  const cur = S.case.derivatives[name];
  const curKind = setKind(cur);
  S.stash[`set:${name}:${curKind}`] = clone(cur);
  const stashed = S.stash[`set:${name}:${kind}`];
  let next = stashed;
  if (!next) {
    if (kind === 'theodorsen') next = { theodorsen: {} };
    else if (kind === 'quasi_steady') next = { quasi_steady: { cl: 0, cd: 0.1, cm: 0, dcl_dalpha: 2 * Math.PI, dcd_dalpha: 0, dcm_dalpha: Math.PI / 2, rotation_lag: 0.25 } };
    else next = { table: { reduced_velocity: [] } };
  }
  commit((c) => { c.derivatives[name] = next; }, { rerender: true });
}

function convertAll() {
  const msg = $('#convert-msg');
  const from = S.case.derivative_convention;
  const to = $('#convert-to').value;
  if (!from) { msg.textContent = 'First state the convention your tables are in (above).'; return; }
  if (from === to) { msg.textContent = `The tables are already in ${to}.`; return; }
  const tables = setNames().filter((n) => setKind(S.case.derivatives[n]) === 'table');
  const converted = {};
  for (const n of tables) {
    try {
      let t = pk.convertTable(S.case.derivatives[n].table, from, to);
      if (t instanceof Map) t = Object.fromEntries(t);
      converted[n] = t;
    } catch (e) {
      msg.textContent = `Not converted (nothing changed): set "${n}": ${e.message}`;
      return;
    }
  }
  commit((c) => {
    for (const [n, t] of Object.entries(converted)) c.derivatives[n] = { table: t };
    c.derivative_convention = to;
  }, { rerender: true });
  msg.textContent = tables.length ? `Converted ${tables.length} table(s) from ${from} to ${to}.` : `No tables; the convention is now ${to}.`;
}

// --- derivative plots -----------------------------------------------------------

let plotTimer = null;
function schedulePlots() {
  clearTimeout(plotTimer);
  plotTimer = setTimeout(drawAllDerivativePlots, 60);
}

function modeFrequencies(c) {
  const s = c.structure || {};
  const inner = s.section || s.modal || s.frame || {};
  return (Array.isArray(inner.modes) ? inner.modes : []).map((m) => m && m.frequency_hz).filter((f) => typeof f === 'number' && f > 0);
}

/** Reduced velocities U/(NB) the wind range reaches, for plotting. */
function urRange(c) {
  const B = c.deck_width;
  const w = c.wind || {};
  const f = w.unit === 'km/h' ? 1 / 3.6 : 1;
  const fr = modeFrequencies(c);
  if (!(B > 0) || !fr.length || !(w.u_max > 0)) return [1, 16];
  const lo = Math.max(0.05, ((w.u_min || 0.1) * f) / (Math.max(...fr) * B));
  const hi = Math.min(500, ((w.u_max * f) / (Math.min(...fr) * B)) * 1.25);
  return hi > lo ? [lo, hi] : [lo, lo * 4];
}

function linspace(a, b, n) {
  return Array.from({ length: n }, (_, i) => a + ((b - a) * i) / (n - 1));
}

function drawAllDerivativePlots() {
  if (!pk || !S.case) return;
  const [ulo, uhi] = urRange(S.case);
  const conv = S.case.derivative_convention;
  for (const box of $$('[data-plots-for]')) {
    const det = box.closest('details');
    if (det && !det.open) { destroyIn(box); if (!det.dataset.lazy) { det.dataset.lazy = '1'; det.addEventListener('toggle', () => { if (det.open) drawAllDerivativePlots(); }); } continue; }
    const name = box.dataset.plotsFor;
    const spec = S.case.derivatives && S.case.derivatives[name];
    destroyIn(box);
    if (!spec) continue;
    const kind = setKind(spec);
    const charts = [];
    if (kind === 'table') {
      const t = spec.table || {};
      const rv = Array.isArray(t.reduced_velocity) ? t.reduced_velocity : [];
      if (rv.length < 2 || rv.some((x) => typeof x !== 'number')) { box.appendChild(h('p', { class: 'hint' }, 'Plots appear once the table has two rows or more.')); continue; }
      const lo = Math.min(rv[0], ulo), hi = Math.max(rv[rv.length - 1], uhi);
      const xs = Array.from(new Set([...rv, ...linspace(lo, hi, 90)])).sort((a, b) => a - b);
      for (const c of NAMES.filter((n) => Array.isArray(t[n]))) {
        const ys = t[c];
        if (ys.length !== rv.length || ys.some((y) => typeof y !== 'number')) continue;
        const at = (x) => {
          let i = rv.findIndex((r) => r > x) - 1;
          if (i < 0) i = x < rv[0] ? 0 : rv.length - 2;
          i = Math.min(Math.max(i, 0), rv.length - 2);
          const tt = (x - rv[i]) / (rv[i + 1] - rv[i]);
          return (1 - tt) * ys[i] + tt * ys[i + 1];
        };
        const inside = xs.map((x) => (x >= rv[0] && x <= rv[rv.length - 1] ? at(x) : null));
        const outside = xs.map((x) => (x <= rv[0] || x >= rv[rv.length - 1] ? at(x) : null));
        // split the extrapolation into its two sides so they are not joined across the table
        const below = outside.map((v, i) => (xs[i] <= rv[0] ? v : null));
        const above = outside.map((v, i) => (xs[i] >= rv[rv.length - 1] ? v : null));
        const pts = xs.map((x) => { const k = rv.indexOf(x); return k >= 0 ? ys[k] : null; });
        charts.push({
          id: `d-${slug(name)}-${c}`, title: `${c}* (${name}, ${conv || 'convention not stated'})`, caption: `${c}*`, xLabel: 'U/(NB)', yLabel: `${c}*`, x: xs, yZero: true,
          series: [
            { label: 'tabulated', values: pts, color: '#111', points: true, line: false },
            { label: 'interpolated', values: inside, color: PALETTE[0] },
            { label: 'extrapolated', values: below, color: PALETTE[1], dash: true },
            { label: 'extrapolated', values: above, color: PALETTE[1], dash: true, legend: false },
          ],
          vlines: [{ value: ulo, color: '#999' }, { value: uhi, color: '#999' }],
        });
      }
    } else if (kind === 'theodorsen') {
      const c2 = conv || 'simiu-scanlan';
      const xs = linspace(Math.max(0.2, ulo), Math.max(uhi, 2), 100);
      let t;
      try { t = pk.theodorsenTable(xs, c2); if (t instanceof Map) t = Object.fromEntries(t); } catch (e) { box.appendChild(h('p', { class: 'hint' }, e.message)); continue; }
      for (const c of NAMES.filter((n) => Array.isArray(t[n]))) {
        charts.push({ id: `d-${slug(name)}-${c}`, title: `${c}* (Theodorsen, ${c2})`, caption: `${c}*`, xLabel: 'U/(NB)', yLabel: `${c}*`, x: t.reduced_velocity || xs, yZero: true, series: [{ label: 'Theodorsen', values: t[c], color: PALETTE[0] }] });
      }
    } else {
      const q = spec.quasi_steady || {};
      const num = (k) => (typeof q[k] === 'number' ? q[k] : NaN);
      const m = typeof q.rotation_lag === 'number' ? q.rotation_lag : 0;
      const xs = linspace(Math.max(0.2, ulo), Math.max(uhi, 2), 100);
      const K = xs.map((x) => (2 * Math.PI) / x);
      const f = {
        H1: (k) => -(num('dcl_dalpha') + num('cd')) / k, H2: (k) => (-m * (num('dcl_dalpha') + num('cd'))) / k, H3: (k) => -num('dcl_dalpha') / (k * k),
        H5: (k) => (2 * num('cl')) / k, P1: (k) => (-2 * num('cd')) / k, P2: (k) => (m * (num('dcd_dalpha') - num('cl'))) / k, P3: (k) => num('dcd_dalpha') / (k * k),
        P5: (k) => (num('dcd_dalpha') - num('cl')) / k, A1: (k) => num('dcm_dalpha') / k, A2: (k) => (m * num('dcm_dalpha')) / k, A3: (k) => num('dcm_dalpha') / (k * k), A5: (k) => (-2 * num('cm')) / k,
      };
      for (const [c, fn] of Object.entries(f)) {
        const ys = K.map(fn);
        if (ys.some((y) => !Number.isFinite(y))) continue;
        if (ys.every((y) => y === 0)) continue;
        charts.push({ id: `d-${slug(name)}-${c}`, title: `${c}* (quasi-steady, simiu-scanlan)`, caption: `${c}*`, xLabel: 'U/(NB)', yLabel: `${c}*`, x: xs, yZero: true, series: [{ label: 'quasi-steady', values: ys, color: PALETTE[0] }] });
      }
    }
    if (!charts.length) { box.appendChild(h('p', { class: 'hint' }, 'Nothing to plot.')); continue; }
    box.appendChild(h('p', { class: 'hint' }, kind === 'table'
      ? `In ${conv || 'the convention of the table (not stated yet)'}. Dots: tabulated values; solid: linear interpolation; dashed red: linear extrapolation of the end segments, as the program does outside the table. Grey lines: reduced velocities reached in the wind range (about ${sig(ulo, 3)} to ${sig(uhi, 3)}).`
      : `${kind === 'theodorsen' ? `Theodorsen, in ${conv || 'simiu-scanlan'}` : 'Quasi-steady, in simiu-scanlan'}, over the reduced velocities reached in the wind range (about ${sig(ulo, 3)} to ${sig(uhi, 3)}).`));
    const grid = h('div', { class: 'small-multiples' });
    box.appendChild(grid);
    for (const spec2 of charts) {
      const cell = h('div', { class: 'sm-cell' });
      grid.appendChild(cell);
      drawChart(cell, spec2, { small: true });
    }
  }
}

// --- structure ------------------------------------------------------------------

function structureKind(c) {
  const s = c.structure || {};
  return 'modal' in s ? 'modal' : 'frame' in s ? 'frame' : 'section';
}

function structureKindChanged(kind) {
  const cur = structureKind(S.case);
  if (cur === kind) return;
  S.stash[`structure:${cur}`] = clone(S.case.structure);
  let next = S.stash[`structure:${kind}`];
  if (!next) {
    if (kind === 'modal') next = { modal: modalFromSection(S.case) };
    else if (kind === 'frame') next = { frame: { nodes: [], members: [], modes: [] } };
    else next = { section: { mass: 20000, inertia: 2e6, derivatives: setNames()[0] || '', modes: [{ name: 'heave', dof: 'heave', frequency_hz: 0.1, damping_ratio: 0.005 }, { name: 'torsion', dof: 'torsion', frequency_hz: 0.3, damping_ratio: 0.005 }] } };
  }
  commit((c) => { c.structure = clone(next); }, { rerender: true });
}

/** A starting modal model: the section model on a 300 m span with half-sine shapes. */
function modalFromSection(c) {
  const sec = (c.structure && c.structure.section) || {};
  const L = 300, n = 13;
  const xs = linspace(0, L, n);
  const shape = xs.map((x) => Number(Math.sin((Math.PI * x) / L).toFixed(6)));
  const modes = (sec.modes || []).map((m) => {
    const o = { name: m.name, frequency_hz: m.frequency_hz, damping_ratio: m.damping_ratio };
    o[m.dof === 'sway' ? 'sway' : m.dof === 'torsion' ? 'torsion' : 'heave'] = shape.slice();
    return o;
  });
  S.shapesText = '';
  return { stations: xs, derivatives: sec.derivatives || setNames()[0] || '', mass_per_length: sec.mass || 20000, inertia_per_length: sec.inertia || 2e6, modes };
}

function renderStructure() {
  const kind = structureKind(S.case);
  for (const r of $$('input[name="structure-kind"]')) r.checked = r.value === kind;
  const box = $('#structure');
  destroyIn(box);
  const inner = (S.case.structure || {})[kind] || {};
  const base = `/structure/${kind}`;
  if (kind === 'section') {
    box.appendChild(h('div', { class: 'grid3' },
      numField(base + '/mass', 'Mass m (kg/m)', { testid: 'mass' }),
      numField(base + '/inertia', 'Mass moment of inertia I (kg·m²/m)', { testid: 'inertia' }),
      setRefSelect(base + '/derivatives', 'sec-derivatives', 'Derivative set')));
    box.appendChild(modesTable(base, inner.modes, 'section'));
  } else if (kind === 'modal') {
    renderModal(box, base, inner);
  } else {
    renderFrame(box, base, inner);
  }
}

function modesTable(base, modes, kind) {
  const list = Array.isArray(modes) ? modes : [];
  const mp = base + '/modes';
  const head = h('tr', null, h('th', { scope: 'col' }, 'Mode name'), kind === 'section' ? h('th', { scope: 'col' }, 'DOF') : null,
    h('th', { scope: 'col' }, 'Frequency (Hz)'), h('th', { scope: 'col', title: 'mechanical damping ratio as a fraction of critical: 0.005 = 0.5 %' }, 'Damping ζ'), kind !== 'section' ? h('th', { scope: 'col' }, kind === 'modal' ? 'Gen. mass (blank: computed)' : 'Generalized mass') : null,
    kind === 'modal' ? h('th', { scope: 'col' }, 'Shape') : null, h('th', { scope: 'col' }, h('span', { class: 'visually-hidden' }, 'Actions')));
  const rows = list.map((m, i) => {
    const p = `${mp}/${i}`;
    const nm = (m && m.name) || `mode ${i + 1}`;
    let dof = null;
    if (kind === 'section') {
      const sel = h('select', { 'data-path': p + '/dof', 'data-type': 'string', 'aria-label': `DOF of mode ${nm}` },
        ['heave', 'sway', 'torsion'].map((d) => h('option', { value: d, selected: m && m.dof === d }, d)));
      dof = h('td', null, sel);
    }
    const rm = h('button', { type: 'button', class: 'mini danger', 'aria-label': `Remove mode ${nm}`, 'data-focus': `rm-mode-${i}` }, 'Remove');
    rm.addEventListener('click', () => commit((c) => { ptrGet(c, mp).splice(i, 1); }, { rerender: true }));
    const shape = kind === 'modal' ? h('td', { class: 'hint' }, ['heave', 'sway', 'torsion'].filter((k) => Array.isArray(m && m[k])).join(', ') || 'none') : null;
    return h('tr', { 'data-path': p },
      h('td', null, cellInput(p + '/name', `Name of mode ${i + 1}`, m && m.name, 'string')),
      dof,
      h('td', null, cellInput(p + '/frequency_hz', `Frequency of mode ${nm} in Hz`, m && m.frequency_hz)),
      h('td', null, cellInput(p + '/damping_ratio', `Damping ratio of mode ${nm}`, m && m.damping_ratio)),
      kind !== 'section' ? h('td', null, cellInput(p + '/generalized_mass', `Generalized mass of mode ${nm}`, m && m.generalized_mass, 'number', { optional: kind === 'modal' })) : null,
      shape,
      h('td', null, rm));
  });
  const wrap = h('div', { class: 'modes-edit' });
  wrap.appendChild(h('div', { class: 'table-wrap', 'data-path': mp, 'data-msg-host': '1' }, h('table', { class: 'grid', 'data-testid': 'modes-input' }, h('caption', null, `Modes (${list.length}); damping ζ as a fraction of critical (0.005 = 0.5 %)`), h('thead', null, head), h('tbody', null, rows))));
  if (kind === 'section') {
    const add = h('button', { type: 'button', 'data-focus': 'add-mode' }, 'Add mode');
    add.addEventListener('click', () => commit((c) => {
      const arr = ptrGet(c, mp) || [];
      const used = new Set(arr.map((m) => m.dof));
      const dof = ['heave', 'torsion', 'sway'].find((d) => !used.has(d)) || 'heave';
      arr.push({ name: `${dof}${used.has(dof) ? ' ' + (arr.length + 1) : ''}`, dof, frequency_hz: 0.2, damping_ratio: 0.005 });
      ptrSet(c, mp, arr);
    }, { rerender: true }));
    wrap.appendChild(add);
  }
  return wrap;
}

function renderModal(box, base, m) {
  const segs = Array.isArray(m.segments);
  const mode = h('div', { class: 'kind', role: 'radiogroup', 'aria-label': 'Derivatives along the deck' },
    h('label', null, h('input', { type: 'radio', name: 'modal-sets', value: 'one', checked: !segs }), ' One set for the whole deck'),
    h('label', null, h('input', { type: 'radio', name: 'modal-sets', value: 'segments', checked: segs }), ' Sets per deck portion (segments)'));
  for (const r of mode.querySelectorAll('input')) {
    r.addEventListener('change', () => commit((c) => {
      const mm = c.structure.modal;
      const xs = Array.isArray(mm.stations) ? mm.stations : [0, 1];
      if (r.value === 'segments') {
        S.stash.modalDerivatives = mm.derivatives;
        mm.segments = S.stash.modalSegments || [{ from: xs[0], to: xs[xs.length - 1], derivatives: mm.derivatives || setNames()[0] || '' }];
        delete mm.derivatives;
      } else {
        S.stash.modalSegments = mm.segments;
        mm.derivatives = S.stash.modalDerivatives || (mm.segments && mm.segments[0] && mm.segments[0].derivatives) || setNames()[0] || '';
        delete mm.segments;
      }
    }, { rerender: true }));
  }
  box.appendChild(mode);
  if (!segs) {
    box.appendChild(h('div', { class: 'grid3' }, setRefSelect(base + '/derivatives', 'modal-derivatives', 'Derivative set'), numField(base + '/width', 'Deck width of this model (m, optional)', { optional: true, placeholder: String(S.case.deck_width ?? '') })));
  } else {
    const sp = base + '/segments';
    const rows = m.segments.map((s, i) => {
      const rm = h('button', { type: 'button', class: 'mini danger', 'aria-label': `Remove segment ${i + 1}` }, 'Remove');
      rm.addEventListener('click', () => commit((c) => { c.structure.modal.segments.splice(i, 1); }, { rerender: true }));
      const sel = h('select', { 'data-path': `${sp}/${i}/derivatives`, 'data-type': 'string', 'data-set-ref': '1', 'aria-label': `Derivative set of segment ${i + 1}` });
      fillSetOptions(sel, s.derivatives, false);
      return h('tr', null,
        h('td', null, cellInput(`${sp}/${i}/from`, `Segment ${i + 1} from x (m)`, s.from)),
        h('td', null, cellInput(`${sp}/${i}/to`, `Segment ${i + 1} to x (m)`, s.to)),
        h('td', null, sel),
        h('td', null, cellInput(`${sp}/${i}/width`, `Segment ${i + 1} deck width (m, optional)`, s.width, 'number', { optional: true })),
        h('td', null, rm));
    });
    const add = h('button', { type: 'button' }, 'Add segment');
    add.addEventListener('click', () => commit((c) => { const ss = c.structure.modal.segments; const last = ss[ss.length - 1]; ss.push({ from: last ? last.to : 0, to: last ? last.to + 100 : 100, derivatives: setNames()[0] || '' }); }, { rerender: true }));
    box.appendChild(h('div', { class: 'table-wrap', 'data-path': sp, 'data-msg-host': '1' }, h('table', { class: 'grid' }, h('caption', null, 'Deck portions: each interval between stations takes the set of the segment holding its midpoint'),
      h('thead', null, h('tr', null, ['From x (m)', 'To x (m)', 'Derivative set', 'Width (m)', ''].map((t) => h('th', { scope: 'col' }, t)))), h('tbody', null, rows))));
    box.appendChild(add);
  }
  const scalar = (k, label) => (Array.isArray(m[k]) ? h('p', { class: 'hint', 'data-path': `${base}/${k}` }, `${label}: one value per station (${m[k].length} values; edit in the Case JSON).`) : numField(`${base}/${k}`, label + ' (optional)', { optional: true }));
  box.appendChild(h('div', { class: 'grid2' }, scalar('mass_per_length', 'Mass per length (kg/m)'), scalar('inertia_per_length', 'Inertia per length (kg·m²/m)')));
  const stations = Array.isArray(m.stations) ? m.stations : [];
  const ta = h('textarea', { id: 'shapes-paste', rows: 5, class: 'paste', spellcheck: 'false', 'data-path': `paste:${base}/stations`, 'data-testid': 'shapes-paste', placeholder: 'x\tbend1:heave\ttors1:torsion\n0\t0\t0\n50\t0.71\t0.012\n100\t1.00\t0.017\n…' });
  ta.value = S.shapesText || '';
  ta.addEventListener('input', () => { S.shapesText = ta.value; });
  const read = h('button', { type: 'button', 'data-testid': 'shapes-read' }, 'Use pasted mode shapes');
  read.addEventListener('click', () => readShapes(ta.value));
  box.appendChild(h('div', { class: 'field' }, h('label', { for: 'shapes-paste' }, 'Paste mode shapes at deck stations: first column x (m), then one column per mode and component, headed "mode:heave" (m, downward), "mode:sway" (m, downwind) or "mode:torsion" (rad, nose-up)'), ta));
  box.appendChild(h('div', { class: 'row' }, read, h('span', { class: 'hint', 'data-path': `${base}/stations` }, stations.length ? `${stations.length} stations, x = ${sig(stations[0])} to ${sig(stations[stations.length - 1])} m.` : 'No stations yet.')));
  box.appendChild(modesTable(base, m.modes, 'modal'));
  // mode shape plot
  if (stations.length >= 2 && Array.isArray(m.modes)) {
    const series = [];
    m.modes.forEach((md, i) => {
      for (const k of ['heave', 'sway', 'torsion']) {
        if (Array.isArray(md[k]) && md[k].length === stations.length) series.push({ label: `${md.name || 'mode ' + (i + 1)} ${k}`, values: md[k], color: PALETTE[series.length % PALETTE.length], dash: k === 'torsion' });
      }
    });
    if (series.length) {
      const cell = h('div', { class: 'chart' });
      box.appendChild(cell);
      requestAnimationFrame(() => drawChart(cell, { id: 'mode-shapes', title: 'Mode shapes at the stations', xLabel: 'x (m)', yLabel: 'shape (m or rad)', x: stations, series, yZero: true }, { height: 200 }));
    }
  }
}

function readShapes(text) {
  const key = '/structure/modal/stations';
  const pkey = `paste:${key}`;
  let parsed;
  try {
    parsed = parseShapes(text);
  } catch (e) {
    setLocal(pkey, 'Mode shapes not used: ' + (e.problems || [{ message: e.message }]).map((p) => p.message).join(' · '));
    return;
  }
  S.local.delete(pkey);
  S.shapesText = '';
  commit((c) => {
    const mm = c.structure.modal;
    const old = Array.isArray(mm.modes) ? mm.modes : [];
    mm.stations = parsed.stations;
    mm.modes = parsed.modes.map((pm) => {
      const prev = old.find((o) => o.name === pm.name) || {};
      const o = { name: pm.name };
      for (const k of ['frequency_hz', 'damping_ratio', 'generalized_mass']) if (prev[k] !== undefined) o[k] = prev[k];
      if (o.damping_ratio === undefined) o.damping_ratio = 0.005;
      for (const k of ['heave', 'sway', 'torsion']) if (pm[k]) o[k] = pm[k];
      return o;
    });
    if (Array.isArray(mm.mass_per_length)) delete mm.mass_per_length;
    if (Array.isArray(mm.inertia_per_length)) delete mm.inertia_per_length;
  }, { rerender: true });
  setStatus(`Mode shapes read: ${parsed.stations.length} stations, ${parsed.modes.length} modes. Give each mode its frequency.`);
}

function renderFrame(box, base, f) {
  const nodes = Array.isArray(f.nodes) ? f.nodes.length : 0;
  const members = Array.isArray(f.members) ? f.members.length : 0;
  const inp = h('input', { type: 'file', id: 'frame-file', accept: '.json,application/json', class: 'visually-hidden-file', 'data-testid': 'frame-import' });
  inp.addEventListener('change', async () => {
    const file = inp.files && inp.files[0];
    if (!file) return;
    importFrameText(await file.text(), file.name);
    inp.value = '';
  });
  box.appendChild(h('div', { class: 'row' }, inp, h('label', { class: 'file-button', for: 'frame-file' }, 'Import frame model (JSON)…'),
    h('span', { class: 'hint', 'data-path': base }, nodes ? `${nodes} nodes, ${members} deck members, ${(f.modes || []).length} modes.` : 'No frame model yet: import one (nodes, members, modes with shapes; see docs/case-format.md).')));
  box.appendChild(h('p', { class: 'hint' }, 'Accepted: {"nodes", "members", "modes"}, {"frame": {…}} or a whole case with structure.frame. Node coordinates and shapes are in global axes: x along the span, y up, z downwind.'));
  box.appendChild(setRefSelect(base + '/derivatives', 'frame-derivatives', 'Derivative set of members that do not name one', true));
  box.appendChild(modesTable(base, f.modes, 'frame'));
}

function importFrameText(text, filename) {
  let v;
  try { v = JSON.parse(text); } catch (e) { setLocal('/structure/frame', `${filename}: not JSON (${e.message}); nothing changed.`); return; }
  const frame = v && v.structure && v.structure.frame ? v.structure.frame : v && v.frame ? v.frame : v;
  if (!frame || typeof frame !== 'object' || !Array.isArray(frame.nodes)) { setLocal('/structure/frame', `${filename}: no "nodes" found; expected a frame model. Nothing changed.`); return; }
  S.local.delete('/structure/frame');
  S.stash[`structure:${structureKind(S.case)}`] = clone(S.case.structure);
  commit((c) => { c.structure = { frame }; }, { rerender: true });
  setStatus(`Frame model imported from ${filename}.`);
}

// --- incidence, stages ---------------------------------------------------------------

function renderIncidence() {
  const box = $('#incidence');
  clear(box);
  const list = Array.isArray(S.case.incidence) ? S.case.incidence : [];
  if (!list.length) { box.appendChild(h('p', { class: 'hint' }, 'Add angles to compute the flutter speed for each angle with its own derivative set (paper Fig. 12, Table 2).')); return; }
  const rows = list.map((a, i) => {
    const sel = h('select', { 'data-path': `/incidence/${i}/derivatives`, 'data-type': 'string', 'data-set-ref': '1', 'aria-label': `Derivative set at angle ${i + 1}` });
    fillSetOptions(sel, a.derivatives, false);
    const rm = h('button', { type: 'button', class: 'mini danger', 'aria-label': `Remove angle ${i + 1}`, 'data-focus': `rm-angle-${i}` }, 'Remove');
    rm.addEventListener('click', () => commit((c) => { c.incidence.splice(i, 1); if (!c.incidence.length) delete c.incidence; }, { rerender: true }));
    return h('tr', { 'data-path': `/incidence/${i}` }, h('td', null, cellInput(`/incidence/${i}/angle_deg`, `Angle ${i + 1} in degrees`, a.angle_deg)), h('td', null, sel), h('td', null, rm));
  });
  box.appendChild(h('div', { class: 'table-wrap', 'data-msg-host': '1' }, h('table', { class: 'grid' }, h('thead', null, h('tr', null, h('th', { scope: 'col' }, 'Angle of incidence (°)'), h('th', { scope: 'col' }, 'Derivative set'), h('th', { scope: 'col' }, h('span', { class: 'visually-hidden' }, 'Actions')))), h('tbody', null, rows))));
}

function renderStagesNote() {
  const n = Array.isArray(S.case.stages) ? S.case.stages.length : 0;
  $('#stages-note').textContent = n ? `${n} construction stage(s) are analysed too: edit them in the Case JSON.` : '';
}

function unitChanged() {
  const to = $('#f-unit').value;
  const from = (S.case.wind && S.case.wind.unit) || 'm/s';
  if (to === from) return;
  const f = to === 'km/h' ? 3.6 : 1 / 3.6;
  const conv = (x) => (typeof x === 'number' ? Number((x * f).toPrecision(6)) : x);
  commit((c) => {
    c.wind = c.wind || {};
    for (const k of ['u_min', 'u_max', 'u_step']) c.wind[k] = conv(c.wind[k]);
    if (c.design_speed !== undefined) c.design_speed = conv(c.design_speed);
    c.wind.unit = to;
  }, { rerender: true });
  setStatus(`Wind speeds converted to ${to}.`);
}

// --- JSON editor --------------------------------------------------------------------

function writeJsonEditor(force) {
  const ta = $('#case-json');
  if (!force && document.activeElement === ta && ta.dataset.dirty === '1') return;
  ta.value = JSON.stringify(S.case, null, 2);
  ta.dataset.dirty = '';
  $('#json-msg').textContent = '';
}

function applyJson() {
  const ta = $('#case-json');
  let v;
  try {
    v = JSON.parse(ta.value);
  } catch (e) {
    setLocal('', `Case JSON not applied (the case is unchanged): ${e.message}`);
    return;
  }
  if (!v || typeof v !== 'object' || Array.isArray(v)) { setLocal('', 'Case JSON not applied: expected a JSON object.'); return; }
  S.local.delete('');
  setCase(v, { rerender: true, keepLocal: false });
  $('#json-msg').textContent = 'Applied.';
}

// --- import / export / share --------------------------------------------------------

async function importFile(file) {
  let text;
  try { text = await file.text(); } catch (e) { setLocal('', `${file.name}: cannot read (${e.message}).`); return; }
  let v;
  try { v = JSON.parse(text); } catch (e) { setLocal('', `${file.name} is not a JSON case (${e.message}); nothing changed.`); return; }
  if (v && typeof v === 'object' && !Array.isArray(v) && (Array.isArray(v.nodes) || (v.frame && !v.structure))) { importFrameText(text, file.name); return; }
  if (!v || typeof v !== 'object' || Array.isArray(v)) { setLocal('', `${file.name}: expected a JSON object (a case); nothing changed.`); return; }
  setCase(v, { rerender: true });
  S.note = `Opened ${file.name}.`;
  if (!S.problems.length) run(); else setStatus(S.note);
}

function caseFileName(ext) {
  return `${slug(S.case.name || 'pkflutter-case')}${ext}`;
}

function exportCase() {
  download(caseFileName('.json'), JSON.stringify(S.case, null, 2) + '\n', 'application/json');
}

function requireResult() {
  if (!S.result) { setStatus('Run the analysis first.'); return false; }
  return true;
}

function csvField(s) {
  s = String(s);
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** The same CSV as `pkflutter --csv`. */
function curvesCsv(r) {
  let out = 'structure,mode,velocity_m_s,velocity_km_h,delta,damping_ratio,frequency_hz\n';
  const push = (label, sr) => {
    for (const m of sr.modes || []) {
      const c = m.curve;
      for (let k = 0; k < c.velocity_m_s.length; k++) out += [csvField(label), csvField(m.name), c.velocity_m_s[k], c.velocity_m_s[k] * 3.6, c.delta[k], c.damping_ratio[k], c.frequency_hz[k]].join(',') + '\n';
    }
  };
  push('main', r);
  for (const s of r.stages || []) push(s.name, s);
  return out;
}

function exportCurvesCsv() {
  if (!requireResult()) return;
  download(caseFileName('-curves.csv'), curvesCsv(S.result), 'text/csv');
}

function exportSummaryCsv() {
  if (!requireResult()) return;
  const r = S.result;
  const rows = [['structure', 'angle_deg', 'derivatives', 'mode', 'pkf_velocity_m_s', 'pkf_velocity_km_h', 'pkf_frequency_hz', 'kind', 'scanlan_velocity_m_s', 'scanlan_velocity_km_h', 'scanlan_frequency_hz', 'natural_frequency_hz', 'mechanical_damping_ratio', 'generalized_mass', 'margin']];
  const block = (label, sr, angle, set, margin) => {
    const fl = sr.flutter;
    (sr.modes || sr.scanlan.map((s, i) => ({ name: s ? s.mode : `mode ${i + 1}` }))).forEach((m, i) => {
      const sc = sr.scanlan[i];
      const crit = fl && fl.mode === m.name;
      rows.push([label, angle ?? '', set ?? '', m.name, crit ? fl.velocity_m_s : '', crit ? fl.velocity_km_h : '', crit ? fl.frequency_hz : '', crit ? fl.kind : '', sc ? sc.velocity_m_s : '', sc ? sc.velocity_km_h : '', sc ? sc.frequency_hz : '', m.natural_frequency_hz ?? '', m.mechanical_damping_ratio ?? '', m.generalized_mass ?? '', crit && margin !== undefined ? margin : '']);
    });
  };
  block('main', r, '', '', r.margin);
  for (const p of r.profile || []) block('profile', { flutter: p.flutter, scanlan: p.scanlan, modes: r.modes }, p.angle_deg, p.derivatives, p.margin);
  for (const s of r.stages || []) block(s.name, s);
  download(caseFileName('-summary.csv'), rows.map((row) => row.map(csvField).join(',')).join('\n') + '\n', 'text/csv');
}

function exportResultJson() {
  if (!requireResult()) return;
  download(caseFileName('-result.json'), JSON.stringify(S.result, null, 2) + '\n', 'application/json');
}

function share() {
  const link = `${location.origin}${location.pathname}#case=${b64urlEncode(JSON.stringify(S.case))}`;
  const box = $('#share-box');
  box.hidden = false;
  const inp = $('#share-link');
  inp.value = link;
  inp.focus();
  inp.select();
  setStatus(`Share link ready (${link.length} characters).`);
}

// --- errors and warnings at the inputs -------------------------------------------------

function findField(path) {
  let p = path;
  for (;;) {
    const el = document.querySelector(`[data-path="${CSS.escape(p)}"]`) || document.querySelector(`[data-msgpath="${CSS.escape(p)}"]`);
    if (el) return el;
    if (p === '' || p.indexOf('/') < 0) return p.startsWith('paste:') || p.startsWith('rename:') ? findField(p.replace(/^[a-z]+:/, '')) : null;
    p = p.slice(0, p.lastIndexOf('/'));
  }
}

function msgHost(el) {
  return el.closest('[data-msg-host]') || el.closest('.field') || el.closest('.row') || el.parentElement;
}

function renderErrors() {
  for (const m of $$('.field-msg.dyn')) m.remove();
  for (const el of $$('.invalid, .warned')) { el.classList.remove('invalid', 'warned'); el.removeAttribute('aria-invalid'); }
  const errors = [];
  for (const [path, message] of S.local) errors.push({ path, message, local: true });
  for (const p of S.problems) errors.push({ path: p.path || '', message: p.message, code: p.code });
  if (S.runError) for (const p of S.runError.problems || [{ path: S.runError.path || '', message: S.runError.message }]) errors.push({ path: p.path || '', message: p.message, code: p.code });
  const warnings = S.result && !resultIsStale() ? (S.result.warnings || []).filter((w) => w.path) : [];
  const place = (item, kind) => {
    const el = findField(item.path);
    if (!el) return;
    const host = msgHost(el);
    if (el.matches('input, select, textarea')) { el.classList.add(kind === 'error' ? 'invalid' : 'warned'); if (kind === 'error') el.setAttribute('aria-invalid', 'true'); }
    host.appendChild(h('p', { class: `field-msg dyn ${kind}`, 'data-testid': kind === 'error' ? 'field-error' : 'field-warning' }, (kind === 'warning' ? 'Warning: ' : '') + item.message));
  };
  errors.forEach((e) => place(e, 'error'));
  warnings.forEach((w) => place(w, 'warning'));
  const box = $('#error');
  clear(box);
  if (errors.length) {
    box.hidden = false;
    box.appendChild(h('p', { class: 'error-title' }, errors.length === 1 ? 'One input needs attention:' : `${errors.length} inputs need attention:`));
    const ul = h('ul');
    for (const e of errors) {
      const go = h('button', { type: 'button', class: 'linkish' }, e.path && !e.path.includes(':') ? e.path : 'show');
      go.addEventListener('click', () => focusPath(e.path));
      ul.appendChild(h('li', null, go, ' ', e.message));
    }
    box.appendChild(ul);
  } else {
    box.hidden = true;
  }
  $('#run').disabled = false;
}

function focusPath(path) {
  const el = findField(path);
  if (!el) return;
  const details = el.closest('details');
  if (details) details.open = true;
  const target = el.matches('input, select, textarea, button') ? el : el.querySelector('input, select, textarea, button') || el;
  target.scrollIntoView({ block: 'center' });
  if (target.focus) target.focus();
}

// --- running ---------------------------------------------------------------------------

function startWorker() {
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  workerReady = new Promise((resolve) => {
    const w = worker;
    w.addEventListener('message', function first(e) {
      if (e.data && 'ready' in e.data) { w.removeEventListener('message', first); resolve(e.data); }
    });
  });
  worker.addEventListener('message', onWorkerMessage);
  worker.addEventListener('error', (e) => {
    if (!S.running) return;
    finishRun();
    S.runError = { message: `The analysis worker failed: ${e.message || 'unknown error'}` };
    renderErrors();
    setStatus('Failed.');
  });
}

let ticker = null;
function run() {
  if (!S.case) return;
  if (S.local.size) {
    setStatus('Fix the inputs marked in red first (they were not applied).');
    renderErrors();
    return;
  }
  revalidate();
  if (S.problems.length) {
    setStatus('The case has input errors: see the list above the inputs.');
    focusError();
    return;
  }
  if (S.running) cancel(true);
  if (!worker) startWorker();
  const id = ++runSeq;
  const text = JSON.stringify(S.case);
  S.running = { id, t0: performance.now(), text, unit: (S.case.wind && S.case.wind.unit) || 'm/s' };
  S.runError = null;
  $('#cancel').disabled = false;
  $('#results').classList.add('busy');
  setStatus('Running…');
  clearInterval(ticker);
  ticker = setInterval(() => { if (S.running) setStatus(`Running… ${((performance.now() - S.running.t0) / 1000).toFixed(1)} s (Cancel stops it)`); }, 250);
  // the case goes to the worker as JSON text: parsing text inside wasm is
  // faster than converting a large JS object value by value (BENCHMARKS.md)
  worker.postMessage({ id, case: text });
}

function focusError() {
  const first = $('#error .linkish');
  if (first) $('#error').scrollIntoView({ block: 'nearest' });
}

function finishRun() {
  S.running = null;
  clearInterval(ticker);
  $('#cancel').disabled = true;
  $('#results').classList.remove('busy');
}

function cancel(silent) {
  if (!S.running) return;
  worker.terminate();
  worker = null;
  finishRun();
  startWorker(); // ready for the next run
  if (!silent) setStatus('Cancelled. The previous result (if any) is still shown.');
}

function onWorkerMessage(e) {
  const msg = e.data;
  if (!msg || msg.id === undefined || !S.running || msg.id !== S.running.id) return;
  const run0 = S.running;
  const secs = (performance.now() - run0.t0) / 1000;
  finishRun();
  if (msg.ok) {
    S.result = msg.result;
    S.resultCaseText = run0.text;
    S.resultUnit = run0.unit;
    S.runError = null;
    renderResult();
    setStatus(`${S.note ? S.note + ' ' : ''}Done in ${secs.toFixed(2)} s.`);
    S.note = '';
  } else {
    S.runError = msg.error;
    setStatus('The analysis stopped with an error (see above the inputs).');
  }
  renderErrors();
  markStale();
}

function resultIsStale() {
  return !!S.result && S.resultCaseText !== JSON.stringify(S.case);
}

function markStale() {
  const stale = resultIsStale();
  $('#results').classList.toggle('stale', stale);
  const note = $('#result-note');
  if (stale) note.textContent = 'The inputs have changed since this result: press Run analysis (or Ctrl+Enter) to update it.';
  else if (S.result) note.textContent = '';
}

function setStatus(t) {
  $('#status').textContent = t || '';
}

// --- results ----------------------------------------------------------------------------

function unitOf() {
  return S.resultUnit === 'km/h' ? 'km/h' : 'm/s';
}

function speedIn(u) {
  return unitOf() === 'km/h' ? u * 3.6 : u;
}

/** First crossing of δ from negative to non-negative on a mode's curve (linear between points). */
function deltaCrossing(curve) {
  const v = curve.velocity_m_s, d = curve.delta, f = curve.frequency_hz;
  for (let i = 1; i < v.length; i++) {
    if (d[i - 1] < 0 && d[i] >= 0) {
      const t = -d[i - 1] / (d[i] - d[i - 1]);
      return { velocity: v[i - 1] + t * (v[i] - v[i - 1]), frequency: f[i - 1] + t * (f[i] - f[i - 1]) };
    }
  }
  if (v.length && d[0] >= 0) return { velocity: v[0], frequency: f[0], atStart: true };
  return null;
}

function renderResult() {
  const r = S.result;
  const fl = r.flutter;
  const fv = $('#flutter-velocity');
  const w = r.wind_m_s || [];
  if (fl) {
    fv.textContent = `${fmt(fl.velocity_m_s, 2)} m/s = ${fmt(fl.velocity_km_h, 1)} km/h`;
  } else {
    fv.textContent = `No flutter from ${sig(speedIn(w[0]))} to ${sig(speedIn(w[1]))} ${unitOf()}`;
  }
  const facts = $('#facts');
  clear(facts);
  const fact = (k, v, tid) => { facts.appendChild(h('dt', null, k)); facts.appendChild(h('dd', { 'data-testid': tid }, v)); };
  if (fl) {
    fact('Flutter frequency', `${fmt(fl.frequency_hz, 3)} Hz`, 'flutter-frequency');
    fact('Critical mode', fl.mode, 'flutter-mode');
    fact('Kind', fl.kind === 'damping-driven' ? 'damping-driven (the mode loses its damping; single-degree, torsional flutter)' : fl.kind === 'stiffness-driven' ? 'stiffness-driven (coupled flutter: aerodynamic stiffness couples modes)' : fl.kind, 'flutter-kind');
    fact('Reduced velocity U/(NB)', fmt(fl.reduced_velocity, 2));
    fact('Reduced frequency K = Bω/U', fmt(fl.reduced_frequency, 3));
  }
  if (r.design_speed_m_s !== undefined) fact('Design wind speed', `${fmt(r.design_speed_m_s * 3.6, 1)} km/h = ${fmt(r.design_speed_m_s, 2)} m/s`);
  if (r.margin !== undefined) fact('Margin (lowest flutter speed / design speed)', fmt(r.margin, 2), 'margin');
  fact('Method', r.method === 'eigen' ? 'eigen (eigenvalue form)' : 'pK-F (determinant iteration)');
  fact('Wind range', `${sig(speedIn(w[0]))} to ${sig(speedIn(w[1]))} ${unitOf()}, step ${sig(speedIn(w[2]))}`);
  fact('Derivative convention', r.derivative_convention || 'no tables');
  renderModesTable(r);
  renderProfile(r);
  renderStages(r);
  renderWarnings(r);
  renderCurves(r);
  renderPrintFacts();
}

function renderModesTable(r) {
  const t = $('#modes-table');
  clear(t);
  const fl = r.flutter;
  t.appendChild(h('thead', null,
    h('tr', null, h('th', { scope: 'col', rowspan: 2 }, 'Mode'), h('th', { scope: 'col', rowspan: 2 }, 'f (Hz)'), h('th', { scope: 'col', rowspan: 2 }, 'ζ mech.'), h('th', { scope: 'col', rowspan: 2 }, 'Generalized mass'), h('th', { scope: 'colgroup', colspan: 3 }, 'pK-F (δ = 0)'), h('th', { scope: 'colgroup', colspan: 3 }, 'Scanlan criterion')),
    h('tr', null, ['km/h', 'm/s', 'Hz', 'km/h', 'm/s', 'Hz'].map((x) => h('th', { scope: 'col' }, x)))));
  const tb = h('tbody');
  (r.modes || []).forEach((m, i) => {
    const sc = (r.scanlan || [])[i];
    const crit = fl && fl.mode === m.name;
    const cr = crit ? { velocity: fl.velocity_m_s, frequency: fl.frequency_hz } : deltaCrossing(m.curve);
    tb.appendChild(h('tr', { class: crit ? 'critical' : '' },
      h('th', { scope: 'row' }, m.name, crit ? h('span', { class: 'badge' }, 'critical') : null),
      h('td', null, fmt(m.natural_frequency_hz, 4)), h('td', null, `${sig(m.mechanical_damping_ratio * 100, 3)} %`), h('td', null, sig(m.generalized_mass)),
      h('td', null, cr ? fmt(cr.velocity * 3.6, 1) : '–'), h('td', null, cr ? fmt(cr.velocity, 2) : '–'), h('td', null, cr ? fmt(cr.frequency, 3) : '–'),
      h('td', null, sc ? fmt(sc.velocity_km_h, 1) : '–'), h('td', null, sc ? fmt(sc.velocity_m_s, 2) : '–'), h('td', null, sc ? fmt(sc.frequency_hz, 3) : '–')));
  });
  t.appendChild(tb);
  t.appendChild(h('caption', null, '– : no flutter of this mode in the wind range. pK-F speeds of non-critical modes are read from their δ curve (linear between speeds).'));
}

function minScanlan(list) {
  let best = null;
  for (const s of list || []) if (s && (!best || s.velocity_m_s < best.velocity_m_s)) best = s;
  return best;
}

function renderProfile(r) {
  const card = $('#profile-card');
  const prof = r.profile || [];
  card.hidden = !prof.length;
  destroyIn($('#chart-profile'));
  const t = $('#profile-table');
  clear(t);
  if (!prof.length) return;
  t.appendChild(h('thead', null,
    h('tr', null, h('th', { scope: 'col', rowspan: 2 }, 'Angle (°)'), h('th', { scope: 'col', rowspan: 2 }, 'Set'), h('th', { scope: 'colgroup', colspan: 3 }, 'pK-F'), h('th', { scope: 'colgroup', colspan: 3 }, 'Scanlan criterion'), h('th', { scope: 'col', rowspan: 2 }, 'Margin')),
    h('tr', null, ['km/h', 'Hz', 'mode', 'km/h', 'Hz', 'mode'].map((x) => h('th', { scope: 'col' }, x)))));
  const tb = h('tbody');
  for (const p of prof) {
    const sc = minScanlan(p.scanlan);
    tb.appendChild(h('tr', null, h('td', null, sig(p.angle_deg)), h('td', null, p.derivatives),
      h('td', null, p.flutter ? fmt(p.flutter.velocity_km_h, 0) : '–'), h('td', null, p.flutter ? fmt(p.flutter.frequency_hz, 3) : '–'), h('td', null, p.flutter ? p.flutter.mode : '–'),
      h('td', null, sc ? fmt(sc.velocity_km_h, 0) : '–'), h('td', null, sc ? fmt(sc.frequency_hz, 3) : '–'), h('td', null, sc ? sc.mode : '–'),
      h('td', null, p.margin !== undefined ? fmt(p.margin, 2) : '–')));
  }
  t.appendChild(tb);
  const u = unitOf();
  const spec = {
    id: 'profile', title: 'Flutter speed over angle of incidence', xLabel: 'angle of incidence (°)', yLabel: `flutter speed (${u})`,
    x: prof.map((p) => p.angle_deg),
    series: [
      { label: 'pK-F', values: prof.map((p) => (p.flutter ? speedIn(p.flutter.velocity_m_s) : null)), color: PALETTE[0], points: true },
      { label: 'Scanlan criterion', values: prof.map((p) => { const s = minScanlan(p.scanlan); return s ? speedIn(s.velocity_m_s) : null; }), color: PALETTE[1], points: true, dash: true },
    ],
    hlines: r.design_speed_m_s !== undefined ? [{ value: speedIn(r.design_speed_m_s), label: 'design wind speed', color: '#b00' }] : [],
  };
  requestAnimationFrame(() => drawChart($('#chart-profile'), spec, { height: 260 }));
}

function renderStages(r) {
  const card = $('#stages-card');
  const st = r.stages || [];
  card.hidden = !st.length;
  const t = $('#stages-table');
  clear(t);
  if (!st.length) return;
  t.appendChild(h('thead', null, h('tr', null, ['Stage', 'Flutter km/h', 'm/s', 'Hz', 'Mode', 'Kind', 'Lowest Scanlan km/h'].map((x) => h('th', { scope: 'col' }, x)))));
  const tb = h('tbody');
  for (const s of st) {
    const f = s.flutter;
    const sc = minScanlan(s.scanlan);
    tb.appendChild(h('tr', null, h('th', { scope: 'row' }, s.name), h('td', null, f ? fmt(f.velocity_km_h, 1) : '–'), h('td', null, f ? fmt(f.velocity_m_s, 2) : '–'), h('td', null, f ? fmt(f.frequency_hz, 3) : '–'), h('td', null, f ? f.mode : '–'), h('td', null, f ? f.kind : '–'), h('td', null, sc ? fmt(sc.velocity_km_h, 1) : '–')));
  }
  t.appendChild(tb);
}

function renderWarnings(r) {
  const list = r.warnings || [];
  const card = $('#warnings-card');
  card.hidden = !list.length;
  const ul = clear($('#warnings'));
  for (const w of list) {
    const li = h('li', null, w.message);
    const extra = [];
    if (w.mode) extra.push(`mode ${w.mode}`);
    if (w.velocity_m_s !== undefined) extra.push(`at ${sig(speedIn(w.velocity_m_s))} ${unitOf()}`);
    if (extra.length) li.appendChild(h('span', { class: 'hint' }, ` (${extra.join(', ')})`));
    if (w.path) {
      const b = h('button', { type: 'button', class: 'linkish' }, `go to ${w.path}`);
      b.addEventListener('click', () => focusPath(w.path));
      li.appendChild(document.createTextNode(' '));
      li.appendChild(b);
    }
    ul.appendChild(li);
  }
}

function renderCurves(r) {
  const box = $('#charts');
  destroyIn(box);
  const modes = r.modes || [];
  const xsSet = new Set();
  for (const m of modes) for (const v of m.curve.velocity_m_s) xsSet.add(v);
  const xsMs = Array.from(xsSet).sort((a, b) => a - b);
  const idx = new Map(xsMs.map((v, i) => [v, i]));
  const col = (key) => modes.map((m, j) => {
    const out = new Array(xsMs.length).fill(null);
    m.curve.velocity_m_s.forEach((v, k) => { out[idx.get(v)] = m.curve[key][k]; });
    return { label: m.name, values: out, color: PALETTE[j % PALETTE.length] };
  });
  const u = unitOf();
  const x = xsMs.map(speedIn);
  const fl = r.flutter;
  const vl = fl ? [{ value: speedIn(fl.velocity_m_s), label: `flutter ${fmt(speedIn(fl.velocity_m_s), 1)} ${u}`, color: '#b00' }] : [];
  const specs = [
    { id: 'delta', title: 'δ against wind speed (paper Figs. 13, 15)', xLabel: `wind speed (${u})`, yLabel: 'δ = Re p / Im p', x, spanGaps: true, series: col('delta'), hlines: [{ value: 0, color: '#444' }], vlines: vl },
    { id: 'damping', title: 'Damping ratio ζ against wind speed', xLabel: `wind speed (${u})`, yLabel: 'ζ = −δ/√(1+δ²)', x, spanGaps: true, series: col('damping_ratio'), hlines: [{ value: 0, color: '#444' }], vlines: vl },
    { id: 'frequency', title: 'Frequency against wind speed (paper Figs. 14, 16)', xLabel: `wind speed (${u})`, yLabel: 'frequency (Hz)', x, spanGaps: true, series: col('frequency_hz'), vlines: vl, yZero: true },
  ];
  for (const s of specs) {
    const cell = h('div', { class: 'chart' });
    box.appendChild(cell);
  }
  requestAnimationFrame(() => {
    Array.from(box.children).forEach((cell, i) => drawChart(cell, specs[i], { height: 230 }));
  });
}

function renderPrintFacts() {
  const dl = $('#print-facts');
  if (!dl || !S.case) return;
  clear(dl);
  const c = S.case;
  const add = (k, v) => { dl.appendChild(h('dt', null, k)); dl.appendChild(h('dd', null, v)); };
  add('Case', c.name || '(unnamed)');
  add('Deck width B', `${c.deck_width} m`);
  add('Air density ρ', `${c.air_density ?? 1.25} kg/m³`);
  add('Derivative convention', c.derivative_convention || 'not stated');
  add('Derivative sets', setNames().map((n) => `${n}: ${setKind(c.derivatives[n]).replace('_', '-')}`).join('; '));
  const kind = structureKind(c);
  const inner = (c.structure || {})[kind] || {};
  add('Structure', kind === 'section' ? `section model, m = ${inner.mass} kg/m, I = ${inner.inertia} kg·m²/m` : kind === 'modal' ? `modal model, ${(inner.stations || []).length} stations` : `frame model, ${(inner.nodes || []).length} nodes, ${(inner.members || []).length} members`);
  add('Modes', (inner.modes || []).map((m) => `${m.name}: ${m.frequency_hz} Hz, ζ = ${m.damping_ratio}`).join('; '));
  const w = c.wind || {};
  add('Wind range', `${w.u_min} to ${w.u_max} ${w.unit || 'm/s'}, step ${w.u_step}; method ${c.method || 'pkf'}`);
  if (c.design_speed !== undefined) add('Design wind speed', `${c.design_speed} ${w.unit || 'm/s'}`);
  add('Computed', `${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC with ${pk ? 'pkflutter ' + pk.version() : 'pkflutter'}`);
}

// exposed for tests and the console (read-only views)
window.pkflutterPage = {
  get case() { return clone(S.case); },
  get result() { return clone(S.result); },
  curvesCsv: () => (S.result ? curvesCsv(S.result) : ''),
  ptrParts,
};
