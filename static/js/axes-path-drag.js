// axes-path-drag.js — the target of the many-axes page dragged in the plane with a mouse, a pen
// or a finger (pointer events): it moves x_target of axis 1 and axis 2 at once, rounded to the
// pixel as the boxes would hold them. The module only turns pointer positions into values;
// axes-page.js owns the boxes, the address and the requests. While the target is held the view
// holds still (PathChart.freeze). A touch that starts on the target does not scroll the page.

import { invert, rounded } from "./drag.js";

/** How far from the target's centre a press still takes it, in CSS pixels. */
const GRAB_PX = { mouse: 14, pen: 16, touch: 26 };

export class PathDrag {
  #canvas;
  #chart;
  #hooks;
  #grab = null;

  /** `hooks`: onMove([x, y] as text), onStart(), onEnd(). */
  constructor(canvas, chart, hooks) {
    this.#canvas = canvas;
    this.#chart = chart;
    this.#hooks = hooks;
    canvas.addEventListener("pointerdown", (event) => this.#down(event));
    canvas.addEventListener("pointermove", (event) => this.#move(event));
    canvas.addEventListener("pointerup", (event) => this.#up(event));
    canvas.addEventListener("pointercancel", (event) => this.#up(event));
    canvas.addEventListener("touchstart", (event) => {
      const touch = event.touches[0];
      if (event.touches.length === 1 && this.#onTarget(this.#pixel(touch), "touch")) event.preventDefault();
    }, { passive: false });
  }

  /** The pointer in the chart's CSS pixels. */
  #pixel(event) {
    const box = this.#canvas.getBoundingClientRect();
    const chart = this.#chart;
    return { px: ((event.clientX - box.left) * chart.width) / box.width, py: ((event.clientY - box.top) * chart.height) / box.height };
  }

  /** The offset from the pointer to the target's centre, if the pointer is on it. */
  #onTarget({ px, py }, pointerType) {
    const { ideal, sx, sy, width } = this.#chart;
    if (!ideal || !sx || !sy || width === 0) return null;
    const dx = sx(ideal.target[0]) - px;
    const dy = sy(ideal.target[1]) - py;
    return Math.hypot(dx, dy) <= (GRAB_PX[pointerType] ?? GRAB_PX.mouse) ? { dx, dy } : null;
  }

  #down(event) {
    if (event.button !== 0) return;
    const offset = this.#onTarget(this.#pixel(event), event.pointerType);
    if (!offset) return;
    event.preventDefault();
    this.#grab = { id: event.pointerId, offset, last: "" };
    try {
      this.#canvas.setPointerCapture(event.pointerId);
    } catch {
      // A pointer that is not active (an event a script made) cannot be captured.
    }
    this.#canvas.classList.add("is-dragging");
    this.#hooks.onStart?.();
  }

  #move(event) {
    const grab = this.#grab;
    const pixel = this.#pixel(event);
    if (!grab || grab.id !== event.pointerId) {
      this.#canvas.classList.toggle("is-over-marker", Boolean(this.#onTarget(pixel, event.pointerType)));
      return;
    }
    const { sx, sy } = this.#chart;
    const f = this.#chart.frame();
    const px = Math.min(Math.max(pixel.px + grab.offset.dx, f.left), f.right);
    const py = Math.min(Math.max(pixel.py + grab.offset.dy, f.top), f.bottom);
    const x = rounded(invert(sx, px), invert(sx, px + 1) - invert(sx, px));
    const y = rounded(invert(sy, py), invert(sy, py - 1) - invert(sy, py));
    const key = `${x},${y}`;
    if (key === grab.last) return;
    grab.last = key;
    this.#hooks.onMove([x, y]);
  }

  #up(event) {
    const grab = this.#grab;
    if (!grab || grab.id !== event.pointerId) return;
    this.#grab = null;
    if (this.#canvas.hasPointerCapture(event.pointerId)) this.#canvas.releasePointerCapture(event.pointerId);
    this.#canvas.classList.remove("is-dragging");
    this.#hooks.onEnd?.();
  }
}
