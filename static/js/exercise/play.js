// exercise/play.js — the student's page /exercise/play?e=CODE[&seed=N|&learner=ID]: the problem
// (GET /exercise/problem), one input per part, and after "Check" (POST /exercise/check) each
// part's verdict, the solution in the usual charts and the score posted to the page that frames
// this one (bangbang:score, statement.js). Before the check it asks the server nothing that
// gives the answer away: only /exercise/models and /exercise/problem. Nothing runs at import:
// play-main.js calls mount(document).

import { OPERATIONS } from "/js/spec.js";
import { ApiError, checkExercise, fetchExerciseModels, fetchExerciseProblem } from "../api.js";
import { ChartSet } from "../charts/set.js";
import { answersOf, inputNames } from "./answers.js";
import { drawSeed, problemOf, searchWithSeed } from "./address.js";
import { formValues, showInputProblems, showParams, showParts } from "./form.js";
import { problemGeometry, showProblemPlane } from "./plane.js";
import { playSolution } from "./solution.js";
import { scoreMessage } from "./statement.js";
import { showVerdict } from "./verdict.js";

const detailOf = (error) => (error instanceof ApiError ? error.detail : String(error));

/** Writes `search` into the address without a new history entry. */
function replaceSearch(search) {
  const { pathname, hash } = window.location;
  history.replaceState(history.state, "", `${pathname}${search}${hash}`);
}

/** The double integrator's charts, or null for a model without a phase plane of its problem. */
function chartsFor(root, operation) {
  if (operation !== "solve") {
    // No plane of the problem: the solution's figures take its place after the check.
    root.querySelector(".exercise-solution").hidden = false;
    root.querySelector("[data-later]").hidden = false;
    return null;
  }
  root.querySelector(".exercise-plane").hidden = false;
  const charts = new ChartSet({
    phase: root.querySelector('canvas[data-chart="phase"]'),
    state: root.querySelector('canvas[data-chart="state"]'),
    control: root.querySelector('canvas[data-chart="control"]'),
  });
  // The page's test hook, as on the others: a count of chart repaints.
  charts.onRepaint = () => {
    const html = root.documentElement;
    html.dataset.renderCount = String(Number(html.dataset.renderCount || 0) + 1);
  };
  return charts;
}

/** The switch point's two boxes, when the problem asks for a point. */
function pointInputs(form, parts) {
  const point = parts.find((part) => part.kind === "point");
  if (!point) return null;
  const [x, v] = inputNames(point).map((name) => form.querySelector(`input[name="${name}"]`));
  return { x, v };
}

/** Shows `problem` and answers its Check. */
function showProblem(root, e, who, problem, model) {
  const $ = (selector) => root.querySelector(selector);
  const spec = OPERATIONS[model.operation] || {};
  const form = $("form[data-exercise]");
  const title = problem.title || `Time-optimal control: ${model.name}`;
  $("#exercise-title").textContent = title;
  root.title = `${title} — bangbang exercise`;
  $("[data-model-name]").textContent = `Model: ${model.name}. Work out the time-optimal move for these parameters:`;
  showParams($(".exercise-params"), problem.params, spec);
  showParts($(".exercise-parts"), problem.parts);
  if (Number.isFinite(problem.tolerance)) {
    const percent = Number((problem.tolerance * 100).toPrecision(3));
    $("[data-hint]").textContent = `Work it out first, then check. A number within ${percent} % of the exact value counts as right; a part left empty counts as wrong.`;
  }
  form.hidden = false;

  const charts = chartsFor(root, model.operation);
  const point = pointInputs(form, problem.parts);
  if (charts) {
    $("[data-plane-hint]").hidden = !point;
    showProblemPlane(charts, problemGeometry(problem.params, spec), spec, point);
  }

  let checking = false;
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    if (checking) return;
    const { answers, problems } = answersOf(problem.parts, formValues(form));
    showInputProblems(form, problems);
    if (problems.length > 0) return;
    checking = true;
    $("[data-check]").disabled = true;
    try {
      const checked = await checkExercise(e, who, answers);
      showVerdict(root, problem.parts, checked);
      const another = $("[data-another]");
      if (another) {
        another.hidden = false;
        another.focus();
      }
      if (window.parent !== window) {
        window.parent.postMessage(scoreMessage({ checked, url: window.location.href, title, answers }), "*");
      }
      openFullPage(root, model, checked.params || problem.params);
      await playSolution(root, model.operation, checked.params || problem.params, charts);
    } catch (error) {
      showError(root, detailOf(error));
      if (!$(".exercise-part.is-right, .exercise-part.is-wrong")) {
        checking = false;
        $("[data-check]").disabled = false;
      }
    }
  });
}

/** The link to the model's full page with the checked case, shown after the check. */
function openFullPage(root, model, params) {
  const [path, modelQuery] = (model.page || "/").split("?");
  const query = new URLSearchParams(modelQuery || "");
  for (const [name, value] of Object.entries(params)) query.set(name, String(value));
  const link = root.querySelector("[data-full-page]");
  link.href = `${path}?${query}`;
  link.closest(".exercise-open").hidden = false;
}

function showError(root, detail) {
  const box = root.querySelector(".exercise-error");
  box.textContent = detail;
  box.hidden = !detail;
}

/** The LTI launch's session, when the server launched this page for a learning platform. */
function sessionOf(root) {
  return root.querySelector('meta[name="bangbang-session"]')?.content || null;
}

export async function mount(root) {
  const session = sessionOf(root);
  const { e, who: asked } = session ? { e: null, who: { session } } : problemOf(window.location.search);
  if (!e && !session) {
    showError(root, "This address names no exercise: it needs ?e= and the exercise's code, as the teacher's link gives it.");
    root.querySelector("[data-model-name]").textContent = "";
    return;
  }
  let who = asked;
  if (!who) {
    who = { seed: drawSeed() };
    replaceSearch(searchWithSeed(window.location.search, who.seed));
  }
  if (session && root.querySelector('meta[name="bangbang-role"]')?.content === "instructor") {
    root.querySelector("[data-instructor]").hidden = false;
  }
  // A learner's problem (a course's, or a launch's) is their own: no other one to draw.
  if (who.learner || who.session) root.querySelector("[data-another]").remove();
  root.querySelector("[data-another]")?.addEventListener("click", () => {
    window.location.replace(`${window.location.pathname}${searchWithSeed(window.location.search, drawSeed())}`);
  });
  try {
    const [models, problem] = await Promise.all([fetchExerciseModels(), fetchExerciseProblem(e, who)]);
    const model = models.find((entry) => entry.model === problem.model);
    if (!model) throw new Error(`This server has no model "${problem.model}".`);
    showProblem(root, e, who, problem, model);
  } catch (error) {
    showError(root, detailOf(error));
    root.querySelector("[data-model-name]").textContent = "";
  }
}
