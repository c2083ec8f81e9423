// The oscillator's and the crane's drawing helpers agree with the closed forms they draw: each
// arc's circle is the arc's own states, its box holds every state, the Hermite pieces pass through
// the exact sinusoid, and the plain bang-bang move built from the API's numbers leaves the sway
// the API states, 4·(a_max/ω²)·sin²(ω·t_final/4), and stops the trolley at the target.
import assert from "node:assert/strict";
import { test } from "node:test";
import { bangBangArcs, endOf, loadPosition, stateAt, swayAmplitude } from "../../static/js/crane-arcs.js";
import { appendHermite, columns } from "../../static/js/hermite.js";
import { boxOf, circleOf, overTime, stateOn } from "../../static/js/oscillator-arcs.js";

const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

/** An oscillator arc from (x, v) under u for `duration`, by the closed form. */
function oscillatorArc(x, v, u, omega, t0, duration) {
  const arc = { u, t_start: t0, t_end: t0 + duration, x_start: x, v_start: v };
  const end = stateOn(arc, omega, duration);
  return { ...arc, x_end: end.x, v_end: end.v };
}

test("an oscillator arc's circle holds each of its states, turning clockwise by ω·τ", () => {
  const omega = 1.7;
  const arc = oscillatorArc(3, -2, 1.2, omega, 0.5, 2.4);
  const { cx, r, phi0, sweep } = circleOf(arc, omega);
  close(sweep, omega * 2.4, 1e-12, "sweep");
  for (let k = 0; k <= 20; k += 1) {
    const tau = (2.4 * k) / 20;
    const { x, v } = stateOn(arc, omega, tau);
    close(x, cx + r * Math.cos(phi0 - omega * tau), 1e-12, "x on the circle");
    close(v / omega, r * Math.sin(phi0 - omega * tau), 1e-12, "v/ω on the circle");
  }
});

test("an oscillator arc's box holds every state on it and touches its extremes", () => {
  const omega = 0.8;
  const arcs = [oscillatorArc(5, 1, -1, omega, 0, 3.9), oscillatorArc(-2, 0.5, 1, omega, 3.9, 1.2)];
  const box = boxOf(arcs, omega);
  let [xlo, xhi] = [Infinity, -Infinity];
  for (const arc of arcs) {
    for (let k = 0; k <= 2000; k += 1) {
      const { x, v } = stateOn(arc, omega, ((arc.t_end - arc.t_start) * k) / 2000);
      assert.ok(x >= box.x[0] - 1e-9 && x <= box.x[1] + 1e-9, `x ${x} in ${box.x}`);
      assert.ok(v / omega >= box.y[0] - 1e-9 && v / omega <= box.y[1] + 1e-9, `v/ω in ${box.y}`);
      xlo = Math.min(xlo, x);
      xhi = Math.max(xhi, x);
    }
  }
  close(box.x[0], xlo, 1e-4, "the box's left edge is reached");
  close(box.x[1], xhi, 1e-4, "the box's right edge is reached");
});

test("the Hermite pieces of x(t) pass within 1e-4 of the amplitude through the exact sinusoid", () => {
  const omega = 2;
  const arc = oscillatorArc(4, 0, 1, omega, 0, 5);
  const s = overTime([arc], omega, "x");
  for (let i = 0; i < s.x0.length; i += 1) {
    const t = 0.5;
    const b = (p0, p1, p2, p3) => (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t * t * p2 + t ** 3 * p3;
    const time = b(s.x0[i], s.c1x[i], s.c2x[i], s.x1[i]);
    close(b(s.y0[i], s.c1y[i], s.c2y[i], s.y1[i]), stateOn(arc, omega, time).x, 1e-4 * 3.75, "x(t)");
  }
});

test("a Hermite piece of a cubic is the cubic", () => {
  const f = (t) => [t * t * t - 2 * t + 1, 3 * t * t - 2];
  const s = appendHermite(columns(), -1, 2, f);
  const t = 0.3;
  const b = (p0, p1, p2, p3) => (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t * t * p2 + t ** 3 * p3;
  const time = b(s.x0[0], s.c1x[0], s.c2x[0], s.x1[0]);
  close(b(s.y0[0], s.c1y[0], s.c2y[0], s.y1[0]), f(time)[0], 1e-12, "the cubic");
});

test("the plain bang-bang move stops at the target and leaves the sway the API states", () => {
  for (const [x_target, a_max, length] of [[10, 1, 5], [-20, 2, 20], [3, 0.5, 1.5]]) {
    const omega = Math.sqrt(9.80665 / length);
    const t_final = 2 * Math.sqrt(Math.abs(x_target) / a_max);
    const arcs = bangBangArcs({ x_target, a_max, omega }, t_final, 10);
    const end = endOf(arcs[1]);
    close(end.p, x_target, 1e-9 * Math.abs(x_target), "at the target");
    close(end.v, 0, 1e-9, "at rest");
    const sway = 4 * (a_max / omega ** 2) * Math.sin((omega * t_final) / 4) ** 2;
    close(swayAmplitude(end, omega), sway, 1e-9, "residual sway");
    // After the move the load swings freely with that amplitude, the trolley still.
    const later = stateAt(arcs, omega, t_final + 3.3);
    close(Math.hypot(later.q, later.w / omega), sway, 1e-9, "the free swing keeps its amplitude");
    close(later.p, x_target, 1e-9 * Math.abs(x_target), "the trolley stays");
  }
});

test("the load hangs below the trolley at rest, and a rope at θ keeps its length", () => {
  assert.deepEqual(loadPosition(2, 0, 5), { x: 2, depth: 5 });
  const { x, depth } = loadPosition(1, 0.5, 4);
  close(Math.hypot(x - 1, depth), 4, 1e-12, "the rope's length");
});
