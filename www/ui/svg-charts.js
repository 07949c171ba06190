// Bar charts drawn as SVG by Preact: the Monte Carlo histogram (bins of
// speed, with vertical marks) and the tornado of elasticities (one
// horizontal bar per input, from zero). uPlot draws lines over a numeric x
// axis; these charts are bars, and one of them has categories, so they are
// SVG from the start: the page shows the element, the SVG download is that
// element's text, the PNG is the same element drawn on a canvas
// (ui/chart-export.js). The numbers are the core's; this file only places
// them. Labels go through text nodes (never markup).

import { html } from "./html.js";
import { exportSvgElement, exportSvgPng, niceTicks, tickLabel } from "./chart-export.js";

const W = 720;
const FONT = "Helvetica, Arial, sans-serif";

/**
 * A chart's frame: its title and the PNG and SVG buttons (testids
 * `png-<id>`, `svg-<id>` as for the uPlot charts).
 * @param {{id: string, title: string, children: any}} props
 */
export function SvgFigure({ id, title, children }) {
  /** @param {Event} e */
  const svgOf = (e) =>
    /** @type {SVGSVGElement} */ (/** @type {HTMLElement} */ (e.currentTarget).closest("figure")?.querySelector("svg"));
  return html`<figure class="chart-fig svg-chart" data-chart=${id}>
    <figcaption>
      <span class="chart-title">${title}</span>
      <span class="chart-buttons">
        <button
          type="button"
          class="mini"
          data-testid=${`png-${id}`}
          aria-label=${`Download chart "${title}" as PNG`}
          onClick=${(/** @type {Event} */ e) => exportSvgPng(svgOf(e), id)}
        >
          PNG
        </button>
        <button
          type="button"
          class="mini"
          data-testid=${`svg-${id}`}
          aria-label=${`Download chart "${title}" as SVG`}
          onClick=${(/** @type {Event} */ e) => exportSvgElement(svgOf(e), id)}
        >
          SVG
        </button>
      </span>
    </figcaption>
    ${children}
  </figure>`;
}

/**
 * @typedef {{value: number, label: string, color: string}} Mark a vertical line
 * @param {{title: string, xLabel: string, edges: number[], counts: number[], marks: Mark[]}} props
 * (edges.length = counts.length + 1, in the unit of xLabel)
 */
export function Histogram({ title, xLabel, edges, counts, marks }) {
  const H = 300,
    ml = 56,
    mr = 16,
    mt = 34,
    mb = 46;
  const pw = W - ml - mr,
    ph = H - mt - mb;
  const xs = [...edges, ...marks.map((m) => m.value)].filter(Number.isFinite);
  let xlo = Math.min(...xs),
    xhi = Math.max(...xs);
  if (!(xhi > xlo)) {
    xlo -= 1;
    xhi += 1;
  }
  const pad = (xhi - xlo) * 0.03;
  xlo -= pad;
  xhi += pad;
  const top = Math.max(1, ...counts) * 1.15; // headroom for the marks' labels
  const X = (/** @type {number} */ x) => ml + ((x - xlo) / (xhi - xlo)) * pw;
  const Y = (/** @type {number} */ y) => mt + ph - (y / top) * ph;
  const yTicks = niceTicks(0, top, 5).filter((t) => Number.isInteger(t));
  return html`<svg
    xmlns="http://www.w3.org/2000/svg"
    viewBox=${`0 0 ${W} ${H}`}
    width=${W}
    height=${H}
    font-family=${FONT}
    font-size="12"
    role="img"
    aria-label=${`${title}: number of samples against ${xLabel}`}
  >
    <rect x="0" y="0" width=${W} height=${H} fill="#ffffff" />
    <text x=${ml} y="20" font-size="14" font-weight="bold" fill="#111">${title}</text>
    <g stroke="#e3e3e3">${yTicks.map((t) => html`<line key=${t} x1=${ml} x2=${ml + pw} y1=${Y(t)} y2=${Y(t)} />`)}</g>
    <g fill="#5b8fd0" stroke="#1f5fa8" stroke-width="0.6">
      ${counts.map(
        (c, i) =>
          html`<rect
            key=${i}
            x=${X(edges[i]).toFixed(2)}
            y=${Y(c).toFixed(2)}
            width=${Math.max(0.5, X(edges[i + 1]) - X(edges[i])).toFixed(2)}
            height=${(ph - (Y(c) - mt)).toFixed(2)}
            data-count=${c}
          />`,
      )}
    </g>
    <rect x=${ml} y=${mt} width=${pw} height=${ph} fill="none" stroke="#888" />
    <g fill="#333">
      ${niceTicks(xlo, xhi, 7).map(
        (t) => html`<text key=${t} x=${X(t)} y=${mt + ph + 16} text-anchor="middle">${tickLabel(t)}</text>`,
      )}
      ${yTicks.map((t) => html`<text key=${t} x=${ml - 6} y=${Y(t) + 4} text-anchor="end">${tickLabel(t)}</text>`)}
    </g>
    <text x=${ml + pw / 2} y=${H - 8} text-anchor="middle" fill="#111">${xLabel}</text>
    <text x="14" y=${mt + ph / 2} text-anchor="middle" fill="#111" transform=${`rotate(-90 14 ${mt + ph / 2})`}>
      samples
    </text>
    ${marks
      .filter((m) => Number.isFinite(m.value))
      .map((m, i) => {
        const x = X(m.value);
        const right = x > ml + pw * 0.6;
        return html`<g key=${i} data-mark=${m.label}>
          <line x1=${x} x2=${x} y1=${mt} y2=${mt + ph} stroke=${m.color} stroke-width="1.8" stroke-dasharray="5 3" />
          <text x=${x + (right ? -4 : 4)} y=${mt + 13 + 14 * i} fill=${m.color} text-anchor=${right ? "end" : "start"}>
            ${m.label}
          </text>
        </g>`;
      })}
  </svg>`;
}

/** A label cut to `n` characters. @param {string} s @param {number} n */
function cut(s, n) {
  return s.length > n ? s.slice(0, n - 1) + "…" : s;
}

/**
 * @typedef {{label: string, value: number}} Bar
 * @param {{title: string, xLabel: string, bars: Bar[]}} props (largest first)
 */
export function Tornado({ title, xLabel, bars }) {
  const row = 22,
    ml = 250,
    mr = 70,
    mt = 34,
    mb = 40;
  const pw = W - ml - mr;
  const ph = Math.max(1, bars.length) * row;
  const H = mt + ph + mb;
  const big = Math.max(1e-12, ...bars.map((b) => Math.abs(b.value)));
  const lo = Math.min(0, ...bars.map((b) => b.value)) < 0 ? -big : 0;
  const hi = Math.max(0, ...bars.map((b) => b.value)) > 0 ? big : 0;
  const xlo = lo === 0 && hi === 0 ? -1 : lo * 1.05,
    xhi = lo === 0 && hi === 0 ? 1 : hi * 1.05;
  const X = (/** @type {number} */ x) => ml + ((x - xlo) / (xhi - xlo)) * pw;
  return html`<svg
    xmlns="http://www.w3.org/2000/svg"
    viewBox=${`0 0 ${W} ${H}`}
    width=${W}
    height=${H}
    font-family=${FONT}
    font-size="11"
    role="img"
    aria-label=${`${title}: ${xLabel} of each input`}
  >
    <rect x="0" y="0" width=${W} height=${H} fill="#ffffff" />
    <text x="8" y="20" font-size="14" font-weight="bold" fill="#111">${title}</text>
    <g stroke="#e3e3e3">
      ${niceTicks(xlo, xhi, 6).map((t) => html`<line key=${t} x1=${X(t)} x2=${X(t)} y1=${mt} y2=${mt + ph} />`)}
    </g>
    ${bars.map((b, i) => {
      const y = mt + i * row + 4;
      const x0 = X(0),
        x1 = X(b.value);
      const pos = b.value >= 0;
      return html`<g key=${i} data-bar=${b.label}>
        <text x=${ml - 6} y=${y + 11} text-anchor="end" fill="#111">${cut(b.label, 40)}</text>
        <rect
          x=${Math.min(x0, x1).toFixed(2)}
          y=${y}
          width=${Math.max(0.5, Math.abs(x1 - x0)).toFixed(2)}
          height=${row - 8}
          fill=${pos ? "#2e8b57" : "#c0392b"}
        />
        <text x=${W - mr + 8} y=${y + 11} fill="#333">${tickLabel(Number(b.value.toPrecision(3)))}</text>
      </g>`;
    })}
    <line x1=${X(0)} x2=${X(0)} y1=${mt - 4} y2=${mt + ph + 4} stroke="#444" />
    <g fill="#333">
      ${niceTicks(xlo, xhi, 6).map(
        (t) => html`<text key=${t} x=${X(t)} y=${mt + ph + 16} text-anchor="middle">${tickLabel(t)}</text>`,
      )}
    </g>
    <text x=${ml + pw / 2} y=${H - 6} text-anchor="middle" fill="#111">${xLabel}</text>
  </svg>`;
}
