// The arcs drawn as Bézier segments are the arcs themselves: every point of each segment, at
// parameter s, is the exact state of its arc at τ = s·T, computed here by integrating the arc
// (x = x0 + v0·τ + u·τ²/2, and one derivative more for the jerk model).
import assert from "node:assert/strict";
import { test } from "node:test";
import { pathOfArcs, phaseSegments, pointOn, positionSegments, readingOf, velocitySegments } from "../../static/js/arcs.js";
import { accelerationSegments, jerkSegments, phaseSegments as jerkPhase, positionSegments as jerkPosition, velocitySegments as jerkVelocity } from "../../static/js/jerk-arcs.js";

/** A deterministic pseudo-random stream (mulberry32), so a failure can be replayed. */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const close = (actual, expected, scale, what) => {
  const tolerance = 1e-12 * (1 + Math.abs(scale));
  assert.ok(Math.abs(actual - expected) <= tolerance, `${what}: ${actual} vs ${expected} (tolerance ${tolerance})`);
};

/** Contiguous arcs of constant control, each state integrated exactly from the last. */
function doubleArcs(next, count) {
  const arcs = [];
  let [t, x, v] = [0, next() * 20 - 10, next() * 10 - 5];
  for (let k = 0; k < count; k += 1) {
    const u = [-3, 0, 2.5][Math.floor(next() * 3)];
    const T = 0.01 + next() * 3;
    arcs.push({ u, t_start: t, t_end: t + T, x_start: x, v_start: v, x_end: x + v * T + (u * T * T) / 2, v_end: v + u * T });
    [t, x, v] = [t + T, x + v * T + (u * T * T) / 2, v + u * T];
  }
  return arcs;
}

const quadratic = (p0, c, p1, s) => (1 - s) ** 2 * p0 + 2 * s * (1 - s) * c + s ** 2 * p1;
const cubicAt = (p0, c1, c2, p1, s) => (1 - s) ** 3 * p0 + 3 * s * (1 - s) ** 2 * c1 + 3 * s ** 2 * (1 - s) * c2 + s ** 3 * p1;

test("each quadratic Bézier of the double integrator is its arc, exactly, in the phase plane and over time", () => {
  const next = random(7);
  for (let trial = 0; trial < 200; trial += 1) {
    const arcs = doubleArcs(next, 1 + Math.floor(next() * 4));
    const path = pathOfArcs(arcs, [arcs[0].x_start, arcs[0].v_start]);
    const phase = phaseSegments(path);
    const position = positionSegments(path);
    const velocity = velocitySegments(path);
    arcs.forEach((arc, i) => {
      const T = arc.t_end - arc.t_start;
      for (const s of [0, 0.1, 0.25, 0.5, 0.8, 1]) {
        const tau = s * T;
        const x = arc.x_start + arc.v_start * tau + (arc.u * tau * tau) / 2;
        const v = arc.v_start + arc.u * tau;
        close(quadratic(phase.x0[i], phase.cx[i], phase.x1[i], s), x, x, "phase x");
        close(quadratic(phase.y0[i], phase.cy[i], phase.y1[i], s), v, v, "phase v");
        close(quadratic(position.x0[i], position.cx[i], position.x1[i], s), arc.t_start + tau, arc.t_end, "position t");
        close(quadratic(position.y0[i], position.cy[i], position.y1[i], s), x, x, "position x");
        close(quadratic(velocity.y0[i], velocity.cy[i], velocity.y1[i], s), v, v, "velocity v");
        const point = pointOn(phase, i, s);
        close(point.x, x, x, "pointOn x");
        close(point.y, v, v, "pointOn v");
      }
    });
  }
});

test("the reading of a solution lists every instant the control changes, and the first switch", () => {
  const arcs = doubleArcs(random(11), 4);
  const reading = readingOf(arcs);
  const changes = arcs.slice(1).filter((arc, k) => arc.u !== arcs[k].u);
  assert.deepEqual(reading.switches.map((point) => point.t), changes.map((arc) => arc.t_start));
  assert.equal(reading.first_control, arcs[0].u);
  assert.equal(reading.t_switch, changes.length ? changes[0].t_start : null);
  assert.equal(reading.second_control, changes.length ? changes[0].u : null);
  const none = readingOf([]);
  assert.deepEqual([none.switches, none.first_control, none.t_switch], [[], null, null]);
});

test("each cubic Bézier of the jerk model is its arc, exactly: x, v, a over time and the (v, a) path", () => {
  const next = random(3);
  for (let trial = 0; trial < 200; trial += 1) {
    let [t, x, v, a] = [0, next() * 20 - 10, next() * 4 - 2, next() * 2 - 1];
    const arcs = [];
    for (let k = 0; k < 1 + Math.floor(next() * 7); k += 1) {
      const j = [-2, 0, 2][Math.floor(next() * 3)];
      const T = 0.01 + next() * 2;
      const end = { x: x + v * T + (a * T * T) / 2 + (j * T ** 3) / 6, v: v + a * T + (j * T * T) / 2, a: a + j * T };
      arcs.push({ j, t_start: t, t_end: t + T, x_start: x, v_start: v, a_start: a, x_end: end.x, v_end: end.v, a_end: end.a });
      [t, x, v, a] = [t + T, end.x, end.v, end.a];
    }
    const [position, velocity, acceleration, phase] = [jerkPosition(arcs), jerkVelocity(arcs), accelerationSegments(arcs), jerkPhase(arcs)];
    arcs.forEach((arc, i) => {
      const T = arc.t_end - arc.t_start;
      for (const s of [0, 0.2, 0.5, 0.7, 1]) {
        const tau = s * T;
        const exact = {
          x: arc.x_start + arc.v_start * tau + (arc.a_start * tau * tau) / 2 + (arc.j * tau ** 3) / 6,
          v: arc.v_start + arc.a_start * tau + (arc.j * tau * tau) / 2,
          a: arc.a_start + arc.j * tau,
        };
        const at = (seg, axis) => cubicAt(seg[`${axis}0`][i], seg[`c1${axis}`][i], seg[`c2${axis}`][i], seg[`${axis}1`][i], s);
        close(at(position, "x"), arc.t_start + tau, arc.t_end, "time");
        close(at(position, "y"), exact.x, exact.x, "x(t)");
        close(at(velocity, "y"), exact.v, exact.v, "v(t)");
        close(at(acceleration, "y"), exact.a, exact.a, "a(t)");
        close(at(phase, "x"), exact.v, exact.v, "phase v");
        close(at(phase, "y"), exact.a, exact.a, "phase a");
      }
    });
    // The jerk is a level on each arc, with an upright step at each switch.
    const jerk = jerkSegments(arcs);
    assert.equal(jerk.x0.length, 2 * arcs.length - 1);
  }
});
