// charts/circle-phase.js — a phase plane whose paths are circle arcs: the harmonic oscillator's
// (x, v/ω) plane, x across and v/ω up on one scale, so that circles look round. The switching
// curve's semicircles (dashed) and the path's arcs (each in its control's colour) are drawn
// exactly, as arcs of the canvas (context.ellipse, whose radii are the scales' pixels per unit),
// not sampled; then the start, the switches and the target.
//
// setIdeal({ arcs, curve, start, switches, box }) (columns and options, no API answer):
//   arcs      [{ cx, r, phi0, sweep, u }]: circle arcs, clockwise from the angle phi0 by sweep
//   curve     [{ cx, r, upper }]: semicircles, above (upper) or below the x axis
//   start     [x, y]; switches [[x, y]]; box { x: [lo, hi], y: [lo, hi] } to show

import { CanvasChart } from "./base.js";
import { startMark, switchMark, targetMark } from "./draw.js";
import { controlColour } from "./palette.js";
import { pad, scale } from "./scale.js";

export class CirclePhaseChart extends CanvasChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const box = this.ideal.box;
    const x = pad(box.x, 0.06);
    const y = pad(box.y, 0.08);
    // One scale on both axes: the tighter one, the other axis widened about its middle.
    const k = Math.min((f.right - f.left) / (x[1] - x[0]), (f.bottom - f.top) / (y[1] - y[0]));
    const widen = ([lo, hi], pixels) => {
      const half = pixels / k / 2;
      const mid = (lo + hi) / 2;
      return [mid - half, mid + half];
    };
    this.sx = scale(widen(x, f.right - f.left), [f.left, f.right]);
    this.sy = scale(widen(y, f.bottom - f.top), [f.bottom, f.top]);
    this.k = k;
  }

  /** A circle arc in data units, clockwise (in the data's orientation) from phi0 by sweep. */
  arcPath(context, cx, r, phi0, sweep) {
    const radius = r * this.k;
    // On the canvas y runs down, so the data's clockwise turn is the canvas's increasing angle.
    context.beginPath();
    context.ellipse(this.sx(cx), this.sy(0), radius, radius, 0, -phi0, -phi0 + sweep, false);
  }

  paintStatic(context) {
    const p = this.palette;
    const { sx, sy } = this;
    const { arcs, curve, start, switches } = this.ideal;
    const xTicks = this.xTicks(sx);
    const yTicks = this.yTicks(sy, 48);
    this.paintAxes(context, sx, sy, xTicks, yTicks, "position x (m)", "v/ω (m)");

    this.clipWithZeroLines(context, { upright: true });

    // The switching curve: upper semicircles from angle π to 0 (clockwise), lower ones from 0 to −π.
    context.setLineDash([7, 5]);
    context.lineWidth = 1.75;
    context.strokeStyle = p["c-curve"];
    for (const { cx, r, upper } of curve) {
      this.arcPath(context, cx, r, upper ? Math.PI : 0, Math.PI);
      context.stroke();
    }
    context.setLineDash([]);

    context.lineWidth = 3;
    context.lineCap = "round";
    for (const arc of arcs) {
      context.strokeStyle = controlColour(p, arc.u);
      this.arcPath(context, arc.cx, arc.r, arc.phi0, arc.sweep);
      context.stroke();
    }
    context.restore();

    const ink = p["c-curve"];
    for (const [x, y] of switches) switchMark(context, sx(x), sy(y), 6, ink, p["chart-bg"]);
    const [ox, oy] = [sx(0), sy(0)];
    targetMark(context, ox, oy, ink);
    this.label(context, "origin", ox + 10, oy + 4, p["chart-title"], "left", "top");
    if (start) {
      const [px, py] = [sx(start[0]), sy(start[1])];
      startMark(context, px, py, ink, p["chart-bg"]);
      this.label(context, "start", px + 10, py - 6, p["chart-title"]);
    }
  }

  /** Nothing moves on this plane. */
  paintCursor() {}
}
