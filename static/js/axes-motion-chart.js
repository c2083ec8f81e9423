// axes-motion-chart.js — one axis's v(t) or a(t) on the many-axes page: charts/curve.js's chart
// of exact curves with the axis's own least time marked, an upright line at t_min labelled
// "t_min 3.035 s", where the axis alone (synchronization none) would be done.
//
// chart.setIdeal({ ...curve.js's options, least: { t, text } })

import { CurveChart } from "./charts/curve.js";

export class MotionChart extends CurveChart {
  paintStatic(context) {
    super.paintStatic(context);
    const { least } = this.ideal;
    if (!least) return;
    const f = this.frame();
    const x = Math.round(this.sx(least.t)) + 0.5;
    context.save();
    this.clipToFrame(context);
    context.strokeStyle = this.palette["c-switch"];
    context.lineWidth = 1.5;
    context.setLineDash([4, 3]);
    context.beginPath();
    context.moveTo(x, f.top);
    context.lineTo(x, f.bottom);
    context.stroke();
    context.restore();
    // The label on the side with room for it.
    const right = x < (f.left + f.right) / 2;
    this.label(context, least.text, right ? x + 5 : x - 5, f.top + 2, this.palette["chart-title"], right ? "left" : "right", "top");
  }
}
