// axes-plane.js — the many-axes answers as curves, for the page's charts. Pure (no DOM), and
// nothing here computes a motion: it only joins what the API sent.
//
// The path in the plane comes from /axes/trajectory's samples, which include every arc boundary
// of every axis: between two consecutive samples each axis's position is a polynomial of degree
// at most 3 in t, so the planar path P(t) = (x₁, x₂) is exactly the cubic Bézier through P at both
// ends with the velocity (v₁, v₂) as slope: control points P(t₀) + (h/3)·P′(t₀) and
// P(t₁) − (h/3)·P′(t₁). The server's path figure is built the same way.
//
// v(t) and a(t) of one axis come from its arcs: on an arc v is a polynomial of degree at most 2
// with slope a, so the Hermite piece through (v, a) at both ends is exact, and a is linear (third
// order, from a_start to a_end) or constant (second order, the arc's u).

import { columns, pushCubic } from "./charts/segments.js";
import { sampledAt, sampledSegments } from "./hermite.js";

/** The three synchronizations, each in the colour and dash of the server's figures (its
 *  palette keys), in the order they are drawn. */
export const SYNCS = [
  { key: "none", name: "none", colour: "c-curve", dash: [1.5, 5] },
  { key: "time", name: "time", colour: "c-plus", dash: [] },
  { key: "phase", name: "phase", colour: "c-overlay", dash: [9, 6] },
];

/** The path of axes 1 and 2 through the trajectory's samples (columns t, x_1, v_1, x_2, v_2). */
export function planePath(trajectory) {
  const { t, x_1: x1, v_1: v1, x_2: x2, v_2: v2 } = trajectory;
  const s = columns();
  for (let i = 0; i + 1 < t.length; i += 1) {
    const third = (t[i + 1] - t[i]) / 3;
    pushCubic(s, x1[i], x2[i], x1[i] + third * v1[i], x2[i] + third * v2[i],
      x1[i + 1] - third * v1[i + 1], x2[i + 1] - third * v2[i + 1], x1[i + 1], x2[i + 1]);
  }
  return s;
}

/** Where the tool is at `time` along the trajectory (its last sample after the end). */
export function planeAt(trajectory, time) {
  const { t } = trajectory;
  return [sampledAt(t, trajectory.x_1, trajectory.v_1, time), sampledAt(t, trajectory.x_2, trajectory.v_2, time)];
}

/** An arc's acceleration at its start and end: the jerk model's a, or the double integrator's
 *  constant control u. */
function accelerations(arc) {
  return arc.u !== undefined ? [arc.u, arc.u] : [arc.a_start, arc.a_end];
}

/** v(t) of one axis's arcs, then at rest until `horizon` (an axis done before the others). */
export function velocitySegments(arcs, horizon) {
  const t = [];
  const v = [];
  const a = [];
  const aIn = [];
  for (const arc of arcs) {
    const [start, end] = accelerations(arc);
    if (t.length === 0) {
      t.push(arc.t_start);
      v.push(arc.v_start);
      aIn.push(start);
    }
    a.push(start);
    t.push(arc.t_end);
    v.push(arc.v_end);
    aIn.push(end);
  }
  a.push(0);
  const last = t[t.length - 1];
  if (last !== undefined && horizon > last) {
    t.push(horizon);
    v.push(0);
    a.push(0);
    aIn.push(0);
  }
  return sampledSegments(t, v, a, aIn);
}

/** a(t) of one axis's arcs as straight pieces, each joined to the last by an upright step where
 *  the acceleration jumps (second order), from 0 at the start and back to 0 at the end, then 0
 *  until `horizon`. */
export function accelerationSegments(arcs, horizon) {
  const s = columns();
  const line = (x0, y0, x1, y1) => pushCubic(s, x0, y0, x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3, x1 - (x1 - x0) / 3, y1 - (y1 - y0) / 3, x1, y1);
  let level = 0;
  let time = arcs.length ? arcs[0].t_start : 0;
  for (const arc of arcs) {
    const [start, end] = accelerations(arc);
    if (start !== level) line(arc.t_start, level, arc.t_start, start);
    line(arc.t_start, start, arc.t_end, end);
    [level, time] = [end, arc.t_end];
  }
  if (level !== 0) line(time, level, time, 0);
  if (horizon > time) line(time, 0, horizon, 0);
  return s;
}
