// page/model-examples.js — the worked examples of a model other than the double integrator
// (index.html's sections of data-for="<key>"): each example's numbers asked from that model's
// API when the browser is idle, and its "Show in the simulator" button, which loads the
// example's parameters into the model's own fields (the address keeps its model=).
//
// An example is <article data-model-example data-params="x_target=10&a_max=1&length=5">; each
// <… data-answer="key" data-unit="s"> in it is filled from the answer: a field of it
// ("t_final", "bang_bang.residual_sway"), or one read off its arcs (ANSWERS). The page computes
// nothing: every number is the API's, or an arc's end as the API sent it.

import { ApiError, fetchModel } from "../api.js";
import { MINUS, fixed3, quantity } from "../format.js";
import { whenIdle } from "./examples.js";

const listOf = (values, unit) => (values.length ? `${values.map(fixed3).join(", ")} ${unit}` : "none");

/** What is read off the arcs rather than taken from a field of the answer. */
const ANSWERS = {
  // The instants where the control changes: every arc's end but the last.
  switch_times: (answer, unit) => listOf(answer.arcs.slice(0, -1).map((arc) => arc.t_end), unit),
  // How long each constant-control piece lasts.
  durations: (answer, unit) => listOf(answer.arcs.map((arc) => arc.t_end - arc.t_start), unit),
  // The sign of the control on each piece, in order: "− + −".
  signs: (answer) => answer.arcs.map((arc) => (arc.u ?? arc.j) > 0 ? "+" : (arc.u ?? arc.j) < 0 ? MINUS : "0").join(" "),
  // The largest |a| along the move of a model whose arcs carry the acceleration, at a piece's end.
  peak_acceleration: (answer, unit) => quantity(Math.max(0, ...answer.arcs.map((arc) => Math.abs(arc.a_end))), unit),
};

/** The text of `key` in `answer`: a field (dotted for a nested one), or an ANSWERS entry. */
export function answerText(answer, key, unit) {
  if (ANSWERS[key]) return ANSWERS[key](answer, unit);
  const value = key.split(".").reduce((part, name) => (part === null || part === undefined ? part : part[name]), answer);
  if (typeof value === "number") return unit ? quantity(value, unit) : Number.isInteger(value) ? String(value) : fixed3(value);
  return value === null || value === undefined ? "—" : String(value);
}

export function paramsOf(article) {
  return Object.fromEntries(new URLSearchParams(article.dataset.params));
}

async function fill(article, model) {
  const answer = await fetchModel(model, "solve", paramsOf(article));
  for (const element of article.querySelectorAll("[data-answer]")) {
    element.textContent = answerText(answer, element.dataset.answer, element.dataset.unit);
  }
}

/**
 * The examples of `model` under `root`: filled once the browser is idle; each button calls
 * `load(params)` (the model page's own form) and brings `section` (the model's simulator) into view.
 */
export function mountModelExamples(root, model, section, load) {
  const container = root.querySelector(`#${model}-examples`);
  if (!container || !model) return;
  const articles = [...container.querySelectorAll("[data-model-example]")];
  whenIdle(() =>
    Promise.allSettled(articles.map((article) => fill(article, model))).then((outcomes) => {
      const failed = outcomes.find((outcome) => outcome.status === "rejected");
      if (failed) {
        const detail = failed.reason instanceof ApiError ? failed.reason.detail : "unknown error";
        container.querySelector(".example-status").textContent = `The example values could not be computed: ${detail}`;
      }
      // For scripts and tests: every example's answer is in.
      document.documentElement.dataset.examples = failed ? "failed" : "filled";
    }),
  );
  for (const article of articles) {
    article.querySelector("[data-load-model-example]")?.addEventListener("click", () => {
      load(paramsOf(article));
      section.scrollIntoView({ block: "start" });
    });
  }
}
