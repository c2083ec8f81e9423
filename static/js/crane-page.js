// crane-page.js — the page's swing-free crane (?model=crane): a trolley p″ = u, |u| ≤ a_max,
// carrying a load on a rope of length L, moved from rest at 0 to rest at x_target with no sway
// left, in least time (/crane/solve); beside it the plain bang-bang move, which is faster but
// leaves the load swinging, and the ZV-shaped move. A drawing of the trolley and its load is
// animated along the move (with reduced motion it waits for Play); one toggle plays the plain
// move instead. Every curve and every frame is drawn through the samples of /crane/trajectory
// (the swing-free move's, and the plain move's with the swing it leaves): the page integrates
// nothing.

import { LatestOnly, fetchModel } from "./api.js";
import { observeSizes } from "./charts/base.js";
import { CraneDrawing } from "./charts/crane-drawing.js";
import { CurveChart } from "./charts/curve.js";
import { readPalette } from "./charts/palette.js";
import { stepAt } from "./charts/sampled.js";
import { spanOf, stepSegments } from "./charts/segments.js";
import { fixed3, quantity } from "./format.js";
import { sampledAt, sampledSegments } from "./hermite.js";
import { GLANCE_HTML, glanceLine, mountGlance } from "./page/glance.js";
import { SwitchingPanel } from "./page/switching.js";
import { chartHtml, modelDownloads } from "./page/model-charts.js";
import { mountModelExamples } from "./page/model-examples.js";
import { ModelForm, fieldsHtml } from "./page/model-form.js";
import { pointLinks, replaceSimulator, writeHowTo, writeSwitch } from "./page/models.js";
import { playerFor } from "./player.js";
import { OPERATIONS } from "/js/spec.js";

const SPEC = OPERATIONS["crane/solve"];
// GET /crane/trajectory answers { solution (the /crane/solve answer), t, p, v, q, w, u, bang_bang:
// the plain move and its free swing sampled to the figures' horizon }. The samples' values and
// slopes (p and v, q and w) draw the curves as Hermite pieces: 200 of them keep each piece under
// 0.85 rad of the sway's phase on every slider's range (within 0.14 % of its amplitude).
const SAMPLES = 200;
/** The "Why bang-bang?" panel's reading of this model: its control and what σ's shape implies. */
const SWITCHING = {
  key: "crane",
  control: "u",
  controlTitle: "u (m/s²)",
  shape: "For the crane σ = λ_v − λ_w is a line plus a sinusoid (the trolley's costate and the swing's): it crosses zero three times, so the trolley's push switches three times.",
};
const FIELDS = [
  ["x_target", "Distance to move <var>x</var><sub>target</sub>"],
  ["a_max", "Acceleration bound <var>a</var><sub>max</sub>"],
  ["length", "Rope length <var>L</var>"],
];
const NAMES = FIELDS.map(([name]) => name);

const SECTION_HTML = `
  <h2 id="crane-title" class="visually-hidden">The swing-free crane</h2>
  <div class="model-grid">
    <form class="panel model-controls" novalidate aria-labelledby="crane-controls-title">
      ${GLANCE_HTML}
      <h3 class="panel-title" id="crane-controls-title">Move and crane</h3>
      ${fieldsHtml("crane", SPEC, FIELDS)}
      <label class="check crane-toggle"><input type="checkbox" name="bang_bang" id="crane-bang-bang"> Play the plain bang-bang move instead</label>
      <p class="status" role="status"></p>
    </form>
    <figure class="panel model-chart model-chart-drawing">
      <figcaption><span class="model-chart-title" id="crane-move-title">The swing-free move</span> <span class="model-chart-sub">the trolley on its rail and the load on its rope, to scale</span></figcaption>
      <div class="model-canvas-box model-canvas-main"><canvas data-chart="drawing" role="img" aria-label="The trolley and its load, animated along the move"></canvas></div>
      <div class="player crane-player">
        <button type="button" class="button button-icon" id="crane-play" aria-pressed="false"><span class="play-label">Play</span></button>
        <span class="clock" id="crane-clock" aria-live="off"></span>
      </div>
    </figure>
    <div class="model-side">
      <section class="panel model-results" aria-labelledby="crane-results-title">
        <h3 class="panel-title" id="crane-results-title">Least time, no sway left</h3>
        <dl class="result-grid" aria-live="polite">
          <div class="result result-primary"><dt>Swing-free move</dt><dd data-result="t_final">…</dd></div>
          <div class="result"><dt>Switches</dt><dd data-result="switches">…</dd></div>
          <div class="result"><dt>ZV-shaped move</dt><dd data-result="zv_t_final">…</dd></div>
          <div class="result"><dt>Plain bang-bang move</dt><dd data-result="bang_bang_t_final">…</dd></div>
          <div class="result"><dt>Sway the plain move leaves</dt><dd data-result="residual_sway">…</dd></div>
        </dl>
      </section>
      ${chartHtml("sway", "Sway q(t)", "the load's offset from below the trolley, m", { download: true })}
    </div>
  </div>
  <div class="model-row">
    ${chartHtml("position", "Trolley position p(t)", "m over s", { download: true })}
    ${chartHtml("control", "Control u(t)", "the trolley's acceleration, m/s²", { download: true })}
  </div>
  <section class="panel model-why" aria-labelledby="crane-why-title">
    <h3 class="panel-title" id="crane-why-title">Why three switches</h3>
    <p data-result="summary">…</p>
    <p>The plain move pushes for half the time and brakes for the other half, ignoring the load: the load lags behind, then swings on when the trolley stops. The swing-free move brakes briefly in the middle and pushes again, so that the load's swing is cancelled exactly when the trolley arrives. It costs a little time against bang-bang, and less than an input shaper, which adds half a sway period.</p>
  </section>`;

class CranePage {
  constructor(section, reducedMotion) {
    this.section = section;
    this.solution = null;
    this.toggle = section.querySelector("#crane-bang-bang");
    this.toggle.checked = new URLSearchParams(window.location.search).get("move") === "bang_bang";
    const canvas = (name) => section.querySelector(`canvas[data-chart="${name}"]`);
    this.drawing = new CraneDrawing(canvas("drawing"));
    this.charts = [this.drawing, ...["sway", "position", "control"].map((name) => new CurveChart(canvas(name)))];
    [, this.sway, this.position, this.control] = this.charts;
    this.time = 0;
    this.applyPalette();
    observeSizes(this.charts, () => this.render());
    window.matchMedia("(prefers-color-scheme: dark)").addEventListener("change", () => {
      this.applyPalette();
      this.render();
    });
    this.clock = section.querySelector("#crane-clock");
    this.player = playerFor(section.querySelector("#crane-play"), canvas("drawing"), reducedMotion, (time) => {
      this.time = time;
      this.render();
    });
    this.reducedMotion = reducedMotion;
    this.glance = mountGlance(section, CurveChart);
    this.downloads = modelDownloads(section, "crane", ["sway", "position", "control"]);
    this.live = new LatestOnly((params) => fetchModel("crane", "trajectory", { ...params, samples: SAMPLES }), (trajectory, params) => this.show(trajectory, params), (error, params) => {
      // The API refuses a distance of 0, naming x_target: there is no move, as a page would say.
      if (error.parameter === "x_target" && Number(params.x_target) === 0) this.showNoMove(params);
      else this.form.showError(error);
    });
    this.switching = new SwitchingPanel(document, SWITCHING, () => this.form.writeAddress());
    this.form = new ModelForm(section, {
      model: "crane",
      spec: SPEC,
      names: NAMES,
      submit: (params) => this.live.submit(params),
      entries: () => [...(this.toggle.checked ? [["move", "bang_bang"]] : []), ...this.switching.addressEntries()],
    });
    this.toggle.addEventListener("change", () => {
      this.form.writeAddress();
      this.draw();
      this.replay();
    });
    this.form.request();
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

  replay() {
    if (this.reducedMotion.matches) this.player.seek(0);
    else this.player.restart();
  }

  /** A distance of 0: nothing to do, no times to show, and the last move's drawing dimmed. */
  showNoMove(params) {
    this.form.shown(params);
    for (const key of ["t_final", "switches", "bang_bang_t_final", "residual_sway", "zv_t_final"]) this.set(key, "—");
    const text = "The distance is 0: the trolley is already at rest at its target and the load hangs still, so there is nothing to do.";
    this.set("summary", text);
    this.form.status.textContent = text;
    this.section.querySelector("#crane-move-title").textContent = "No move: the distance is 0";
    this.section.classList.add("is-idle");
    for (const chart of this.charts) Object.assign(chart, { emptyText: "No move: the distance is 0", stale: true });
    this.render();
  }

  set(key, text) {
    this.section.querySelector(`[data-result="${key}"]`).textContent = text;
  }

  show(trajectory, params) {
    const first = this.solution === null;
    const { solution } = trajectory;
    this.solution = solution;
    this.trajectory = trajectory;
    this.section.classList.remove("is-idle");
    const set = (key, text) => this.set(key, text);
    set("t_final", quantity(solution.t_final, "s"));
    set("switches", String(solution.switches));
    set("bang_bang_t_final", quantity(solution.bang_bang.t_final, "s"));
    set("residual_sway", quantity(solution.bang_bang.residual_sway, "m"));
    set("zv_t_final", quantity(solution.zv_shaped.t_final, "s"));
    set("summary", solution.summary);
    this.form.shown(params);
    this.downloads.update(params);
    this.switching.setCase(params);
    this.draw();
    if (first) this.replay();
    else this.player.nudge();
  }

  /** The samples of the move on screen, to the plain move's horizon: the swing-free move's, and
   *  after its end the trolley at rest at the target with the load still (as the API states, no
   *  sway is left); or the plain move's with the swing it leaves. */
  samples(plain) {
    const { t, p, v, q, w, u, bang_bang: bangBang } = this.trajectory;
    if (plain) return bangBang;
    const horizon = bangBang.t[bangBang.t.length - 1];
    const last = t.length - 1;
    return { t: [...t, horizon], p: [...p, p[last]], v: [...v, 0], q: [...q, 0], w: [...w, 0], u: [...u, 0] };
  }

  /** The move on screen, the swing-free one or the plain one, and then the load watched with the
   *  trolley at rest. */
  draw() {
    const s = this.solution;
    if (!s) return;
    const plain = this.toggle.checked;
    const end = plain ? s.bang_bang.t_final : s.t_final;
    const m = this.samples(plain);
    const horizon = m.t[m.t.length - 1];
    const swing = plain ? s.bang_bang.residual_sway : 0;
    const sway = sampledSegments(m.t, m.q, m.w);
    const reach = Math.max(...m.q.map(Math.abs), swing);
    const label = plain ? "bang-bang" : "swing-free";
    const state = (t) => ({ p: sampledAt(m.t, m.p, m.v, t), q: sampledAt(m.t, m.q, m.w, t), u: stepAt(m.t, m.u, t) });
    this.drawing.setIdeal({ x_target: s.x_target, length: s.length, reach, label, state });
    const time = { domain: [0, horizon], title: "t (s)" };
    const swayChart = { series: [{ segments: sway, colour: "c-x" }], x: time, y: { domain: spanOf([sway], "y", [0, swing, -swing]), title: "q (m)" } };
    this.sway.setIdeal({ ...swayChart, cursor: true });
    this.glance.show(plain ? `bang-bang ${quantity(end, "s")}, then the load swings ±${quantity(swing, "m")}` : glanceLine(end, s.switches, "swing-free"), swayChart);
    const p = sampledSegments(m.t, m.p, m.v);
    this.position.setIdeal({ series: [{ segments: p, colour: "c-x" }], x: time, y: { domain: spanOf([p], "y", [0, s.x_target]), title: "p (m)" }, cursor: true });
    const u = stepSegments(plain ? pushesOf(m) : s.arcs);
    this.control.setIdeal({ series: [{ segments: u, colour: "c-minus" }], x: time, y: { domain: spanOf([u], "y", [0, s.a_max, -s.a_max]), title: "u (m/s²)" }, cursor: true });
    this.section.querySelector("#crane-move-title").textContent = plain
      ? `The plain bang-bang move: ${fixed3(end)} s, then the load swings ±${fixed3(swing)} m`
      : `The swing-free move: ${fixed3(end)} s, the load still at the end`;
    this.player.setDuration(horizon);
    this.render();
    const root = document.documentElement;
    root.dataset.renderCount = String(Number(root.dataset.renderCount || 0) + 1);
    root.dataset.craneMove = plain ? "bang_bang" : "swing_free";
  }
}

/** The pushes of a sampled move, as arcs { u, t_start, t_end }: each run of samples under one
 *  nonzero control u (u[i] applies from t[i] on). */
function pushesOf({ t, u }) {
  const arcs = [];
  for (let i = 0; i + 1 < t.length; i += 1) {
    const open = arcs[arcs.length - 1];
    if (open && open.u === u[i] && open.t_end === t[i]) open.t_end = t[i + 1];
    else if (u[i] !== 0) arcs.push({ u: u[i], t_start: t[i], t_end: t[i + 1] });
  }
  return arcs;
}

/** Composes the crane in the simulator's place (only with ?model=crane). */
export function mount(root) {
  writeSwitch(root, "crane");
  pointLinks(root, "crane", "crane");
  root.title = "The swing-free crane: three switches, no sway · bangbang";
  const section = replaceSimulator(root, "crane", SECTION_HTML);
  const page = new CranePage(section, window.matchMedia("(prefers-reduced-motion: reduce)"));
  mountModelExamples(root, "crane", section, (values) => page.form.load(values));
  writeHowTo(root, HOW_TO_HTML);
}

const HOW_TO_HTML = `
  <li><strong>Set the move.</strong> Drag or type the distance <var>x</var><sub>target</sub> (m), the trolley's acceleration bound <var>a</var><sub>max</sub> (m/s²) and the rope length <var>L</var> (m).</li>
  <li><strong>Watch it.</strong> The drawing plays the swing-free move: the trolley on its rail, the load on its rope, to scale. Play/Pause runs it again (with reduced motion it waits for Play).</li>
  <li><strong>Compare.</strong> Tick <em>Play the plain bang-bang move instead</em>: faster, but the load swings on after the trolley stops, by the sway shown in the results. The ZV-shaped move is the input-shaping answer, slower still.</li>
  <li><strong>Share or bookmark it.</strong> The address bar holds the case and the move shown, for example <a href="/?model=crane&amp;x_target=10&amp;a_max=1&amp;length=5&amp;move=bang_bang"><code>/?model=crane&amp;x_target=10&amp;a_max=1&amp;length=5&amp;move=bang_bang</code></a>.</li>`;
