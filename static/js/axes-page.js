// axes-page.js — the page's many axes (?model=axes): an xy plotter whose two axes have limits of
// their own, moved from a start to a target in least time, with the three synchronizations of
// /axes/solve side by side: none (each axis in its own least time), time (both arrive together)
// and phase (a straight path). The main picture is the tool's path in the plane for all three,
// with a marker running along each in real time; the target is dragged there. Below, each axis's
// v(t) and a(t) with its own least time marked. Every curve is drawn through what
// /axes/trajectory sent (axes-plane.js): the page integrates nothing.

import { LatestOnly, fetchModel } from "./api.js";
import { observeSizes } from "./charts/base.js";
import { readPalette } from "./charts/palette.js";
import { spanOf } from "./charts/segments.js";
import { fixed3, quantity } from "./format.js";
import { explain } from "./axes-explain.js";
import { AXES, AxesForm, fieldsHtml, listsOf, perAxisSpec } from "./axes-form.js";
import { MotionChart } from "./axes-motion-chart.js";
import { PathChart } from "./axes-path-chart.js";
import { PathDrag } from "./axes-path-drag.js";
import { SYNCS, accelerationSegments, planeAt, planePath, velocitySegments } from "./axes-plane.js";
import { chartHtml, modelDownloads } from "./page/model-charts.js";
import { mountModelExamples } from "./page/model-examples.js";
import { pointLinks, replaceSimulator, writeHowTo, writeSwitch } from "./page/models.js";
import { playerFor } from "./player.js";
import { OPERATIONS } from "/js/spec.js";

const SPEC = OPERATIONS["axes/trajectory"];
/** The fewest samples: t = 0 and t_final, and every arc boundary of every axis, which is all an
 *  exact drawing needs (axes-plane.js). */
const SAMPLES = 2;
const MOTION = AXES.flatMap((k) => [["v", k], ["a", k]]);

const legendHtml = SYNCS.map(({ key, name }) => `<div class="result axes-sync"><dt><span class="axes-swatch axes-swatch-${key}" aria-hidden="true"></span>${name}</dt><dd data-result="t_final_${key}">…</dd></div>`).join("");

const SECTION_HTML = `
  <h2 id="axes-title" class="visually-hidden">Many axes: an xy plotter</h2>
  <div class="model-grid axes-grid">
    <form class="panel model-controls axes-controls" novalidate aria-labelledby="axes-controls-title">
      <h3 class="panel-title" id="axes-controls-title">Move and limits, per axis</h3>
      ${fieldsHtml(SPEC)}
      <label class="check axes-toggle"><input type="checkbox" name="second_order" id="axes-second-order"> Second order: no jerk limit, the acceleration jumps</label>
      <p class="status" role="status"></p>
    </form>
    <figure class="panel model-chart axes-path has-downloads">
      <figcaption><span class="model-chart-title">The tool's path</span> <span class="model-chart-sub">axis 1 across, axis 2 up, to scale; drag the target</span></figcaption>
      <div class="model-canvas-box model-canvas-main"><canvas data-chart="path" role="img" aria-label="The tool's path in the plane for none, time and phase synchronization"></canvas></div>
      <div class="downloads-slot" data-downloads="path"></div>
      <div class="player axes-player">
        <button type="button" class="button button-icon" id="axes-play" aria-pressed="false"><span class="play-label">Play</span></button>
        <span class="clock" id="axes-clock" aria-live="off"></span>
      </div>
    </figure>
    <div class="model-side">
      <section class="panel model-results" aria-labelledby="axes-results-title">
        <h3 class="panel-title" id="axes-results-title">Least time, together</h3>
        <dl class="result-grid" aria-live="polite">
          <div class="result result-primary"><dt>Both arrive together (time)</dt><dd data-result="t_final">…</dd></div>
          <div class="result"><dt>Limiting axis</dt><dd data-result="limiting_axis">…</dd></div>
          <div class="result"><dt>Each axis alone</dt><dd data-result="t_min">…</dd></div>
        </dl>
        <dl class="result-grid axes-legend" aria-label="The three paths">${legendHtml}</dl>
      </section>
      <section class="panel model-why axes-why" aria-labelledby="axes-why-title">
        <h3 class="panel-title" id="axes-why-title">Why</h3>
        <p data-result="summary">…</p>
      </section>
    </div>
  </div>
  <div class="model-row axes-motion">
    ${MOTION.map(([q, k]) => chartHtml(`${q}_${k}`, `Axis ${k}: ${q}(t)`, q === "v" ? "velocity, m/s" : "acceleration, m/s²")).join("")}
  </div>`;

class AxesPage {
  constructor(section, reducedMotion) {
    this.section = section;
    this.answers = null;
    this.time = 0;
    const canvas = (name) => section.querySelector(`canvas[data-chart="${name}"]`);
    this.path = new PathChart(canvas("path"));
    this.motion = MOTION.map(([q, k]) => ({ q, k, chart: new MotionChart(canvas(`${q}_${k}`)) }));
    this.charts = [this.path, ...this.motion.map(({ chart }) => chart)];
    this.applyPalette();
    observeSizes(this.charts, () => this.render());
    window.matchMedia("(prefers-color-scheme: dark)").addEventListener("change", () => {
      this.applyPalette();
      this.render();
    });
    this.mountPlayer(reducedMotion, canvas("path"));
    this.downloads = modelDownloads(section, "axes", ["path"]);
    this.live = new LatestOnly(
      (lists) => Promise.all(SYNCS.map(({ key }) => fetchModel("axes", "trajectory", { ...lists, synchronization: key, samples: SAMPLES }))),
      (answers, lists) => this.show(answers, lists),
      (error) => this.form.showError(error),
    );
    this.form = new AxesForm(section, { model: "axes", spec: perAxisSpec(SPEC), submit: (params) => this.live.submit(listsOf(params)) }, section.querySelector("#axes-second-order"));
    new PathDrag(canvas("path"), this.path, {
      onStart: () => this.path.freeze(true),
      onMove: (target) => this.form.load(Object.fromEntries(AXES.map((k) => [`x_target_${k}`, target[k - 1]]))),
      onEnd: () => {
        this.path.freeze(false);
        this.render();
      },
    });
    this.form.request();
  }

  mountPlayer(reducedMotion, canvas) {
    this.clock = this.section.querySelector("#axes-clock");
    this.player = playerFor(this.section.querySelector("#axes-play"), canvas, reducedMotion, (time) => {
      this.time = time;
      this.render();
    });
    this.reducedMotion = reducedMotion;
  }

  applyPalette() {
    const palette = readPalette();
    for (const chart of this.charts) chart.setPalette(palette);
  }

  render() {
    for (const chart of this.charts) chart.render(this.time);
    const duration = this.player.duration;
    this.clock.textContent = duration > 0 ? `t = ${fixed3(this.time)} s of ${fixed3(duration)} s` : "";
  }

  set(key, text) {
    this.section.querySelector(`[data-result="${key}"]`).textContent = text;
  }

  /** The three answers, none, time and phase, for the case `lists` (the API's lists). */
  show(answers, lists) {
    const first = this.answers === null;
    this.answers = Object.fromEntries(SYNCS.map(({ key }, i) => [key, answers[i]]));
    const { time, phase } = this.answers;
    this.set("t_final", quantity(time.solution.t_final, "s"));
    this.set("limiting_axis", `axis ${time.solution.limiting_axis}`);
    this.set("t_min", time.solution.axes.map((axis) => quantity(axis.t_min, "s")).join(", "));
    for (const { key } of SYNCS) this.set(`t_final_${key}`, quantity(this.answers[key].solution.t_final, "s"));
    this.set("summary", explain(time.solution, phase.solution));
    this.form.shown(lists);
    this.downloads.update(lists, "The tool's path");
    this.draw();
    if (first && !this.reducedMotion.matches) this.player.restart();
    else if (first) this.player.seek(0);
    else this.player.nudge();
  }

  /** The paths in the plane, and each axis's v(t) and a(t), for the three answers. */
  draw() {
    const answers = this.answers;
    const horizon = Math.max(...SYNCS.map(({ key }) => answers[key].solution.t_final));
    const paths = SYNCS.map(({ key, colour, dash }) => ({ key, colour, dash, segments: planePath(answers[key]), at: (time) => planeAt(answers[key], time) }));
    const first = answers.time;
    const last = first.t.length - 1;
    this.path.setIdeal({ paths, start: [first.x_1[0], first.x_2[0]], target: [first.x_1[last], first.x_2[last]] });
    const canvas = this.path.canvas;
    for (const { key, segments } of paths) canvas.dataset[`pieces${key[0].toUpperCase()}${key.slice(1)}`] = String(segments.x0.length);
    const times = SYNCS.map(({ key, name }) => `${name} ${quantity(answers[key].solution.t_final, "s")}`).join(", ");
    canvas.setAttribute("aria-label", `The tool's path in the plane from the start to the target, for each synchronization: ${times}`);
    const time = { domain: [0, horizon], title: "t (s)" };
    for (const { q, k, chart } of this.motion) {
      const series = SYNCS.map(({ key, colour, dash }) => {
        const arcs = answers[key].solution.axes[k - 1].arcs;
        return { segments: q === "v" ? velocitySegments(arcs, horizon) : accelerationSegments(arcs, horizon), colour, dash, width: 2 };
      });
      const tMin = first.solution.axes[k - 1].t_min;
      const unit = q === "v" ? "m/s" : "m/s²";
      chart.setIdeal({ series, x: time, y: { domain: spanOf(series.map((s) => s.segments), "y", [0]), title: `${q}${k === 1 ? "₁" : "₂"} (${unit})` }, cursor: true, least: { t: tMin, text: `t_min ${fixed3(tMin)} s` } });
    }
    this.player.setDuration(horizon);
    this.render();
    const root = document.documentElement;
    root.dataset.renderCount = String(Number(root.dataset.renderCount || 0) + 1);
  }
}

/** The page once mounted, for scripts and tests (the path chart's scales, as app.js exports the
 *  double integrator's charts). */
export const mounted = { page: null };

/** Composes the many axes in the simulator's place (only with ?model=axes). */
export function mount(root) {
  writeSwitch(root, "axes");
  pointLinks(root, "axes", "plotter");
  root.title = "Many axes: synchronized time-optimal motion · bangbang";
  const section = replaceSimulator(root, "axes", SECTION_HTML);
  // The "Why bang-bang?" panel reads a model's certificate, which /axes/trajectory has none of;
  // the theory below says why each axis alone is bang-bang.
  root.querySelector("#switching")?.remove();
  const page = new AxesPage(section, window.matchMedia("(prefers-reduced-motion: reduce)"));
  mounted.page = page;
  mountModelExamples(root, "axes", section, (values) => page.form.loadLists(values));
  writeHowTo(root, HOW_TO_HTML);
}

const HOW_TO_HTML = `
  <li><strong>Set the move.</strong> Each row is one limit, with a slider and a box for axis 1 and for axis 2: the start, the target, and the velocity, acceleration and jerk limits.</li>
  <li><strong>Drag the target.</strong> In the plane, the ringed target moves the targets of both axes at once.</li>
  <li><strong>Compare the three paths.</strong> Dotted, each axis alone (none); solid, both arriving together (time); dashed, the straight path (phase). The markers run along them in real time; Play runs them again.</li>
  <li><strong>Share or bookmark it.</strong> The address bar holds the case, as the API's lists, for example <a href="/?model=axes&amp;x0=0,1&amp;x_target=3,-1&amp;v_max=1,2&amp;a_max=2,1&amp;j_max=5,5"><code>/?model=axes&amp;x0=0,1&amp;x_target=3,-1&amp;v_max=1,2&amp;a_max=2,1&amp;j_max=5,5</code></a>.</li>`;
