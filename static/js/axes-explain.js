// axes-explain.js — the many-axes page's sentence on its case: why arriving together is slower
// than the fastest axis alone (and, with blocked spans, than the slowest), and why the path
// curves or what the straight one costs. Every number is one of the API's answers (the three
// synchronizations' /axes/trajectory solutions); the page only compares them. Pure (no DOM).

import { quantity } from "./format.js";

/** Two times closer than this (relative) are the same time, as the API rounds them. */
const SAME = 1e-9;

const same = (a, b) => Math.abs(a - b) <= SAME * Math.max(1, Math.abs(a), Math.abs(b));
const seconds = (value) => quantity(value, "s");
const spans = (blocked) => blocked.map(([from, to]) => `${seconds(from).replace(" s", "")} to ${seconds(to)}`).join(", ");

/** What "time" did: each axis's own least time against the common one. */
function timeSentence(time) {
  const mins = time.axes.map((axis) => axis.t_min);
  const slowest = Math.max(...mins);
  const alone = mins.map((t, k) => `axis ${k + 1} ${seconds(t)}`).join(", ");
  const limiting = time.limiting_axis;
  if (!same(time.t_final, slowest)) {
    const blocked = time.axes.map((axis, k) => (axis.blocked.length ? `axis ${k + 1} cannot arrive from ${spans(axis.blocked)}` : "")).filter(Boolean);
    return `Alone, each axis would be done in its least time (${alone}). Together they take ${seconds(time.t_final)}, longer than even the slowest axis alone: ${blocked.join("; ")}, so the move waits for the first time at which every axis can arrive. Axis ${limiting} sets it.`;
  }
  if (mins.every((t) => same(t, slowest))) {
    return `Alone, both axes need the same time, ${seconds(slowest)}: both go bang-bang, and arriving together costs nothing.`;
  }
  const slowed = mins.map((t, k) => (same(t, slowest) ? "" : `axis ${k + 1} from ${seconds(t)}`)).filter(Boolean).join(" and ");
  return `Alone, each axis would be done in its least time (${alone}). To arrive together, the move takes the slowest one's, ${seconds(time.t_final)}, set by axis ${limiting}: ${slowed} is slowed down to match, so it no longer goes bang-bang, and the path curves because the axes do not keep in step.`;
}

/** What "phase" did: the straight path's cost against "time", or why there is none. */
function phaseSentence(time, phase) {
  if (phase.synchronization !== "phase") {
    return `No straight path here: ${phase.reason ?? "the start and target do not allow one"}; phase synchronization falls back to time.`;
  }
  if (same(phase.t_final, time.t_final)) {
    return `The straight path (phase) costs nothing here: it also takes ${seconds(phase.t_final)}.`;
  }
  return `The straight path (phase) takes ${seconds(phase.t_final)}, ${seconds(phase.t_final - time.t_final)} more: on a straight line every axis follows the same profile scaled, so at each instant the tightest of the axes' limits, scaled to the line, sets the pace for all.`;
}

/** The sentence for the solutions of time and phase synchronization. */
export function explain(time, phase) {
  return `${timeSentence(time)} ${phaseSentence(time, phase)}`;
}
