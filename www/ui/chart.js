// A chart as a component: draws a spec (ui/charts.js) with uPlot into its
// own element when the spec changes, and destroys the plot on unmount.
// Specs must be memoised by the caller, so a re-render does not redraw.
//
// Charts are drawn a few per frame, oldest first, not all in the frame after
// they mount: a case with two derivative sets mounts 36 derivative charts at
// once, and drawing them in one animation frame held the main thread for one
// task of 0.25-0.28 s, 0.45-0.8 s at load 2-4 (the 20 000-member case of
// scripts/bench-page-large.mjs in headless chromium; docs/benchmarks/2026-12-22.md,
// "Where round two stands: 2026-12-22, afternoon"). Each frame draws charts until
// FRAME_BUDGET_MS have passed (at least one), then leaves the rest to the
// next frame, so the page answers input between them.

import { html, useEffect, useRef } from "./html.js";
import { drawChart, destroyIn } from "./charts.js";

/** Milliseconds of chart drawing per animation frame (at least one chart). */
const FRAME_BUDGET_MS = 30;

/** Charts waiting to be drawn, in the order they were asked for. */
const waiting = /** @type {Map<HTMLElement, () => void>} */ (new Map());
let frame = 0;

function drawSome() {
  frame = 0;
  const start = performance.now();
  try {
    for (const [el, draw] of waiting) {
      waiting.delete(el);
      draw();
      if (performance.now() - start >= FRAME_BUDGET_MS) break;
    }
  } finally {
    // a chart that failed to draw does not hold up the others
    if (waiting.size && !frame) frame = requestAnimationFrame(drawSome);
  }
}

/** How many charts are waiting to be drawn (for the tests and benchmarks). */
export function chartsWaiting() {
  return waiting.size;
}

/** Draw into el in a coming frame (after layout, so el has its width). */
function schedule(/** @type {HTMLElement} */ el, /** @type {() => void} */ draw) {
  waiting.delete(el); // a newer spec goes to the back of the queue
  waiting.set(el, draw);
  if (!frame) frame = requestAnimationFrame(drawSome);
}

/** @param {{spec: any, small?: boolean, height?: number, cls?: string}} props */
export function Chart({ spec, small = false, height, cls = "chart" }) {
  const ref = useRef(/** @type {HTMLDivElement | null} */ (null));
  useEffect(() => {
    const el = ref.current;
    if (!el || !spec) return undefined;
    schedule(el, () => drawChart(el, spec, { small, height }));
    return () => {
      waiting.delete(el);
      destroyIn(el);
    };
  }, [spec, small, height]);
  return html`<div class=${cls} ref=${ref}></div>`;
}
