// charts/curve.js — a chart of exact curves: series of cubic Bézier columns (jerk-arcs.js) and
// points, on the canvas base, palette and ticks of every other chart. Any model whose answer is
// a list of polynomial arcs draws through it.
//
// chart.setIdeal({ series, points, x, y }) (columns and options, as uPlot takes them):
//   series  [{ segments, colour, width = 2.5, dash = [] }], segments { x0, y0, c1x, c1y, c2x,
//           c2y, x1, y1 } columns, colour a palette key ("c-x")
//   points  [{ x, y, fill, ring, r = 4 }], fill and ring palette keys
//   x, y    { domain: [lo, hi], title, marks }; a zero line where 0 is in range; marks, values
//           that get a tick of their own (a bound, so that it can be read off the axis)
//   cursor  true: a line at the time render(time) is given

import { CanvasChart } from "./base.js";
import { cubic, dot } from "./draw.js";
import { tick } from "../format.js";
import { scale } from "./scale.js";

/** At least this many ticks on each axis, so a short chart still shows a value either side of 0. */
const LEAST_TICKS = 3;

export class CurveChart extends CanvasChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    this.sx = scale(this.ideal.x.domain, [f.left, f.right]);
    this.sy = scale(this.ideal.y.domain, [f.bottom, f.top]);
  }

  paintStatic(context) {
    const { series, points = [], x, y } = this.ideal;
    const p = this.palette;
    const { sx, sy } = this;
    const xTicks = this.xTicks(sx, 2, LEAST_TICKS);
    const round = this.yTicks(sy, 45, 2, LEAST_TICKS);
    // A mark's tick replaces the round ones too close to it to be read apart.
    const marks = (y.marks || []).filter((value) => value >= sy.domain[0] && value <= sy.domain[1]);
    const kept = round.values.filter((value) => marks.every((mark) => Math.abs(sy(value) - sy(mark)) >= 24));
    const yTicks = { step: round.step, values: [...kept, ...marks].sort((a, b) => a - b) };
    const yLabel = (value) => (marks.includes(value) ? String(Number(value.toPrecision(4))).replace("-", "\u2212") : tick(value, round.step));
    this.paintAxes(context, sx, sy, xTicks, yTicks, x.title, y.title, yLabel);

    const inside = ({ domain: [lo, hi] }) => lo < 0 && hi > 0;
    this.clipWithZeroLines(context, { level: inside(sy), upright: inside(sx) });
    context.lineJoin = "round";
    for (const { segments, colour, width = 2.5, dash = [] } of series) {
      context.strokeStyle = p[colour];
      context.lineWidth = width;
      context.setLineDash(dash);
      cubic(context, segments, sx, sy);
      context.stroke();
    }
    context.setLineDash([]);
    for (const point of points) dot(context, sx(point.x), sy(point.y), point.r || 4, p[point.fill], point.ring && p[point.ring]);
    context.restore();
  }

  /** With `cursor` in the options, a line at the animation's time (the crane's charts); without
   *  it nothing moves (the jerk model's charts have no animation). */
  paintCursor(context, time) {
    if (this.ideal.cursor) this.paintTimeCursor(context, time);
  }
}
