// charts/time.js — the charts over time: position and velocity (data-chart="state") and the
// control u(t) (data-chart="control"), on one time axis so that their cursors line up, with a
// dotted line at each switch instant. They take the same columns as the phase plane (phase.js).

import { bounds, positionSegments, stateAt, velocitySegments } from "../arcs.js";
import { fixed3 } from "../format.js";
import { CanvasChart } from "./base.js";
import { bezier, dot, polyline } from "./draw.js";
import { controlColour, overlayColour } from "./palette.js";
import { interpolate, stepAt } from "./sampled.js";
import { extent, pad, scale } from "./scale.js";

/** Shared time axis for the two time charts, so their cursors line up. */
function timeDomain(ideal, overlays) {
  let end = ideal.t_final;
  for (const overlay of overlays) {
    if (overlay.t && overlay.t.length) end = Math.max(end, overlay.t[overlay.t.length - 1]);
  }
  return end > 0 && Number.isFinite(end) ? [0, end * 1.04] : [0, 1];
}

export class TimeChart extends CanvasChart {
  /** A strip above the plot holds the switch label, where no curve or level line can cross it. */
  frame() {
    return { ...super.frame(), top: this.compact ? 22 : 24 };
  }

  /** A dotted line at each switch instant, labelled where the label fits. */
  paintTimeMarks(context) {
    const p = this.palette;
    const f = this.frame();
    context.save();
    context.font = this.font(this.compact ? 11 : 12, 600);
    let lastRight = -Infinity;
    for (const { t } of this.ideal.switches) {
      context.strokeStyle = p["c-switch"];
      context.lineWidth = 1.5;
      context.setLineDash([2, 4]);
      const xs = Math.round(this.sx(t)) + 0.5;
      context.beginPath();
      context.moveTo(xs, f.top - 5);
      context.lineTo(xs, f.bottom);
      context.stroke();
      const text = `switch ${fixed3(t)} s`;
      const width = context.measureText(text).width;
      // Right of the line if it fits, else left of it; never beyond the chart nor over another.
      const left = xs + 5 + width <= this.width - 4 ? xs + 5 : Math.max(4, xs - 5 - width);
      if (left < lastRight + 8) continue;
      lastRight = left + width;
      context.fillStyle = p["chart-title"];
      context.textAlign = "left";
      context.textBaseline = "alphabetic";
      context.fillText(text, left, f.top - 6);
    }
    context.restore();
  }

  overlayColour(overlay) {
    return overlayColour(this.palette, overlay);
  }

  /** The colour of an overlay's x(t), distinct from its v(t). */
  overlayColourX(overlay) {
    return overlayColour(this.palette, overlay, "colourX", "--c-overlay-x");
  }
}

/** Position x(t) and velocity v(t) on one time axis. */
export class StateChart extends TimeChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const { path } = this.ideal;
    this.position = positionSegments(path);
    this.velocity = velocitySegments(path);
    const values = extent([bounds(this.position).y, path.x, path.v, [0], ...this.overlays.flatMap((o) => [o.x, o.v])]);
    this.sx = scale(timeDomain(this.ideal, this.overlays), [f.left, f.right]);
    this.sy = scale(pad(values, 0.1), [f.bottom, f.top]);
  }

  paintStatic(context) {
    const p = this.palette;
    const { sx, sy } = this;
    const xTicks = this.xTicks(sx);
    const yTicks = this.yTicks(sy, 40, 2);
    this.paintAxes(context, sx, sy, xTicks, yTicks, "time t (s)", "x (m), v (m/s)");

    this.clipWithZeroLines(context);

    context.lineWidth = 2.5;
    context.lineJoin = "round";
    context.strokeStyle = p["c-x"];
    bezier(context, this.position, sx, sy);
    context.stroke();
    context.strokeStyle = p["c-v"];
    context.setLineDash([7, 4]);
    bezier(context, this.velocity, sx, sy);
    context.stroke();
    context.setLineDash([]);

    // Overlays on top: x dotted, v dash-dotted, both unlike the ideal's solid x and dashed v, and
    // each in its own colour, so the two stay apart where they run close together near zero.
    for (const overlay of this.overlays) {
      if (!overlay.t) continue;
      context.lineWidth = 2.25;
      for (const [series, dash, cap, colour] of [[overlay.x, [0.1, 4.5], "round", this.overlayColourX(overlay)], [overlay.v, [9, 3, 2, 3], "butt", this.overlayColour(overlay)]]) {
        if (!series) continue;
        context.strokeStyle = colour;
        context.setLineDash(dash);
        context.lineCap = cap;
        polyline(context, overlay.t, series, sx, sy);
        context.stroke();
      }
      context.setLineDash([]);
      context.lineCap = "butt";
    }
    context.restore();

    this.paintTimeMarks(context);
  }

  paintCursor(context, time) {
    const p = this.palette;
    const { path, t_final: end } = this.ideal;
    this.paintTimeCursor(context, time);
    const cx = this.sx(Math.min(time, end));
    const state = stateAt(path, time);
    dot(context, cx, this.sy(state.x), 4.5, p["c-x"], p["c-marker-ring"]);
    dot(context, cx, this.sy(state.v), 4.5, p["c-v"], p["c-marker-ring"]);
    for (const overlay of this.overlays) {
      if (!overlay.t) continue;
      const ox = this.sx(Math.min(time, overlay.t[overlay.t.length - 1]));
      for (const [series, colour] of [[overlay.x, this.overlayColourX(overlay)], [overlay.v, this.overlayColour(overlay)]]) {
        if (series) dot(context, ox, this.sy(interpolate(overlay.t, series, time)), 3.5, colour, p["c-marker-ring"]);
      }
    }
  }
}

/** The control u(t): ideally one limit, then the other, zero from t_final on (zero throughout at
 *  the origin); an overlay's control may take any value in between. */
export class ControlChart extends TimeChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const values = extent([this.ideal.controls, ...this.overlays.map((o) => o.u)]);
    const top = (Math.max(Math.abs(values[0]), Math.abs(values[1])) || 1) * 1.3;
    this.sx = scale(timeDomain(this.ideal, this.overlays), [f.left, f.right]);
    this.sy = scale([-top, top], [f.bottom, f.top]);
  }

  /** The step path of u over t: u[i] holds from t[i] to t[i+1], then u = 0 after the end. */
  stepPath(context, t, u, end) {
    const { sx, sy } = this;
    context.beginPath();
    context.moveTo(sx(t[0]), sy(u[0]));
    for (let i = 1; i < t.length; i += 1) {
      context.lineTo(sx(t[i]), sy(u[i - 1]));
      context.lineTo(sx(t[i]), sy(u[i]));
    }
    context.lineTo(sx(end), sy(u[u.length - 1]));
  }

  paintStatic(context) {
    const p = this.palette;
    const { sx, sy } = this;
    const { path, controls } = this.ideal;
    const xTicks = this.xTicks(sx);
    const yTicks = { step: Math.min(-controls[0], controls[1]), values: [controls[0], 0, controls[1]] };
    this.paintAxes(context, sx, sy, xTicks, yTicks, "time t (s)", "u (m/s²)", (value) => (value === 0 ? "0" : fixed3(value).replace(/\.?0+$/, "")));

    this.clipWithZeroLines(context);

    // Each arc: a tinted bar to zero and a thick line at its level; then zero to the end.
    const pieces = path.u.map((u, i) => ({ u, from: path.t[i], to: path.t[i + 1] }));
    pieces.push({ u: 0, from: path.t[path.t.length - 1], to: sx.domain[1] });
    for (const piece of pieces) {
      if (piece.u === 0) continue;
      context.fillStyle = piece.u < 0 ? p["region-minus"] : p["region-plus"];
      const y0 = sy(0);
      const y1 = sy(piece.u);
      context.fillRect(sx(piece.from), Math.min(y0, y1), sx(piece.to) - sx(piece.from), Math.abs(y1 - y0));
    }
    context.lineWidth = 3;
    context.lineCap = "round";
    context.lineJoin = "round";
    for (let k = 0; k < pieces.length; k += 1) {
      const piece = pieces[k];
      context.strokeStyle = controlColour(p, piece.u);
      context.beginPath();
      context.moveTo(sx(piece.from), sy(piece.u));
      context.lineTo(sx(piece.to), sy(piece.u));
      context.stroke();
      const next = pieces[k + 1];
      if (next) {
        context.strokeStyle = p["c-curve"];
        context.lineWidth = 1.5;
        context.beginPath();
        context.moveTo(sx(next.from), sy(piece.u));
        context.lineTo(sx(next.from), sy(next.u));
        context.stroke();
        context.lineWidth = 3;
      }
    }

    for (const overlay of this.overlays) {
      if (!overlay.t || !overlay.u) continue;
      context.strokeStyle = this.overlayColour(overlay);
      context.lineWidth = 1.5;
      context.lineCap = "butt";
      context.lineJoin = "miter";
      this.stepPath(context, overlay.t, overlay.u, overlay.t[overlay.t.length - 1]);
      context.stroke();
    }
    context.restore();

    this.paintTimeMarks(context);
  }

  paintCursor(context, time) {
    const p = this.palette;
    this.paintTimeCursor(context, time);
    const value = stateAt(this.ideal.path, time).u;
    dot(context, this.sx(Math.min(time, this.sx.domain[1])), this.sy(value), 5, controlColour(p, value), p["c-marker-ring"]);
    for (const overlay of this.overlays) {
      if (!overlay.t || !overlay.u) continue;
      const ox = this.sx(Math.min(time, overlay.t[overlay.t.length - 1]));
      dot(context, ox, this.sy(stepAt(overlay.t, overlay.u, time)), 4, this.overlayColour(overlay), p["c-marker-ring"]);
    }
  }
}
