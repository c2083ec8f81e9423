// compare.js — the "Other criteria" panel: the case's move given a chosen duration T, from its
// minimum time to three times it, done three ways by GET /compare: the time-optimal schedule
// (bang-bang, then rest), the least fuel ∫|u| dt (bang-off-bang) and the least energy ∫u² dt
// (u linear in t, clipped at the bounds), and the least jerk ∫u'² dt (the smooth quintic, where
// its peak fits the bounds; otherwise the API's least duration at which it does). A chart of
// their u(t) (compare-chart.js, drawn from the arcs; the quintic from its samples), a table of
// their arrival, fuel, energy and peak |u|, and a sentence that puts this case's numbers into
// words. Part of the front end mapped in the README.
//
// The panel is off by default and asks nothing while off; on, it asks once per answer of the
// case (LatestOnly: one in flight, the newest next). The duration is kept as a multiple of the
// minimum time, so a new start keeps its place on the slider.

import { ApiError, LatestOnly, fetchComparison } from "./api.js";
import { mountChart } from "./charts/base.js";
import { ControlsChart, schedulePath } from "./compare-chart.js";
import { fixed3, quantity, richText } from "./format.js";

/** The schedules, in the table's order, with their names and their lines on the chart. */
const SCHEDULES = [
  { key: "time_optimal", name: "Least time (bang-bang)", colour: "c-curve", dash: [], width: 3 },
  { key: "min_fuel", name: "Least fuel (bang-off-bang)", colour: "c-plus", dash: [9, 5], width: 2.75 },
  { key: "min_energy", name: "Least energy", colour: "c-v", dash: [1, 5], width: 3.5 },
  { key: "min_jerk", name: "Least jerk (smooth)", colour: "c-minus", dash: [12, 4, 2, 4], width: 2.5 },
];
/** What the table shows of each schedule, with the unit. */
const COLUMNS = [
  ["t_final", "s"],
  ["fuel", "m/s"],
  ["energy", "m²/s³"],
  ["peak_u", "m/s²"],
];
/** The duration's place between the minimum time and three times it, at first. */
const FIRST_FACTOR = 1.5;
const MAX_FACTOR = 3;
/** The slider's steps between the minimum time and three times it. */
const STEPS = 200;
/** Samples of each schedule: the quintic's u is drawn from them (the others from their arcs). */
const SAMPLES = 81;

/** The address's parameter: compare=F, the panel on at F times the minimum time. */
const ADDRESS_PARAM = "compare";

/**
 * What of the case /compare does not take, in words, or "" if it takes it all: a speed limit
 * (v_max, v_min), or an arrival velocity (v_target other than 0).
 */
function unsupportedBy(params) {
  const set = (name) => name in params && String(params[name]).trim() !== "";
  if (set("v_max") || set("v_min")) return "a speed limit (v_max)";
  if (set("v_target") && Number(params.v_target) !== 0) return "an arrival velocity (v_target ≠ 0)";
  return "";
}

const percent = (part, whole) => `${Math.round((100 * part) / whole)} %`;

export class Compare {
  #live;
  #chart;
  #paint;
  #on = false;
  #solution = null;
  #params = null;
  #factor = FIRST_FACTOR;
  #blocked = false;

  /**
   * @param {Element} panel  the panel's section
   * @param {function} onAddress  called when what the address should hold has changed
   */
  constructor(panel, onAddress = () => {}) {
    const $ = (selector) => panel.querySelector(selector);
    this.toggle = $("#compare-toggle");
    this.body = $("#compare-body");
    this.intro = $("#compare-intro");
    this.slider = $('input[name="duration"]');
    this.durationText = $("#duration-text");
    this.status = $("#compare-status");
    this.table = $("#compare-table");
    this.sentence = $("[data-compare-text]");
    this.canvas = $('canvas[data-chart="compare"]');
    this.#chart = new ControlsChart(this.canvas);
    this.#paint = mountChart(this.#chart);
    this.#live = new LatestOnly(fetchComparison, (answer) => this.#show(answer), (error) => this.#fail(error));
    this.toggle.addEventListener("change", () => {
      this.#setOn(this.toggle.checked);
      onAddress();
    });
    this.slider.addEventListener("input", () => {
      const t = this.#solution?.t_final;
      if (!(t > 0)) return;
      this.#factor = Math.min(MAX_FACTOR, Math.max(1, Number(this.slider.value) / t));
      this.#request();
      onAddress();
    });
  }

  /**
   * Restores the panel from the address: compare=F turns it on with the duration at F times
   * the minimum time (1 to 3; any other value, or none, keeps the first place, 1.5).
   */
  readAddress(search) {
    const value = search.get(ADDRESS_PARAM);
    if (value === null) return;
    const factor = Number(value);
    if (value.trim() !== "" && factor >= 1 && factor <= MAX_FACTOR) this.#factor = factor;
    this.#setOn(true);
  }

  /** What the address bar should hold for the panel: compare=F while it is on. */
  addressEntries() {
    return this.#on ? [[ADDRESS_PARAM, String(Number(this.#factor.toFixed(3)))]] : [];
  }

  /** The case on screen: its /solve answer and the parameters it was asked with. */
  setSolution(solution, params) {
    this.#solution = solution;
    this.#params = params;
    if (this.#on) this.#request();
  }

  #setOn(on) {
    this.#on = on;
    this.toggle.checked = on;
    this.body.hidden = !on;
    this.intro.hidden = on;
    if (on) this.#request();
  }

  #request() {
    const solution = this.#solution;
    if (!solution || !this.#params) return;
    const unsupported = unsupportedBy(this.#params);
    if (unsupported) {
      this.#unavailable(`The other criteria are compared for an arrival at rest with no speed limit; this case has ${unsupported}. Take it out under Options to compare the four.`);
      return;
    }
    this.#blocked = false;
    const t = solution.t_final;
    if (!(t > 0)) {
      this.#fail(null, "The start is already at rest on the target: there is no move to compare.");
      return;
    }
    // The minimum itself is sent as it is, not as 1 × it recomputed.
    const duration = this.#factor === 1 ? t : t * this.#factor;
    this.slider.min = String(t);
    this.slider.max = String(t * MAX_FACTOR);
    this.slider.step = String((t * (MAX_FACTOR - 1)) / STEPS);
    this.slider.value = String(duration);
    this.#showDuration(duration, t);
    this.#live.submit({ ...this.#params, duration, samples: SAMPLES });
  }

  #showDuration(duration, t) {
    const text = `T = ${quantity(duration, "s")}, ${(duration / t).toFixed(2)} × the minimum time`;
    this.durationText.textContent = text;
    this.slider.setAttribute("aria-valuetext", text);
  }

  #show(answer) {
    // An answer for an earlier case that arrives after one /compare does not take is dropped.
    if (!this.#on || this.#blocked) return;
    this.status.textContent = "";
    this.body.classList.remove("is-stale", "is-unavailable");
    this.#showDuration(answer.duration, answer.t_min);
    const schedules = SCHEDULES.map((s) => ({ ...s, ...answer.schedules[s.key] }));
    this.#chart.setIdeal({
      duration: answer.duration,
      bounds: [answer.u_min, answer.u_max],
      series: schedules
        .filter((s) => s.arcs || s.u)
        .map((s) => ({ ...(s.arcs ? schedulePath(s.arcs) : { t: s.t, u: s.u }), colour: s.colour, dash: s.dash, width: s.width })),
    });
    this.#paint();
    this.#fillTable(schedules);
    this.#explain(answer, Object.fromEntries(schedules.map((s) => [s.key, s])));
  }

  #fillTable(schedules) {
    const labels = [...this.table.tHead.rows[0].cells].slice(1).map((cell) => cell.textContent.replace(/\s+/g, " ").trim());
    const least = Object.fromEntries(
      COLUMNS.map(([key]) => [key, Math.min(...schedules.map((s) => s[key]).filter((value) => Number.isFinite(value)))]),
    );
    const rows = schedules.map((s) => {
      const row = document.createElement("tr");
      row.dataset.schedule = s.key;
      const head = document.createElement("th");
      head.scope = "row";
      const swatch = document.createElement("span");
      swatch.className = `swatch swatch-line swatch-${s.key.replaceAll("_", "-")}`;
      swatch.setAttribute("aria-hidden", "true");
      head.append(swatch, ` ${s.name}`);
      row.append(head);
      if (!Number.isFinite(s.peak_u)) {
        // The quintic leaves the bounds at this duration: the reason, and where it fits.
        const cell = document.createElement("td");
        cell.colSpan = COLUMNS.length;
        cell.className = "compare-reason";
        cell.dataset.value = "least_duration";
        cell.dataset.label = "Within the bounds";
        cell.title = s.method;
        cell.textContent = Number.isFinite(s.least_duration)
          ? `Its peak |u| leaves the bounds at this T; the least duration at which it fits is ${quantity(s.least_duration, "s")}`
          : "Its peak |u| leaves the bounds at this T";
        row.append(cell);
        return row;
      }
      for (const [index, [key, unit]] of COLUMNS.entries()) {
        const cell = document.createElement("td");
        cell.dataset.value = key;
        cell.dataset.label = labels[index];
        cell.textContent = quantity(s[key], unit);
        // The least of the four (equal to three decimals counts as equal).
        if (fixed3(s[key]) === fixed3(least[key])) cell.classList.add("is-least");
        row.append(cell);
      }
      return row;
    });
    this.table.tBodies[0].replaceChildren(...rows);
  }

  /** This case's numbers, in words. */
  #explain(answer, s) {
    const fast = s.time_optimal;
    const fuel = s.min_fuel;
    const energy = s.min_energy;
    const smooth = s.min_jerk;
    const T = quantity(answer.duration, "s");
    if (answer.duration === answer.t_min || fixed3(answer.duration) === fixed3(answer.t_min)) {
      this.sentence.replaceChildren(richText(`With no time to spare (T = ${T}, the minimum), all three are the same bang-bang push: fuel ${quantity(fast.fuel, "m/s")}, energy ${quantity(fast.energy, "m²/s³")}. Give the move more time and they part.`));
      return;
    }
    const coast = fuel.arcs.filter((arc) => arc.u_start === 0 && arc.u_end === 0 && arc.t_end < fuel.t_final).reduce((sum, arc) => sum + arc.t_end - arc.t_start, 0);
    const parts = [
      `Given T = ${T} instead of the minimum ${quantity(answer.t_min, "s")}, bang-bang still arrives at ${quantity(fast.t_final, "s")} and waits, having spent fuel ${quantity(fast.fuel, "m/s")} and energy ${quantity(fast.energy, "m²/s³")}.`,
      coast > 0
        ? `The least-fuel schedule pushes just as hard but coasts for ${quantity(coast, "s")} in between, arriving at T on ${percent(fuel.fuel, fast.fuel)} of that fuel.`
        : `The least-fuel schedule arrives at T on ${percent(fuel.fuel, fast.fuel)} of that fuel.`,
      `The least-energy schedule never jumps: it needs ${percent(energy.energy, fast.energy)} of the energy, and its push peaks at ${quantity(energy.peak_u, "m/s²")} of the ${quantity(answer.u_max, "m/s²")} allowed${energy.peak_u < answer.u_max ? ", so it is not bang-bang at all" : ", held at the bound only where its straight line would pass it"}.`,
      Number.isFinite(smooth.jerk_cost)
        ? `The least-jerk schedule starts and ends with no push at all and changes it smoothly (∫u′² dt = ${quantity(smooth.jerk_cost, "m²/s⁵")}), peaking at ${quantity(smooth.peak_u, "m/s²")}.`
        : Number.isFinite(smooth.least_duration)
          ? `The least-jerk schedule would push past the bounds in this time; it fits in ${quantity(smooth.least_duration, "s")}.`
          : "The least-jerk schedule would push past the bounds in this time.",
    ];
    this.sentence.replaceChildren(richText(parts.join(" ")));
  }

  /** A case /compare does not take: say why in the panel, and show no stale chart or table. */
  #unavailable(text) {
    this.#blocked = true;
    this.body.classList.add("is-unavailable");
    this.status.textContent = text;
  }

  #fail(error, text) {
    this.body.classList.remove("is-unavailable");
    this.body.classList.add("is-stale");
    const detail = text ?? (error instanceof ApiError ? error.detail : "The comparison could not be computed.");
    this.status.textContent = text ? detail : `No comparison for this case: ${detail}`;
  }
}
