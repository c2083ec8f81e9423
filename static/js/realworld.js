// realworld.js — the "Real world" panel: the start state of the ideal case, run by /simulate
// through a sampled controller on an imperfect plant, drawn over the ideal solution
// (ChartSet.setOverlays) and measured: switches, settling, final state, overshoot, effort.
// Part of the module map in api.js.
//
// The panel is off by default, so the ideal case stays the default view. While it is on, the
// address bar holds real_world=1 and every setting that differs from the API's default; a
// setting that only one controller reads (width, handover_radius) is sent and written only
// for that controller. Every number the panel shows comes from a /simulate answer, or from the
// ideal solution that app.js hands over; the explanations only put those numbers into words.

import { ApiError, LatestOnly, fetchSimulation } from "./api.js";
import { quantity, richText, signedControl } from "./format.js";

/** Enough points to draw a chattering control; the metrics are computed on every step anyway. */
const SAMPLES = 1500;
const SWITCH_PARAM = "real_world";
/** What the panel takes from the ideal case: the start, and the target position (the plant is
 *  translation-invariant). The other options of the ideal case it cannot follow. */
const START = ["x0", "v0", "u_max", "x_target"];
const NOT_SIMULATED = ["v_target", "u_min", "v_max", "v_min"];

/** The API's defaults (see /docs); "" is an absent parameter (rate_limit: no limit). */
const DEFAULTS = {
  controller: "switching_curve",
  sample_period: "0.001",
  gain: "1",
  disturbance: "0",
  viscous: "0",
  coulomb: "0",
  delay: "0",
  noise_std: "0",
  seed: "0",
  rate_limit: "",
  width: "0.05",
  handover_radius: "0.1",
};
const SETTINGS = Object.keys(DEFAULTS);
const NUMERIC = SETTINGS.filter((name) => name !== "controller");
/** Settings that only one controller reads. */
const ONLY_FOR = { width: "boundary_layer", handover_radius: "hybrid" };
/** The rate limit the field offers when it is first ticked (m/s³). */
const RATE_LIMIT_OFFER = "30";

const CONTROLLER_NAME = {
  open_loop: "open loop",
  switching_curve: "switching curve",
  boundary_layer: "boundary layer",
  hybrid: "hybrid (hand-over to linear)",
  fhan: "fhan",
};
const CONTROLLER_HINT = {
  open_loop: "Plays the ideal switch times on a timer and never measures the state.",
  switching_curve: "At every sample: −u_max above the switching curve, +u_max below it.",
  boundary_layer: "The switching law, but close to the curve the push is proportional to the distance from it.",
  hybrid: "The switching law far away, then linear feedback once the state is close to the origin.",
  fhan: "Han’s time-optimal law for a controller that can only act once per sample.",
};

const $ = (selector, root = document) => root.querySelector(selector);
const $$ = (selector, root = document) => [...root.querySelectorAll(selector)];

function isDefault(name, value) {
  const text = String(value).trim();
  if (text === "") return true;
  if (name === "controller") return text === DEFAULTS.controller;
  return DEFAULTS[name] !== "" && Number(text) === Number(DEFAULTS[name]);
}

/** Two values of a setting that the API reads alike ("0.10" and "0.1", "" and the default). */
function sameSetting(name, a, b) {
  if (isDefault(name, a) || isDefault(name, b)) return isDefault(name, a) && isDefault(name, b);
  return name === "controller" ? String(a).trim() === String(b).trim() : Number(a) === Number(b);
}

function relevant(name, controller) {
  return !ONLY_FOR[name] || ONLY_FOR[name] === controller;
}

/** The settings the API needs to hear about: relevant, non-empty and not at their default. */
function changed(settings) {
  return SETTINGS.filter((name) => relevant(name, settings.controller) && !isDefault(name, settings[name]))
    .map((name) => [name, String(settings[name]).trim()]);
}

/** The settings behind a request: its parameters minus the start state, over the defaults. */
function settingsOf(params) {
  const settings = { ...DEFAULTS };
  for (const [name, value] of Object.entries(params)) if (!START.includes(name)) settings[name] = value;
  return settings;
}

const key = (params) => JSON.stringify(Object.entries(params).sort());
const seconds = (value) => quantity(value, "s");
const plural = (count, word, many = `${word}s`) => `${count} ${count === 1 ? word : many}`;
/** A value that shows as 0.000 is zero on this page. */
const nonzero = (value) => Math.abs(value) >= 0.0005;

/** What the page shows in each [data-sim-result]: 3 decimals and a unit, switches as a count. */
const METRICS = {
  switches: (m) => [String(m.switches), false],
  settle_time: (m) => (m.settle_time === null ? ["never settles", true] : [seconds(m.settle_time), false]),
  ideal_t_final: (m) => [seconds(m.ideal_t_final), false],
  time_penalty: (m) => (m.time_penalty === null ? ["—", true] : [seconds(m.time_penalty), false]),
  final_x: (m) => [quantity(m.final_x, "m"), false],
  final_v: (m) => [quantity(m.final_v, "m/s"), false],
  overshoot: (m) => [quantity(m.overshoot, "m"), false],
  effort: (m) => [quantity(m.effort, "m/s"), false],
};

// ---- the explanations: what the student is looking at, with the numbers of this run ----

function settleSentence(m) {
  if (m.settle_time === null) {
    const drift = nonzero(m.final_v) ? `, still moving at v = ${quantity(m.final_v, "m/s")}` : ", at rest";
    return `It never settles: at the end of the run, t = ${seconds(m.duration)}, it is at x = ${quantity(m.final_x, "m")}${drift}.`;
  }
  const penalty = m.time_penalty;
  const when = !nonzero(penalty) ? "right at the ideal time"
    : penalty > 0 ? `${seconds(penalty)} after the ideal ${seconds(m.ideal_t_final)}`
    : `${seconds(-penalty)} before the ideal ${seconds(m.ideal_t_final)}, because it enters the goal circle just before the exact arrival`;
  return `It settles at ${seconds(m.settle_time)}, ${when}.`;
}

/** The ways the plant differs from the model ẍ = u, in words. */
function modelErrors(s) {
  const errors = [];
  const gain = Number(s.gain);
  if (gain === 0) errors.push("an actuator that delivers nothing at all (gain 0)");
  else if (gain !== 1) errors.push(`an actuator that delivers ${s.gain} × the authority the controller assumes`);
  if (Number(s.disturbance) !== 0) errors.push(`a steady disturbance of ${s.disturbance} m/s²`);
  if (Number(s.viscous) > 0) errors.push(`viscous friction c = ${s.viscous} 1/s`);
  if (Number(s.coulomb) > 0) errors.push(`dry friction μ = ${s.coulomb} m/s²`);
  if (s.rate_limit !== "") errors.push(`a control that can change by at most ${s.rate_limit} m/s³`);
  return errors;
}

function listed(items) {
  return items.length <= 1 ? items.join("") : `${items.slice(0, -1).join(", ")} and ${items[items.length - 1]}`;
}

/** One remark per imperfection a feedback law has to live with. */
function imperfectionRemarks(s, m) {
  const remarks = [];
  const gain = Number(s.gain);
  if (gain === 0) remarks.push("With a gain of 0 the actuator does nothing, so no law can move the mass.");
  else if (gain < 1) remarks.push(`The actuator delivers only ${s.gain} × what the law assumes, so every braking arc is weaker than planned: the state overshoots the curve before the law can correct it.`);
  else if (gain > 1) remarks.push(`The actuator is stronger than the law assumes (${s.gain} ×), so braking stops the state short of the curve and the law must switch again.`);
  if (Number(s.disturbance) !== 0) remarks.push(`The disturbance of ${s.disturbance} m/s² pushes all the time, so near the origin the law keeps fighting it.`);
  if (Number(s.viscous) > 0) remarks.push("Viscous friction brakes harder the faster the mass moves, so it slows down more than the law expects.");
  if (Number(s.coulomb) > 0) remarks.push(`Dry friction holds the mass still whenever the push is weaker than μ = ${s.coulomb} m/s².`);
  if (Number(s.delay) > 0) {
    remarks.push(m.delay_steps > 0
      ? `The controller acts on a measurement ${plural(m.delay_steps, "sample")} old, so every correction comes late and every overshoot grows.`
      : "The delay rounds to zero whole samples at this sample period, so it changes nothing.");
  }
  if (Number(s.noise_std) > 0) remarks.push("Measurement noise makes the law react to states that are not there; near the origin, where the distance to the curve is tiny, noise alone can flip the control.");
  if (s.rate_limit !== "") remarks.push(`The rate limit of ${s.rate_limit} m/s³ rounds every switch: the control needs time to swing between its limits, so each reversal comes late.`);
  return remarks;
}

/**
 * The median time between successive switches of a run, read from its output samples; null
 * unless those resolve every switch (spaced closer than one sample period, and showing as many
 * sign changes as the metrics count on the full resolution).
 */
function medianSwitchGap(run, m, period) {
  const { t, u } = run || {};
  if (!t || !u || t.length < 2 || !t.every((time, i) => i === 0 || time - t[i - 1] < period)) return null;
  const times = [];
  let last = 0;
  u.forEach((value, i) => {
    const sign = Math.sign(value);
    if (sign === 0) return;
    if (last !== 0 && sign !== last) times.push(t[i]);
    last = sign;
  });
  if (times.length !== m.switches || times.length < 3) return null;
  const gaps = times.slice(1).map((time, i) => time - times[i]).sort((a, b) => a - b);
  const middle = gaps.length >> 1;
  return gaps.length % 2 ? gaps[middle] : (gaps[middle - 1] + gaps[middle]) / 2;
}

function explain(s, m, ideal, run) {
  const h = `h = ${s.sample_period} s`;
  const period = Number(s.sample_period);
  /** A time as a count of sample periods: "about 4 samples". */
  const inSamples = (time) => {
    const count = Math.max(1, Math.round(time / period));
    return `about ${count === 1 ? "one sample" : plural(count, "sample")} of ${h}`;
  };
  const idealSwitches = ideal ? ideal.switches : 1;
  const chatters = m.switches > idealSwitches + 4;
  const count = plural(m.switches, "switch", "switches");
  const remarks = imperfectionRemarks(s, m);
  const paragraphs = [];

  if (s.controller === "open_loop") {
    const schedule = ideal && ideal.t_switch !== null
      ? `u = ${signedControl(ideal.first_control)} until t_switch = ${seconds(ideal.t_switch)}, then ${signedControl(ideal.second_control)} until ${seconds(ideal.t_final)}, then nothing`
      : "the ideal controls at the ideal times, then nothing";
    paragraphs.push(`Open loop plays the ideal schedule on a timer: ${schedule}. It never measures the state.`);
    const errors = modelErrors(s);
    if (errors.length === 0) {
      paragraphs.push(`With an exact model that is all it takes, and the simulated path lies on the ideal one. ${settleSentence(m)} Now give the model an error: a gain of 0.9 is enough to miss.`);
    } else {
      const overshoot = nonzero(m.overshoot) ? ` On the way the state passes the origin by ${quantity(m.overshoot, "m")}.` : "";
      paragraphs.push(`But the real machine has ${listed(errors)}. The switch instant was computed for the model, so it comes at the wrong moment for the real machine, and the braking that should end exactly at the origin ends somewhere else.${overshoot} Nobody measures the error, so nothing corrects it. ${settleSentence(m)}`);
      paragraphs.push("A feedback law would notice and correct the miss: try the switching-curve controller with the same settings.");
    }
    if (Number(s.noise_std) > 0 || Number(s.delay) > 0) paragraphs.push("Noise and delay change nothing here: the schedule never looks at a measurement.");
    return paragraphs;
  }

  if (s.controller === "switching_curve") {
    paragraphs.push(`The switching law measures the state every ${h}, pushes with −u_max above the switching curve and +u_max below it, and holds that command until the next sample.`);
    if (chatters) {
      const ideally = ideal ? `, where the ideal control needs only ${ideal.switches}` : "";
      const gap = medianSwitchGap(run, m, period);
      const often = gap !== null ? `; the median time between two switches is ${seconds(gap)}, ${inSamples(gap)}` : "";
      const smaller = m.settle_time !== null && remarks.length === 0 ? " A shorter sample period makes the chatter smaller and faster, but it never goes away: the actuator still slams between its limits." : "";
      paragraphs.push(`Between two samples the state crosses the curve unseen, so the control flips up to one sample late, with the state already past the curve. It pushes back, overshoots the curve the other way and flips again: ${count} in all${ideally}${often}. ${settleSentence(m)}${smaller}`);
    } else {
      paragraphs.push(`Here the sampled law stays close to the ideal path: ${count}. ${settleSentence(m)}`);
    }
  } else if (s.controller === "boundary_layer") {
    paragraphs.push(`Within a layer of width w = ${s.width} m around the switching curve, the control stops slamming between its limits: the push is proportional to the distance from the curve, and a damping term lets the state slide in along a gentler curve.`);
    if (chatters) {
      paragraphs.push(`But the layer is too thin for the sample period ${h}: the state crosses it between two samples, so the law chatters like the plain switching law, ${count}. Widen the layer. ${settleSentence(m)}`);
    } else {
      paragraphs.push(`That removes the chattering: ${count}. The price is time. Inside the layer the push is weaker than u_max, so the mass brakes earlier and more gently than the time-optimal law. ${settleSentence(m)} A wider layer is smoother and slower; one too thin for the sample period chatters again.`);
    }
  } else if (s.controller === "hybrid") {
    paragraphs.push(`Far from the target this is the switching law at full effort. Once the measured state comes within R = ${s.handover_radius} of the origin, a linear feedback law (a spring and a damper: u proportional to −x and −v) takes over for good, so near the origin the control no longer flips between its limits.`);
    const overshoot = nonzero(m.overshoot) ? ` Before the hand-over the sampled switching law still overshoots the curve: the state passes the origin by ${quantity(m.overshoot, "m")}.` : "";
    paragraphs.push(chatters
      ? `The switching law still chatters before the state reaches the hand-over circle: ${count}.${overshoot} ${settleSentence(m)}`
      : `${count[0].toUpperCase()}${count.slice(1)} in all.${overshoot} ${settleSentence(m)} The linear finish is gentle and does not chatter, but it is slower than braking at full strength.`);
  } else if (s.controller === "fhan") {
    paragraphs.push(`fhan is a time-optimal law for sampled control itself. It knows the command can only change every ${h}, so instead of aiming at the continuous switching curve, which a sampled law can only overshoot, it plans the last approach in whole samples and blends into a linear finish.`);
    paragraphs.push(chatters
      ? `It still switches ${m.switches} times here${remarks.length ? ": the imperfections below are more than it was designed for" : ""}. ${settleSentence(m)}`
      : `It does not chatter: ${count}. ${settleSentence(m)}${m.time_penalty !== null && m.time_penalty >= period / 2 ? ` That delay is ${inSamples(m.time_penalty)}.` : ""}`);
  }
  paragraphs.push(...remarks);
  return paragraphs;
}

/**
 * The panel. app.js owns the start state, the charts' ideal trajectory, the player and the
 * address bar; it tells the panel about a new start (submit) and a new ideal answer (setIdeal),
 * and the panel calls back when the animation length (onDuration) or the address (onAddress)
 * should change, or the animation should start over (onRestart).
 */
export class RealWorld {
  #charts;
  #hooks;
  #live;
  #settings = { ...DEFAULTS };
  #on = false;
  #start = null;
  #ignored = [];
  #latest = "";
  #simulation = null;
  #params = null;
  #ideal = null;
  #busyTimer = 0;

  constructor({ charts, onDuration, onAddress, onRestart }) {
    this.#charts = charts;
    this.#hooks = { onDuration, onAddress, onRestart };
    this.#live = new LatestOnly((params) => fetchSimulation(params, SAMPLES), (answer, params) => this.#showAnswer(answer, params), (error, params) => this.#showError(error, params));
    this.form = $("#real-world");
    this.toggle = $("#real-world-toggle");
    this.body = $("#real-world-body");
    this.results = $("#sim-results");
    this.live = $("#sim-live");
    this.status = $("#real-world-status");
    this.select = $("#controller");
    this.sliders = Object.fromEntries(NUMERIC.map((name) => [name, $(`input[type="range"][data-sim-param="${name}"]`, this.form)]));
    this.numbers = Object.fromEntries(NUMERIC.map((name) => [name, $(`input[type="number"][data-sim-param="${name}"]`, this.form)]));
    this.errors = Object.fromEntries(SETTINGS.map((name) => [name, $(`[data-error-for="${name}"]`, this.form)]));
    this.rateOn = $("#rate_limit-on");
    this.#bind();
  }

  /** Seconds the animation should run to show the whole simulation; 0 when there is none. */
  get duration() {
    return this.#on && this.#simulation ? this.#simulation.metrics.duration : 0;
  }

  /** Restores the panel from the address: real_world=1, or any setting, turns it on. */
  readAddress(search) {
    let any = false;
    for (const name of SETTINGS) {
      const value = search.get(name);
      if (value !== null && value.trim() !== "") {
        this.#settings[name] = value.trim();
        any = true;
      }
    }
    const flag = search.get(SWITCH_PARAM);
    this.#writeInputs();
    this.#setOn(flag !== null ? flag !== "0" : any, false);
  }

  /** What the address bar should hold for the panel: the settings of the simulation on screen. */
  addressEntries() {
    if (!this.#on) return [];
    const settings = this.#params ? settingsOf(this.#params) : this.#settings;
    return [[SWITCH_PARAM, "1"], ...changed(settings)];
  }

  /** A new start state (as typed): simulate it, if the panel is on. */
  submit(start) {
    this.#start = Object.fromEntries(Object.entries(start).filter(([name]) => START.includes(name)));
    const ignored = NOT_SIMULATED.filter((name) => name in start);
    this.#ignored = ignored;
    const note = $("#real-world-ignores");
    note.hidden = ignored.length === 0;
    note.replaceChildren(richText(ignored.length === 0 ? "" : `The simulation cannot follow ${ignored.join(", ")}: it runs a symmetric bound ±u_max to the target at rest, with no speed limit, so it does not compare with this ideal case.`));
    this.#request();
  }

  /** The ideal solution on screen, for the explanations (used only while it matches the run). */
  setIdeal(solution) {
    this.#ideal = solution;
    if (this.#simulation) this.#explain();
  }

  // ---- settings <-> inputs ----

  #bind() {
    this.toggle.addEventListener("change", () => this.#setOn(this.toggle.checked, true));
    this.select.addEventListener("change", () => {
      this.#settings.controller = this.select.value;
      this.#writeInputs();
      this.#request();
    });
    for (const name of NUMERIC) {
      const slider = this.sliders[name];
      const number = this.numbers[name];
      if (slider) {
        slider.addEventListener("input", () => {
          this.#settings[name] = slider.value;
          number.value = slider.value;
          this.#markBusy();
          this.#request();
          this.#markPreset();
        });
      }
      number.addEventListener("change", () => {
        this.#settings[name] = number.value.trim();
        const value = Number(this.#settings[name]);
        if (slider && this.#settings[name] !== "" && Number.isFinite(value)) slider.value = String(value);
        // An emptied rate limit is no limit: untick its box.
        if (name === "rate_limit") this.#writeInputs();
        this.#request();
        this.#markPreset();
      });
    }
    this.rateOn.addEventListener("change", () => {
      this.#settings.rate_limit = this.rateOn.checked ? this.numbers.rate_limit.value.trim() || RATE_LIMIT_OFFER : "";
      this.#writeInputs();
      this.#request();
    });
    for (const button of $$("[data-sim-preset]", this.form)) {
      button.addEventListener("click", () => {
        this.#load(this.#presetOf(button));
        // On a narrow screen the results are far below the presets: bring them up.
        const box = this.results.getBoundingClientRect();
        if (box.top > window.innerHeight || box.bottom < 0) {
          this.results.scrollIntoView({ block: "start", behavior: matchMedia("(prefers-reduced-motion: reduce)").matches ? "auto" : "smooth" });
        }
      });
    }
    $("#real-world-reset").addEventListener("click", () => this.#load({ ...DEFAULTS }));
    this.form.addEventListener("submit", (event) => event.preventDefault());
  }

  #presetOf(button) {
    const settings = { ...DEFAULTS };
    for (const name of SETTINGS) if (button.dataset[name] !== undefined) settings[name] = button.dataset[name];
    return settings;
  }

  #load(settings) {
    this.#settings = settings;
    this.#writeInputs();
    this.#request();
    this.#hooks.onRestart();
  }

  #writeInputs() {
    const s = this.#settings;
    this.select.value = CONTROLLER_NAME[s.controller] ? s.controller : DEFAULTS.controller;
    $("#controller-hint").replaceChildren(richText(CONTROLLER_HINT[this.select.value]));
    for (const name of NUMERIC) {
      const slider = this.sliders[name];
      const number = this.numbers[name];
      if (name === "rate_limit") {
        const limited = s.rate_limit !== "";
        this.rateOn.checked = limited;
        slider.disabled = !limited;
        number.disabled = !limited;
        if (limited) number.value = s.rate_limit;
      } else {
        number.value = s[name];
      }
      const value = Number(number.value);
      // Values beyond the slider stay in the number box; the slider rests at its nearest end.
      if (slider && number.value !== "" && Number.isFinite(value)) slider.value = String(value);
    }
    for (const field of $$("[data-only-for]", this.form)) field.hidden = field.dataset.onlyFor !== s.controller;
    this.#markPreset();
  }

  #markPreset() {
    for (const button of $$("[data-sim-preset]", this.form)) {
      const preset = this.#presetOf(button);
      const same = SETTINGS.every((name) => !relevant(name, preset.controller) || sameSetting(name, preset[name], this.#settings[name]));
      button.setAttribute("aria-pressed", String(same));
    }
  }

  #setOn(on, byUser) {
    this.#on = on;
    this.toggle.checked = on;
    this.body.hidden = !on;
    this.results.hidden = !on;
    $("#real-world-intro").hidden = on;
    $("#side").classList.toggle("is-long", on);
    for (const element of $$("[data-sim-legend], [data-sim-ideal]")) element.hidden = !on;
    // Screen readers hear the explanation of the run with each chart.
    for (const canvas of $$("canvas[data-chart]")) {
      if (on) canvas.setAttribute("aria-describedby", "sim-explain");
      else canvas.removeAttribute("aria-describedby");
    }
    if (on) {
      this.#request();
    } else {
      this.#simulation = null;
      this.#params = null;
      this.#charts.setOverlays([]);
      this.#clearErrors();
      this.#hooks.onDuration();
    }
    if (byUser) this.#hooks.onAddress();
  }

  #request() {
    if (!this.#on || !this.#start) return;
    const params = { ...this.#start, ...Object.fromEntries(changed(this.#settings)) };
    this.#latest = key(params);
    if (this.#simulation) this.live.classList.add("is-stale");
    this.#live.submit(params);
  }

  #markBusy() {
    // While a slider is dragged, screen readers wait and then announce the settled result once.
    this.live.setAttribute("aria-busy", "true");
    clearTimeout(this.#busyTimer);
    this.#busyTimer = setTimeout(() => this.live.setAttribute("aria-busy", "false"), 600);
  }

  // ---- answers ----

  #showAnswer(simulation, params) {
    if (!this.#on) return;
    this.#simulation = simulation;
    this.#params = params;
    this.#clearErrors();
    this.live.classList.toggle("is-stale", key(params) !== this.#latest);

    const m = simulation.metrics;
    for (const [name, format] of Object.entries(METRICS)) {
      const element = $(`[data-sim-result="${name}"]`, this.results);
      const [text, none] = format(m);
      if (element.textContent !== text) element.textContent = text;
      element.classList.toggle("is-none", none);
    }
    const settings = settingsOf(params);
    const name = CONTROLLER_NAME[simulation.controller] || simulation.controller;
    $("#sim-controller-name").textContent = name;
    for (const element of $$("[data-sim-name]")) element.textContent = name;
    $("#delay-steps").textContent = Number(settings.delay) > 0 ? ` (here ${plural(m.delay_steps, "sample", "samples")})` : "";
    this.#explain();

    this.#charts.setOverlays([{ label: `simulated, ${name}`, t: simulation.t, x: simulation.x, v: simulation.v, u: simulation.u }]);
    this.#hooks.onDuration();
    this.#hooks.onAddress();
  }

  #explain() {
    const params = this.#params;
    const ideal = this.#ideal;
    // The ideal answer may belong to a newer start than the simulation on screen.
    const matches = ideal && START.every((name) => Number(params[name] ?? 0) === ideal[name]) && this.#ignored.length === 0;
    const paragraphs = explain(settingsOf(params), this.#simulation.metrics, matches ? ideal : null, this.#simulation);
    const box = $("#sim-explain");
    box.replaceChildren(...paragraphs.map((text) => {
      const p = document.createElement("p");
      p.append(richText(text));
      return p;
    }));
  }

  #clearErrors() {
    for (const name of SETTINGS) {
      const error = this.errors[name];
      if (!error) continue;
      error.hidden = true;
      error.textContent = "";
    }
    for (const input of $$("[data-sim-param]", this.form)) input.removeAttribute("aria-invalid");
    this.status.textContent = "";
    this.status.classList.remove("is-error");
  }

  #showError(error, params) {
    if (!this.#on) return;
    this.#clearErrors();
    this.live.classList.toggle("is-stale", Boolean(this.#simulation));
    const detail = error instanceof ApiError ? error.detail : "Something went wrong while simulating this case.";
    const parameter = error instanceof ApiError ? error.parameter : null;
    const kept = this.#simulation ? " The charts still show the last valid simulation." : "";
    if (!this.#simulation) $("#sim-explain").replaceChildren(Object.assign(document.createElement("p"), { textContent: "Nothing to show until the settings are valid." }));
    if (parameter && this.errors[parameter]) {
      this.errors[parameter].textContent = detail;
      this.errors[parameter].hidden = false;
      for (const input of $$(`[data-sim-param="${parameter}"]`, this.form)) input.setAttribute("aria-invalid", "true");
      this.status.textContent = `A setting is not valid; the message beside it says why.${kept}`;
    } else if (parameter && START.includes(parameter) && params) {
      this.status.textContent = `The starting state is not valid (see its field), so there is nothing to simulate.${kept}`;
      this.status.classList.add("is-error");
    } else {
      this.status.textContent = `${detail}${kept}`;
      this.status.classList.add("is-error");
    }
  }
}
