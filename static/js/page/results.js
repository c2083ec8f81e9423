// page/results.js — the results of a double-integrator solution, its legends and its charts'
// descriptions, all read off the solution's arcs (arcs.js readingOf): the page and the embed
// show them through this part. Every element is looked up under the root given at mount and may
// be absent (the embed shows fewer).

import { readingOf } from "../arcs.js";
import { fixed3, quantity, richText, signedControl } from "../format.js";

/** Where the start lies, relative to the switching curve through the target. */
const CASE_TEXT = {
  above_curve: "Above the switching curve",
  below_curve: "Below the switching curve",
  on_curve: "On the switching curve",
  origin: "Already at rest on the target",
};
/** What the profile does, in words. */
const PROFILE_TEXT = {
  rest: "there is nothing to do",
  bang: "one arc at full effort straight into the target, no switch",
  bang_bang: "full effort one way, one switch, full effort the other way",
  bang_coast_bang: "full effort up to the speed limit, coast at it, then full effort the other way (a trapezoid)",
  coast_bang: "coast at the speed limit, then full effort into the target",
};
function profileText(profile) {
  if (PROFILE_TEXT[profile]) return PROFILE_TEXT[profile];
  const braked = /^brake_then_(.*)$/.exec(profile);
  if (braked) return `faster than the speed limit: brake at full effort back to it, then ${profileText(braked[1])}`;
  return profile.replaceAll("_", " ");
}

/** The answer in one short line, for the phone's glance and for screen readers:
 *  "t_final 4.066 s, one switch at 2.366 s". */
export function summaryOf(solution) {
  const times = readingOf(solution.arcs).switches.map((point) => point.t);
  const switches = times.length === 0 ? "no switch"
    : times.length === 1 ? `one switch at ${quantity(times[0], "s")}`
    : `${times.length} switches, at ${times.map(fixed3).join(", ")} s`;
  return `t_final ${quantity(solution.t_final, "s")}, ${switches}`;
}

const KEYS = ["t_final", "t_switch", "first_control", "second_control", "v_switch", "x_switch", "u_max", "switches", "profile", "switch_times"];
// Screen readers hear the summary once the answer has settled, not every step of a drag.
const SETTLED_MS = 500;

export class Results {
  /** `brief`: the case in a few words (the embed), not with the profile's sentence. */
  constructor(root, { brief = false } = {}) {
    this.root = root;
    this.brief = brief;
    this.written = new Map();
    this.summaryTimer = 0;
  }

  $(selector) {
    return this.root.querySelector(selector);
  }

  $$(selector) {
    return [...this.root.querySelectorAll(selector)];
  }

  /** Writes a result; `rich` text gets its symbols typeset (u_max as u with a subscript). */
  set(key, text, none = false, rich = false) {
    const element = this.$(`[data-result="${key}"]`);
    if (!element) return;
    if (this.written.get(key) !== text) {
      this.written.set(key, text);
      if (rich) element.replaceChildren(richText(text));
      else element.textContent = text;
    }
    element.classList.toggle("is-none", none);
  }

  /** Nothing valid has been shown yet: say so, instead of numbers. */
  showNothing(caseText) {
    this.set("case", caseText, false, true);
    for (const key of KEYS) this.set(key, "—", true);
    this.set("glance", "—", true);
    this.$("#case-dot")?.classList.remove("is-minus", "is-plus");
    // The charts draw nothing yet, so their legends have nothing to explain.
    if (!this.brief) for (const legend of this.$$(".legend")) legend.hidden = true;
  }

  show(solution) {
    const reading = readingOf(solution.arcs);
    const { switches } = reading;
    const none = reading.t_switch === null;
    const caseText = CASE_TEXT[solution.case] || solution.case;
    this.set("case", this.brief ? caseText : `${caseText}: ${profileText(solution.profile)}.`, false, true);
    this.set("t_final", quantity(solution.t_final, "s"));
    this.set("t_switch", none ? "no switch" : quantity(reading.t_switch, "s"), none);
    this.set("first_control", reading.first_control !== null ? signedControl(reading.first_control) : "none", reading.first_control === null);
    this.set("second_control", none ? (this.brief ? "none" : "no switch") : signedControl(reading.second_control), none);
    this.set("v_switch", none ? "no switch" : quantity(reading.v_switch, "m/s"), none);
    this.set("x_switch", none ? "no switch" : quantity(reading.x_switch, "m"), none);
    this.set("u_max", quantity(solution.u_max, "m/s²"));
    this.set("switches", String(switches.length));
    this.set("profile", solution.profile.replaceAll("_", "-"));
    this.set("switch_times", switches.length ? switches.map((point) => quantity(point.t, "s")).join(", ") : "no switch", switches.length === 0);
    this.set("glance", summaryOf(solution), false, true);
    this.announce(summaryOf(solution));

    const dot = this.$("#case-dot");
    dot?.classList.toggle("is-minus", reading.first_control !== null && reading.first_control < 0);
    dot?.classList.toggle("is-plus", reading.first_control !== null && reading.first_control > 0);
    if (!this.brief) for (const legend of this.$$(".legend")) legend.hidden = false;
    this.showLegend(solution, reading);
    this.describeCharts(solution, reading);
  }

  announce(text) {
    const box = this.$("#results-summary");
    if (!box) return;
    clearTimeout(this.summaryTimer);
    this.summaryTimer = setTimeout(() => {
      box.textContent = text.replace("t_final", "Minimum time");
    }, SETTLED_MS);
  }

  showLegend(solution, { switches, controls }) {
    // Only what the charts draw: no start marker at the origin, no switch marker or line without
    // a switch, and a control level only if the ideal control takes it.
    const shows = {
      start: solution.case !== "origin",
      switch: switches.length > 0,
      "switch-instant": switches.length > 0,
      "u-minus": controls.some((u) => u < 0),
      "u-plus": controls.some((u) => u > 0),
    };
    for (const item of this.$$("[data-legend]")) item.hidden = !shows[item.dataset.legend];
    // Every switch is marked; the legend says how many there are.
    for (const item of this.$$('[data-legend="switch"] span:last-child')) item.textContent = switches.length > 1 ? `${switches.length} switches` : "switch";
    // The path's arcs are coloured by their control: one entry for each control it takes.
    const arcs = solution.arcs;
    const takes = {
      plus: arcs.find((arc) => arc.u > 0),
      minus: arcs.find((arc) => arc.u < 0),
      coast: arcs.find((arc) => arc.u === 0),
    };
    for (const item of this.$$("[data-arc]")) {
      const arc = takes[item.dataset.arc];
      item.hidden = !arc;
      if (!arc) continue;
      const what = arc.u > 0 ? "pushing" : arc.u < 0 ? "braking" : "coasting at a speed limit";
      item.querySelector("[data-arc-text]").textContent = `path, ${what}: u = ${arc.u === 0 ? "0" : signedControl(arc.u)}`;
    }
    // With an asymmetric bound the lower level is u_min; the target is the origin only at (0, 0).
    const symmetric = solution.u_min === undefined || solution.u_min === null || solution.u_min === -solution.u_max;
    const symbol = (tag, text) => Object.assign(document.createElement(tag), { textContent: text });
    for (const label of this.$$("[data-lower-bound]")) {
      const level = symmetric ? ["−", symbol("var", "u"), symbol("sub", "max")] : [symbol("var", "u"), symbol("sub", "min")];
      label.replaceChildren(symbol("var", "u"), " = ", ...level);
    }
    const name = this.$("[data-target-name]");
    if (name) name.textContent = (solution.x_target ?? 0) === 0 && (solution.v_target ?? 0) === 0 ? "origin" : "target";
  }

  describeCharts(s, { switches }) {
    const target = (s.x_target ?? 0) === 0 && (s.v_target ?? 0) === 0 ? "the origin" : `the target (x = ${fixed3(s.x_target)} m, v = ${fixed3(s.v_target)} m/s)`;
    const start = `Start at x = ${fixed3(s.x0)} m, v = ${fixed3(s.v0)} m/s.`;
    const arcs = s.arcs;
    const control = (u) => (u === 0 ? "u = 0 (coasting)" : `u = ${fixed3(u)} m/s²`);
    let phase;
    if (arcs.length === 0) phase = `The state is already at ${target}; there is no trajectory.`;
    else {
      const steps = arcs.map((arc, i) => {
        const last = i === arcs.length - 1;
        return `${i === 0 ? "First" : "then"} ${control(arc.u)} ${last ? `into ${target}` : `to x = ${fixed3(arc.x_end)} m, v = ${fixed3(arc.v_end)} m/s`}`;
      });
      phase = `${start} ${steps.join("; ")}.`;
    }
    const label = (chart, text) => this.$(`canvas[data-chart="${chart}"]`)?.setAttribute("aria-label", text);
    label("phase", `Phase plane. ${phase}`);
    const switchText = switches.length ? `, switching at ${switches.map((point) => fixed3(point.t)).join(", ")} s` : ", without a switch";
    label("state", `Position and velocity over time: they reach ${target} at ${fixed3(s.t_final)} s${switchText}.`);
    label("control", arcs.length === 0
      ? "Control over time: zero, nothing to do."
      : `Control over time: ${arcs.map((arc) => `${control(arc.u)} until ${fixed3(arc.t_end)} s`).join(", then ")}, then zero.`);
  }
}
