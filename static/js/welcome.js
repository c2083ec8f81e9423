// welcome.js — the welcome's chart (welcome-chart.js): t_final against u_max for the current
// start, from one POST /solve/batch of that start at bounds from a quarter of u_max to four
// times it, eight to a doubling, so that the bound, its double and its quadruple are all asked
// exactly. It is asked once the user lets go of a control (app.js's settled hooks), not on every
// step of a drag, so a slider move still costs one /solve. Part of the front end mapped in the README.
//
// With u_min set, it is scaled with u_max, so the curve is the problem with both bounds scaled.

import { ApiError, LatestOnly, fetchBatch } from "./api.js";
import { mountChart } from "./charts/base.js";
import { fixed3, richText } from "./format.js";
import { ScalingChart } from "./welcome-chart.js";

const PER_DOUBLING = 8;
const DOUBLINGS = 2;
const AT = PER_DOUBLING * DOUBLINGS;

/** A bound as the text says it: 3, 1.5, 0.75. */
const short = (value) => String(Number(value.toPrecision(4))).replace("-", "\u2212");

/** The symbols as a screen reader should say them. */
const spoken = (text) => text.replaceAll("t_final", "the minimum time").replaceAll("u_max", "u max");

export class Welcome {
  #chart;
  #paint;
  #live;
  #key = "";

  constructor(figure) {
    this.figure = figure;
    this.canvas = figure.querySelector("canvas");
    this.text = figure.querySelector("[data-welcome-text]");
    this.#chart = new ScalingChart(this.canvas);
    this.#paint = mountChart(this.#chart);
    this.#live = new LatestOnly((items) => fetchBatch(items), (answer, items) => this.#show(answer, items), (error) => this.#fail(error));
  }

  /** A case as the API is asked it ({ name: text }): ask for its curve, unless it is shown. */
  update(params) {
    const key = JSON.stringify(params);
    if (key === this.#key) return;
    this.#key = key;
    const problem = Object.fromEntries(Object.entries(params).map(([name, value]) => [name, Number(value)]));
    const items = [];
    for (let k = -AT; k <= AT; k += 1) {
      const factor = 2 ** (k / PER_DOUBLING);
      const item = { ...problem, u_max: problem.u_max * factor };
      if ("u_min" in problem) item.u_min = problem.u_min * factor;
      items.push(item);
    }
    this.#live.submit(items);
  }

  #show(answer, items) {
    const solved = new Map();
    for (const result of answer.results) if (result.ok) solved.set(result.index, result.solution.t_final);
    const at = solved.has(AT) ? { u: items[AT].u_max, t: solved.get(AT) } : null;
    if (!at) {
      this.#fail(null);
      return;
    }
    const twice = solved.has(AT + PER_DOUBLING) ? { u: items[AT + PER_DOUBLING].u_max, t: solved.get(AT + PER_DOUBLING) } : null;
    const indices = [...solved.keys()].sort((a, b) => a - b);
    // At rest on the target every time is 0: no marks to label (they would print on each other).
    const marked = at.t > 0;
    this.#chart.setIdeal({ u: indices.map((i) => items[i].u_max), t: indices.map((i) => solved.get(i)), at, twice: marked ? twice : null, marks: marked });
    this.#paint();

    let sentence;
    if (at.t === 0) sentence = "The start is already at rest on the target: t_final is 0 whatever u_max is.";
    else if (!twice) sentence = `At u_max ${short(at.u)} m/s², t_final is ${fixed3(at.t)} s.`;
    else if ("u_min" in items[AT]) {
      // Both bounds are scaled: say so, since the simulator's u_max slider moves u_max alone.
      const lower = (item) => short(item.u_min);
      sentence = `Doubling both bounds (u_max from ${short(at.u)} to ${short(twice.u)} m/s², u_min from ${lower(items[AT])} to ${lower(items[AT + PER_DOUBLING])} m/s²) takes t_final from ${fixed3(at.t)} s to ${fixed3(twice.t)} s: ×${(twice.t / at.t).toFixed(2)}, not ×0.5.`;
    } else {
      sentence = `Doubling u_max from ${short(at.u)} to ${short(twice.u)} m/s² takes t_final from ${fixed3(at.t)} s to ${fixed3(twice.t)} s: ×${(twice.t / at.t).toFixed(2)}, not ×0.5.`;
    }
    this.text.replaceChildren(richText(sentence));
    this.figure.dataset.state = "shown";
    this.canvas.setAttribute("aria-label", `Minimum time against the control bound, from ${short(items[0].u_max)} to ${short(items[items.length - 1].u_max)} m/s², for this start. ${spoken(sentence)}`);
  }

  #fail(error) {
    this.#key = "";
    const detail = error instanceof ApiError ? error.detail : "this case has no answer.";
    this.text.textContent = `The chart could not be drawn: ${detail}`;
    this.figure.dataset.state = "failed";
  }
}
