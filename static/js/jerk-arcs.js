// jerk-arcs.js — a jerk-limited answer's arcs as exact cubic Bézier columns, for the charts.
//
// On an arc of constant jerk j lasting T, a(τ) is a line, v(τ) a parabola and x(τ) a cubic. A
// cubic (and a parabola, as a cubic) over [0, T] is exactly the cubic Bézier with control points
// P0 + (T/3)·P0′ and P1 − (T/3)·P1′, where P′ is the derivative at the ends; time itself is
// linear, so its control points sit at the thirds. The (v, a) phase view is the curve
// (v(τ), a(τ)), whose derivative is (a, j): again exactly one cubic Bézier per arc. Nothing here
// decides a control: the arcs are the API's answer. Pure (no DOM).
//
// Columns: { x0, y0, c1x, c1y, c2x, c2y, x1, y1 }, drawn by charts/curve.js.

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
