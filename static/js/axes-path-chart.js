// axes-path-chart.js — the many-axes page's main picture: the tool's path in the plane of the
// first two axes, one curve per synchronization (none, time, phase) in its colour and dash, the
// start and the target (which axes-path-drag.js moves), and a marker on each
// curve at the animation's time. Both axes share one scale, so a straight path looks straight
// and a turn looks as sharp as it is. It takes columns and options, not the API's answer:
//
// chart.setIdeal({ paths, start, target })
//   paths   [{ key, segments, colour, dash, at(time) -> [x, y] }], segments the cubic Bézier
//           columns of the path (axes-plane.js), colour a palette key
//   start, target  [x, y]

import { CanvasChart } from "./charts/base.js";
import { cubic, dot } from "./charts/draw.js";
import { niceTicks, scale } from "./charts/scale.js";
import { spanOf } from "./charts/segments.js";

/** The part of the plot around the paths' hull, on each side. */
const PAD = 0.08;

/** The domains of one scale for both axes: the span of the paths, the start and the target,
 *  widened on the shorter side so that a metre is as long across as up. */
function squareDomains(ideal, width, height) {
  const extra = [ideal.start, ideal.target];
  const sets = ideal.paths.map((path) => path.segments);
  let [x0, x1] = spanOf(sets, "x", extra.map((p) => p[0]));
  let [y0, y1] = spanOf(sets, "y", extra.map((p) => p[1]));
  const perPixel = Math.max((x1 - x0) / width, (y1 - y0) / height) * (1 + PAD);
  const cx = (x0 + x1) / 2;
  const cy = (y0 + y1) / 2;
  [x0, x1] = [cx - (perPixel * width) / 2, cx + (perPixel * width) / 2];
  [y0, y1] = [cy - (perPixel * height) / 2, cy + (perPixel * height) / 2];
  return { x: [x0, x1], y: [y0, y1] };
}

export class PathChart extends CanvasChart {
  /** The view holds still while the target is dragged (so the plane does not slide under the
   *  pointer); freeze(false) lets it fit the next answer again. */
  freeze(frozen) {
    this.frozen = frozen;
    if (!frozen) this.stale = true;
  }

  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    if (!this.frozen || !this.domains) this.domains = squareDomains(this.ideal, f.right - f.left, f.bottom - f.top);
    this.sx = scale(this.domains.x, [f.left, f.right]);
    this.sy = scale(this.domains.y, [f.bottom, f.top]);
  }

  paintStatic(context) {
    const { paths, start, target } = this.ideal;
    const p = this.palette;
    const f = this.frame();
    const { sx, sy } = this;
    const count = (pixels) => Math.max(2, Math.floor(pixels / 80));
    const xTicks = niceTicks(sx.domain[0], sx.domain[1], count(f.right - f.left), 3);
    const yTicks = niceTicks(sy.domain[0], sy.domain[1], count(f.bottom - f.top), 3);
    this.paintAxes(context, sx, sy, xTicks, yTicks, "x₁ (m), axis 1", "x₂ (m), axis 2");
    context.save();
    this.clipToFrame(context);
    context.lineJoin = "round";
    context.lineCap = "round";
    for (const { segments, colour, dash } of paths) {
      context.strokeStyle = p[colour];
      context.lineWidth = 2.5;
      context.setLineDash(dash);
      cubic(context, segments, sx, sy);
      context.stroke();
    }
    context.setLineDash([]);
    const [ax, ay, bx, by] = [sx(start[0]), sy(start[1]), sx(target[0]), sy(target[1])];
    dot(context, ax, ay, 5, p["c-curve"], p["chart-bg"]);
    dot(context, bx, by, 8, p["c-marker-ring"], p["chart-title"], 2.5);
    dot(context, bx, by, 2.5, p["chart-title"]);
    // Each label on the far side of its point from the other, where the paths are not.
    this.endLabel(context, "start", ax, ay, ax - bx, ay - by, 9);
    this.endLabel(context, "target (drag it)", bx, by, bx - ax, by - ay, 12);
    context.restore();
  }

  /** `text` beside the point (x, y), `gap` pixels off it in the direction (dx, dy). */
  endLabel(context, text, x, y, dx, dy, gap) {
    const below = dy >= 0;
    const right = dx >= 0;
    this.label(context, text, right ? x + gap : x - gap, below ? y + gap - 4 : y - gap + 4, this.palette["chart-title"], right ? "left" : "right", below ? "top" : "bottom");
  }

  /** A marker on each path where the tool is at `time` (at its end once that path is over). */
  paintCursor(context, time) {
    const p = this.palette;
    context.save();
    this.clipToFrame(context);
    for (const path of this.ideal.paths) {
      const [x, y] = path.at(time);
      dot(context, this.sx(x), this.sy(y), 5.5, p[path.colour], p["chart-bg"], 2);
    }
    context.restore();
  }
}
