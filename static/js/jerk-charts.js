// jerk-charts.js — Canvas 2D charts of a jerk-limited answer, drawn exactly from its arcs.
//
// On an arc of constant jerk j lasting T, a(τ) is a line, v(τ) a parabola and x(τ) a cubic. A
// cubic (and a parabola, as a cubic) over [0, T] is exactly the cubic Bézier with control points
// P0 + (T/3)·P0′ and P1 − (T/3)·P1′, where P′ is the derivative at the ends; time itself is
// linear, so its control points sit at the thirds. The (v, a) phase view is the curve
// (v(τ), a(τ)), whose derivative is (a, j): again exactly one cubic Bézier per arc. Nothing here
// decides a control: the arcs are the API's answer.
//
// A chart takes columns of segments and options (uPlot's shape), not the API's answer:
//   drawChart(canvas, { series: [{ segments, colour, width, dash }], points, x, y, palette })
// where segments are { x0, y0, c1x, c1y, c2x, c2y, x1, y1 } columns.

const PALETTE_KEYS = ["chart-bg", "chart-grid", "chart-axis", "chart-text", "c-x", "c-v", "c-plus", "c-minus", "c-switch", "c-curve", "c-overlay", "c-marker-ring"];

/** The chart colours and font, read from the page's CSS custom properties (light or dark). */
export function jerkPalette() {
  const style = getComputedStyle(document.documentElement);
  const palette = {};
  for (const key of PALETTE_KEYS) palette[key] = style.getPropertyValue(`--${key}`).trim() || "#888";
  palette.font = getComputedStyle(document.body).fontFamily || "system-ui, sans-serif";
  return palette;
}

function columns() {
  return { x0: [], y0: [], c1x: [], c1y: [], c2x: [], c2y: [], x1: [], y1: [] };
}

function push(s, x0, y0, c1x, c1y, c2x, c2y, x1, y1) {
  s.x0.push(x0);
  s.y0.push(y0);
  s.c1x.push(c1x);
  s.c1y.push(c1y);
  s.c2x.push(c2x);
  s.c2y.push(c2y);
  s.x1.push(x1);
  s.y1.push(y1);
}

/** A quantity over time as cubic Bézier columns: value(arc, end) and slope(arc, end) give the
 *  quantity and its time derivative at the arc's start ("start") or end ("end"). */
function overTime(arcs, value, slope) {
  const s = columns();
  for (const arc of arcs) {
    const third = (arc.t_end - arc.t_start) / 3;
    const y0 = value(arc, "start");
    const y1 = value(arc, "end");
    push(s, arc.t_start, y0, arc.t_start + third, y0 + third * slope(arc, "start"), arc.t_end - third, y1 - third * slope(arc, "end"), arc.t_end, y1);
  }
  return s;
}

/** x(t): cubic on each arc, slope v. */
export const positionSegments = (arcs) => overTime(arcs, (a, e) => a[`x_${e}`], (a, e) => a[`v_${e}`]);
/** v(t): parabola on each arc, slope a. */
export const velocitySegments = (arcs) => overTime(arcs, (a, e) => a[`v_${e}`], (a, e) => a[`a_${e}`]);
/** a(t): a line on each arc, slope j. */
export const accelerationSegments = (arcs) => overTime(arcs, (a, e) => a[`a_${e}`], (a) => a.j);

/** j(t): a level on each arc, joined by upright steps at the switches. */
export function jerkSegments(arcs) {
  const s = columns();
  arcs.forEach((arc, i) => {
    const line = (x0, y0, x1, y1) => push(s, x0, y0, x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3, x1 - (x1 - x0) / 3, y1 - (y1 - y0) / 3, x1, y1);
    if (i > 0) line(arc.t_start, arcs[i - 1].j, arc.t_start, arc.j);
    line(arc.t_start, arc.j, arc.t_end, arc.j);
  });
  return s;
}

/** A piecewise-constant control u(t) (the double integrator's arcs {u, t_start, t_end}). */
export function stepSegments(arcs) {
  const steps = arcs.map((arc) => ({ j: arc.u, t_start: arc.t_start, t_end: arc.t_end }));
  if (steps.length === 0) return jerkSegments(steps);
  // From nothing at the start, back to nothing at the end.
  const first = steps[0].t_start;
  const last = steps[steps.length - 1].t_end;
  return jerkSegments([{ j: 0, t_start: first, t_end: first }, ...steps, { j: 0, t_start: last, t_end: last }]);
}

/** The (v, a) phase view: one Bézier per arc, derivative (a, j). */
export function phaseSegments(arcs) {
  const s = columns();
  for (const arc of arcs) {
    const third = (arc.t_end - arc.t_start) / 3;
    push(s, arc.v_start, arc.a_start, arc.v_start + third * arc.a_start, arc.a_start + third * arc.j, arc.v_end - third * arc.a_end, arc.a_end - third * arc.j, arc.v_end, arc.a_end);
  }
  return s;
}

/** The span of the Bézier hulls (which contain the curves) and of `extra` values. */
export function spanOf(segmentSets, axis, extra = []) {
  let lo = Infinity;
  let hi = -Infinity;
  const keys = axis === "x" ? ["x0", "c1x", "c2x", "x1"] : ["y0", "c1y", "c2y", "y1"];
  for (const s of segmentSets) {
    for (const key of keys) {
      for (const value of s[key]) {
        if (value < lo) lo = value;
        if (value > hi) hi = value;
      }
    }
  }
  for (const value of extra) {
    if (value < lo) lo = value;
    if (value > hi) hi = value;
  }
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [-1, 1];
  if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) return [lo - 1, hi + 1];
  const pad = 0.06 * (hi - lo);
  return [lo - pad, hi + pad];
}

/** Round tick values: steps of 1, 2 or 5 times a power of ten; at least three ticks, so that a
 *  short chart still shows a value either side of 0. */
function ticks([lo, hi], count) {
  const raw = (hi - lo) / Math.max(1, count);
  const power = 10 ** Math.floor(Math.log10(raw));
  const steps = [0.5, 1, 2, 5, 10].map((m) => m * power);
  let index = steps.findIndex((s) => s >= raw);
  if (index < 0) index = steps.length - 1;
  const at = (step) => {
    const values = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) values.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return { values, step };
  };
  let result = at(steps[index]);
  while (result.values.length < 3 && index > 0) result = at(steps[--index]);
  return result;
}

function label(value, step) {
  const digits = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
  return value.toFixed(digits).replace("-", "\u2212");
}

/**
 * Draws a chart: series of Bézier segments, optional points { x, y, fill, ring, r }, axes
 * x = { domain, title }, y = { domain, title }, with a zero line when 0 is in range.
 */
export function drawChart(canvas, { series, points = [], x, y, palette }) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  if (width === 0 || height === 0) return;
  if (canvas.width !== Math.round(width * ratio) || canvas.height !== Math.round(height * ratio)) {
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
  }
  const context = canvas.getContext("2d");
  context.setTransform(ratio, 0, 0, ratio, 0, 0);
  context.fillStyle = palette["chart-bg"];
  context.fillRect(0, 0, width, height);
  const margin = { left: 52, right: 12, top: 10, bottom: 34 };
  const plotW = Math.max(10, width - margin.left - margin.right);
  const plotH = Math.max(10, height - margin.top - margin.bottom);
  const sx = (v) => margin.left + ((v - x.domain[0]) / (x.domain[1] - x.domain[0])) * plotW;
  const sy = (v) => margin.top + (1 - (v - y.domain[0]) / (y.domain[1] - y.domain[0])) * plotH;

  context.font = `12px ${palette.font}`;
  context.lineWidth = 1;
  const xTicks = ticks(x.domain, Math.max(2, Math.floor(plotW / 80)));
  const yTicks = ticks(y.domain, Math.max(2, Math.floor(plotH / 45)));
  context.strokeStyle = palette["chart-grid"];
  context.fillStyle = palette["chart-text"];
  context.textAlign = "center";
  context.textBaseline = "top";
  for (const v of xTicks.values) {
    context.beginPath();
    context.moveTo(sx(v), margin.top);
    context.lineTo(sx(v), margin.top + plotH);
    context.stroke();
    context.fillText(label(v, xTicks.step), sx(v), margin.top + plotH + 4);
  }
  context.textAlign = "right";
  context.textBaseline = "middle";
  for (const v of yTicks.values) {
    context.beginPath();
    context.moveTo(margin.left, sy(v));
    context.lineTo(margin.left + plotW, sy(v));
    context.stroke();
    context.fillText(label(v, yTicks.step), margin.left - 6, sy(v));
  }
  context.strokeStyle = palette["chart-axis"];
  if (y.domain[0] < 0 && y.domain[1] > 0) {
    context.beginPath();
    context.moveTo(margin.left, sy(0));
    context.lineTo(margin.left + plotW, sy(0));
    context.stroke();
  }
  if (x.domain[0] < 0 && x.domain[1] > 0) {
    context.beginPath();
    context.moveTo(sx(0), margin.top);
    context.lineTo(sx(0), margin.top + plotH);
    context.stroke();
  }
  context.strokeRect(margin.left, margin.top, plotW, plotH);
  context.textAlign = "center";
  context.textBaseline = "bottom";
  context.fillText(x.title, margin.left + plotW / 2, height - 1);
  context.save();
  context.translate(12, margin.top + plotH / 2);
  context.rotate(-Math.PI / 2);
  context.textBaseline = "middle";
  context.fillText(y.title, 0, 0);
  context.restore();

  context.save();
  context.beginPath();
  context.rect(margin.left, margin.top, plotW, plotH);
  context.clip();
  for (const { segments: s, colour, width: lineWidth = 2.5, dash = [] } of series) {
    context.strokeStyle = colour;
    context.lineWidth = lineWidth;
    context.setLineDash(dash);
    context.lineJoin = "round";
    context.beginPath();
    for (let i = 0; i < s.x0.length; i += 1) {
      if (i === 0 || s.x0[i] !== s.x1[i - 1] || s.y0[i] !== s.y1[i - 1]) context.moveTo(sx(s.x0[i]), sy(s.y0[i]));
      context.bezierCurveTo(sx(s.c1x[i]), sy(s.c1y[i]), sx(s.c2x[i]), sy(s.c2y[i]), sx(s.x1[i]), sy(s.y1[i]));
    }
    context.stroke();
  }
  context.setLineDash([]);
  for (const point of points) {
    context.beginPath();
    context.arc(sx(point.x), sy(point.y), point.r || 4, 0, 2 * Math.PI);
    if (point.fill) {
      context.fillStyle = point.fill;
      context.fill();
    }
    if (point.ring) {
      context.strokeStyle = point.ring;
      context.lineWidth = 2;
      context.stroke();
    }
  }
  context.restore();
}
