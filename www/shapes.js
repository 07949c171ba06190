// Mode shapes pasted from a spreadsheet: first column the station x (m), then
// one column per mode and component, headed "name:heave", "name:sway" or
// "name:torsion" (also "name heave", "name (torsion)", h/p/a, alpha, twist).
// Delimiter from the header: tab, else semicolon, else comma, else spaces.
// Errors carry paths /header/{c}, /rows/{r}/{c} and messages naming the line.

import { parseNumber } from './dom.js';

const COMPONENTS = { heave: 'heave', h: 'heave', vertical: 'heave', v: 'heave', sway: 'sway', p: 'sway', lateral: 'sway', torsion: 'torsion', twist: 'torsion', alpha: 'torsion', a: 'torsion', 'α': 'torsion', rotation: 'torsion' };

function splitLine(line, delim) {
  if (delim === ' ') return line.trim().split(/\s+/);
  const out = [];
  let cur = '';
  let q = false;
  for (let i = 0; i < line.length; i++) {
    const ch = line[i];
    if (q) {
      if (ch === '"' && line[i + 1] === '"') { cur += '"'; i++; } else if (ch === '"') q = false; else cur += ch;
    } else if (ch === '"' && cur.trim() === '') { q = true; cur = ''; } else if (ch === delim) { out.push(cur.trim()); cur = ''; } else cur += ch;
  }
  out.push(cur.trim());
  return out;
}

export function parseDelimited(text) {
  const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/);
  let header = null;
  let delim = null;
  const rows = [];
  lines.forEach((raw, i) => {
    const line = raw.replace(/\s+$/, '');
    const t = line.trim();
    if (!t || /^(#|\/\/|%)/.test(t) || /^[;,\t ]+$/.test(line)) return;
    if (!header) {
      delim = line.includes('\t') ? '\t' : line.includes(';') ? ';' : line.includes(',') ? ',' : ' ';
      header = { line: i + 1, cells: splitLine(line, delim) };
      return;
    }
    const cells = splitLine(line, delim);
    while (cells.length > header.cells.length && cells[cells.length - 1] === '') cells.pop();
    rows.push({ line: i + 1, cells });
  });
  return { header, rows, delim };
}

export function parseShapes(text) {
  const problems = [];
  const fail = () => { const e = new Error(problems.map((p) => p.message).join('; ')); e.problems = problems; throw e; };
  const { header, rows, delim } = parseDelimited(text);
  if (!header) { problems.push({ path: '', message: 'nothing pasted: expected a header row such as "x, bend1:heave, tors1:torsion"' }); fail(); }
  const cols = header.cells;
  if (!/^(x|station|stations|x \(m\)|x\[m\]|x \[m\])$/i.test(cols[0] || '')) problems.push({ path: '/header/0', message: `line ${header.line}: the first column must be the station x (m), headed "x"; found "${cols[0]}"` });
  const modes = [];
  const byName = new Map();
  const colMap = [];
  for (let c = 1; c < cols.length; c++) {
    const m = /^(.*?)[\s]*[:.([\s][\s]*(heave|h|vertical|v|sway|p|lateral|torsion|twist|alpha|a|α|rotation)[\s]*[)\]]?$/i.exec(cols[c]);
    if (!m || !m[1].trim()) { problems.push({ path: `/header/${c}`, message: `line ${header.line}, column ${c + 1}: "${cols[c]}" is not "mode:heave", "mode:sway" or "mode:torsion"` }); continue; }
    const name = m[1].trim();
    const comp = COMPONENTS[m[2].toLowerCase()];
    let mode = byName.get(name);
    if (!mode) { mode = { name }; byName.set(name, mode); modes.push(mode); }
    if (mode[comp]) { problems.push({ path: `/header/${c}`, message: `line ${header.line}: "${name}:${comp}" appears twice` }); continue; }
    mode[comp] = [];
    colMap[c] = { mode, comp };
  }
  if (problems.length) fail();
  if (!modes.length) { problems.push({ path: '/header', message: 'no mode columns: add columns like "bend1:heave"' }); fail(); }
  const stations = [];
  const decimalComma = delim !== ',' && rows.some((r) => r.cells.some((c) => /^[+-\u2212]?\d+,\d+$/.test(c)));
  rows.forEach((r, ri) => {
    if (r.cells.length !== cols.length) { problems.push({ path: `/rows/${ri}`, message: `line ${r.line}: ${r.cells.length} cells but the header has ${cols.length} columns` }); return; }
    r.cells.forEach((cell, c) => {
      const x = parseNumber(decimalComma ? cell.replace(',', '.') : cell);
      if (x === null) { problems.push({ path: `/rows/${ri}/${c}`, message: `line ${r.line}, column "${cols[c]}": "${cell}" is not a number` }); return; }
      if (c === 0) stations.push(x);
      else colMap[c].mode[colMap[c].comp].push(x);
    });
  });
  for (let k = 1; k < stations.length; k++) if (!(stations[k] > stations[k - 1])) problems.push({ path: `/rows/${k}/0`, message: `line ${rows[k].line}: station x = ${stations[k]} is not greater than ${stations[k - 1]} before it` });
  if (rows.length < 2) problems.push({ path: '/rows', message: `${rows.length} station row(s); at least 2 are needed` });
  if (problems.length) fail();
  return { stations, modes };
}
