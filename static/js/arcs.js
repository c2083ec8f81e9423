// arcs.js — the geometry of the API's answer, for drawing: a solution is a list of arcs of
// constant control u, and on each arc x(τ) = x_start + v_start·τ + u·τ²/2, v(τ) = v_start + u·τ.
// Part of the front end mapped in the README.
//
// A path is the arcs as columns (uPlot's shape): knots t, x, v (one more than the arcs, the start
// of each arc and the end of the last) and the control u of each arc.
//
// Curves are handed to the charts as quadratic Bézier segments, also as columns
// { x0, y0, cx, cy, x1, y1 }: a parabola is exactly a quadratic Bézier, so every arc is drawn
// exactly, at any zoom, from the API's own numbers. With τ running over [0, T] the control point
// is where the tangents at both ends meet: P0 + (T/2)·P0′. In the phase plane that is
// (x_start + v_start·T/2, v_start + u·T/2); over time it is (t_start + T/2, x_start + v_start·T/2),
// and v(t) is a straight line. Nothing here decides a control: the arcs are the API's answer.

import { pushRow } from "./charts/segments.js";

/** The API's arcs as a path; no arcs (at rest on the target) is the single knot `start`. */
export function pathOfArcs(arcs, start) {
  if (!arcs || arcs.length === 0) return { t: [0], x: [start[0]], v: [start[1]], u: [] };
  const path = { t: [arcs[0].t_start], x: [arcs[0].x_start], v: [arcs[0].v_start], u: [] };
  for (const arc of arcs) {
    path.t.push(arc.t_end);
    path.x.push(arc.x_end);
    path.v.push(arc.v_end);
    path.u.push(arc.u);
  }
  return path;
}

/** The arc in force at `time`: the last one that starts at or before it (clamped). */
function arcAt(path, time) {
  let lo = 0;
  let hi = path.u.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (path.t[mid] <= time) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** The state { x, v, u } at `time`, integrated exactly on its arc; before the start it is the
 *  start, after the end the end, with u = 0 (nothing left to do). */
export function stateAt(path, time) {
  const n = path.u.length;
  const last = path.t.length - 1;
  if (n === 0 || !(time < path.t[last])) return { x: path.x[last], v: path.v[last], u: 0 };
  const i = arcAt(path, time);
  const tau = Math.max(0, time - path.t[i]);
  const u = path.u[i];
  return { x: path.x[i] + tau * (path.v[i] + (u * tau) / 2), v: path.v[i] + u * tau, u };
}

function segments() {
  return { x0: [], y0: [], cx: [], cy: [], x1: [], y1: [], u: [] };
}

/** Appends one segment from (x0, y0) to (x1, y1) with control point (cx, cy), under control u. */
function push(s, x0, y0, cx, cy, x1, y1, u) {
  pushRow(s, x0, y0, cx, cy, x1, y1, u);
}

/** The path in the phase plane (x across, v up), one segment per arc. */
export function phaseSegments(path) {
  const s = segments();
  for (let i = 0; i < path.u.length; i += 1) {
    const half = (path.t[i + 1] - path.t[i]) / 2;
    push(s, path.x[i], path.v[i], path.x[i] + path.v[i] * half, path.v[i] + path.u[i] * half, path.x[i + 1], path.v[i + 1], path.u[i]);
  }
  return s;
}

/** x over t, one parabola per arc. */
export function positionSegments(path) {
  const s = segments();
  for (let i = 0; i < path.u.length; i += 1) {
    const half = (path.t[i + 1] - path.t[i]) / 2;
    push(s, path.t[i], path.x[i], path.t[i] + half, path.x[i] + path.v[i] * half, path.t[i + 1], path.x[i + 1], path.u[i]);
  }
  return s;
}

/** v over t, one straight line per arc. */
export function velocitySegments(path) {
  const s = segments();
  for (let i = 0; i < path.u.length; i += 1) {
    const [t0, t1, v0, v1] = [path.t[i], path.t[i + 1], path.v[i], path.v[i + 1]];
    push(s, t0, v0, (t0 + t1) / 2, (v0 + v1) / 2, t1, v1, path.u[i]);
  }
  return s;
}

/** The least and greatest value of one coordinate of a quadratic Bézier over the segment. */
function range(p0, p1, p2) {
  let lo = Math.min(p0, p2);
  let hi = Math.max(p0, p2);
  const denominator = p0 - 2 * p1 + p2;
  if (denominator !== 0) {
    const s = (p0 - p1) / denominator;
    if (s > 0 && s < 1) {
      const value = (1 - s) * (1 - s) * p0 + 2 * s * (1 - s) * p1 + s * s * p2;
      lo = Math.min(lo, value);
      hi = Math.max(hi, value);
    }
  }
  return [lo, hi];
}

/** The exact bounding box of the segments: { x: [lo, hi], y: [lo, hi] } (infinite if none). */
export function bounds(s) {
  const box = { x: [Infinity, -Infinity], y: [Infinity, -Infinity] };
  for (let i = 0; i < s.x0.length; i += 1) {
    for (const [axis, a, b, c] of [["x", s.x0[i], s.cx[i], s.x1[i]], ["y", s.y0[i], s.cy[i], s.y1[i]]]) {
      const [lo, hi] = range(a, b, c);
      if (Number.isFinite(lo) && lo < box[axis][0]) box[axis][0] = lo;
      if (Number.isFinite(hi) && hi > box[axis][1]) box[axis][1] = hi;
    }
  }
  return box;
}

/** The point of segment i at Bézier parameter s, and the direction of motion there. */
export function pointOn(seg, i, s) {
  const a = (1 - s) * (1 - s);
  const b = 2 * s * (1 - s);
  const c = s * s;
  return {
    x: a * seg.x0[i] + b * seg.cx[i] + c * seg.x1[i],
    y: a * seg.y0[i] + b * seg.cy[i] + c * seg.y1[i],
    dx: 2 * (1 - s) * (seg.cx[i] - seg.x0[i]) + 2 * s * (seg.x1[i] - seg.cx[i]),
    dy: 2 * (1 - s) * (seg.cy[i] - seg.y0[i]) + 2 * s * (seg.y1[i] - seg.cy[i]),
  };
}

/** Segment i of `s` run backwards (a Bézier reversed keeps its control point). */
function pushReversed(into, s, i) {
  push(into, s.x1[i], s.y1[i], s.cx[i], s.cy[i], s.x0[i], s.y0[i], s.u[i]);
}

const near = (a, b) => Math.abs(a - b) <= 1e-9 * (1 + Math.abs(a) + Math.abs(b));

/**
 * The switching curve through the target as one chain of phase-plane segments from its lower
 * end to its upper end, from the API's pieces: each piece is an arc that runs into the target,
 * either straight (the two half-parabolas) or through another piece (a coast line at a velocity
 * limit feeds the half-parabola that starts where it ends). The branch that comes in from the
 * right of the target is the lower one.
 */
export function curveSegments(pieces, target) {
  if (!pieces || pieces.length === 0) return null;
  const arcs = pieces.map((arc) => phaseSegments(pathOfArcs([arc])));
  const chains = [];
  pieces.forEach((arc, k) => {
    if (!(near(arc.x_end, target[0]) && near(arc.v_end, target[1]))) return;
    const chain = [k];
    for (let guard = 0; guard < pieces.length; guard += 1) {
      const head = pieces[chain[0]];
      const feeder = pieces.findIndex((other, j) => !chain.includes(j) && near(other.x_end, head.x_start) && near(other.v_end, head.v_start));
      if (feeder < 0) break;
      chain.unshift(feeder);
    }
    chains.push(chain);
  });
  const outer = (chain) => pieces[chain[0]].x_start;
  const lower = chains.filter((chain) => outer(chain) > target[0]);
  const upper = chains.filter((chain) => !(outer(chain) > target[0]));
  const s = segments();
  // Lower branch forwards (outer end up to the target), then the upper one backwards.
  for (const chain of lower) for (const k of chain) for (const key of Object.keys(s)) s[key].push(arcs[k][key][0]);
  for (const chain of upper) for (const k of [...chain].reverse()) pushReversed(s, arcs[k], 0);
  return s.x0.length > 0 ? s : null;
}

/**
 * What the charts draw of a /solve answer (asked with curve=true): the path of its arcs, the
 * switching curve through the target, the start and target markers, the switch points, the
 * control bounds and the velocity limits, for ChartSet.setIdeal.
 */
export function idealOf(solution) {
  const start = [solution.x0, solution.v0];
  const target = [solution.x_target, solution.v_target];
  const path = pathOfArcs(solution.arcs, start);
  const switches = [];
  for (let k = 1; k < path.u.length; k += 1) {
    if (path.u[k] !== path.u[k - 1]) switches.push({ t: path.t[k], x: path.x[k], v: path.v[k] });
  }
  return {
    path,
    curve: curveSegments(solution.switching_curve, target),
    start: solution.case === "origin" ? null : start,
    target,
    switches,
    controls: [solution.u_min, solution.u_max],
    limits: solution.v_max !== null ? [solution.v_min, solution.v_max] : null,
    t_final: solution.t_final,
  };
}

/**
 * What a reader wants to know of a solution, read off its arcs (never from the one-switch fields
 * beside them): every switch { t, x, v, from, to } (each instant the control changes, so every
 * switch of a trapezoid or a braked start), the first control, and the first switch's instant,
 * state and new control (null without a switch).
 */
export function readingOf(arcs) {
  const switches = [];
  for (let k = 1; k < arcs.length; k += 1) {
    if (arcs[k].u !== arcs[k - 1].u) switches.push({ t: arcs[k].t_start, x: arcs[k].x_start, v: arcs[k].v_start, from: arcs[k - 1].u, to: arcs[k].u });
  }
  const first = switches[0] ?? null;
  return {
    switches,
    first_control: arcs.length > 0 ? arcs[0].u : null,
    second_control: first && first.to,
    t_switch: first && first.t,
    x_switch: first && first.x,
    v_switch: first && first.v,
    controls: arcs.map((arc) => arc.u),
  };
}
