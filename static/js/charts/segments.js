// charts/segments.js — curves as cubic Bézier columns, the shape charts/curve.js draws, for every
// model's charts: a piecewise-constant control as levels joined by upright steps, and the span of
// a set of curves for an axis. Pure (no DOM); nothing here decides a control.
//
// Columns: { x0, y0, c1x, c1y, c2x, c2y, x1, y1 }, one entry per cubic.

export function columns() {
  return { x0: [], y0: [], c1x: [], c1y: [], c2x: [], c2y: [], x1: [], y1: [] };
}

/** Appends one row to the columns `s`: each value to its column, in the columns' order. */
export function pushRow(s, ...values) {
  Object.values(s).forEach((column, i) => column.push(values[i]));
}

/** Appends one cubic from (x0, y0) to (x1, y1) with control points (c1x, c1y), (c2x, c2y). */
export function pushCubic(s, x0, y0, c1x, c1y, c2x, c2y, x1, y1) {
  pushRow(s, x0, y0, c1x, c1y, c2x, c2y, x1, y1);
}

/** A straight line as a cubic, its control points at the thirds. */
function pushLine(s, x0, y0, x1, y1) {
  pushCubic(s, x0, y0, x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3, x1 - (x1 - x0) / 3, y1 - (y1 - y0) / 3, x1, y1);
}

/** Levels { level, t_start, t_end }, each joined to the one before by an upright step. */
export function levelSegments(levels) {
  const s = columns();
  levels.forEach((piece, i) => {
    if (i > 0) pushLine(s, piece.t_start, levels[i - 1].level, piece.t_start, piece.level);
    pushLine(s, piece.t_start, piece.level, piece.t_end, piece.level);
  });
  return s;
}

/** A piecewise-constant control u(t) from arcs { u, t_start, t_end }: from nothing at the start,
 *  its levels, back to nothing at the end. */
export function stepSegments(arcs) {
  const levels = arcs.map((arc) => ({ level: arc.u, t_start: arc.t_start, t_end: arc.t_end }));
  if (levels.length === 0) return levelSegments(levels);
  const first = levels[0].t_start;
  const last = levels[levels.length - 1].t_end;
  return levelSegments([{ level: 0, t_start: first, t_end: first }, ...levels, { level: 0, t_start: last, t_end: last }]);
}

/** The span of the Bézier hulls (which contain the curves) and of `extra` values, padded. */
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
