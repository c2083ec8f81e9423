// app.js — the bangbang page, composed: mount(root) builds the parts and connects them. Nothing
// runs at import time; js/boot.js imports this module and calls mount(document).
//
// Parts (each a module of one job; the README's "Front end" section has the whole map):
//   js/page/problem.js   the problem's sliders, boxes, presets and address bar
//   js/page/results.js   the results, legends and chart descriptions, read off the arcs
//   js/page/animation.js Play, speed, scrubber and clock around js/player.js
//   js/page/examples.js  the worked examples' numbers and buttons
//   js/page/downloads.js each chart's SVG/PNG/CSV menu and the share snippets
//   js/charts/set.js     the phase plane and the two time charts, kept in step
//   js/drag.js, js/field.js, js/compare.js, js/realworld.js, js/welcome.js   the panels
//   js/page/switching.js "Why bang-bang?", the maximum principle's σ(t) (every model's page)
//
// The page computes no control: every number it shows comes from an API answer.
// For tests and measurements, <html data-render-count> counts chart repaints. The live chart
// set and player are exported once mounted, so another panel (or a test) can draw overlays:
//   import { charts } from "/app.js"; charts.setOverlays([{ label, t, x, v, u }]);

import { ApiError, LatestOnly, fetchSolution } from "./js/api.js";
import { idealOf } from "./js/arcs.js";
import { ChartSet } from "./js/charts/set.js";
import { Compare } from "./js/compare.js";
import { PhaseDrag } from "./js/drag.js";
import { TimeField } from "./js/field.js";
import { MINUS } from "./js/format.js";
import { Animation } from "./js/page/animation.js";
import { Downloads } from "./js/page/downloads.js";
import { mountExamples, whenIdle } from "./js/page/examples.js";
import { MODELS, modelOf } from "./js/page/models.js";
import { PARAMETERS, ProblemForm } from "./js/page/problem.js";
import { Results } from "./js/page/results.js";
import { DOUBLE_INTEGRATOR, SwitchingPanel } from "./js/page/switching.js";
import { RealWorld } from "./js/realworld.js";
import { Welcome } from "./js/welcome.js";
import { OPERATIONS } from "/js/spec.js";

export let charts = null;
export let player = null;

/** The headline names where the case goes: the origin, or the target the options set. */
function writeHeadline(root, solution) {
  const title = root.querySelector("#page-title");
  const number = (value) => String(value).replace("-", MINUS);
  const { x_target: x, v_target: v } = solution;
  const text = x === 0 && v === 0 ? MODELS[0].headline
    : v === 0 ? `Come to rest at x = ${number(x)} m in the least possible time`
    : `Reach x = ${number(x)} m moving at ${number(v)} m/s in the least possible time`;
  if (title && title.textContent !== text) title.textContent = text;
}

/** The chart set, the player around it and the download menus: the page's pictures. */
function mountCharts(page) {
  const { $, html } = page;
  charts = new ChartSet({
    phase: $('canvas[data-chart="phase"]'),
    state: $('canvas[data-chart="state"]'),
    control: $('canvas[data-chart="control"]'),
    glance: $('canvas[data-chart="glance"]'),
  });
  charts.onRepaint = () => {
    html.dataset.renderCount = String(Number(html.dataset.renderCount || 0) + 1);
  };
  page.animation = new Animation(page.root, charts, page.reducedMotion);
  player = page.animation.player;
  page.results = new Results(page.root);
  page.downloads = new Downloads(page.root, {
    charts: [
      [$('[data-downloads="phase"]'), "phase", "the phase plane"],
      [$('[data-downloads="state"]'), "motion", "position and velocity over time"],
      [$('[data-downloads="control"]'), "control", "the control over time"],
    ],
    share: $("[data-share]"),
    base: "",
    file: "bangbang-double-integrator",
  });
}

/** The problem's form, and the panels that follow the case and write into the address. */
function mountForm(page) {
  const { $, $$, spec, reducedMotion } = page;
  const settledHooks = [];
  const form = new ProblemForm(page.root, spec, {
    request(params, problems) {
      if (params) page.live.submit(params);
      else showProblems(page, problems);
      // The panel asks /simulate in any case; for a bad start it says there is nothing to simulate.
      page.realWorld.submit(form.params());
    },
    settled: (params) => settledHooks.forEach((hook) => hook(params)),
    loaded: () => (reducedMotion.matches ? player.seek(0) : player.restart()),
    panels: () => [page.field, page.compare, page.realWorld, page.switching].filter(Boolean),
  });
  page.form = form;
  const writeAddress = () => form.writeAddress();
  page.field = new TimeField(charts, {
    toggle: $("#field-toggle"),
    legend: $$("[data-field-legend], [data-field-readout]"),
    regions: $$("[data-region-legend]"),
    scaleTop: $("[data-field-top]"),
    readout: $("[data-field-readout]"),
    status: $("#field-status"),
  }, { x: [spec.x0.slider.min, spec.x0.slider.max], v: [spec.v0.slider.min, spec.v0.slider.max] }, writeAddress);
  page.compare = new Compare($("#compare"), writeAddress);
  page.realWorld = new RealWorld({
    charts,
    spec: OPERATIONS.simulate,
    onDuration: () => {
      if (page.shown) page.animation.setDuration(Math.max(page.shown.t_final, page.realWorld.duration));
    },
    onAddress: writeAddress,
    onRestart: () => (reducedMotion.matches ? player.seek(0) : player.restart()),
  });
  // The double integrator's "Why bang-bang?" (another model's page makes its own).
  page.switching = modelOf().key ? null : new SwitchingPanel(page.root, DOUBLE_INTEGRATOR, writeAddress);
  const welcome = new Welcome($("#welcome"));
  settledHooks.push((params) => welcome.update(params));
}

function showAnswer(page, solution, params) {
  const { form, animation } = page;
  page.shown = solution;
  clearErrors(page);
  page.resultsLive.classList.remove("is-stale");
  page.results.show(solution);
  writeHeadline(page.root, solution);
  animation.setDuration(Math.max(solution.t_final, page.realWorld.duration));
  charts.time = player.time;
  charts.setIdeal(idealOf(solution));
  page.field.setCase(params);
  page.compare.setSolution(solution, params);
  page.switching?.setCase(params);
  form.writeAddress(params);
  page.downloads.update(params);
  form.markPreset();
  page.realWorld.setIdeal(solution);
  // The answer may be older than the inputs, which may have become invalid meanwhile.
  const problems = form.problems();
  if (Object.keys(problems).length > 0) showProblems(page, problems);
  // A change plays the motion again for a while (with reduced motion, only after Play).
  player.nudge();
}

function showNothing(page, caseText) {
  page.results.showNothing(caseText);
  page.animation.showPlayable();
  page.animation.showClock(0);
}

function clearErrors(page) {
  page.form.clearErrors();
  page.status.textContent = "";
  page.status.classList.remove("is-error");
}

/** Local problems with the fields: each gets its message, and no request is sent. */
function showProblems(page, problems) {
  const { status, shown } = page;
  clearErrors(page);
  const names = Object.keys(problems);
  for (const name of names) page.form.flag(name, problems[name]);
  const which = names.length === 1 ? "One value needs" : `${names.length} values need`;
  status.textContent = shown
    ? `${which} fixing; the message beside each says why. The results and charts still show the last valid case.`
    : `${which} fixing; the message beside each says why.`;
  status.classList.add("is-error");
  if (shown) page.resultsLive.classList.add("is-stale");
  else showNothing(page, "No case to show yet: fix the values marked in the starting state.");
}

function showError(page, error) {
  const { status, shown, form } = page;
  const problems = form.problems();
  if (Object.keys(problems).length > 0) {
    showProblems(page, problems);
    return;
  }
  clearErrors(page);
  const detail = error instanceof ApiError ? error.detail : "Something went wrong while computing this case.";
  const parameter = error instanceof ApiError ? error.parameter : null;
  const kept = shown ? " The results and charts still show the last valid case." : "";
  if (parameter && PARAMETERS.includes(parameter)) {
    // The API's message names the parameter as the API spells it.
    form.flag(parameter, detail, false);
    status.textContent = `One value needs fixing; the message beside it says why.${kept}`;
  } else {
    status.textContent = `${detail}${kept}`;
  }
  status.classList.add("is-error");
  if (shown) page.resultsLive.classList.add("is-stale");
  else showNothing(page, parameter ? "No case to show yet: fix the value marked in the starting state." : "No case to show: the solver gave no answer.");
}

/** While a slider is dragged (by a pointer, not stepped from the keyboard) or a marker is, the
 *  phase plane keeps its view and the field is asked on a coarser grid; letting go fits the
 *  view again and asks the full field. */
function holdWhileDragging(page) {
  const { $, form, field } = page;
  let sliderHeld = false;
  for (const slider of Object.values(form.sliders)) {
    slider.addEventListener("pointerdown", () => {
      sliderHeld = true;
      charts.freezeView(true);
      field.setDragging(true);
    });
  }
  for (const type of ["pointerup", "pointercancel"]) {
    window.addEventListener(type, () => {
      if (!sliderHeld) return;
      sliderHeld = false;
      charts.freezeView(false);
      field.setDragging(false);
    });
  }
  const phaseCanvases = [$('canvas[data-chart="phase"]'), $('canvas[data-chart="glance"]')];
  charts.phaseCharts.forEach((chart, k) => {
    new PhaseDrag(phaseCanvases[k], chart, {
      onStart: () => {
        charts.freezeView(true, true);
        field.setDragging(true);
      },
      onMove: (changes) => form.apply(changes),
      onEnd: () => {
        charts.freezeView(false);
        field.setDragging(false);
        form.settled();
      },
      onHover: (point) => field.hover(point),
    });
  });
}

/** The case of the address (on the double integrator's page), asked at once. */
function start(page) {
  const { form } = page;
  const search = new URLSearchParams(window.location.search);
  form.readAddress(search);
  form.writeInputs();
  for (const panel of [page.field, page.compare, page.realWorld]) panel.readAddress(search);
  form.request();
  // The welcome's batch and the worked examples' answers are asked once the first answer has
  // been handled and the browser is idle, so that they do not lengthen the page's first tasks.
  whenIdle(() => form.settled());
  // Another model's page has examples of its own (js/page/model-examples.js).
  mountExamples(page.root, (values) => form.load(values));
}

/** Composes the double integrator's page under `root` (a document). With ?model=jerk the
 *  simulator is left to js/jerk-page.js (and another model to its own module, js/page/models.js),
 *  and only the shared parts are mounted. */
export function mount(root) {
  const $ = (selector) => root.querySelector(selector);
  const page = {
    root,
    $,
    $$: (selector) => [...root.querySelectorAll(selector)],
    html: root.documentElement,
    spec: OPERATIONS.solve,
    reducedMotion: window.matchMedia("(prefers-reduced-motion: reduce)"),
    status: $("#status"),
    resultsLive: $("#results-live"),
    shown: null,
  };
  mountCharts(page);
  mountForm(page);
  page.live = new LatestOnly(
    (params) => fetchSolution({ ...params, curve: true }),
    (solution, params) => showAnswer(page, solution, params),
    (error) => showError(page, error),
  );
  holdWhileDragging(page);
  for (const element of page.$$("[data-origin]")) element.textContent = window.location.origin;
  if (page.reducedMotion.matches) $(".chart-sub").textContent = "position x across, velocity v up; press Play to animate";
  if (!modelOf().key) start(page);
}
