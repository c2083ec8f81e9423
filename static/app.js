// app.js — entry point of the bangbang page: wires the controls, the address bar, the results,
// the presets, the worked examples and the animation to the API and the charts.
//
// Module map:
//   app.js          this file: DOM wiring and page state (the three inputs, as typed)
//   js/realworld.js the "Real world" panel: /simulate under a real controller, drawn as an overlay
//   js/api.js       fetch /solve, /trajectory, /simulate; ApiError; LatestOnly (coalesced live requests)
//   js/format.js    number formatting ("4.066 s", "−3.000 m/s²")
//   js/charts.js    ChartSet: phase plane, x/v over time, u over time, with overlays
//   js/player.js    Player: animation clock with play/pause, speed and looping
//
// The page computes no control: every number it shows comes from an API answer.
// For tests and measurements, <html data-render-count> counts chart repaints.
// It exports the live chart set and player, so another panel can draw overlays on them:
//   import { charts } from "/app.js"; charts.setOverlays([{ label, t, x, v, u }]);

import { ApiError, LatestOnly, fetchSolution, fetchTrajectory } from "./js/api.js";
import { ChartSet } from "./js/charts.js";
import { fixed3, quantity, signedControl } from "./js/format.js";
import { Player } from "./js/player.js";
import { RealWorld } from "./js/realworld.js";

const PARAMETERS = ["x0", "v0", "u_max"];
const DEFAULTS = { x0: "8", v0: "2", u_max: "3" };
const SAMPLES = 400;
const CASE_TEXT = {
  above_curve: "Above the switching curve: push with −u_max, switch once, finish with +u_max.",
  below_curve: "Below the switching curve: push with +u_max, switch once, finish with −u_max.",
  on_curve: "On the switching curve: one braking arc straight into the origin, no switch.",
  origin: "Already at rest at the origin: there is nothing to do.",
};

const $ = (selector, root = document) => root.querySelector(selector);
const $$ = (selector, root = document) => [...root.querySelectorAll(selector)];

const root = document.documentElement;
const form = $("#controls");
const status = $("#status");
const resultsLive = $("#results-live");
const playButton = $("#play");
const speedSelect = $("#speed");
const scrub = $("#scrub");
const clock = $("#clock");
const reducedMotion = window.matchMedia("(prefers-reduced-motion: reduce)");

const sliders = Object.fromEntries(PARAMETERS.map((name) => [name, $(`input[type="range"][data-param="${name}"]`)]));
const numbers = Object.fromEntries(PARAMETERS.map((name) => [name, $(`input[type="number"][data-param="${name}"]`)]));
const fieldErrors = Object.fromEntries(PARAMETERS.map((name) => [name, $(`[data-error-for="${name}"]`)]));

/** The three inputs exactly as the user typed them; the API is the judge of their validity. */
const state = { ...DEFAULTS };
let shown = null;
let firstAnswer = true;

const charts = new ChartSet({
  phase: $('canvas[data-chart="phase"]'),
  state: $('canvas[data-chart="state"]'),
  control: $('canvas[data-chart="control"]'),
});
charts.onRepaint = () => {
  root.dataset.renderCount = String(Number(root.dataset.renderCount || 0) + 1);
};

const player = new Player(
  (time) => {
    charts.setTime(time);
    showClock(time);
  },
  (playing) => {
    playButton.setAttribute("aria-pressed", String(playing));
    $(".play-label", playButton).textContent = playing ? "Pause" : "Play";
  },
);

const live = new LatestOnly((params) => fetchTrajectory(params, SAMPLES), showAnswer, showError);

/** The animation covers the ideal run and, while the Real world panel is on, the simulated one. */
function fitDuration() {
  if (!shown) return;
  player.setDuration(Math.max(shown.solution.t_final, realWorld.duration));
  showClock(player.time);
}

const realWorld = new RealWorld({
  charts,
  onDuration: fitDuration,
  onAddress: () => writeAddress(),
  onRestart: () => (reducedMotion.matches ? player.seek(0) : player.restart()),
});

// ---- state <-> inputs <-> address bar ----

function readAddress() {
  const search = new URLSearchParams(window.location.search);
  for (const name of PARAMETERS) {
    const value = search.get(name);
    if (value !== null && value.trim() !== "") state[name] = value.trim();
  }
}

function writeInputs() {
  for (const name of PARAMETERS) {
    numbers[name].value = state[name];
    const value = Number(state[name]);
    // Out-of-range values stay in the number box; the slider rests at its nearest end.
    if (state[name] !== "" && Number.isFinite(value)) sliders[name].value = String(value);
  }
  markPreset();
}

// Browsers ignore history updates that come too fast (Chromium: about 200 in 10 s), so during a
// drag the address is written at most every ADDRESS_INTERVAL_MS, and always for the last answer.
const ADDRESS_INTERVAL_MS = 200;
let addressWritten = 0;
let addressTimer = 0;
let addressParams = null;

/** The address holds the case on screen: the last answered start and the Real world panel. */
function writeAddress(params = addressParams) {
  addressParams = params;
  if (!params || addressTimer) return;
  const wait = addressWritten + ADDRESS_INTERVAL_MS - performance.now();
  if (wait > 0) {
    addressTimer = setTimeout(() => {
      addressTimer = 0;
      writeAddress(addressParams);
    }, wait);
    return;
  }
  addressWritten = performance.now();
  const search = new URLSearchParams();
  for (const name of PARAMETERS) search.set(name, params[name]);
  for (const [name, value] of realWorld.addressEntries()) search.set(name, value);
  const next = `${window.location.pathname}?${search}${window.location.hash}`;
  if (next !== `${window.location.pathname}${window.location.search}${window.location.hash}`) {
    history.replaceState(history.state, "", next);
  }
}

function request() {
  live.submit({ ...state });
  realWorld.submit(state);
}

function markPreset() {
  for (const button of $$("[data-preset]")) {
    const same = PARAMETERS.every((name) => Number(button.dataset[name]) === Number(state[name]) && state[name] !== "");
    button.setAttribute("aria-pressed", String(same));
  }
}

let busyTimer = 0;
function markBusy() {
  // While a slider is dragged, screen readers wait and then announce the settled result once.
  resultsLive.setAttribute("aria-busy", "true");
  clearTimeout(busyTimer);
  busyTimer = setTimeout(() => resultsLive.setAttribute("aria-busy", "false"), 500);
}

// ---- answers ----

function setResult(key, text, none = false) {
  const element = $(`[data-result="${key}"]`);
  if (element.textContent !== text) element.textContent = text;
  element.classList.toggle("is-none", none);
}

function showAnswer(trajectory, params) {
  const solution = trajectory.solution;
  shown = trajectory;
  clearErrors();
  resultsLive.classList.remove("is-stale");

  const hasSwitch = solution.t_switch !== null;
  setResult("case", CASE_TEXT[solution.case] || solution.case);
  setResult("t_final", quantity(solution.t_final, "s"));
  setResult("t_switch", hasSwitch ? quantity(solution.t_switch, "s") : "no switch", !hasSwitch);
  setResult("first_control", solution.first_control !== null ? quantity(solution.first_control, "m/s²") : "none", solution.first_control === null);
  setResult("second_control", solution.second_control !== null ? quantity(solution.second_control, "m/s²") : "no switch", solution.second_control === null);
  setResult("v_switch", solution.v_switch !== null ? quantity(solution.v_switch, "m/s") : "no switch", solution.v_switch === null);
  setResult("x_switch", solution.x_switch !== null ? quantity(solution.x_switch, "m") : "no switch", solution.x_switch === null);
  setResult("u_max", quantity(solution.u_max, "m/s²"));
  setResult("switches", String(solution.switches));

  const dot = $("#case-dot");
  dot.classList.toggle("is-minus", solution.first_control !== null && solution.first_control < 0);
  dot.classList.toggle("is-plus", solution.first_control !== null && solution.first_control > 0);

  showLegend(solution);
  describeCharts(solution);

  player.setDuration(Math.max(solution.t_final, realWorld.duration));
  charts.time = player.time;
  charts.setTrajectory(trajectory);
  showClock(player.time);
  writeAddress(params);
  markPreset();
  realWorld.setIdeal(solution);

  if (firstAnswer) {
    firstAnswer = false;
    if (!reducedMotion.matches) player.play();
  }
}

function showLegend(solution) {
  const arcs = [
    ["#legend-first-arc", "First arc", solution.first_control],
    ["#legend-second-arc", "Second arc", solution.second_control],
  ];
  for (const [id, name, value] of arcs) {
    const swatch = $(id);
    const item = swatch.closest("li");
    item.hidden = value === null;
    swatch.classList.toggle("is-minus", value !== null && value < 0);
    swatch.classList.toggle("is-plus", value !== null && value > 0);
    $(`${id}-text`).textContent = value === null ? name : `${name}, u = ${signedControl(value)}`;
  }
}

function describeCharts(s) {
  const start = `Start at x = ${fixed3(s.x0)} m, v = ${fixed3(s.v0)} m/s.`;
  let phase;
  if (s.case === "origin") phase = "The state is already at the origin; there is no trajectory.";
  else if (s.switches === 0) phase = `${start} One arc with u = ${fixed3(s.first_control)} m/s² along the switching curve into the origin.`;
  else phase = `${start} First arc with u = ${fixed3(s.first_control)} m/s² to the switch at x = ${fixed3(s.x_switch)} m, v = ${fixed3(s.v_switch)} m/s; second arc with u = ${fixed3(s.second_control)} m/s² along the switching curve into the origin.`;
  $('canvas[data-chart="phase"]').setAttribute("aria-label", `Phase plane. ${phase}`);
  const switchText = s.t_switch !== null ? `, switching at ${fixed3(s.t_switch)} s` : ", without a switch";
  $('canvas[data-chart="state"]').setAttribute("aria-label", `Position and velocity over time: both reach zero at ${fixed3(s.t_final)} s${switchText}.`);
  $('canvas[data-chart="control"]').setAttribute("aria-label", s.first_control === null
    ? "Control over time: zero, nothing to do."
    : `Control over time: ${fixed3(s.first_control)} m/s²${s.second_control !== null ? ` until ${fixed3(s.t_switch)} s, then ${fixed3(s.second_control)} m/s²` : ""} until ${fixed3(s.t_final)} s, then zero.`);
}

function clearErrors() {
  for (const name of PARAMETERS) {
    fieldErrors[name].hidden = true;
    fieldErrors[name].textContent = "";
    numbers[name].removeAttribute("aria-invalid");
  }
  status.textContent = "";
  status.classList.remove("is-error");
}

function showError(error) {
  clearErrors();
  const detail = error instanceof ApiError ? error.detail : "Something went wrong while computing this case.";
  const parameter = error instanceof ApiError ? error.parameter : null;
  if (parameter && fieldErrors[parameter]) {
    fieldErrors[parameter].textContent = detail;
    fieldErrors[parameter].hidden = false;
    numbers[parameter].setAttribute("aria-invalid", "true");
    status.textContent = shown ? "The charts still show the last valid case." : "";
  } else {
    status.textContent = shown ? `${detail} The charts still show the last valid case.` : detail;
    status.classList.add("is-error");
  }
  if (shown) resultsLive.classList.add("is-stale");
}

// ---- animation ----

function showClock(time) {
  const duration = player.duration;
  clock.textContent = `t = ${fixed3(time)} s of ${fixed3(duration)} s`;
  scrub.value = String(duration > 0 ? Math.round((time / duration) * 1000) : 0);
  scrub.setAttribute("aria-valuetext", `${fixed3(time)} seconds`);
}

playButton.addEventListener("click", () => player.toggle());
speedSelect.addEventListener("change", () => player.setSpeed(Number(speedSelect.value)));
scrub.addEventListener("input", () => {
  player.pause();
  player.seek((Number(scrub.value) / 1000) * player.duration);
});

// ---- controls ----

for (const name of PARAMETERS) {
  sliders[name].addEventListener("input", () => {
    state[name] = sliders[name].value;
    numbers[name].value = state[name];
    markBusy();
    request();
  });
  numbers[name].addEventListener("change", () => {
    state[name] = numbers[name].value.trim();
    const value = Number(state[name]);
    if (state[name] !== "" && Number.isFinite(value)) sliders[name].value = String(value);
    request();
  });
}

form.addEventListener("submit", (event) => {
  event.preventDefault();
  for (const name of PARAMETERS) state[name] = numbers[name].value.trim();
  writeInputs();
  request();
  player.restart();
});

function loadCase(values) {
  for (const name of PARAMETERS) state[name] = values[name];
  writeInputs();
  request();
  if (reducedMotion.matches) player.seek(0);
  else player.restart();
}

for (const button of $$("[data-preset]")) {
  button.addEventListener("click", () => loadCase({ x0: button.dataset.x0, v0: button.dataset.v0, u_max: button.dataset.u_max }));
}

// ---- worked examples and the API section ----

async function fillExample(article) {
  const params = { x0: article.dataset.x0, v0: article.dataset.v0, u_max: article.dataset.u_max };
  const solution = await fetchSolution(params);
  const units = { t_final: "s", t_switch: "s", first_control: "m/s²", second_control: "m/s²", x_switch: "m", v_switch: "m/s" };
  for (const element of $$("[data-example-value]", article)) {
    const key = element.dataset.exampleValue;
    const value = solution[key];
    element.textContent = value === null || value === undefined ? "—" : quantity(value, units[key]);
  }
}

function fillExamples() {
  const articles = $$("[data-example]");
  Promise.allSettled(articles.map(fillExample)).then((outcomes) => {
    const failed = outcomes.find((outcome) => outcome.status === "rejected");
    if (failed) {
      const detail = failed.reason instanceof ApiError ? failed.reason.detail : "unknown error";
      $("#example-status").textContent = `The example values could not be computed: ${detail}`;
    }
  });
  for (const button of $$("[data-load-example]")) {
    const article = $(`[data-example="${button.dataset.loadExample}"]`);
    button.addEventListener("click", () => {
      loadCase({ x0: article.dataset.x0, v0: article.dataset.v0, u_max: article.dataset.u_max });
      $("#simulator").scrollIntoView({ block: "start" });
    });
  }
}

for (const element of $$("[data-origin]")) element.textContent = window.location.origin;

export { charts, player };

readAddress();
writeInputs();
realWorld.readAddress(new URLSearchParams(window.location.search));
request();
fillExamples();
if (reducedMotion.matches) $(".chart-sub").textContent = "position x across, velocity v up; press Play to animate";
