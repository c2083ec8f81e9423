// compare-chart.js — the compare panel's chart: the control u(t) of several schedules over one
// duration, each drawn exactly from its arcs (u is linear in t on each arc, so a straight line
// from the arc's first value to its last, and a jump where one arc gives way to the next), with
// the control bounds as thin lines. Part of the front end mapped in the README.
//
// ControlsChart.setIdeal({ duration, bounds: [u_lo, u_hi], series: [{ t, u, colour, dash }] }):
//   t, u     the knots of the polyline, from schedulePath
//   colour   a palette key ("c-plus"); dash a line dash ([] for solid)

import { CanvasChart } from "./charts/base.js";
import { polyline } from "./charts/draw.js";
import { scale } from "./charts/scale.js";
import { fixed3 } from "./format.js";

/** The knots of u(t) of a schedule's arcs: each arc's start and end, jumps included. */
export function schedulePath(arcs) {
  const t = [];
  const u = [];
  for (const arc of arcs) {
    t.push(arc.t_start, arc.t_end);
    u.push(arc.u_start, arc.u_end);
  }
  return { t, u };
}

export class ControlsChart extends CanvasChart {
  frame() {
    return { ...super.frame(), top: 12 };
  }

  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const [lo, hi] = this.ideal.bounds;
    const reach = Math.max(Math.abs(lo), Math.abs(hi)) || 1;
    this.sx = scale([0, this.ideal.duration > 0 ? this.ideal.duration * 1.02 : 1], [f.left, f.right]);
    this.sy = scale([Math.min(lo, 0) - reach * 0.18, Math.max(hi, 0) + reach * 0.18], [f.bottom, f.top]);
  }

  paintStatic(context) {
    const p = this.palette;
    const f = this.frame();
    const { sx, sy } = this;
    const [lo, hi] = this.ideal.bounds;
    const xTicks = this.xTicks(sx);
    const yTicks = { step: Math.min(-lo, hi), values: [lo, 0, hi] };
    this.paintAxes(context, sx, sy, xTicks, yTicks, "time t (s)", "u (m/s²)", (value) => (value === 0 ? "0" : fixed3(value).replace(/\.?0+$/, "")));

    this.clipWithZeroLines(context);
    context.setLineDash([1.5, 3.5]);
    context.strokeStyle = p["c-switch"];
    context.beginPath();
    for (const bound of [lo, hi]) {
      context.moveTo(f.left, Math.round(sy(bound)) + 0.5);
      context.lineTo(f.right, Math.round(sy(bound)) + 0.5);
    }
    context.stroke();
    context.setLineDash([]);

    context.lineJoin = "round";
    context.lineCap = "round";
    for (const series of this.ideal.series) {
      context.strokeStyle = p[series.colour] || p["c-curve"];
      context.lineWidth = series.width || 2.5;
      context.setLineDash(series.dash || []);
      polyline(context, series.t, series.u, sx, sy);
      context.stroke();
    }
    context.restore();
    this.label(context, `u_max ${fixed3(hi)}`, f.right - 6, sy(hi) - 2, p["chart-text"], "right", "bottom", 500);
    this.label(context, `u_min ${fixed3(lo)}`, f.right - 6, sy(lo) + 2, p["chart-text"], "right", "top", 500);
  }

  paintCursor() {}
}
