// app.js — entry point of the bangbang page: wires the controls, the address bar, the results,
// the presets, the worked examples and the animation to the API and the charts.
//
// Module map:
//   app.js          this file: DOM wiring and page state (the three inputs, as typed)
//   js/realworld.js the "Real world" panel: /simulate under a real controller, drawn as an overlay
//   js/api.js       fetch /solve, /trajectory, /simulate; ApiError; LatestOnly (coalesced live requests)
//   js/arcs.js      the arcs as columns and exact Bézier segments, the state at a time
//   js/format.js    number formatting ("4.066 s", "−3.000 m/s²")
//   js/charts.js    ChartSet: phase plane, x/v over time, u over time, with overlays
//   js/player.js    Player: animation clock with play/pause, speed and looping
//
// The page computes no control: every number it shows comes from an API answer.
// For tests and measurements, <html data-render-count> counts chart repaints.
// It exports the live chart set and player, so another panel can draw overlays on them:
//   import { charts } from "/app.js"; charts.setOverlays([{ label, t, x, v, u }]);

import { ApiError, LatestOnly, fetchCase, fetchSolution } from "./js/api.js";
import { pathOfArcs, polylineSegments } from "./js/arcs.js";
import { ChartSet } from "./js/charts.js";
import { fixed3, quantity, richText, signedControl } from "./js/format.js";
import { Player } from "./js/player.js";
import { RealWorld } from "./js/realworld.js";

const PARAMETERS = ["x0", "v0", "u_max"];
const DEFAULTS = { x0: "8", v0: "2", u_max: "3" };
const CASE_TEXT = {
  above_curve: "Above the switching curve: push with −u_max, switch once, finish with +u_max.",
  below_curve: "Below the switching curve: push with +u_max, switch once, finish with −u_max.",
  on_curve: "On the switching curve: one braking arc straight into the origin, no switch.",
  origin: "Already at rest at the origin: there is nothing to do.",
};

// The API's ranges for the start (see /docs). The sliders cover only the usual part of them;
// any value in these ranges may be typed into a box.
const LIMITS = {
  x0: { min: -1e12, max: 1e12, range: "−10¹² to 10¹²", unit: "m", what: "the initial position x0" },
  v0: { min: -1e12, max: 1e12, range: "−10¹² to 10¹²", unit: "m/s", what: "the initial velocity v0" },
  u_max: { min: 1e-12, max: 1e12, range: "10⁻¹² to 10¹²", unit: "m/s²", what: "the control bound u_max" },
};
/** A decimal number as the API reads one: digits with an optional point and exponent. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** What is wrong with each start field, as { name: message }; empty when all three are valid. */
function checkStart(values) {
  const problems = {};
  for (const name of PARAMETERS) {
    const text = String(values[name] ?? "").trim();
    const { min, max, range, unit, what } = LIMITS[name];
    const typed = `“${text.length > 24 ? `${text.slice(0, 24)}…` : text}”`;
    if (text === "") {
      problems[name] = `Enter ${what}, a number in ${unit}.`;
    } else if (/^[+-]?\d*,\d+$/.test(text)) {
      problems[name] = `${typed} is not a number: use a point as the decimal separator, as in ${text.replace(",", ".")}.`;
    } else if (!DECIMAL.test(text)) {
      problems[name] = `${typed} is not a number. Enter ${what} in ${unit}, for example ${DEFAULTS[name]}.`;
    } else {
      const value = Number(text);
      if (name === "u_max" && value <= 0) {
        problems[name] = `The control bound u_max must be greater than 0, and ${typed} is not: it is the size of the strongest push, which acts in either direction.`;
      } else if (!(value >= min && value <= max)) {
        problems[name] = `${what[0].toUpperCase()}${what.slice(1)} must be from ${range} ${unit}; ${typed} is outside that range.`;
      }
    }
  }
  return problems;
}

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
const numbers = Object.fromEntries(PARAMETERS.map((name) => [name, $(`#${name}-number`)]));
const fieldErrors = Object.fromEntries(PARAMETERS.map((name) => [name, $(`[data-error-for="${name}"]`)]));

/** The three inputs exactly as the user typed them. They are checked here against the API's own
 *  rules (checkStart) so that every bad field gets its message at once; the API remains the judge
 *  of anything else. */
const state = { ...DEFAULTS };
let shown = null;

const charts = new ChartSet({
  phase: $('canvas[data-chart="phase"]'),
  state: $('canvas[data-chart="state"]'),
  control: $('canvas[data-chart="control"]'),
  glance: $('canvas[data-chart="glance"]'),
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

const live = new LatestOnly(fetchCase, showAnswer, showError);

/** The animation covers the ideal run and, while the Real world panel is on, the simulated one. */
function fitDuration() {
  if (!shown) return;
  player.setDuration(Math.max(shown.t_final, realWorld.duration));
  showPlayable();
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
  const problems = checkStart(state);
  if (Object.keys(problems).length > 0) showProblems(problems);
  else live.submit({ ...state });
  // The panel asks /simulate in any case; for a bad start it says there is nothing to simulate.
  realWorld.submit(state);
}

function markPreset() {
  for (const button of $$("[data-preset]")) {
    const same = PARAMETERS.every((name) => Number(button.dataset[name]) === Number(state[name]) && state[name] !== "");
    button.setAttribute("aria-pressed", String(same));
  }
}

/** The answer in one short line, for the phone's glance and for screen readers:
 *  "t_final 4.066 s, one switch at 2.366 s". */
function summaryOf(solution) {
  const times = solution.switch_times ?? (solution.t_switch !== null ? [solution.t_switch] : []);
  const switches = times.length === 0 ? "no switch"
    : times.length === 1 ? `one switch at ${quantity(times[0], "s")}`
    : `${times.length} switches, at ${times.map(fixed3).join(", ")} s`;
  return `t_final ${quantity(solution.t_final, "s")}, ${switches}`;
}

// Screen readers hear the summary once the answer has settled, not every step of a drag.
const SETTLED_MS = 500;
let summaryTimer = 0;
function announce(text) {
  clearTimeout(summaryTimer);
  summaryTimer = setTimeout(() => {
    $("#results-summary").textContent = text.replace("t_final", "Minimum time");
  }, SETTLED_MS);
}

// ---- answers ----

const written = new Map();
/** Writes a result; `rich` text gets its symbols typeset (u_max as u with a subscript). */
function setResult(key, text, none = false, rich = false) {
  const element = $(`[data-result="${key}"]`);
  if (written.get(key) !== text) {
    written.set(key, text);
    if (rich) element.replaceChildren(richText(text));
    else element.textContent = text;
  }
  element.classList.toggle("is-none", none);
}

/** Nothing valid has been shown yet: say so, instead of numbers. */
function showNothing(caseText) {
  setResult("case", caseText, false, true);
  for (const key of ["t_final", "t_switch", "first_control", "second_control", "v_switch", "x_switch", "u_max", "switches"]) setResult(key, "—", true);
  setResult("glance", "—", true);
  $("#case-dot").classList.remove("is-minus", "is-plus");
  // The charts draw nothing yet, so their legends have nothing to explain.
  for (const legend of $$(".legend")) legend.hidden = true;
  showPlayable();
  showClock(0);
}

/** What the charts draw of a solution: its arcs as columns, its marks and the switching curve. */
function idealOf(solution, curve) {
  const start = [solution.x0, solution.v0];
  const path = pathOfArcs(solution.arcs, start);
  const switches = [];
  for (let k = 1; k < path.u.length; k += 1) {
    if (path.u[k] !== path.u[k - 1]) switches.push({ t: path.t[k], x: path.x[k], v: path.v[k] });
  }
  return {
    path,
    curve: curve && curve.x.length >= 2 ? polylineSegments(curve.x, curve.v) : null,
    start: solution.case === "origin" ? null : start,
    target: [solution.x_target ?? 0, solution.v_target ?? 0],
    switches,
    controls: [solution.u_min ?? -solution.u_max, solution.u_max],
    t_final: solution.t_final,
  };
}

function showAnswer({ solution, curve }, params) {
  shown = solution;
  clearErrors();
  resultsLive.classList.remove("is-stale");

  const hasSwitch = solution.t_switch !== null;
  setResult("case", CASE_TEXT[solution.case] || solution.case, false, true);
  setResult("t_final", quantity(solution.t_final, "s"));
  setResult("t_switch", hasSwitch ? quantity(solution.t_switch, "s") : "no switch", !hasSwitch);
  setResult("first_control", solution.first_control !== null ? signedControl(solution.first_control) : "none", solution.first_control === null);
  setResult("second_control", solution.second_control !== null ? signedControl(solution.second_control) : "no switch", solution.second_control === null);
  setResult("v_switch", solution.v_switch !== null ? quantity(solution.v_switch, "m/s") : "no switch", solution.v_switch === null);
  setResult("x_switch", solution.x_switch !== null ? quantity(solution.x_switch, "m") : "no switch", solution.x_switch === null);
  setResult("u_max", quantity(solution.u_max, "m/s²"));
  setResult("switches", String(solution.switches));
  setResult("glance", summaryOf(solution), false, true);
  announce(summaryOf(solution));

  const dot = $("#case-dot");
  dot.classList.toggle("is-minus", solution.first_control !== null && solution.first_control < 0);
  dot.classList.toggle("is-plus", solution.first_control !== null && solution.first_control > 0);

  for (const legend of $$(".legend")) legend.hidden = false;
  showLegend(solution);
  describeCharts(solution);

  player.setDuration(Math.max(solution.t_final, realWorld.duration));
  showPlayable();
  charts.time = player.time;
  charts.setIdeal(idealOf(solution, curve));
  showClock(player.time);
  writeAddress(params);
  markPreset();
  realWorld.setIdeal(solution);

  // The answer may be older than the inputs, which may have become invalid meanwhile.
  const problems = checkStart(state);
  if (Object.keys(problems).length > 0) showProblems(problems);

  // A change plays the motion again for a while (with reduced motion, only after Play).
  player.nudge();
}

function showLegend(solution) {
  // Only what the charts draw: no start marker at the origin, no switch marker or line without
  // a switch, and a control level only if the ideal control takes it.
  const controls = [solution.first_control, solution.second_control];
  const shows = {
    start: solution.case !== "origin",
    switch: solution.x_switch !== null && solution.v_switch !== null,
    "switch-instant": solution.t_switch !== null,
    "u-minus": controls.some((u) => u !== null && u < 0),
    "u-plus": controls.some((u) => u !== null && u > 0),
  };
  for (const item of $$("[data-legend]")) item.hidden = !shows[item.dataset.legend];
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

function flagField(name, message) {
  fieldErrors[name].replaceChildren(richText(message));
  fieldErrors[name].hidden = false;
  numbers[name].setAttribute("aria-invalid", "true");
}

/** Local problems with the start fields: each gets its message, and no request is sent. */
function showProblems(problems) {
  clearErrors();
  const names = Object.keys(problems);
  for (const name of names) flagField(name, problems[name]);
  const which = names.length === 1 ? "One value needs" : `${names.length} values need`;
  status.textContent = shown
    ? `${which} fixing; the message beside each says why. The results and charts still show the last valid case.`
    : `${which} fixing; the message beside each says why.`;
  status.classList.add("is-error");
  if (shown) resultsLive.classList.add("is-stale");
  else showNothing("No case to show yet: fix the values marked in the starting state.");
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
  const problems = checkStart(state);
  if (Object.keys(problems).length > 0) {
    showProblems(problems);
    return;
  }
  clearErrors();
  const detail = error instanceof ApiError ? error.detail : "Something went wrong while computing this case.";
  const parameter = error instanceof ApiError ? error.parameter : null;
  const kept = shown ? " The results and charts still show the last valid case." : "";
  if (parameter && fieldErrors[parameter]) {
    // The API's message names the parameter as the API spells it.
    fieldErrors[parameter].textContent = detail;
    fieldErrors[parameter].hidden = false;
    numbers[parameter].setAttribute("aria-invalid", "true");
    status.textContent = `One value needs fixing; the message beside it says why.${kept}`;
  } else {
    status.textContent = `${detail}${kept}`;
  }
  status.classList.add("is-error");
  if (shown) resultsLive.classList.add("is-stale");
  else showNothing(parameter ? "No case to show yet: fix the value marked in the starting state." : "No case to show: the solver gave no answer.");
}

// ---- animation ----

/** A run of length zero (at rest at the origin) has nothing to play. */
function showPlayable() {
  const idle = !(player.duration > 0);
  playButton.disabled = idle;
  scrub.disabled = idle;
}

function showClock(time) {
  const duration = player.duration;
  clock.textContent = duration > 0 ? `t = ${fixed3(time)} s of ${fixed3(duration)} s` : "at rest: nothing to play";
  scrub.value = String(duration > 0 ? Math.round((time / duration) * 1000) : 0);
  scrub.setAttribute("aria-valuetext", `${fixed3(time)} seconds`);
}

// With reduced motion the animation waits for Play.
player.held = reducedMotion.matches;
playButton.addEventListener("click", () => player.toggle());
// The pointer over the charts asks for the motion again; off screen or in a hidden tab, the
// animation asks for no frames.
const chartsPanel = $(".charts");
chartsPanel.addEventListener("pointerenter", () => player.nudge());
let chartsOnScreen = true;
const showVisibility = () => player.setVisible(chartsOnScreen && !document.hidden);
new IntersectionObserver((entries) => {
  chartsOnScreen = entries[entries.length - 1].isIntersecting;
  showVisibility();
}).observe(chartsPanel);
document.addEventListener("visibilitychange", showVisibility);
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
    request();
  });
  numbers[name].addEventListener("change", () => {
    state[name] = numbers[name].value.trim();
    const value = Number(state[name]);
    if (state[name] !== "" && Number.isFinite(value)) sliders[name].value = String(value);
    request();
  });
  // The boxes are text fields (so a mistyped value stays visible next to its message); the
  // arrow keys step them as they would a number field, by the slider's step.
  numbers[name].addEventListener("keydown", (event) => {
    if (event.key !== "ArrowUp" && event.key !== "ArrowDown") return;
    const value = Number(numbers[name].value.trim());
    if (numbers[name].value.trim() === "" || !Number.isFinite(value)) return;
    event.preventDefault();
    const step = Number(sliders[name].step) * (event.shiftKey ? 10 : 1);
    const next = Math.round((value + (event.key === "ArrowUp" ? step : -step)) / step) * step;
    // Round away the binary noise of the multiplication (0.30000000000000004).
    numbers[name].value = String(Number(next.toPrecision(12)));
    numbers[name].dispatchEvent(new Event("change"));
  });
}

form.addEventListener("submit", (event) => {
  event.preventDefault();
  for (const name of PARAMETERS) state[name] = numbers[name].value.trim();
  writeInputs();
  request();
  // Invalid values leave the last valid case on screen as it was.
  if (Object.keys(checkStart(state)).length === 0) player.restart();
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
  const units = { t_final: "s", t_switch: "s", x_switch: "m", v_switch: "m/s" };
  for (const element of $$("[data-example-value]", article)) {
    const key = element.dataset.exampleValue;
    const value = solution[key];
    // Controls carry their sign, as in the results and the legends: "+3.000 m/s²".
    element.textContent = value === null || value === undefined ? "—" : units[key] ? quantity(value, units[key]) : signedControl(value);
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
