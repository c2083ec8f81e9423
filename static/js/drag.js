// drag.js — direct manipulation of the phase plane: a click (or a tap) moves the start there,
// and the start and target markers can be dragged, with a mouse, a pen or a finger alike
// (pointer events). Part of the front end mapped in the README.
//
// The module only turns pointer positions into values, as the number boxes would hold them;
// app.js owns the state, the boxes, the sliders and the address, and its LatestOnly keeps a drag
// to one request in flight plus the newest. Keyboard users keep the sliders and the boxes.
//
// While a marker is held the view holds still (ChartSet.freezeView), so the plane does not slide
// under the pointer as the answer changes. A touch that starts on a marker does not scroll the
// page; a touch anywhere else scrolls as usual (the canvas keeps touch-action: auto).

/** How far from a marker's centre a press still takes it, in CSS pixels. */
const GRAB_PX = { mouse: 12, pen: 14, touch: 24 };
/** A press that moves further than this is not a click. */
const CLICK_SLOP_PX = 6;
/** The target snaps to the axes (at rest, or at x = 0) within this distance. */
const SNAP_PX = 8;

/** The data value at pixel `pixel` of a linear scale (charts/scale.js `scale`). */
export function invert(map, pixel) {
  const [d0, d1] = map.domain;
  const [r0, r1] = map.range;
  return d0 + ((pixel - r0) * (d1 - d0)) / (r1 - r0);
}

/** `value` rounded to the smallest decade at least one pixel wide, as short text a box takes:
 *  "2.3", "-0.05". */
export function rounded(value, perPixel) {
  const step = 10 ** Math.ceil(Math.log10(Math.abs(perPixel) || 1e-12));
  const text = String(Number((Math.round(value / step) * step).toPrecision(12)));
  return text === "-0" ? "0" : text;
}

export class PhaseDrag {
  #canvas;
  #chart;
  #hooks;
  #grab = null;

  /**
   * @param {HTMLCanvasElement} canvas  a phase-plane canvas
   * @param {object} chart  its PhasePlaneChart (for the scales, the frame and the markers)
   * @param {object} hooks  onMove(changes) with { x0, v0 } or { x_target, v_target } as text;
   *                        onStart() when a marker is taken; onEnd() once a click or a drag is
   *                        over;
   *                        onHover(point | null) with { x, v } under a hovering pointer
   */
  constructor(canvas, chart, hooks) {
    this.#canvas = canvas;
    this.#chart = chart;
    this.#hooks = hooks;
    canvas.addEventListener("pointerdown", (event) => this.#down(event));
    canvas.addEventListener("pointermove", (event) => this.#move(event));
    canvas.addEventListener("pointerup", (event) => this.#up(event, true));
    canvas.addEventListener("pointercancel", (event) => this.#up(event, false));
    canvas.addEventListener("pointerleave", () => {
      if (!this.#grab) this.#hover(null);
    });
    // Only a touch on a marker is kept from scrolling the page.
    canvas.addEventListener("touchstart", (event) => {
      const touch = event.touches[0];
      if (event.touches.length === 1 && this.#markerAt(this.#pixel(touch), "touch")) event.preventDefault();
    }, { passive: false });
  }

  /** The pointer in the chart's CSS pixels. */
  #pixel(event) {
    const box = this.#canvas.getBoundingClientRect();
    const chart = this.#chart;
    return { px: ((event.clientX - box.left) * chart.width) / box.width, py: ((event.clientY - box.top) * chart.height) / box.height };
  }

  #ready() {
    const chart = this.#chart;
    return Boolean(chart.ideal && chart.sx && chart.sy && chart.width > 0);
  }

  #inFrame({ px, py }) {
    const f = this.#chart.frame();
    return px >= f.left && px <= f.right && py >= f.top && py <= f.bottom;
  }

  /** The marker under the pointer ("start" or "target"), the nearer one if both are. */
  #markerAt({ px, py }, pointerType) {
    if (!this.#ready()) return null;
    const { sx, sy, ideal } = this.#chart;
    const reach = GRAB_PX[pointerType] ?? GRAB_PX.mouse;
    let best = null;
    for (const [name, point] of [["start", ideal.start], ["target", ideal.target]]) {
      if (!point) continue;
      const distance = Math.hypot(sx(point[0]) - px, sy(point[1]) - py);
      if (distance <= reach && (!best || distance < best.distance)) best = { name, distance, dx: sx(point[0]) - px, dy: sy(point[1]) - py };
    }
    return best;
  }

  /** The values of a marker at pixel (px, py), clamped to the plot and rounded to the pixel. */
  #valuesAt(name, px, py) {
    const { sx, sy } = this.#chart;
    const f = this.#chart.frame();
    const cx = Math.min(Math.max(px, f.left), f.right);
    const cy = Math.min(Math.max(py, f.top), f.bottom);
    let x = invert(sx, cx);
    let v = invert(sy, cy);
    const perX = invert(sx, cx + 1) - x;
    const perV = invert(sy, cy - 1) - v;
    if (name === "target") {
      if (Math.abs(sy(0) - cy) <= SNAP_PX) v = 0;
      if (Math.abs(sx(0) - cx) <= SNAP_PX) x = 0;
      // An option at its default (0) is left empty, as the boxes show it.
      const text = (value, per) => (value === 0 ? "" : rounded(value, per));
      return { x_target: text(x, perX), v_target: text(v, perV) };
    }
    return { x0: rounded(x, perX), v0: rounded(v, perV) };
  }

  #down(event) {
    if (event.button !== 0 || !this.#ready()) return;
    const pixel = this.#pixel(event);
    const marker = this.#markerAt(pixel, event.pointerType);
    if (!marker && !this.#inFrame(pixel)) return;
    this.#grab = { id: event.pointerId, marker, from: pixel, last: "" };
    // Captured, the drag goes on outside the canvas (a pointer that is not active, as an
    // event a script made, cannot be).
    try {
      this.#canvas.setPointerCapture(event.pointerId);
    } catch {
      // The drag then ends where the pointer leaves the canvas.
    }
    if (marker) {
      event.preventDefault();
      this.#canvas.classList.add("is-dragging");
      this.#hooks.onStart?.();
    }
  }

  #move(event) {
    const grab = this.#grab;
    const pixel = this.#pixel(event);
    if (!grab || grab.id !== event.pointerId) {
      if (event.buttons === 0 && this.#ready()) this.#hover(pixel, event.pointerType);
      return;
    }
    if (!grab.marker) {
      // A press away from the markers that moves is not a click (on a touch screen, a scroll).
      if (Math.hypot(pixel.px - grab.from.px, pixel.py - grab.from.py) > CLICK_SLOP_PX) this.#release(event);
      return;
    }
    this.#emit(grab, this.#valuesAt(grab.marker.name, pixel.px + grab.marker.dx, pixel.py + grab.marker.dy));
  }

  #up(event, done) {
    const grab = this.#grab;
    if (!grab || grab.id !== event.pointerId) return;
    if (done && !grab.marker) {
      const pixel = this.#pixel(event);
      this.#emit(grab, this.#valuesAt("start", pixel.px, pixel.py));
    }
    this.#release(event);
    if (done || grab.marker) this.#hooks.onEnd?.();
  }

  #release(event) {
    const grab = this.#grab;
    this.#grab = null;
    if (this.#canvas.hasPointerCapture(event.pointerId)) this.#canvas.releasePointerCapture(event.pointerId);
    this.#canvas.classList.remove("is-dragging");
    return grab;
  }

  /** Hands on a change only when the rounded values differ from the last ones sent. */
  #emit(grab, changes) {
    const key = JSON.stringify(changes);
    if (key === grab.last) return;
    grab.last = key;
    this.#hooks.onMove(changes);
  }

  #hover(pixel, pointerType = "mouse") {
    const over = pixel && this.#inFrame(pixel);
    this.#canvas.classList.toggle("is-over-marker", Boolean(pixel && this.#markerAt(pixel, pointerType)));
    this.#hooks.onHover?.(over ? { x: invert(this.#chart.sx, pixel.px), v: invert(this.#chart.sy, pixel.py) } : null);
  }
}
