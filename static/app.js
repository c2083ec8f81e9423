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
//   js/drag.js      PhaseDrag: a click on the phase plane moves the start, the markers drag
//   js/field.js     TimeField: the time-to-go field and isochrones under the phase plane
//   js/welcome.js   Welcome: the welcome's chart of t_final against u_max (welcome-chart.js)
//   js/compare.js   Compare: the Other criteria panel, /compare's three schedules (compare-chart.js)
//
// The page computes no control: every number it shows comes from an API answer.
// For tests and measurements, <html data-render-count> counts chart repaints.
// It exports the live chart set and player, so another panel can draw overlays on them:
//   import { charts } from "/app.js"; charts.setOverlays([{ label, t, x, v, u }]);

import { ApiError, LatestOnly, fetchSolution } from "./js/api.js";
import { idealOf } from "./js/arcs.js";
import { ChartSet } from "./js/charts.js";
import { fixed3, quantity, richText, signedControl } from "./js/format.js";
import { Compare } from "./js/compare.js";
import { PhaseDrag } from "./js/drag.js";
import { TimeField } from "./js/field.js";
import { Player } from "./js/player.js";
import { RealWorld } from "./js/realworld.js";
import { Welcome } from "./js/welcome.js";
import { OPERATIONS } from "/js/spec.js";

// Every parameter's range, default, unit and slider range comes from the server's one table.
const SPEC = OPERATIONS.solve;
/** The start: a slider and a box each, always sent. */
const START = ["x0", "v0", "u_max"];
/** The options, in the Options disclosure: a box each, sent (and in the address) only when set. */
const OPTIONS = ["x_target", "v_target", "u_min", "v_max", "v_min"];
const PARAMETERS = [...START, ...OPTIONS];
const DEFAULTS = { x0: "8", v0: "2", u_max: "3", ...Object.fromEntries(OPTIONS.map((name) => [name, ""])) };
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
const caseLine = (solution) => `${CASE_TEXT[solution.case] || solution.case}: ${profileText(solution.profile)}.`;

const SUPERSCRIPT = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹" };
/** A bound as a reader writes it: "10¹²", "−10⁻¹²", "1000". */
function boundText(value) {
  const exponent = Math.log10(Math.abs(value));
  const sign = value < 0 ? "−" : "";
  if (Number.isInteger(exponent) && Math.abs(exponent) >= 4) return `${sign}10${String(exponent).replace(/./g, (c) => SUPERSCRIPT[c])}`;
  return fixed3(value).replace(/\.?0+$/, "");
}
const what = (name) => SPEC[name].description.replace(/ \(.*$/, "").replace(/[,:].*$/, "").replace(/^./, (c) => c.toLowerCase());

/** A decimal number as the API reads one: digits with an optional point and exponent. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** What is wrong with each field, as { name: message }; empty when every field is valid. The
 *  rules are the API's own (its table); rules between fields are left to the API. */
function checkStart(values) {
  const problems = {};
  for (const name of PARAMETERS) {
    const text = String(values[name] ?? "").trim();
    const { min, max, unit } = SPEC[name];
    const typed = `“${text.length > 24 ? `${text.slice(0, 24)}…` : text}”`;
    const range = `${boundText(min)} to ${boundText(max)} ${unit}`;
    if (text === "") {
      if (START.includes(name)) problems[name] = `Enter ${what(name)}, a number in ${unit}.`;
    } else if (/^[+-]?\d*,\d+$/.test(text)) {
      problems[name] = `${typed} is not a number: use a point as the decimal separator, as in ${text.replace(",", ".")}.`;
    } else if (!DECIMAL.test(text)) {
      problems[name] = `${typed} is not a number. Enter ${what(name)} in ${unit}, for example ${DEFAULTS[name] || SPEC[name].slider?.min || 1}.`;
    } else {
      const value = Number(text);
      if (name === "u_max" && value <= 0) {
        problems[name] = `The control bound u_max must be greater than 0, and ${typed} is not: it is the size of the strongest push.`;
      } else if (min > 0 && value <= 0) {
        problems[name] = `${name} must be greater than 0, and ${typed} is not.`;
      } else if (max < 0 && value >= 0) {
        problems[name] = `${name} must be less than 0, and ${typed} is not: it is a push or a speed the other way.`;
      } else if (!(value >= min && value <= max)) {
        problems[name] = `${name} must be from ${range}; ${typed} is outside that range.`;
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

const sliders = Object.fromEntries(START.map((name) => [name, $(`input[type="range"][data-param="${name}"]`)]));
// The sliders' ranges and the options' hints, from the server's table.
for (const name of START) {
  const { min, max, step } = SPEC[name].slider;
  Object.assign(sliders[name], { min: String(min), max: String(max), step: String(step) });
}
for (const name of OPTIONS) {
  const { min, max, unit, default: fallback, absent } = SPEC[name];
  const empty = absent ?? `${fallback}`;
  // What an empty box means, short enough for it ("−u_max"; "none" for "no velocity limit");
  // the hint below says it in full.
  const short = absent?.startsWith("no ") ? "none" : absent?.replace(/[;(].*$/, "").trim();
  $(`#${name}-number`).placeholder = short ?? empty;
  $(`[data-hint-for="${name}"]`).replaceChildren(richText(`${SPEC[name].description} Empty: ${empty}. ${boundText(min)} to ${boundText(max)} ${unit}.`));
}
const optionsBox = $("#options");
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

const field = new TimeField(charts, {
  toggle: $("#field-toggle"),
  legend: $$("[data-field-legend], [data-field-readout]"),
  regions: $$("[data-region-legend]"),
  scaleTop: $("[data-field-top]"),
  readout: $("[data-field-readout]"),
  status: $("#field-status"),
}, { x: [SPEC.x0.slider.min, SPEC.x0.slider.max], v: [SPEC.v0.slider.min, SPEC.v0.slider.max] }, () => writeAddress());

const compare = new Compare($("#compare"), () => writeAddress());

const live = new LatestOnly((params) => fetchSolution({ ...params, curve: true }), showAnswer, showError);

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
    if (sliders[name] && state[name] !== "" && Number.isFinite(value)) sliders[name].value = String(value);
  }
  // Options that are set show themselves.
  if (OPTIONS.some((name) => state[name] !== "")) optionsBox.open = true;
  markPreset();
}

/** What the API is asked: the start, and the options that are set. */
function paramsOf(values) {
  return Object.fromEntries(PARAMETERS.filter((name) => START.includes(name) || String(values[name]).trim() !== "").map((name) => [name, String(values[name]).trim()]));
}

// Browsers ignore history updates that come too fast (Chromium: about 200 in 10 s), so during a
// drag the address is written at most every ADDRESS_INTERVAL_MS, and always for the last answer.
const ADDRESS_INTERVAL_MS = 200;
let addressWritten = 0;
let addressTimer = 0;
let addressParams = null;

/** The address holds the case on screen: the last answered start, and the field, the Other
 * criteria and the Real world panels when they are on. */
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
  for (const [name, value] of Object.entries(params)) search.set(name, value);
  for (const panel of [field, compare, realWorld]) {
    for (const [name, value] of panel.addressEntries()) search.set(name, value);
  }
  const next = `${window.location.pathname}?${search}${window.location.hash}`;
  if (next !== `${window.location.pathname}${window.location.search}${window.location.hash}`) {
    history.replaceState(history.state, "", next);
  }
}

function request() {
  const problems = checkStart(state);
  if (Object.keys(problems).length > 0) showProblems(problems);
  else live.submit(paramsOf(state));
  // The panel asks /simulate in any case; for a bad start it says there is nothing to simulate.
  realWorld.submit(paramsOf(state));
}

function markPreset() {
  for (const button of $$("[data-preset]")) {
    const same = PARAMETERS.every((name) => {
      const preset = button.dataset[name] ?? "";
      return preset === "" ? state[name] === "" : state[name] !== "" && Number(preset) === Number(state[name]);
    });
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
  for (const key of ["t_final", "t_switch", "first_control", "second_control", "v_switch", "x_switch", "u_max", "switches", "profile", "switch_times"]) setResult(key, "—", true);
  setResult("glance", "—", true);
  $("#case-dot").classList.remove("is-minus", "is-plus");
  // The charts draw nothing yet, so their legends have nothing to explain.
  for (const legend of $$(".legend")) legend.hidden = true;
  showPlayable();
  showClock(0);
}

/** What the charts draw of a solution: its arcs as columns, its marks and the switching curve. */
function showAnswer(solution, params) {
  shown = solution;
  clearErrors();
  resultsLive.classList.remove("is-stale");

  const hasSwitch = solution.t_switch !== null;
  setResult("case", caseLine(solution), false, true);
  setResult("t_final", quantity(solution.t_final, "s"));
  setResult("t_switch", hasSwitch ? quantity(solution.t_switch, "s") : "no switch", !hasSwitch);
  setResult("first_control", solution.first_control !== null ? signedControl(solution.first_control) : "none", solution.first_control === null);
  setResult("second_control", solution.second_control !== null ? signedControl(solution.second_control) : "no switch", solution.second_control === null);
  setResult("v_switch", solution.v_switch !== null ? quantity(solution.v_switch, "m/s") : "no switch", solution.v_switch === null);
  setResult("x_switch", solution.x_switch !== null ? quantity(solution.x_switch, "m") : "no switch", solution.x_switch === null);
  setResult("u_max", quantity(solution.u_max, "m/s²"));
  setResult("switches", String(solution.switches));
  setResult("profile", solution.profile.replaceAll("_", "-"));
  setResult("switch_times", solution.switch_times.length ? solution.switch_times.map((t) => quantity(t, "s")).join(", ") : "no switch", solution.switch_times.length === 0);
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
  charts.setIdeal(idealOf(solution));
  field.setCase(params);
  compare.setSolution(solution, params);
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
  const controls = (solution.arcs || []).map((arc) => arc.u);
  const shows = {
    start: solution.case !== "origin",
    switch: solution.x_switch !== null && solution.v_switch !== null,
    "switch-instant": solution.t_switch !== null,
    "u-minus": controls.some((u) => u !== null && u < 0),
    "u-plus": controls.some((u) => u !== null && u > 0),
  };
  for (const item of $$("[data-legend]")) item.hidden = !shows[item.dataset.legend];
  // The path's arcs are coloured by their control: one entry for each control it takes.
  const arcs = solution.arcs || [];
  const takes = {
    plus: arcs.find((arc) => arc.u > 0),
    minus: arcs.find((arc) => arc.u < 0),
    coast: arcs.find((arc) => arc.u === 0),
  };
  for (const item of $$("[data-arc]")) {
    const arc = takes[item.dataset.arc];
    item.hidden = !arc;
    if (!arc) continue;
    const what = arc.u > 0 ? "pushing" : arc.u < 0 ? "braking" : "coasting at a speed limit";
    $("[data-arc-text]", item).textContent = `path, ${what}: u = ${arc.u === 0 ? "0" : signedControl(arc.u)}`;
  }
  // With an asymmetric bound the lower level is u_min; the target is the origin only at (0, 0).
  const symmetric = solution.u_min === undefined || solution.u_min === null || solution.u_min === -solution.u_max;
  const symbol = (tag, text) => Object.assign(document.createElement(tag), { textContent: text });
  for (const label of $$("[data-lower-bound]")) {
    const level = symmetric ? ["−", symbol("var", "u"), symbol("sub", "max")] : [symbol("var", "u"), symbol("sub", "min")];
    label.replaceChildren(symbol("var", "u"), " = ", ...level);
  }
  const atOrigin = (solution.x_target ?? 0) === 0 && (solution.v_target ?? 0) === 0;
  $("[data-target-name]").textContent = atOrigin ? "origin" : "target";
}

function describeCharts(s) {
  const target = (s.x_target ?? 0) === 0 && (s.v_target ?? 0) === 0 ? "the origin" : `the target (x = ${fixed3(s.x_target)} m, v = ${fixed3(s.v_target)} m/s)`;
  const start = `Start at x = ${fixed3(s.x0)} m, v = ${fixed3(s.v0)} m/s.`;
  const arcs = s.arcs || [];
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
  $('canvas[data-chart="phase"]').setAttribute("aria-label", `Phase plane. ${phase}`);
  const switchText = s.switch_times.length ? `, switching at ${s.switch_times.map(fixed3).join(", ")} s` : ", without a switch";
  $('canvas[data-chart="state"]').setAttribute("aria-label", `Position and velocity over time: they reach ${target} at ${fixed3(s.t_final)} s${switchText}.`);
  $('canvas[data-chart="control"]').setAttribute("aria-label", arcs.length === 0
    ? "Control over time: zero, nothing to do."
    : `Control over time: ${arcs.map((arc) => `${control(arc.u)} until ${fixed3(arc.t_end)} s`).join(", then ")}, then zero.`);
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

/** Panels that follow the case once the user has let go (a slider released, a box left, a
 *  marker dropped, a preset): each gets the parameters as the API is asked them. */
const settledHooks = [];
function settled() {
  if (Object.keys(checkStart(state)).length > 0) return;
  const params = paramsOf(state);
  for (const hook of settledHooks) hook(params);
}

const welcome = new Welcome($("#welcome"));
settledHooks.push((params) => welcome.update(params));

for (const name of START) {
  sliders[name].addEventListener("input", () => {
    state[name] = sliders[name].value;
    numbers[name].value = state[name];
    request();
  });
  // A slider fires change when it is let go (or stepped from the keyboard).
  sliders[name].addEventListener("change", settled);
}

/** Values set on the phase plane, as if typed into their boxes. */
function applyValues(changes) {
  Object.assign(state, changes);
  writeInputs();
  request();
}

// While a slider is dragged (by a pointer, not stepped from the keyboard) or a marker is, the
// field is asked on a coarser grid; letting go asks the full one.
for (const name of START) sliders[name].addEventListener("pointerdown", () => field.setDragging(true));
for (const type of ["pointerup", "pointercancel"]) window.addEventListener(type, () => field.setDragging(false));

const phaseCanvases = [$('canvas[data-chart="phase"]'), $('canvas[data-chart="glance"]')];
charts.phaseCharts.forEach((chart, k) => {
  new PhaseDrag(phaseCanvases[k], chart, {
    onStart: () => {
      charts.freezeView(true);
      field.setDragging(true);
    },
    onMove: applyValues,
    onEnd: () => {
      charts.freezeView(false);
      field.setDragging(false);
      settled();
    },
    onHover: (point) => field.hover(point),
  });
});
for (const name of PARAMETERS) {
  const slider = sliders[name];
  // An option updates as it is typed; a start box when it is left (its slider moves live).
  numbers[name].addEventListener(slider ? "change" : "input", () => {
    state[name] = numbers[name].value.trim();
    const value = Number(state[name]);
    if (slider && state[name] !== "" && Number.isFinite(value)) slider.value = String(value);
    request();
    settled();
  });
  // The boxes are text fields (so a mistyped value stays visible next to its message); the
  // arrow keys step them as they would a number field, by the slider's step.
  numbers[name].addEventListener("keydown", (event) => {
    if (event.key !== "ArrowUp" && event.key !== "ArrowDown") return;
    const value = Number(numbers[name].value.trim());
    if (numbers[name].value.trim() === "" || !Number.isFinite(value)) return;
    event.preventDefault();
    const step = Number(slider ? slider.step : SPEC[name].slider?.step ?? 0.1) * (event.shiftKey ? 10 : 1);
    const next = Math.round((value + (event.key === "ArrowUp" ? step : -step)) / step) * step;
    // Round away the binary noise of the multiplication (0.30000000000000004).
    numbers[name].value = String(Number(next.toPrecision(12)));
    numbers[name].dispatchEvent(new Event(slider ? "change" : "input"));
  });
}

form.addEventListener("submit", (event) => {
  event.preventDefault();
  for (const name of PARAMETERS) state[name] = numbers[name].value.trim();
  writeInputs();
  request();
  settled();
  // Invalid values leave the last valid case on screen as it was.
  if (Object.keys(checkStart(state)).length === 0) player.restart();
});

function loadCase(values) {
  for (const name of PARAMETERS) state[name] = values[name] ?? "";
  writeInputs();
  request();
  settled();
  if (reducedMotion.matches) player.seek(0);
  else player.restart();
}

for (const button of $$("[data-preset]")) {
  button.addEventListener("click", () => loadCase(Object.fromEntries(PARAMETERS.map((name) => [name, button.dataset[name]]))));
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
  // The values are asked when the browser is idle; the buttons work at once.
  whenIdle(() =>
    Promise.allSettled(articles.map(fillExample)).then((outcomes) => {
      const failed = outcomes.find((outcome) => outcome.status === "rejected");
      if (failed) {
        const detail = failed.reason instanceof ApiError ? failed.reason.detail : "unknown error";
        $("#example-status").textContent = `The example values could not be computed: ${detail}`;
      }
      // For scripts and tests: every example's answer is in.
      document.documentElement.dataset.examples = failed ? "failed" : "filled";
    }),
  );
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

/** Runs `work` when the browser is idle (within a second at most). */
function whenIdle(work) {
  if ("requestIdleCallback" in window) window.requestIdleCallback(() => work(), { timeout: 1000 });
  else setTimeout(work, 200);
}

// ?model=jerk: js/jerk-page.js takes the simulator's place and the address bar.
if (new URLSearchParams(window.location.search).get("model") !== "jerk") {
  readAddress();
  writeInputs();
  const search = new URLSearchParams(window.location.search);
  for (const panel of [field, compare, realWorld]) panel.readAddress(search);
  request();
  // The welcome's batch and the worked examples' answers are asked once the first answer has
  // been handled and the browser is idle, so that they do not lengthen the page's first tasks.
  whenIdle(settled);
}
fillExamples();
if (reducedMotion.matches) $(".chart-sub").textContent = "position x across, velocity v up; press Play to animate";
