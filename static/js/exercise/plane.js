// exercise/plane.js — the double integrator's problem on the phase plane, before the check: the
// start and the target (and the velocity limits, when the problem has them), and no path, no
// switching curve and no shading, so that nothing on it gives the answer away. The student's
// switch point, typed or clicked, is drawn as a switch marker. After the check the same charts
// play the solution (solution.js).
//
// The plane's view is held (PhasePlaneChart's held view) on the parameter table's slider ranges
// of x0 and v0, widened to the start, the target and the student's point, so that there is room
// to click where the switch may be. Nothing here computes dynamics.

import { extent, pad } from "../charts/scale.js";
import { parseNumber } from "./answers.js";

/** The data value at pixel `pixel` of a linear scale (charts/scale.js `scale`). */
export function invert(map, pixel) {
  const [d0, d1] = map.domain;
  const [r0, r1] = map.range;
  return d0 + ((pixel - r0) * (d1 - d0)) / (r1 - r0);
}

/** `value` rounded to the smallest decade at least `perPixel` wide, as text a box takes. */
export function roundedText(value, perPixel) {
  const step = 10 ** Math.ceil(Math.log10(Math.abs(perPixel) || 1e-12));
  const text = String(Number((Math.round(value / step) * step).toPrecision(12)));
  return text === "-0" ? "0" : text;
}

/** The problem's start, target, control bounds and velocity limits, from its params and the
 *  solve operation's table `spec` (for the defaults of what the params leave out). */
export function problemGeometry(params, spec) {
  const value = (name) => params[name] ?? spec[name]?.default ?? null;
  const limits = params.v_max !== undefined && params.v_max !== null ? [value("v_min") ?? -params.v_max, params.v_max] : null;
  return {
    start: [params.x0, params.v0],
    target: [value("x_target") ?? 0, value("v_target") ?? 0],
    controls: [value("u_min") ?? -params.u_max, params.u_max],
    limits,
  };
}

/** What the charts draw of a problem: the start alone as the path (no arcs), no curve, and the
 *  student's point `guess` ({ x, v } or null) as a switch marker. */
export function problemIdeal(geometry, guess) {
  const [x, v] = geometry.start;
  return {
    path: { t: [0], x: [x], v: [v], u: [] },
    curve: null,
    start: geometry.start,
    target: geometry.target,
    switches: guess ? [{ t: 0, x: guess.x, v: guess.v }] : [],
    controls: geometry.controls,
    limits: geometry.limits,
    t_final: 0,
  };
}

/** The view { x, v } that holds the sliders' box of x0 and v0, the start, the target and `guess`. */
export function problemView(geometry, spec, guess) {
  const box = (name) => (spec[name]?.slider ? [spec[name].slider.min, spec[name].slider.max] : []);
  const points = [geometry.start, geometry.target, ...(guess ? [[guess.x, guess.v]] : [])];
  const limits = geometry.limits || [];
  return {
    x: pad(extent([box("x0"), points.map((p) => p[0])]), 0.05),
    v: pad(extent([box("v0"), points.map((p) => p[1]), limits]), 0.08),
  };
}

/**
 * Shows the problem on `charts` (a ChartSet) and, when `inputs` ({ x, v } boxes of the switch
 * point) are given, lets a click on the plane fill them; typing in them moves the marker.
 */
export function showProblemPlane(charts, geometry, spec, inputs) {
  const phase = charts.phaseCharts[0];
  const guessOf = () => {
    if (!inputs) return null;
    const [x, v] = [parseNumber(inputs.x.value), parseNumber(inputs.v.value)];
    return x !== null && v !== null ? { x, v } : null;
  };
  const draw = () => {
    const guess = guessOf();
    phase.frozenView = problemView(geometry, spec, guess);
    phase.firmView = true;
    charts.setIdeal(problemIdeal(geometry, guess));
  };
  draw();
  if (!inputs) return () => {};
  const onClick = (event) => {
    if (!phase.sx) return;
    const rect = phase.canvas.getBoundingClientRect();
    const [px, py] = [event.clientX - rect.left, event.clientY - rect.top];
    const f = phase.frame();
    if (px < f.left || px > f.right || py < f.top || py > f.bottom) return;
    const perX = Math.abs(invert(phase.sx, px + 1) - invert(phase.sx, px));
    const perV = Math.abs(invert(phase.sy, py + 1) - invert(phase.sy, py));
    inputs.x.value = roundedText(invert(phase.sx, px), perX);
    inputs.v.value = roundedText(invert(phase.sy, py), perV);
    for (const box of [inputs.x, inputs.v]) box.dispatchEvent(new Event("input", { bubbles: true }));
  };
  phase.canvas.addEventListener("click", onClick);
  inputs.x.addEventListener("input", draw);
  inputs.v.addEventListener("input", draw);
  return () => {
    phase.canvas.removeEventListener("click", onClick);
    inputs.x.removeEventListener("input", draw);
    inputs.v.removeEventListener("input", draw);
  };
}
