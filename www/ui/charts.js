// Charts drawn with uPlot (www/vendor/uPlot.iife.min.js, a global), and the
// same series data turned into SVG (built here) or PNG (from uPlot's canvas).
//
// A chart spec: {
//   id, title, xLabel, yLabel,
//   x: [numbers, increasing],
//   series: [{label, values: [number|null, ...], color, dash: bool, points: bool, line: bool}],
//   hlines: [{value, label, color}], vlines: [{value, label, color}],
//   xRange: [min, max] (optional), yZero: bool (include 0)
// }

import { h } from "./dom.js";
import { exportPng, exportSvg } from "./chart-export.js";

export const PALETTE = [
  "#1f5fa8",
  "#c0392b",
  "#2e8b57",
  "#8e44ad",
  "#d35400",
  "#16a085",
  "#7f6a00",
  "#5d6d7e",
  "#e84393",
  "#0984e3",
  "#6c5ce7",
  "#00b894",
];

const live = new Set();

/**
 * Draw spec into container (emptied first). Returns {plot, spec}.
 * opts: {height, small, buttons: bool}
 */
export function drawChart(container, spec, opts = {}) {
  destroyIn(container);
  const small = !!opts.small;
  const height = opts.height || (small ? 150 : 240);
  const fig = h("figure", { class: "chart-fig" + (small ? " small" : ""), "data-chart": spec.id });
  const cap = h("figcaption", null, h("span", { class: "chart-title" }, spec.caption || spec.title));
  if (opts.buttons !== false) {
    cap.appendChild(
      h(
        "span",
        { class: "chart-buttons" },
        h(
          "button",
          {
            type: "button",
            class: "mini",
            "data-testid": `png-${spec.id}`,
            "aria-label": `Download chart "${spec.title}" as PNG`,
            onclick: () => exportPng(fig),
          },
          "PNG",
        ),
        h(
          "button",
          {
            type: "button",
            class: "mini",
            "data-testid": `svg-${spec.id}`,
            "aria-label": `Download chart "${spec.title}" as SVG`,
            onclick: () => exportSvg(fig),
          },
          "SVG",
        ),
      ),
    );
  }
  fig.appendChild(cap);
  const plotBox = h("div", {
    class: "plot-box",
    role: "img",
    "aria-label": `${spec.title}: ${spec.yLabel} against ${spec.xLabel}`,
  });
  fig.appendChild(plotBox);
  container.appendChild(fig);

  const width = Math.max(200, Math.floor((container.clientWidth || 600) - 2));
  const data = [spec.x, ...spec.series.map((s) => s.values)];
  const hooks = { draw: [(u) => drawGuides(u, spec)] };
  const uopts = {
    width,
    height,
    legend: { show: !small },
    cursor: { drag: { x: true, y: false } },
    scales: {
      x: { time: false, ...(spec.xRange ? { range: spec.xRange } : {}) },
      y: {
        range: (u, min, max) => {
          let lo = min,
            hi = max;
          for (const g of spec.hlines || []) {
            lo = Math.min(lo, g.value);
            hi = Math.max(hi, g.value);
          }
          if (spec.yZero) {
            lo = Math.min(lo, 0);
            hi = Math.max(hi, 0);
          }
          if (lo === null || hi === null || !Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
          if (lo === hi) {
            const d = Math.abs(lo) * 0.1 || 1;
            return [lo - d, hi + d];
          }
          const pad = (hi - lo) * 0.05;
          return [lo - pad, hi + pad];
        },
      },
    },
    axes: [
      {
        label: spec.xLabel,
        labelSize: small ? 18 : 24,
        size: small ? 36 : 44,
        font: "11px system-ui, sans-serif",
        labelFont: "12px system-ui, sans-serif",
      },
      {
        label: spec.yLabel,
        labelSize: small ? 18 : 24,
        size: small ? 46 : 60,
        font: "11px system-ui, sans-serif",
        labelFont: "12px system-ui, sans-serif",
      },
    ],
    series: [
      { label: spec.xLabel },
      ...spec.series.map((s) => ({
        label: s.label,
        show: true,
        stroke: s.color,
        width: s.line === false ? 0 : 1.6,
        dash: s.dash ? [6, 4] : undefined,
        spanGaps: !!spec.spanGaps,
        paths: s.line === false ? () => null : undefined,
        points: s.points ? { show: true, size: 7, fill: s.color, stroke: s.color } : { show: false },
        value: (u, v) => (v === null || v === undefined ? "–" : Number(v.toPrecision(4))),
      })),
    ],
    hooks,
  };
  const plot = new uPlot(uopts, data, plotBox);
  const entry = { plot, spec, fig, container, opts };
  fig._chart = entry;
  live.add(entry);
  return entry;
}

function drawGuides(u, spec) {
  const ctx = u.ctx;
  const { left, top, width, height } = u.bbox;
  ctx.save();
  ctx.lineWidth = 1.5 * devicePixelRatio;
  ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
  for (const g of spec.hlines || []) {
    const y = u.valToPos(g.value, "y", true);
    if (!(y >= top - 1 && y <= top + height + 1)) continue;
    ctx.strokeStyle = g.color || "#555";
    ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
    ctx.beginPath();
    ctx.moveTo(left, y);
    ctx.lineTo(left + width, y);
    ctx.stroke();
    if (g.label) {
      ctx.fillStyle = g.color || "#555";
      ctx.textAlign = "right";
      ctx.fillText(g.label, left + width - 4 * devicePixelRatio, y - 4 * devicePixelRatio);
    }
  }
  for (const g of spec.vlines || []) {
    const x = u.valToPos(g.value, "x", true);
    if (!(x >= left - 1 && x <= left + width + 1)) continue;
    ctx.strokeStyle = g.color || "#555";
    ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
    ctx.beginPath();
    ctx.moveTo(x, top);
    ctx.lineTo(x, top + height);
    ctx.stroke();
    if (g.label) {
      ctx.fillStyle = g.color || "#555";
      const right = x > left + width * 0.7;
      ctx.textAlign = right ? "right" : "left";
      ctx.fillText(g.label, x + (right ? -4 : 4) * devicePixelRatio, top + 12 * devicePixelRatio);
    }
  }
  ctx.restore();
}

export function destroyIn(container) {
  for (const e of Array.from(live)) {
    if (container.contains(e.fig) || e.container === container) {
      e.plot.destroy();
      live.delete(e);
    }
  }
  while (container.firstChild) container.removeChild(container.firstChild);
}

/** Re-fit every live chart to its container width. */
export function resizeAll() {
  for (const e of Array.from(live)) {
    if (!document.body.contains(e.fig)) {
      e.plot.destroy();
      live.delete(e);
      continue;
    }
    const w = Math.max(200, Math.floor(e.container.clientWidth - 2));
    if (Math.abs(w - e.plot.width) > 2) e.plot.setSize({ width: w, height: e.plot.height });
  }
}
