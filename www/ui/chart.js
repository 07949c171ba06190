// A chart as a component: draws a spec (ui/charts.js) with uPlot into its
// own element when the spec changes, and destroys the plot on unmount.
// Specs must be memoised by the caller, so a re-render does not redraw.

import { html, useEffect, useRef } from "./html.js";
import { drawChart, destroyIn } from "./charts.js";

/** @param {{spec: any, small?: boolean, height?: number, cls?: string}} props */
export function Chart({ spec, small = false, height, cls = "chart" }) {
  const ref = useRef(/** @type {HTMLDivElement | null} */ (null));
  useEffect(() => {
    const el = ref.current;
    if (!el || !spec) return undefined;
    // after layout, so the container has its width
    const frame = requestAnimationFrame(() => drawChart(el, spec, { small, height }));
    return () => {
      cancelAnimationFrame(frame);
      destroyIn(el);
    };
  }, [spec, small, height]);
  return html`<div class=${cls} ref=${ref}></div>`;
}
