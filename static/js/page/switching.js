// page/switching.js — the "Why bang-bang?" panel of every model's page (#switching in
// index.html): the maximum principle's reason for the answer on screen. It shows the switching
// function σ(t) above the control on one time axis (charts/switching.js), drawn from the API's
// exact sigma_curve, says what σ's shape implies for this model, and states the principle with
// the case's own costate λ(0), from the API's certificate. When the API gives no certificate,
// the panel says why in its own words.
//
// Off by default; on, it is certificate=1 in the address and it asks one certified trajectory
// per answered case (LatestOnly: one in flight, the newest next). Off, it asks nothing. The
// chart's element carries σ's zero crossings as data-zeros (read off the pieces' ends), for a
// reader and for the tests.

import { LatestOnly, fetchCertificate } from "../api.js";
import { mountChart } from "../charts/base.js";
import { SwitchingChart } from "../charts/switching.js";
import { fixed3 } from "../format.js";

/** `text` as text nodes with each costate entry written as λ with its subscript (λ_v → λ<sub>v</sub>). */
function subscripted(text) {
  const fragment = document.createDocumentFragment();
  let last = 0;
  for (const match of text.matchAll(/λ_([a-z0-9]+)/g)) {
    const sub = document.createElement("sub");
    sub.textContent = match[1];
    fragment.append(text.slice(last, match.index), "λ", sub);
    last = match.index + match[0].length;
  }
  fragment.append(text.slice(last));
  return fragment;
}

/** The address's parameter: certificate=1, the panel on. */
const ADDRESS_PARAM = "certificate";

/** The double integrator's control (its arcs' key, its axis) and what σ's shape implies; another
 *  model's page gives its own (a SwitchingPanel's `model`). */
export const DOUBLE_INTEGRATOR = {
  key: "",
  control: "u",
  controlTitle: "u (m/s²)",
  shape: "For the double integrator σ = λ_v is linear in time: a straight line crosses zero at most once, so the control switches at most once.",
};

/** Where σ changes sign: the end of each piece after which the next lies on the other side of
 *  zero (each piece's side read from its four Bézier ordinates, which bound it). */
export function zeroCrossings(sigma) {
  const side = (i) => Math.sign(sigma.y0[i] + sigma.c1y[i] + sigma.c2y[i] + sigma.y1[i]);
  const zeros = [];
  for (let i = 0; i + 1 < sigma.x0.length; i += 1) {
    const [before, after] = [side(i), side(i + 1)];
    if (before !== 0 && after !== 0 && before !== after) zeros.push(sigma.x1[i]);
  }
  return zeros;
}

/** How many times, in words, for the few a sentence names so. */
const COUNTS = ["no times", "once", "twice", "three times", "four times"];

/** A list of times in words: "1.000 s, 2.000 s and 5.000 s" (the first six, then how many more). */
function timesText(times) {
  const shown = times.slice(0, 6).map((t) => `${fixed3(t)} s`);
  if (times.length > 6) return `${shown.join(", ")} and ${times.length - 6} more`;
  return shown.length > 1 ? `${shown.slice(0, -1).join(", ")} and ${shown[shown.length - 1]}` : shown.join("");
}

export class SwitchingPanel {
  /**
   * @param {Document} root  the page
   * @param {{key: string, control: string, controlTitle: string, shape: string}} model  the
   *   model's key (page/models.js), its arcs' control key and axis title, and what σ's shape
   *   implies for it (DOUBLE_INTEGRATOR, or the model page's own)
   * @param {function} onAddress  called when what the address should hold has changed
   */
  constructor(root, model, onAddress = () => {}) {
    this.section = root.querySelector("#switching");
    this.model = model;
    this.onAddress = onAddress;
    this.params = null;
    this.on = new URLSearchParams(window.location.search).get(ADDRESS_PARAM) === "1";
    if (!this.section) return;
    const $ = (selector) => this.section.querySelector(selector);
    this.toggle = $("#switching-toggle");
    this.body = $("#switching-body");
    this.figures = [...this.section.querySelectorAll("[data-switching-figure]")];
    this.canvas = $('canvas[data-chart="switching"]');
    this.status = $("[data-switching-status]");
    this.reading = $("[data-switching-reading]");
    this.principle = $("[data-switching-principle]");
    $("[data-switching-shape]").replaceChildren(subscripted(model.shape));
    $("[data-switching-control]").replaceChildren(subscripted(`control ${model.controlTitle}`));
    this.chart = null;
    this.live = new LatestOnly((params) => fetchCertificate(this.model.key, params), (answer, params) => this.show(answer, params), (error) => this.showError(error));
    this.toggle.checked = this.on;
    this.body.hidden = !this.on;
    this.toggle.addEventListener("change", () => {
      this.on = this.toggle.checked;
      this.body.hidden = !this.on;
      this.onAddress();
      if (this.on && this.params) this.live.submit(this.params);
    });
  }

  /** The address's entries while the panel is on. */
  addressEntries() {
    return this.on ? [[ADDRESS_PARAM, "1"]] : [];
  }

  /** A new case is on screen: asked at once when on, else when the panel is turned on. */
  setCase(params) {
    this.params = params;
    if (this.section && this.on) this.live.submit(params);
  }

  show({ solution, sigma_curve: sigma, ...columns }, params) {
    const certificate = solution.certificate;
    if (!certificate || !sigma) {
      this.showNothing(`This case has no such certificate: ${solution.certificate_reason || "the API gave none"}. The charts above still show the time-optimal answer.`);
      return;
    }
    this.status.textContent = "";
    for (const element of this.figures) element.hidden = false;
    this.principle.hidden = false;
    const { control, controlTitle } = this.model;
    const controls = solution.arcs.map((arc) => ({ t0: arc.t_start, t1: arc.t_end, u: arc[control] }));
    const levels = controls.map((arc) => arc.u);
    const zeros = zeroCrossings(sigma);
    this.canvas.dataset.zeros = zeros.join(",");
    this.draw({
      sigma,
      controls,
      zeros,
      x: { domain: [0, Math.max(solution.t_final, 1e-9) * 1.02], title: "t (s)" },
      sigmaTitle: "σ",
      controlTitle: `${control} (${controlTitle.split("(")[1]}`,
      controlDomain: [Math.min(0, ...levels) * 1.15 - (levels.length ? 0 : 1), Math.max(0, ...levels) * 1.15 + (levels.length ? 0 : 1)],
    });
    const crossings = zeros.length === 0 ? "σ keeps one sign from start to end: no switch" : `σ crosses zero ${COUNTS[zeros.length] ?? `${zeros.length} times`}, at ${timesText(zeros)}: exactly where the control switches`;
    this.reading.textContent = `Here ${crossings}. Where σ > 0 (shaded orange) the control is at its lower bound, where σ < 0 (shaded blue) at its upper bound.`;
    this.writePrinciple(certificate, columns);
    const query = new URLSearchParams(params);
    for (const link of this.section.querySelectorAll("[data-switching-file]")) {
      link.href = `${this.model.key ? `/${this.model.key}` : ""}/figure/switching.${link.dataset.switchingFile}?${query}`;
    }
  }

  /** The principle in a few lines, with this case's λ(0) and σ(0) from the API. */
  writePrinciple(certificate, columns) {
    const entries = certificate.state.map((name, k) => [`λ_${name}`, fixed3(certificate.costate[k])]);
    const sigmaText = certificate.switching_function.replaceAll("lambda_", "λ_").replace(" - ", " − ");
    const sigmaAtStart = Array.isArray(columns.sigma) ? fixed3(columns.sigma[0]) : "—";
    this.principle.replaceChildren(
      subscripted(`With the cost multiplier λ_0 = 1 the Hamiltonian is H = 1 + λ·(A·x + B·u), and the costate follows λ′ = −Aᵀ·λ from its start λ(0). For this case the API's certificate is λ(0) = (${entries.map(([name]) => name).join(", ")}) = (${entries.map(([, value]) => value).join(", ")}), so σ = Bᵀ·λ = ${sigmaText} starts at σ(0) = ${sigmaAtStart}. `),
      subscripted(`The answer is time-optimal because H = 0 along the whole path (the final time is free), u minimizes H at every instant (at its upper bound where σ < 0, at its lower bound where σ > 0), and σ = 0 only at the switches.`),
    );
  }

  showNothing(message) {
    this.status.textContent = message;
    for (const element of this.figures) element.hidden = true;
    this.principle.hidden = true;
    this.reading.textContent = "";
    delete this.canvas.dataset.zeros;
  }

  showError(error) {
    this.showNothing(error?.detail ? `No certificate to show: ${error.detail}` : "No certificate to show: the server gave no answer.");
  }

  draw(ideal) {
    // Mounted on first use: the panel is hidden until then, and a chart sizes itself to its box.
    if (!this.chart) {
      this.chart = new SwitchingChart(this.canvas);
      this.paint = mountChart(this.chart);
    }
    this.chart.setIdeal(ideal);
    this.paint();
  }
}
