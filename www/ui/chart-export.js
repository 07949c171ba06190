// Chart downloads: PNG from uPlot's canvas (with title and legend on
// white), SVG built from the spec's own numbers; for the charts that are SVG
// on the page (ui/svg-charts.js), the element's own text and that text drawn
// on a canvas.

import { download, slug } from "./dom.js";

// --- PNG: uPlot's canvas on white, with title and legend ----------------------

export function chartPngBlob(fig) {
  const { plot, spec } = fig._chart;
  const src = plot.ctx.canvas;
  const dpr = src.width / plot.width || 1;
  const titleH = 24 * dpr;
  const legendH = 20 * dpr * Math.ceil(spec.series.filter((s) => s.legend !== false).length / 4) + 8 * dpr;
  const c = document.createElement("canvas");
  c.width = src.width;
  c.height = src.height + titleH + legendH + 6 * dpr;
  const ctx = c.getContext("2d");
  if (!ctx) throw new Error("this browser gives no 2D canvas to draw the PNG on");
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, c.width, c.height);
  ctx.fillStyle = "#111";
  ctx.font = `bold ${13 * dpr}px system-ui, sans-serif`;
  ctx.fillText(spec.title, 8 * dpr, 17 * dpr);
  ctx.drawImage(src, 0, titleH);
  ctx.font = `${11 * dpr}px system-ui, sans-serif`;
  ctx.textAlign = "left";
  const colW = c.width / 4;
  spec.series
    .filter((s) => s.legend !== false)
    .forEach((s, i) => {
      const x = (i % 4) * colW + 8 * dpr;
      const y = titleH + src.height + 6 * dpr + Math.floor(i / 4) * 20 * dpr + 12 * dpr;
      ctx.strokeStyle = s.color;
      ctx.fillStyle = s.color;
      ctx.lineWidth = 2 * dpr;
      ctx.setLineDash(s.dash ? [5 * dpr, 3 * dpr] : []);
      if (s.line !== false) {
        ctx.beginPath();
        ctx.moveTo(x, y - 4 * dpr);
        ctx.lineTo(x + 18 * dpr, y - 4 * dpr);
        ctx.stroke();
      }
      if (s.points) {
        ctx.beginPath();
        ctx.arc(x + 9 * dpr, y - 4 * dpr, 3 * dpr, 0, 2 * Math.PI);
        ctx.fill();
      }
      ctx.fillStyle = "#111";
      ctx.fillText(s.label, x + 24 * dpr, y);
    });
  return new Promise((resolve) => c.toBlob(resolve, "image/png"));
}

export async function exportPng(fig) {
  const blob = await chartPngBlob(fig);
  download(`pkflutter-${slug(fig._chart.spec.id)}.png`, blob);
}

// --- SVG: built from the spec's numbers -----------------------------------------

export function niceTicks(lo, hi, n = 6) {
  if (!(hi > lo)) return [lo];
  const span = hi - lo;
  const step0 = span / n;
  const mag = Math.pow(10, Math.floor(Math.log10(step0)));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => span / s <= n) || 10 * mag;
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
    out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return out;
}

export function tickLabel(t) {
  return String(Number(t.toPrecision(6)));
}

export function chartSvg(spec) {
  const NS = "http://www.w3.org/2000/svg";
  const W = 720,
    H = 420,
    ml = 70,
    mr = 20,
    mt = 36,
    mb = 56 + 18 * Math.ceil(spec.series.length / 4);
  const pw = W - ml - mr,
    ph = H - mt - mb;
  const el = (tag, attrs, text) => {
    const e = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs || {})) if (v !== undefined) e.setAttribute(k, String(v));
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const xs = spec.x;
  let xlo = spec.xRange ? spec.xRange[0] : Math.min(...xs);
  let xhi = spec.xRange ? spec.xRange[1] : Math.max(...xs);
  if (xlo === xhi) {
    xlo -= 1;
    xhi += 1;
  }
  let ylo = Infinity,
    yhi = -Infinity;
  for (const s of spec.series)
    for (const v of s.values)
      if (v !== null && v !== undefined && Number.isFinite(v)) {
        ylo = Math.min(ylo, v);
        yhi = Math.max(yhi, v);
      }
  for (const g of spec.hlines || []) {
    ylo = Math.min(ylo, g.value);
    yhi = Math.max(yhi, g.value);
  }
  if (spec.yZero) {
    ylo = Math.min(ylo, 0);
    yhi = Math.max(yhi, 0);
  }
  if (!Number.isFinite(ylo)) {
    ylo = 0;
    yhi = 1;
  }
  if (ylo === yhi) {
    const d = Math.abs(ylo) * 0.1 || 1;
    ylo -= d;
    yhi += d;
  }
  const pad = (yhi - ylo) * 0.05;
  ylo -= pad;
  yhi += pad;
  const X = (x) => ml + ((x - xlo) / (xhi - xlo)) * pw;
  const Y = (y) => mt + ph - ((y - ylo) / (yhi - ylo)) * ph;

  const svg = el("svg", {
    xmlns: NS,
    width: W,
    height: H,
    viewBox: `0 0 ${W} ${H}`,
    "font-family": "Helvetica, Arial, sans-serif",
    "font-size": 12,
  });
  svg.appendChild(el("rect", { x: 0, y: 0, width: W, height: H, fill: "#ffffff" }));
  svg.appendChild(el("text", { x: ml, y: 22, "font-size": 15, "font-weight": "bold", fill: "#111" }, spec.title));
  const clipId = "plot-area";
  const defs = el("defs");
  const cp = el("clipPath", { id: clipId });
  cp.appendChild(el("rect", { x: ml, y: mt, width: pw, height: ph }));
  defs.appendChild(cp);
  svg.appendChild(defs);
  const grid = el("g", { stroke: "#e3e3e3", "stroke-width": 1 });
  const labels = el("g", { fill: "#333" });
  for (const t of niceTicks(xlo, xhi)) {
    grid.appendChild(el("line", { x1: X(t), x2: X(t), y1: mt, y2: mt + ph }));
    labels.appendChild(el("text", { x: X(t), y: mt + ph + 16, "text-anchor": "middle" }, tickLabel(t)));
  }
  for (const t of niceTicks(ylo, yhi)) {
    grid.appendChild(el("line", { x1: ml, x2: ml + pw, y1: Y(t), y2: Y(t) }));
    labels.appendChild(el("text", { x: ml - 6, y: Y(t) + 4, "text-anchor": "end" }, tickLabel(t)));
  }
  svg.appendChild(grid);
  svg.appendChild(el("rect", { x: ml, y: mt, width: pw, height: ph, fill: "none", stroke: "#888" }));
  svg.appendChild(labels);
  svg.appendChild(el("text", { x: ml + pw / 2, y: mt + ph + 36, "text-anchor": "middle", fill: "#111" }, spec.xLabel));
  svg.appendChild(
    el(
      "text",
      { x: 16, y: mt + ph / 2, "text-anchor": "middle", fill: "#111", transform: `rotate(-90 16 ${mt + ph / 2})` },
      spec.yLabel,
    ),
  );
  const plotG = el("g", { "clip-path": `url(#${clipId})` });
  for (const g of spec.hlines || []) {
    plotG.appendChild(
      el("line", {
        x1: ml,
        x2: ml + pw,
        y1: Y(g.value),
        y2: Y(g.value),
        stroke: g.color || "#555",
        "stroke-dasharray": "4 3",
        "stroke-width": 1.5,
      }),
    );
    if (g.label)
      plotG.appendChild(
        el("text", { x: ml + pw - 4, y: Y(g.value) - 4, fill: g.color || "#555", "text-anchor": "end" }, g.label),
      );
  }
  for (const g of spec.vlines || []) {
    plotG.appendChild(
      el("line", {
        x1: X(g.value),
        x2: X(g.value),
        y1: mt,
        y2: mt + ph,
        stroke: g.color || "#555",
        "stroke-dasharray": "4 3",
        "stroke-width": 1.5,
      }),
    );
    if (g.label) {
      const right = X(g.value) > ml + pw * 0.7;
      plotG.appendChild(
        el(
          "text",
          {
            x: X(g.value) + (right ? -4 : 4),
            y: mt + 12,
            fill: g.color || "#555",
            "text-anchor": right ? "end" : "start",
          },
          g.label,
        ),
      );
    }
  }
  for (const s of spec.series) {
    const g = el("g", { "data-series": s.label });
    if (s.line !== false) {
      let d = "";
      let pen = false;
      s.values.forEach((v, i) => {
        if (v === null || v === undefined || !Number.isFinite(v)) {
          pen = false;
          return;
        }
        d += `${pen ? "L" : "M"}${X(xs[i]).toFixed(2)},${Y(v).toFixed(2)}`;
        pen = true;
      });
      if (d)
        g.appendChild(
          el("path", {
            d,
            fill: "none",
            stroke: s.color,
            "stroke-width": 1.6,
            "stroke-dasharray": s.dash ? "6 4" : undefined,
          }),
        );
    }
    if (s.points) {
      s.values.forEach((v, i) => {
        if (v === null || v === undefined || !Number.isFinite(v)) return;
        g.appendChild(el("circle", { cx: X(xs[i]).toFixed(2), cy: Y(v).toFixed(2), r: 3.2, fill: s.color }));
      });
    }
    plotG.appendChild(g);
  }
  svg.appendChild(plotG);
  const legend = el("g", {});
  spec.series
    .filter((s) => s.legend !== false)
    .forEach((s, i) => {
      const x = ml + (i % 4) * (pw / 4);
      const y = mt + ph + 56 + Math.floor(i / 4) * 18;
      if (s.line !== false)
        legend.appendChild(
          el("line", {
            x1: x,
            x2: x + 20,
            y1: y - 4,
            y2: y - 4,
            stroke: s.color,
            "stroke-width": 2,
            "stroke-dasharray": s.dash ? "5 3" : undefined,
          }),
        );
      if (s.points) legend.appendChild(el("circle", { cx: x + 10, cy: y - 4, r: 3.2, fill: s.color }));
      legend.appendChild(el("text", { x: x + 26, y, fill: "#111" }, s.label));
    });
  svg.appendChild(legend);
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(svg) + "\n";
}

export function exportSvg(fig) {
  const spec = fig._chart.spec;
  download(`pkflutter-${slug(spec.id)}.svg`, chartSvg(spec), "image/svg+xml");
}

// --- charts that are SVG on the page (ui/svg-charts.js) -------------------------

/** The text of an SVG element, as a standalone file. @param {SVGSVGElement} svg */
export function svgText(svg) {
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(svg) + "\n";
}

/** @param {SVGSVGElement} svg @param {string} id */
export function exportSvgElement(svg, id) {
  download(`pkflutter-${slug(id)}.svg`, svgText(svg), "image/svg+xml");
}

/**
 * The SVG element drawn on a canvas at twice its size, as a PNG blob.
 * @param {SVGSVGElement} svg @returns {Promise<Blob>}
 */
export function svgPngBlob(svg) {
  const w = Number(svg.getAttribute("width")) || 720;
  const h = Number(svg.getAttribute("height")) || 400;
  const url = URL.createObjectURL(new Blob([svgText(svg)], { type: "image/svg+xml" }));
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => {
      const c = document.createElement("canvas");
      c.width = 2 * w;
      c.height = 2 * h;
      const ctx = c.getContext("2d");
      URL.revokeObjectURL(url);
      if (!ctx) return reject(new Error("this browser gives no 2D canvas to draw the PNG on"));
      ctx.fillStyle = "#fff";
      ctx.fillRect(0, 0, c.width, c.height);
      ctx.drawImage(img, 0, 0, c.width, c.height);
      c.toBlob((b) => (b ? resolve(b) : reject(new Error("the canvas gave no PNG"))), "image/png");
    };
    img.onerror = () => {
      URL.revokeObjectURL(url);
      reject(new Error("the chart could not be drawn as an image"));
    };
    img.src = url;
  });
}

/** @param {SVGSVGElement} svg @param {string} id */
export async function exportSvgPng(svg, id) {
  download(`pkflutter-${slug(id)}.png`, await svgPngBlob(svg));
}
