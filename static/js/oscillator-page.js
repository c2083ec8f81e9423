// oscillator-page.js — the page's harmonic oscillator (?model=oscillator): x″ + ω²x = u,
// |u| ≤ u_max, to rest at the origin in least time, from /oscillator/solve with its switching
// curve. The (x, v/ω) plane shows the curve's semicircles and the path's circle arcs, exactly;
// beside it the numbers, the motion x(t), v(t) and the control u(t), and why this second-order
// system switches more than once. Like every page it computes no control: the arcs are the API's,
// and x(t), v(t) are drawn through the samples of /oscillator/trajectory.

import { LatestOnly, fetchModel } from "./api.js";
import { mountChart } from "./charts/base.js";
import { CirclePhaseChart } from "./charts/circle-phase.js";
import { CurveChart } from "./charts/curve.js";
import { quantity } from "./format.js";
import { spanOf, stepSegments } from "./charts/segments.js";
import { pieceSlopes, sampledSegments } from "./hermite.js";
import { boxOf, circleOf } from "./oscillator-arcs.js";
import { GLANCE_HTML, glanceLine, mountGlance } from "./page/glance.js";
import { chartHtml, modelDownloads } from "./page/model-charts.js";
import { mountModelExamples } from "./page/model-examples.js";
import { ModelForm, fieldsHtml } from "./page/model-form.js";
import { pointLinks, replaceSimulator, writeHowTo, writeSwitch } from "./page/models.js";
import { SwitchingPanel } from "./page/switching.js";
import { OPERATIONS } from "/js/spec.js";

const SPEC = OPERATIONS["oscillator/solve"];
// The trajectory's samples: enough to draw x(t) and v(t) through them as Hermite pieces, each
// under a quarter radian of phase for up to 30 switches.
const SAMPLES = 400;
/** The "Why bang-bang?" panel's reading of this model: its control and what σ's shape implies. */
const SWITCHING = {
  key: "oscillator",
  control: "u",
  controlTitle: "u (m/s²)",
  shape: "For the oscillator σ = λ_v is a sinusoid of frequency ω: it crosses zero every π/ω, so the control switches every π/ω for as long as the move lasts.",
};
const FIELDS = [
  ["x0", "Start position <var>x</var><sub>0</sub>"],
  ["v0", "Start velocity <var>v</var><sub>0</sub>"],
  ["omega", "Natural frequency <var>ω</var>"],
  ["u_max", "Control bound <var>u</var><sub>max</sub>"],
];
const NAMES = FIELDS.map(([name]) => name);

const SECTION_HTML = `
  <h2 id="oscillator-title" class="visually-hidden">The harmonic oscillator</h2>
  <div class="model-grid">
    <form class="panel model-controls" novalidate aria-labelledby="oscillator-controls-title">
      ${GLANCE_HTML}
      <h3 class="panel-title" id="oscillator-controls-title">Start and system</h3>
      ${fieldsHtml("oscillator", SPEC, FIELDS)}
      <p class="status" role="status"></p>
    </form>
    ${chartHtml("phase", "Phase plane (x, v/ω)", "semicircles: the switching curve; arcs: the path, blue u = +u<sub>max</sub>, orange u = −u<sub>max</sub>", { box: "model-canvas-box model-canvas-main", download: true })}
    <div class="model-side">
      <section class="panel model-results" aria-labelledby="oscillator-results-title">
        <h3 class="panel-title" id="oscillator-results-title">Least time to rest</h3>
        <dl class="result-grid" aria-live="polite">
          <div class="result result-primary"><dt>Time to rest at the origin</dt><dd data-result="t_final">…</dd></div>
          <div class="result"><dt>Switches</dt><dd data-result="switches">…</dd></div>
        </dl>
      </section>
      ${chartHtml("motion", "Motion x(t), v(t)", "x solid, v dashed", { download: true })}
      ${chartHtml("control", "Control u(t)", "switched every π/ω", { download: true })}
    </div>
  </div>
  <section class="panel model-why" aria-labelledby="oscillator-why-title">
    <h3 class="panel-title" id="oscillator-why-title">Why not at most one switch?</h3>
    <p>For a linear system of order <var>n</var> whose eigenvalues are all real, the time-optimal control switches at most <var>n</var> − 1 times: once for a second-order system such as the double integrator. That rule needs real eigenvalues. The oscillator's are ±<var>iω</var>: the costate that decides the sign of <var>u</var> is a sinusoid, sin(<var>ωt</var> + <var>φ</var>), which changes sign every π/<var>ω</var> seconds for as long as the move lasts. Each half-turn can take the state only about 2<var>u</var><sub>max</sub>/<var>ω</var>² closer to rest, so the farther the start, the more switches: <strong data-result="switches_text">…</strong>.</p>
  </section>`;

class OscillatorPage {
  constructor(section) {
    this.section = section;
    this.charts = Object.fromEntries(["phase", "motion", "control"].map((name) => {
      const canvas = section.querySelector(`canvas[data-chart="${name}"]`);
      const chart = name === "phase" ? new CirclePhaseChart(canvas) : new CurveChart(canvas);
      return [name, { chart, paint: mountChart(chart) }];
    }));
    this.glance = mountGlance(section, CirclePhaseChart);
    this.downloads = modelDownloads(section, "oscillator", ["phase", "motion", "control"]);
    this.live = new LatestOnly(
      (params) => Promise.all([
        fetchModel("oscillator", "solve", { ...params, curve: true }),
        fetchModel("oscillator", "trajectory", { ...params, samples: SAMPLES }),
      ]),
      ([solution, samples], params) => this.show(solution, samples, params),
      (error) => this.form.showError(error),
    );
    this.switching = new SwitchingPanel(document, SWITCHING, () => this.form.writeAddress());
    this.form = new ModelForm(section, { model: "oscillator", spec: SPEC, names: NAMES, submit: (params) => this.live.submit(params), entries: () => this.switching.addressEntries() });
    this.form.request();
  }

  show(solution, samples, params) {
    const set = (key, text) => {
      this.section.querySelector(`[data-result="${key}"]`).textContent = text;
    };
    set("t_final", quantity(solution.t_final, "s"));
    set("switches", String(solution.switches));
    const n = solution.switches;
    set("switches_text", `from this start, ${n} switch${n === 1 ? "" : "es"}`);
    this.form.shown(params);
    this.downloads.update(params);
    this.switching.setCase(params);
    this.draw(solution, samples);
  }

  draw(solution, { t, x: xs, v: vs, u: us }) {
    const { omega, arcs } = solution;
    const circles = arcs.map((arc) => ({ ...circleOf(arc, omega), u: arc.u }));
    const box = arcs.length ? boxOf(arcs, omega) : { x: [-1, 1], y: [-1, 1] };
    const reach = Math.max(Math.abs(box.x[0]), Math.abs(box.x[1]), 0);
    const curve = (solution.switching_curve || [])
      .filter((arc) => Math.abs(arc.x_center) - arc.radius <= reach * 1.1)
      .map((arc) => ({ cx: arc.x_center, r: arc.radius, upper: arc.u < 0 }));
    const switches = arcs.slice(1).map((arc) => [arc.x_start, arc.v_start / omega]);
    const phase = { arcs: circles, curve, start: [solution.x0, solution.v0 / omega], switches, box: { x: [Math.min(box.x[0], 0), Math.max(box.x[1], 0)], y: [Math.min(box.y[0], 0), Math.max(box.y[1], 0)] } };
    this.set("phase", phase);
    this.glance.show(glanceLine(solution.t_final, solution.switches), phase);
    const end = Math.max(solution.t_final, 1e-9);
    const time = { domain: [0, end * 1.02], title: "t (s)" };
    // x with its slope v; v with the slopes of its samples on each arc (the API sends no a).
    const x = sampledSegments(t, xs, vs);
    const v = sampledSegments(t, vs, ...pieceSlopes(t, vs, us));
    this.set("motion", { series: [{ segments: x, colour: "c-x" }, { segments: v, colour: "c-v", dash: [7, 4] }], x: time, y: { domain: spanOf([x, v], "y", [0]), title: "x (m), v (m/s)" } });
    const u = stepSegments(arcs);
    this.set("control", { series: [{ segments: u, colour: "c-minus" }], x: time, y: { domain: spanOf([u], "y", [0, solution.u_max, -solution.u_max]), title: "u (m/s²)" } });
    const root = document.documentElement;
    root.dataset.renderCount = String(Number(root.dataset.renderCount || 0) + 1);
  }

  set(name, ideal) {
    const { chart, paint } = this.charts[name];
    chart.setIdeal(ideal);
    paint();
  }
}

/** Composes the oscillator in the simulator's place (only with ?model=oscillator). */
export function mount(root) {
  writeSwitch(root, "oscillator");
  pointLinks(root, "oscillator", "oscillator");
  root.title = "The harmonic oscillator: many switches · bangbang";
  const section = replaceSimulator(root, "oscillator", SECTION_HTML);
  const page = new OscillatorPage(section);
  mountModelExamples(root, "oscillator", section, (values) => page.form.load(values));
  writeHowTo(root, HOW_TO_HTML);
}

const HOW_TO_HTML = `
  <li><strong>Set the start.</strong> Drag or type <var>x</var><sub>0</sub> (m) and <var>v</var><sub>0</sub> (m/s): the mass on its spring, to be brought to rest at <var>x</var> = 0.</li>
  <li><strong>Set the system.</strong> <var>ω</var> (rad/s) is the spring's natural frequency, <var>u</var><sub>max</sub> (m/s²) the strongest push either way.</li>
  <li><strong>Read the plane.</strong> In (<var>x</var>, <var>v</var>/<var>ω</var>) each push is a circle arc about (±<var>u</var><sub>max</sub>/<var>ω</var>², 0); the dashed semicircles are the switching curve, and the diamonds the switches, π/<var>ω</var> apart.</li>
  <li><strong>Read the answer.</strong> The least time to rest and the number of switches; below, why this second-order system switches more than once.</li>
  <li><strong>Share or bookmark it.</strong> The address bar holds the case, for example <a href="/?model=oscillator&amp;x0=20&amp;v0=0&amp;omega=1&amp;u_max=1"><code>/?model=oscillator&amp;x0=20&amp;v0=0&amp;omega=1&amp;u_max=1</code></a>.</li>`;
