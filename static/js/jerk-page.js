// jerk-page.js — the page's jerk model (?model=jerk): the triple integrator x‴ = j, |j| ≤ j_max,
// with optional a_max and v_max, from /jerk/solve; and beside it the double integrator's
// bang-bang answer for the same move from /solve, so the price of smoothness is in seconds.
//
// js/boot.js calls mount(document) with ?model=jerk in the address (index.html offers the
// switch): it takes the simulator's place (app.js leaves the page to it) and owns the address
// bar. Like app.js it computes no control: every number comes from an API answer.

import { LatestOnly, fetchModel, fetchSolution } from "./api.js";
import { fixed3, quantity, richText } from "./format.js";
import { mountChart } from "./charts/base.js";
import { CurveChart } from "./charts/curve.js";
import { spanOf, stepSegments } from "./charts/segments.js";
import { accelerationSegments, jerkSegments, phaseSegments, positionSegments, velocitySegments } from "./jerk-arcs.js";
import { Downloads } from "./page/downloads.js";
import { GLANCE_HTML, glanceLine, mountGlance } from "./page/glance.js";
import { mountModelExamples } from "./page/model-examples.js";
import { ModelForm, fieldsHtml } from "./page/model-form.js";
import { pointLinks, writeSwitch } from "./page/models.js";
import { SwitchingPanel } from "./page/switching.js";
import { OPERATIONS } from "/js/spec.js";

const SPEC = OPERATIONS["jerk/solve"];
/** The "Why bang-bang?" panel's reading of this model: its control and what σ's shape implies. */
const SWITCHING = {
  key: "jerk",
  control: "j",
  controlTitle: "j (m/s³)",
  shape: "For the jerk-limited model σ = λ_a is quadratic in time: a parabola crosses zero at most twice, so the jerk switches at most twice.",
};
/** The fields, in the order shown; the start and the bound move with a slider beside the box,
 *  as the double integrator's do, and the options may be left empty. */
const OPTION = { slider: false, optional: true };
const FIELDS = [
  ["x0", "Start position <var>x</var><sub>0</sub>"],
  ["v0", "Start velocity <var>v</var><sub>0</sub>"],
  ["a0", "Start acceleration <var>a</var><sub>0</sub>", { optional: true }],
  ["j_max", "Jerk bound <var>j</var><sub>max</sub>"],
  ["x_target", "Target position <var>x</var><sub>target</sub>", OPTION],
  ["a_max", "Acceleration limit <var>a</var><sub>max</sub>", OPTION],
  ["v_max", "Velocity limit <var>v</var><sub>max</sub>", OPTION],
];
const NAMES = FIELDS.map(([name]) => name);
const OPTIONAL = FIELDS.filter(([, , options]) => options?.optional).map(([name]) => name);

const isJerkModel = () => new URLSearchParams(window.location.search).get("model") === "jerk";

/** The server's figure of each chart that has one (position and velocity share `motion`). */
const FIGURES = { acceleration: "acceleration", jerk: "control", position: "motion", velocity: "motion", phase: "phase", compare: "compare" };

/** A chart's panel; `legend`, HTML under its canvas (the comparison's two lines). */
function chartHtml(name, title, caption, legend = "") {
  return `<figure class="panel jerk-chart">
      <figcaption><span class="jerk-chart-title">${title}</span> <span class="jerk-chart-sub">${caption}</span></figcaption>
      <div class="jerk-canvas-box"><canvas data-chart="${name}" role="img" aria-label="${title}"></canvas></div>
      ${legend}
      ${FIGURES[name] ? `<div class="downloads-slot" data-downloads="${name}"></div>` : ""}
    </figure>`;
}

const COMPARE_LEGEND = `<ul class="jerk-legend" aria-label="Legend of the comparison">
        <li><span class="jerk-swatch jerk-swatch-scurve"></span> S-curve acceleration a(t)</li>
        <li><span class="jerk-swatch jerk-swatch-bang"></span> double integrator, bang-bang u(t) with u<sub>max</sub> = the same acceleration limit</li>
      </ul>`;

const SECTION_HTML = `
  <h2 id="jerk-title">Jerk-limited motion: the S-curve</h2>
  <div class="jerk-grid">
    <form class="panel jerk-controls" id="jerk-controls" novalidate aria-labelledby="jerk-controls-title">
      ${GLANCE_HTML}
      <h3 class="panel-title" id="jerk-controls-title">Start, target and limits</h3>
      ${fieldsHtml("jerk", SPEC, FIELDS)}
      <p class="status" id="jerk-status" role="status"></p>
    </form>
    <div class="jerk-main">
      <section class="panel jerk-results" aria-labelledby="jerk-results-title">
        <h3 class="panel-title" id="jerk-results-title">The fastest S-curve</h3>
        <dl class="result-grid" aria-live="polite">
          <div class="result result-primary"><dt>Time to rest at the target</dt><dd data-result="t_final">…</dd></div>
          <div class="result"><dt>Bang-bang, same move</dt><dd data-result="bang_bang_t_final">…</dd></div>
          <div class="result"><dt>Price of smoothness</dt><dd data-result="price">…</dd></div>
          <div class="result"><dt>Jerk switches</dt><dd data-result="switches">…</dd></div>
          <div class="result result-wide"><dt>Jerk of each piece</dt><dd data-result="profile">…</dd></div>
        </dl>
        <p class="jerk-compare-note" id="jerk-compare-note"></p>
      </section>
      <div class="jerk-charts">
        ${chartHtml("acceleration", "Acceleration a(t)", "m/s² over s; straight on each piece")}
        ${chartHtml("jerk", "Jerk j(t)", "m/s³ over s: the control, switched")}
        ${chartHtml("position", "Position x(t)", "m over s; cubic on each piece")}
        ${chartHtml("velocity", "Velocity v(t)", "m/s over s")}
        ${chartHtml("phase", "Phase view (v, a)", "acceleration up, velocity across; dots are the switches")}
        ${chartHtml("compare", "The price of smoothness", "acceleration over time: bang-bang (steps) against the S-curve", COMPARE_LEGEND)}
      </div>
      <section class="panel share" aria-labelledby="jerk-share-title">
        <h3 class="panel-title" id="jerk-share-title">Share the figure</h3>
        <p class="panel-intro">The phase view as an image that follows its numbers: paste a line into a page, a README or a notebook.</p>
        <div class="share-snippets" data-share></div>
      </section>
    </div>
  </div>
  <p class="jerk-lede">Here the push cannot jump: the jerk <var>j</var> = <var>x</var>‴, the rate at which the acceleration changes, is bounded by <var>j</var><sub>max</sub>, and optionally |<var>a</var>| ≤ <var>a</var><sub>max</sub> and |<var>v</var>| ≤ <var>v</var><sub>max</sub>. The fastest move to rest at the target is an S-curve of constant-jerk pieces.</p>
  <section class="panel jerk-why" aria-labelledby="jerk-why-title">
    <h3 class="panel-title" id="jerk-why-title">Why one more derivative means one more switch</h3>
    <p>For a chain of <var>n</var> integrators driven by a bounded input, the time-optimal input is always at one bound or the other, and which one is decided by the sign of a single function of time. That function comes from the costate of the chain, and for <var>n</var> integrators it is a polynomial in <var>t</var> of degree <var>n</var> − 1. A polynomial of degree <var>n</var> − 1 changes sign at most <var>n</var> − 1 times, so the input switches at most <var>n</var> − 1 times.</p>
    <p>The double integrator (<var>n</var> = 2) has a straight line for that function: one switch, push then brake. The triple integrator (<var>n</var> = 3) has a parabola: two switches, so the jerk goes +, −, + (or the mirror image). Intuitively, each switch undoes one more derivative: the last one stops the acceleration, the one before it the velocity. Limits on <var>a</var> and <var>v</var> add pieces where the jerk is zero while a limit holds, which is why the elevator's S-curve has up to seven pieces and six switches.</p>
    <p>The price is time. Acceleration can no longer jump to its limit, so from a start with no acceleration the S-curve takes longer than bang-bang with the same acceleration limit; the difference is shown above, and it shrinks as <var>j</var><sub>max</sub> grows.</p>
  </section>`;

/** The model switch (in index.html, for the double integrator) turned round for this model. */
function turnSwitch(root) {
  writeSwitch(root, "jerk");
  pointLinks(root, "jerk", "S-curve");
}

class JerkPage {
  constructor(section) {
    this.section = section;
    this.canvases = Object.fromEntries([...section.querySelectorAll("canvas[data-chart]:not([data-chart=glance])")].map((c) => [c.dataset.chart, c]));
    this.solution = null;
    this.bangBang = null;
    this.downloads = new Downloads(section, {
      charts: Object.entries(FIGURES).map(([name, figure]) => [section.querySelector(`[data-downloads="${name}"]`), figure, section.querySelector(`canvas[data-chart="${name}"]`).getAttribute("aria-label")]),
      share: section.querySelector("[data-share]"),
      base: "/jerk",
      file: "bangbang-jerk",
    });
    this.switching = new SwitchingPanel(document, SWITCHING, () => this.form.writeAddress());
    this.live = new LatestOnly(
      (params) => this.fetchBoth(params),
      (answer, params) => this.show(answer, params),
      (error) => this.form.showError(error),
    );
    this.form = new ModelForm(section, {
      model: "jerk",
      spec: SPEC,
      names: NAMES,
      optional: OPTIONAL,
      noun: "move",
      submit: (params) => this.live.submit(params),
      entries: () => this.switching.addressEntries(),
    });
    // Repainted on a new answer, size or colour scheme only: the idle page asks for no frames.
    this.charts = Object.fromEntries(Object.entries(this.canvases).map(([name, canvas]) => {
      const chart = new CurveChart(canvas);
      return [name, { chart, paint: mountChart(chart) }];
    }));
    this.glance = mountGlance(section, CurveChart);
    this.form.request();
  }

  /** The S-curve, then the double integrator for the same move with u_max = the S-curve's
   *  acceleration limit (its peak |a| when no a_max is given). */
  async fetchBoth(params) {
    const body = await fetchModel("jerk", "solve", params);
    const peak = body.arcs.reduce((m, arc) => Math.max(m, Math.abs(arc.a_start), Math.abs(arc.a_end)), 0);
    const uMax = params.a_max ?? (peak > 0 ? String(peak) : null);
    let bangBang = null;
    if (uMax !== null) {
      const di = { x0: params.x0, v0: params.v0, u_max: uMax };
      if (params.x_target !== undefined) di.x_target = params.x_target;
      if (params.v_max !== undefined) Object.assign(di, { v_max: params.v_max, v_min: `-${params.v_max}` });
      bangBang = await fetchSolution(di).catch(() => null);
    }
    return { solution: body, bangBang, uMax };
  }

  show({ solution, bangBang, uMax }, params) {
    this.solution = solution;
    this.bangBang = bangBang;
    const set = (key, text) => {
      this.section.querySelector(`[data-result="${key}"]`).textContent = text;
    };
    set("t_final", quantity(solution.t_final, "s"));
    set("switches", String(solution.switches));
    set("profile", solution.profile === "rest" ? "at rest: nothing to do" : [...solution.profile].map((c) => (c === "-" ? "\u2212" : c)).join(" "));
    const note = this.section.querySelector("#jerk-compare-note");
    if (bangBang) {
      set("bang_bang_t_final", quantity(bangBang.t_final, "s"));
      const price = solution.t_final - bangBang.t_final;
      set("price", `${price >= 0 ? "+" : ""}${fixed3(price)} s`);
      const start = Number(params.a0 ?? 0) !== 0 ? " The double integrator has no acceleration state: it starts from the same x0 and v0." : "";
      note.replaceChildren(richText(`Bang-bang with u_max = ${fixed3(Number(uMax))} m/s² (${params.a_max ? "the acceleration limit" : "the S-curve's peak acceleration, as no a_max is set"}) ${params.v_max ? "and the same v_max " : ""}switches ${bangBang.switches} time${bangBang.switches === 1 ? "" : "s"}; the S-curve ${solution.switches}.${start}`));
    } else {
      set("bang_bang_t_final", "—");
      set("price", "—");
      note.textContent = "No bang-bang comparison for this move.";
    }
    this.form.shown(params);
    this.downloads.update(params, "Phase view (v, a)");
    this.switching.setCase(params);
    this.draw();
  }

  /** Each chart takes columns and options; colours are palette keys. */
  draw() {
    const solution = this.solution;
    if (!solution) return;
    const arcs = solution.arcs;
    const tEnd = Math.max(solution.t_final, this.bangBang?.t_final ?? 0, 1e-9);
    const time = { domain: [0, tEnd * 1.02], title: "t (s)" };
    const atRest = arcs.length === 0;
    const restAt = (value) => ({ x0: [0], y0: [value], c1x: [tEnd / 3], c1y: [value], c2x: [(2 * tEnd) / 3], c2y: [value], x1: [tEnd], y1: [value] });
    const options = {};
    const overTime = {
      position: [atRest ? restAt(solution.x0) : positionSegments(arcs), "c-x", "x (m)", [solution.x_target]],
      velocity: [atRest ? restAt(0) : velocitySegments(arcs), "c-v", "v (m/s)", [0]],
      acceleration: [atRest ? restAt(0) : accelerationSegments(arcs), "c-plus", "a (m/s²)", [0]],
      jerk: [atRest ? restAt(0) : jerkSegments(arcs), "c-minus", "j (m/s³)", [0, solution.j_max, -solution.j_max]],
    };
    for (const [name, [segments, colour, title, extra]] of Object.entries(overTime)) {
      options[name] = { series: [{ segments, colour }], x: time, y: { domain: spanOf([segments], "y", extra), title } };
    }
    // The jerk's axis reads off its bound.
    options.jerk.y.marks = [solution.j_max, -solution.j_max];
    // The phase view: the path through (v, a), its switches and its end at rest.
    const phase = phaseSegments(arcs);
    const points = arcs.slice(1).map((arc) => ({ x: arc.v_start, y: arc.a_start, fill: "c-curve", r: 4 }));
    points.push({ x: solution.v0, y: solution.a0, ring: "c-curve", fill: "chart-bg", r: 5 });
    points.push({ x: 0, y: 0, fill: "c-curve", ring: "c-marker-ring", r: 5 });
    options.phase = {
      series: [{ segments: phase, colour: "c-plus" }],
      points,
      x: { domain: spanOf([phase], "x", [0, solution.v0]), title: "v (m/s)" },
      y: { domain: spanOf([phase], "y", [0, solution.a0]), title: "a (m/s²)" },
    };
    // The side-by-side: bang-bang's steps against the S-curve's ramps, on one time axis.
    const series = [{ segments: atRest ? restAt(0) : accelerationSegments(arcs), colour: "c-plus" }];
    if (this.bangBang && this.bangBang.arcs.length > 0) series.unshift({ segments: stepSegments(this.bangBang.arcs), colour: "c-minus", width: 2, dash: [6, 4] });
    options.compare = { series, x: time, y: { domain: spanOf(series.map((s) => s.segments), "y", [0]), title: "a, u (m/s²)" } };
    this.glance.show(glanceLine(solution.t_final, solution.switches), options.position);
    for (const [name, { chart, paint }] of Object.entries(this.charts)) {
      if (!options[name]) continue;
      chart.setIdeal(options[name]);
      paint();
    }
    const root = document.documentElement;
    root.dataset.renderCount = String(Number(root.dataset.renderCount || 0) + 1);
  }
}

/** Composes the jerk model in the simulator's place (only with ?model=jerk in the address). */
export function mount(root) {
  if (!isJerkModel()) return;
  turnSwitch(root);
  root.documentElement.dataset.model = "jerk";
  root.title = "Jerk-limited motion: the S-curve · bangbang";
  const section = document.createElement("section");
  section.id = "jerk";
  section.className = "jerk wrap";
  section.setAttribute("aria-labelledby", "jerk-title");
  section.innerHTML = SECTION_HTML;
  // The simulator is the double integrator's; in the jerk model this section takes its place.
  const simulator = root.querySelector("#simulator");
  if (simulator) simulator.replaceWith(section);
  else root.querySelector("main")?.prepend(section);
  const page = new JerkPage(section);
  mountModelExamples(root, "jerk", section, (values) => page.form.load(values));
  // "How to use this page" describes the double integrator's simulator: say this model's.
  const steps = root.querySelector("#how-to .steps");
  if (steps) steps.innerHTML = HOW_TO_HTML;
}

/** The steps of "How to use this page" for this model. */
const HOW_TO_HTML = `
  <li><strong>Set the start.</strong> Type <var>x</var><sub>0</sub> (position, m), <var>v</var><sub>0</sub> (velocity, m/s) and, if the move starts while already accelerating, <var>a</var><sub>0</sub> (m/s²; empty for 0). The target is at rest at <var>x</var><sub>target</sub> (empty for 0).</li>
  <li><strong>Set the bounds.</strong> <var>j</var><sub>max</sub> (m/s³) is how fast the acceleration may change: the one bound every move needs. <var>a</var><sub>max</sub> and <var>v</var><sub>max</sub> are optional limits on the acceleration and the speed, as on a lift; leave one empty for none. A start beyond a limit is braked back to it first.</li>
  <li><strong>Read the answer.</strong> The time to rest at the target, the number of jerk switches and the sign of the jerk on each piece (+, − or 0 while a limit holds). Beside it, bang-bang for the same move with <var>u</var><sub>max</sub> = <var>a</var><sub>max</sub>, and the difference: the price of smoothness in seconds.</li>
  <li><strong>Read the charts.</strong> Position, velocity, acceleration and jerk over time, every switch marked, and the (<var>v</var>, <var>a</var>) plane, where each piece is a parabola and the dots are the switches.</li>
  <li><strong>Share or bookmark it.</strong> The address bar holds the case, for example <a href="/?model=jerk&amp;x0=8&amp;v0=0&amp;j_max=3"><code>/?model=jerk&amp;x0=8&amp;v0=0&amp;j_max=3</code></a>.</li>
  <li><strong>Go back to the double integrator.</strong> The model switch just above this explanation (“Model: …”) leads to the page's first model, with its sliders, phase plane and panels.</li>`;

