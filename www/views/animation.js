// The deck cross-section moving at flutter, drawn on a canvas.
//
// Display only: the core computes the complex amplitudes q̂ = (ĥ, p̂, α̂) of
// heave, sway and twist at a station (result.flutter.deck_motion, from the
// flutter eigenvector). This file evaluates the harmonic motion
// q(t) = Re(q̂ e^{iωt}) = |q̂| cos(ωt + arg q̂) to draw it; it computes no
// engineering quantity. The motion is exaggerated by one factor for all
// three components (the motion stays the core's, scaled), and the time is
// not to scale: one cycle takes CYCLE_MS.

import { html, useEffect, useRef } from "../ui/html.js";

export const CYCLE_MS = 3000;

/**
 * @typedef {{h: number, hPhase: number, p: number, pPhase: number, a: number, aPhase: number}} Station
 * amplitudes (m, m, rad) and phases (degrees) at one station
 */

/**
 * Draw one frame. `theta` is ωt in rad, `scale` the exaggeration factor,
 * `b` the deck width in m.
 * @param {HTMLCanvasElement} canvas @param {Station} st @param {number} b @param {number} scale @param {number} theta
 */
export function drawFrame(canvas, st, b, scale, theta) {
  const ctx = canvas.getContext("2d");
  if (!ctx) return;
  const w = canvas.width;
  const hgt = canvas.height;
  ctx.clearRect(0, 0, w, hgt);
  // metres to pixels: the deck takes half the width at rest
  const px = (0.5 * w) / b;
  const cx = w / 2;
  const cy = hgt / 2;
  const d2r = Math.PI / 180;
  // Re(|q̂| e^{i(θ + φ)}): display of the core's complex amplitudes
  const h = scale * st.h * Math.cos(theta + st.hPhase * d2r);
  const p = scale * st.p * Math.cos(theta + st.pPhase * d2r);
  const a = scale * st.a * Math.cos(theta + st.aPhase * d2r);
  // rest position
  ctx.strokeStyle = "#b8bec6";
  ctx.lineWidth = 1;
  ctx.setLineDash([4, 4]);
  ctx.beginPath();
  ctx.moveTo(cx - (b / 2) * px, cy);
  ctx.lineTo(cx + (b / 2) * px, cy);
  ctx.stroke();
  ctx.setLineDash([]);
  // wind arrow (from the left: sway is downwind, to the right)
  ctx.strokeStyle = "#5b6470";
  ctx.fillStyle = "#5b6470";
  ctx.beginPath();
  ctx.moveTo(10, 16);
  ctx.lineTo(46, 16);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(46, 12);
  ctx.lineTo(54, 16);
  ctx.lineTo(46, 20);
  ctx.fill();
  ctx.font = "12px sans-serif";
  ctx.fillText("wind", 10, 32);
  // the deck: chord points s ∈ [−B/2, B/2], leading edge upwind (left);
  // heave down (+y on screen), sway downwind (+x), twist nose-up (leading edge up)
  const depth = Math.max(3, 0.08 * b * px);
  const pt = (/** @type {number} */ s, /** @type {number} */ n) => [
    cx + (p + s * Math.cos(a) + n * Math.sin(a)) * px,
    cy + (h + s * Math.sin(a) - n * Math.cos(a)) * px,
  ];
  const corners = [
    pt(-b / 2, 0),
    pt(b / 2, 0),
    pt(b / 2 - depth / px, -depth / px),
    pt(-b / 2 + depth / px, -depth / px),
  ];
  ctx.fillStyle = "#1f5fa8";
  ctx.beginPath();
  ctx.moveTo(corners[0][0], corners[0][1]);
  for (const c of corners.slice(1)) ctx.lineTo(c[0], c[1]);
  ctx.closePath();
  ctx.fill();
  // the shear centre
  const c0 = pt(0, 0);
  ctx.fillStyle = "#c0392b";
  ctx.beginPath();
  ctx.arc(c0[0], c0[1], 3, 0, 2 * Math.PI);
  ctx.fill();
}

/**
 * The canvas, animated while `playing`. `data-frame` counts drawn frames
 * (tests read it to see that the animation runs and pauses).
 * @param {{station: Station, b: number, scale: number, playing: boolean, label: string}} props
 */
export function DeckAnimation({ station, b, scale, playing, label }) {
  const ref = useRef(/** @type {HTMLCanvasElement | null} */ (null));
  const theta = useRef(0);
  useEffect(() => {
    const canvas = ref.current;
    if (!canvas) return undefined;
    let frames = Number(canvas.dataset.frame || 0);
    const draw = () => {
      drawFrame(canvas, station, b, scale, theta.current);
      canvas.dataset.frame = String(++frames);
    };
    draw();
    if (!playing) return undefined;
    let last = performance.now();
    /** @type {number} */
    let id = 0;
    const step = (/** @type {number} */ now) => {
      theta.current = (theta.current + (2 * Math.PI * (now - last)) / CYCLE_MS) % (2 * Math.PI);
      last = now;
      draw();
      id = requestAnimationFrame(step);
    };
    id = requestAnimationFrame(step);
    return () => cancelAnimationFrame(id);
  }, [station, b, scale, playing]);
  return html`<canvas
    ref=${ref}
    id="mechanism-canvas"
    data-testid="mechanism-canvas"
    class="deck-canvas"
    width="560"
    height="220"
    role="img"
    aria-label=${label}
  ></canvas>`;
}
