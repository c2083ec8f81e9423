// oscillator-arcs.js — the harmonic oscillator's answer (x″ + ω²x = u, /oscillator/solve) read
// for drawing. On an arc of constant u, with c = u/ω² and τ = t − t_start, the state turns
// clockwise about (c, 0) in the (x, v/ω) plane at the rate ω:
//   x = c + (x_start − c)·cos ωτ + (v_start/ω)·sin ωτ,   v/ω = −(x_start − c)·sin ωτ + (v_start/ω)·cos ωτ,
// so each arc is a circle arc, drawn as one (charts/oscillator-phase.js), and x(t), v(t) are
// sinusoids, drawn through hermite.js. Nothing here decides a control: the arcs are the API's.
// Pure (no DOM).

import { appendHermite, columns, piecesOf } from "./hermite.js";

/** The state on `arc` at τ after its start: { x, v }. */
export function stateOn(arc, omega, tau) {
  const c = arc.u / (omega * omega);
  const cos = Math.cos(omega * tau);
  const sin = Math.sin(omega * tau);
  const dx = arc.x_start - c;
  return { x: c + dx * cos + (arc.v_start / omega) * sin, v: -dx * omega * sin + arc.v_start * cos };
}

/** The arc as a circle in the (x, v/ω) plane: centre (cx, 0), radius r, the start's angle phi0
 *  (counter-clockwise from the +x direction, v/ω up) and the clockwise sweep ω·(t_end − t_start). */
export function circleOf(arc, omega) {
  const cx = arc.u / (omega * omega);
  const y = arc.v_start / omega;
  return { cx, r: Math.hypot(arc.x_start - cx, y), phi0: Math.atan2(y, arc.x_start - cx), sweep: omega * (arc.t_end - arc.t_start) };
}

/** The box { x: [lo, hi], y: [lo, hi] } of the arcs in (x, v/ω), exactly: their ends and each
 *  point where a circle is furthest along an axis, if the arc passes it. */
export function boxOf(arcs, omega) {
  const box = { x: [Infinity, -Infinity], y: [Infinity, -Infinity] };
  const take = (x, y) => {
    box.x = [Math.min(box.x[0], x), Math.max(box.x[1], x)];
    box.y = [Math.min(box.y[0], y), Math.max(box.y[1], y)];
  };
  for (const arc of arcs) {
    const { cx, r, phi0, sweep } = circleOf(arc, omega);
    take(arc.x_start, arc.v_start / omega);
    take(arc.x_end, arc.v_end / omega);
    for (let k = 0; k < 4; k += 1) {
      const angle = (k * Math.PI) / 2;
      // Clockwise from phi0: the angle is passed after (phi0 − angle) mod 2π of turning.
      const turn = (((phi0 - angle) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
      if (turn <= sweep) take(cx + r * Math.cos(angle), r * Math.sin(angle));
    }
  }
  return box;
}

/** x(t) (`which` "x") or v(t) ("v") over the arcs, as cubic Bézier columns. */
export function overTime(arcs, omega, which) {
  const s = columns();
  for (const arc of arcs) {
    const at = (t) => {
      const { x, v } = stateOn(arc, omega, t - arc.t_start);
      return which === "x" ? [x, v] : [v, arc.u - omega * omega * x];
    };
    appendHermite(s, arc.t_start, arc.t_end, at, piecesOf(omega, arc.t_end - arc.t_start));
  }
  return s;
}
