// The many axes page's pure parts: the planar path through samples is exact for positions that
// are cubics in t (checked against the polynomials themselves, at points between the samples),
// an axis's v(t) and a(t) from its arcs, and the sentence's branches (each axis slowed, a phase
// that fell back, blocked spans). The numbers are our own, not the API's.
import assert from "node:assert/strict";
import { test } from "node:test";
import { explain } from "../../static/js/axes-explain.js";
import { accelerationSegments, planePath, velocitySegments } from "../../static/js/axes-plane.js";

/** The cubic Bézier of piece i at parameter s. */
function bezierAt(seg, i, s) {
  const r = 1 - s;
  const mix = (a, b, c, d) => r * r * r * a + 3 * r * r * s * b + 3 * r * s * s * c + s * s * s * d;
  return [mix(seg.x0[i], seg.c1x[i], seg.c2x[i], seg.x1[i]), mix(seg.y0[i], seg.c1y[i], seg.c2y[i], seg.y1[i])];
}

test("the path through samples of two cubics in t is those cubics between the samples", () => {
  const x1 = (t) => 0.5 * t ** 3 - t + 2;
  const v1 = (t) => 1.5 * t ** 2 - 1;
  const x2 = (t) => 1 - 2 * t ** 2 + 0.25 * t ** 3;
  const v2 = (t) => -4 * t + 0.75 * t ** 2;
  const t = [0, 0.7, 2];
  const trajectory = { t, x_1: t.map(x1), v_1: t.map(v1), x_2: t.map(x2), v_2: t.map(v2) };
  const path = planePath(trajectory);
  assert.equal(path.x0.length, 2);
  for (let i = 0; i < 2; i += 1) {
    for (const s of [0.1, 0.5, 0.85]) {
      const time = t[i] + s * (t[i + 1] - t[i]);
      const [x, y] = bezierAt(path, i, s);
      assert.ok(Math.abs(x - x1(time)) < 1e-12 && Math.abs(y - x2(time)) < 1e-12, `${time}: ${x}, ${y}`);
    }
  }
});

test("a second-order axis's v(t) is its ramps and a(t) its levels with upright steps, then rest", () => {
  const arcs = [
    { u: 2, t_start: 0, t_end: 1, x_start: 0, v_start: 0, x_end: 1, v_end: 2 },
    { u: -2, t_start: 1, t_end: 2, x_start: 1, v_start: 2, x_end: 2, v_end: 0 },
  ];
  const v = velocitySegments(arcs, 3);
  assert.equal(v.x0.length, 3);
  const [, vMid] = bezierAt(v, 0, 0.5);
  assert.ok(Math.abs(vMid - 1) < 1e-12, `${vMid}`);
  assert.deepEqual([v.x1[2], v.y1[2]], [3, 0]);
  const a = accelerationSegments(arcs, 3);
  // Up to 2, along, down to −2, along, back to 0, then 0 until the horizon.
  assert.deepEqual(a.y0, [0, 2, 2, -2, -2, 0]);
  assert.deepEqual(a.x1, [0, 1, 1, 2, 2, 3]);
});

test("a third-order axis's a(t) is straight from a_start to a_end on each arc", () => {
  const arcs = [
    { j: 3, t_start: 0, t_end: 1, v_start: 0, a_start: 0, v_end: 1.5, a_end: 3 },
    { j: -3, t_start: 1, t_end: 2, v_start: 1.5, a_start: 3, v_end: 3, a_end: 0 },
  ];
  const a = accelerationSegments(arcs, 2);
  assert.deepEqual([a.y0, a.y1], [[0, 3], [3, 0]]);
  const v = velocitySegments(arcs, 2);
  // v = 1.5 t² on the first arc: 0.375 at t = 0.5.
  const [, vHalf] = bezierAt(v, 0, 0.5);
  assert.ok(Math.abs(vHalf - 0.375) < 1e-12, `${vHalf}`);
});

const axis = (t_min, blocked = []) => ({ t_min, blocked });

test("the sentence names the axis slowed down, and the straight path's cost", () => {
  const time = { t_final: 4, limiting_axis: 1, synchronization: "time", axes: [axis(4), axis(3)] };
  const phase = { t_final: 4.5, synchronization: "phase", reason: null };
  const text = explain(time, phase);
  assert.match(text, /axis 2 from 3\.000 s is slowed down/);
  assert.match(text, /4\.500 s, 0\.500 s more/);
});

test("the sentence gives the reason of a phase that fell back, and the blocked spans", () => {
  const time = { t_final: 5, limiting_axis: 2, synchronization: "time", axes: [axis(4), axis(3, [[3.5, 5]])] };
  const phase = { t_final: 5, synchronization: "time", reason: "the start velocity is not along the line" };
  const text = explain(time, phase);
  assert.match(text, /longer than even the slowest axis alone: axis 2 cannot arrive from 3\.500 to 5\.000 s/);
  assert.match(text, /No straight path here: the start velocity is not along the line/);
});
