// crane-arcs.js — the crane's moves read for drawing and animating: the trolley p″ = u and the
// load's offset q (q = L·θ, w = q′) with q″ + ω²q = −u. On an arc of constant u, with τ the time
// into it (the closed form /crane/solve states for its arcs):
//   p = p_start + v_start·τ + u·τ²/2,   q = −u/ω² + (q_start + u/ω²)·cos ωτ + (w_start/ω)·sin ωτ.
// The swing-free move's arcs are the API's. The plain bang-bang move's are built here from the
// API's numbers alone (its t_final, the bound and the direction): + then −, each for half of
// t_final, as the API documents it; the sway it leaves then swings freely (u = 0). Pure (no DOM).

import { appendHermite, columns, piecesOf } from "./hermite.js";

/** The state { p, v, q, w } on `arc` ({ u, p_start, v_start, q_start, w_start }) at τ into it. */
export function stateOn(arc, omega, tau) {
  const k = arc.u / (omega * omega);
  const cos = Math.cos(omega * tau);
  const sin = Math.sin(omega * tau);
  const dq = arc.q_start + k;
  return {
    p: arc.p_start + arc.v_start * tau + (arc.u * tau * tau) / 2,
    v: arc.v_start + arc.u * tau,
    q: -k + dq * cos + (arc.w_start / omega) * sin,
    w: -dq * omega * sin + arc.w_start * cos,
  };
}

/** An arc of control `u` from `state` at t_start to t_end, with both ends' states. */
export function arcFrom(state, u, t_start, t_end, omega) {
  const arc = { u, t_start, t_end, p_start: state.p, v_start: state.v, q_start: state.q, w_start: state.w };
  const end = stateOn(arc, omega, t_end - t_start);
  return { ...arc, p_end: end.p, v_end: end.v, q_end: end.q, w_end: end.w };
}

/** The plain bang-bang move over `t_final` (the API's bang_bang.t_final) from rest at 0 toward
 *  x_target, and then `swing` seconds of the load swinging with the trolley at rest. */
export function bangBangArcs({ x_target, a_max, omega }, t_final, swing = 0) {
  const push = Math.sign(x_target) * a_max;
  const rest = { p: 0, v: 0, q: 0, w: 0 };
  const first = arcFrom(rest, push, 0, t_final / 2, omega);
  const second = arcFrom(endOf(first), -push, t_final / 2, t_final, omega);
  const arcs = [first, second];
  if (swing > 0) arcs.push(arcFrom({ ...endOf(second), v: 0 }, 0, t_final, t_final + swing, omega));
  return arcs;
}

export function endOf(arc) {
  return { p: arc.p_end, v: arc.v_end, q: arc.q_end, w: arc.w_end };
}

/** The amplitude of the free swing from `state`: √(q² + (w/ω)²). */
export function swayAmplitude(state, omega) {
  return Math.hypot(state.q, state.w / omega);
}

/** The state at time t: on its arc, before the first at the first's start, after the last at rest
 *  (the trolley stopped, the load swinging freely from the last arc's end). */
export function stateAt(arcs, omega, t) {
  if (arcs.length === 0) return { p: 0, v: 0, q: 0, w: 0, u: 0 };
  if (t <= arcs[0].t_start) return { ...stateOn(arcs[0], omega, 0), u: arcs[0].u };
  for (const arc of arcs) {
    if (t <= arc.t_end) return { ...stateOn(arc, omega, t - arc.t_start), u: arc.u };
  }
  const last = arcs[arcs.length - 1];
  const free = { ...arcFrom({ ...endOf(last), v: 0 }, 0, last.t_end, t, omega) };
  return { ...stateOn(free, omega, t - last.t_end), u: 0 };
}

/** p(t) ("p") or q(t) ("q") over the arcs, as cubic Bézier columns. */
export function overTime(arcs, omega, which) {
  const s = columns();
  for (const arc of arcs) {
    const at = (t) => {
      const state = stateOn(arc, omega, t - arc.t_start);
      return which === "p" ? [state.p, state.v] : [state.q, state.w];
    };
    const pieces = which === "p" ? 1 : piecesOf(omega, arc.t_end - arc.t_start);
    appendHermite(s, arc.t_start, arc.t_end, at, pieces);
  }
  return s;
}

/** Where the load hangs: the rope of `length` at the angle θ = q/L from below the trolley at p,
 *  as { x, depth } (depth below the rail, m). */
export function loadPosition(p, q, length) {
  const theta = q / length;
  return { x: p + length * Math.sin(theta), depth: length * Math.cos(theta) };
}
