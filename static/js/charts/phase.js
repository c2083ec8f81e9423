// charts/phase.js — the phase plane (data-chart="phase", and the phone's glance): x across,
// v up, the switching curve and the two regions it bounds, the path's arcs coloured by their
// control, the start, the switches and the target, velocity limits, overlays, the moving state.
//
// setIdeal({ path, curve, start, target, switches, controls, limits, t_final }) (see arcs.js
// idealOf): path the arcs as columns { t, x, v, u }; curve the switching curve as segments
// { x0, y0, cx, cy, x1, y1 } or null; start [x, v] or null; target [x, v]; switches [{ t, x, v }];
// controls [u_lo, u_hi]; limits [v_min, v_max] or null.

import { phaseSegments, stateAt } from "../arcs.js";
import { fixed3 } from "../format.js";
import { CanvasChart } from "./base.js";
import { bezierOn, dot, startMark, switchMark, targetMark } from "./draw.js";
import { controlColour, overlayColour } from "./palette.js";
import { paintArcs, paintCurve, paintOverlays } from "./phase-arcs.js";
import { insetLayout, paintInset, paintInsetText } from "./phase-inset.js";
import { phaseLabels } from "./phase-labels.js";
import { fitView, keepsCurve, viewHolds } from "./phase-view.js";
import { interpolate } from "./sampled.js";
import { scale } from "./scale.js";

/** Phase plane: x across, v up, switching curve, shaded regions, arcs, markers, moving state. */
export class PhasePlaneChart extends CanvasChart {
  /** A new case; while the view is held, the curve already drawn stays if the new one is part
   *  of it (phase-view.js keepsCurve). */
  setIdeal(ideal) {
    this.answered = ideal;
    super.setIdeal(this.frozenView && keepsCurve(this.ideal, ideal) ? { ...ideal, curve: this.ideal.curve } : ideal);
  }

  /** Holds the view where it is (true), or lets it fit the case again (false). A firm hold (a
   *  marker's drag) keeps it even when the case leaves it, so the plane never slides under the
   *  pointer; a slider's hold gives way to a case that no longer fits. */
  holdView(held, firm = false) {
    this.frozenView = held && this.sx ? { x: this.sx.domain, v: this.sy.domain } : null;
    this.firmView = held && firm;
    if (!held && this.answered) this.ideal = this.answered;
    this.stale = true;
  }

  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    this.arcs = phaseSegments(this.ideal.path);
    // While a slider or a marker is dragged the view holds still (ChartSet.freezeView), so the
    // start and the switch are seen to move; during a slider's drag a case that no longer fits
    // gets a new view, held in turn (a marker's drag holds firmly: the pointer stays on it).
    if (this.frozenView && !this.firmView && !viewHolds(this.frozenView, this.ideal, this.arcs, this.overlays)) {
      this.frozenView = fitView(this.ideal, this.arcs, this.overlays);
    }
    const view = this.frozenView || fitView(this.ideal, this.arcs, this.overlays);
    this.sx = scale(view.x, [f.left, f.right]);
    this.sy = scale(view.v, [f.bottom, f.top]);
    this.canvas.dataset.view = `${view.x[0]} ${view.x[1]} ${view.v[0]} ${view.v[1]}`;
  }

  /** Shades the two sides of the switching curve: right of and above it the control is the
   *  lower bound, left of and below it the upper one. The curve runs from its lower end to its
   *  upper end; an end that is a coast line (horizontal, at a velocity limit) goes on to the
   *  side it comes from, an end of a half-parabola to the edge above or below. */
  paintRegions(context, sx, sy, top, bottom, left, right) {
    const p = this.palette;
    const { curve } = this.ideal;
    if (!curve || curve.x0.length === 0) return;
    const n = curve.x0.length;
    const flat = (i) => curve.y0[i] === curve.y1[i];
    const start = flat(0) ? [curve.x0[0] > curve.x1[0] ? right : left, sy(curve.y0[0])] : [sx(curve.x0[0]), bottom];
    const end = flat(n - 1) ? [curve.x1[n - 1] > curve.x0[n - 1] ? right : left, sy(curve.y1[n - 1])] : [sx(curve.x1[n - 1]), top];
    const region = (side, fill) => {
      context.beginPath();
      context.moveTo(start[0], start[1]);
      bezierOn(context, curve, sx, sy);
      context.lineTo(end[0], end[1]);
      context.lineTo(end[0], top);
      context.lineTo(side, top);
      context.lineTo(side, bottom);
      context.lineTo(start[0], bottom);
      context.closePath();
      context.fillStyle = fill;
      context.fill();
    };
    // Beyond a velocity limit the state is first braked back to it, whichever side of the curve
    // it is on: the lower bound above v_max, the upper one below v_min. The two regions are
    // clipped to between the limits and the bands beyond them take those colours.
    const limits = this.ideal.limits;
    const [high, low] = limits && limits.length === 2 ? [sy(limits[1]), sy(limits[0])] : [top, bottom];
    context.save();
    context.beginPath();
    context.rect(left, Math.max(top, high), right - left, Math.min(bottom, low) - Math.max(top, high));
    context.clip();
    region(right, p["region-minus"]);
    region(left, p["region-plus"]);
    context.restore();
    const band = (from, to, fill) => {
      if (to <= from) return;
      context.fillStyle = fill;
      context.fillRect(left, from, right - left, to - from);
    };
    band(top, Math.min(bottom, high), p["region-minus"]);
    band(Math.max(top, low), bottom, p["region-plus"]);
  }

  /** The velocity limits, as thin lines across the plot with their names. */
  paintLimits(context) {
    const { limits } = this.ideal;
    if (!limits) return;
    const p = this.palette;
    const f = this.frame();
    context.save();
    context.strokeStyle = p["c-switch"];
    context.lineWidth = 1.25;
    context.setLineDash([1.5, 3.5]);
    for (const [value, name] of [[limits[1], "v_max"], [limits[0], "v_min"]]) {
      const y = Math.round(this.sy(value)) + 0.5;
      if (y < f.top || y > f.bottom) continue;
      context.beginPath();
      context.moveTo(f.left, y);
      context.lineTo(f.right, y);
      context.stroke();
      this.label(context, `${name} ${fixed3(value)}`, f.left + 8, name === "v_max" ? y - 3 : y + 3, p["chart-text"], "left", name === "v_max" ? "bottom" : "top", 500);
    }
    context.restore();
  }

  paintStatic(context) {
    const f = this.frame();
    const { sx, sy } = this;
    const xTicks = this.xTicks(sx);
    const yTicks = this.yTicks(sy, 48);

    // Where the names go, worked out first: an underlay's labels keep clear of them.
    const labels = phaseLabels(this, context);
    this.reserved = labels.reserved;

    context.save();
    this.clipToFrame(context);
    // An underlay (the time-to-go field, field.js) shades the plane in place of the two regions.
    if (this.underlay) this.underlay.paint(context, this);
    else this.paintRegions(context, sx, sy, f.top - 50, f.bottom + 50, f.left - 50, f.right + 50);
    context.restore();

    this.paintAxes(context, sx, sy, xTicks, yTicks, "position x (m)", "velocity v (m/s)");
    this.paintCurves(context);
    this.paintMarkers(context, labels);

    // The regions' names only where the regions are shaded: without a curve (an exercise's
    // problem, exercise/plane.js) there are none.
    for (const corner of labels.corners) {
      if (corner.clear && this.ideal.curve) this.label(context, corner.text, corner.x, corner.y, this.palette[corner.colour], corner.align, corner.baseline);
    }

    this.inset = insetLayout(this);
    if (this.inset) paintInset(this, context, this.inset);
  }

  /** The axes through the origin, the switching curve, the limits, the arcs and the overlays,
   *  clipped to the frame. */
  paintCurves(context) {
    const p = this.palette;
    const { sx, sy } = this;
    const { curve } = this.ideal;
    this.clipWithZeroLines(context, { upright: true });

    if (curve) paintCurve(context, p, curve, sx, sy, 1.75);

    this.paintLimits(context);
    paintArcs(context, p, this.arcs, sx, sy, 3, true);

    // Overlays go on top.
    paintOverlays(context, p, this.overlays, sx, sy, 2.5);
    context.restore();
  }

  /** The markers: the target, the start and the switch points, with their names. */
  paintMarkers(context, labels) {
    const p = this.palette;
    const { sx, sy } = this;
    const { start, target, switches } = this.ideal;
    const ink = p["c-curve"];
    const ox = sx(target[0]);
    const oy = sy(target[1]);
    targetMark(context, ox, oy, ink);
    const atOrigin = target[0] === 0 && target[1] === 0;
    this.label(context, atOrigin ? "origin" : "target", ox + 10, oy + 4, p["chart-title"], "left", "top");

    if (start) {
      const startX = sx(start[0]);
      const startY = sy(start[1]);
      startMark(context, startX, startY, ink, p["chart-bg"]);
      this.label(context, "start", startX + 10, startY - 6, p["chart-title"]);
    }

    switches.forEach((point, k) => {
      switchMark(context, sx(point.x), sy(point.v), 7, ink, p["chart-bg"]);
      const name = labels.switches[k];
      if (name) this.label(context, "switch", name.x, name.y, p["chart-title"], name.align, name.baseline);
    });
  }

  paintCursor(context, time) {
    const p = this.palette;
    const state = stateAt(this.ideal.path, time);
    const px = this.sx(state.x);
    const py = this.sy(state.v);
    const colour = controlColour(p, state.u);
    if (Number.isFinite(px) && Number.isFinite(py)) {
      context.save();
      context.globalAlpha = 0.22;
      dot(context, px, py, 13, colour);
      context.restore();
      dot(context, px, py, 7, colour, p["c-marker-ring"], 2.5);
    }
    // The overlay's marker last, so it stays visible while it runs on top of the ideal one.
    const inset = this.inset;
    const inInset = (a, b) => inset && Math.abs(a - inset.tx) <= inset.halfX && Math.abs(b - inset.tv) <= inset.halfV;
    if (inInset(state.x, state.v)) dot(context, inset.zx(state.x), inset.zy(state.v), 4.5, colour, p["c-marker-ring"], 1.5);
    for (const overlay of this.overlays) {
      if (!overlay.t || !overlay.x || !overlay.v) continue;
      const ox = interpolate(overlay.t, overlay.x, time);
      const ov = interpolate(overlay.t, overlay.v, time);
      if (!Number.isFinite(ox) || !Number.isFinite(ov)) continue;
      dot(context, this.sx(ox), this.sy(ov), 5.5, overlayColour(p, overlay), p["c-marker-ring"], 2);
      if (inInset(ox, ov)) dot(context, inset.zx(ox), inset.zy(ov), 4.5, overlayColour(p, overlay), p["c-marker-ring"], 1.5);
    }
    if (inset) paintInsetText(this, context, inset);
  }
}
