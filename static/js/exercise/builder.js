// exercise/builder.js — the teacher's page /exercise/new: pick a model (GET /exercise/models),
// the parts and how each parameter is drawn (defaults and limits from /js/spec.js), see a random
// problem of the definition (POST /exercise, then GET /exercise/problem with a random seed) as
// it changes, and "Create" gives the link, the iframe and the SCORM package. The server's 422s
// are shown beside the field they name. Nothing runs at import: builder-main.js calls mount.

import { OPERATIONS } from "/js/spec.js";
import { ApiError, createExercise, fetchExerciseModels, fetchExerciseProblem } from "../api.js";
import { drawSeed } from "./address.js";
import { builderValues, showFieldProblems, showParamRows, showPartChoices } from "./builder-form.js";
import { definitionOf, settableParams } from "./definition.js";
import { element, showParams } from "./form.js";

const PREVIEW_DELAY_MS = 250;

export async function mount(root) {
  const $ = (selector) => root.querySelector(selector);
  const form = $("form[data-builder]");
  const select = $("#builder-model");
  let models = [];
  let model = null;
  let names = [];
  let seed = drawSeed();
  let asked = 0;
  let timer = 0;

  const spec = () => OPERATIONS[model.operation] || {};

  function showModel() {
    model = models.find((entry) => entry.model === select.value) || models[0];
    names = settableParams(spec());
    showPartChoices($("[data-parts]"), model.parts);
    showParamRows($("[data-params]"), names, spec());
  }

  /** POSTs the form's definition: the answer, or null (its problems shown) when it is refused. */
  async function create() {
    const { definition, problems } = definitionOf(model.model, names, builderValues(form));
    showFieldProblems(form, problems);
    if (problems.length > 0) return null;
    try {
      return await createExercise(definition);
    } catch (error) {
      const detail = error instanceof ApiError ? error.detail : String(error);
      showFieldProblems(form, [{ field: error instanceof ApiError ? error.parameter : null, detail }]);
      return null;
    }
  }

  async function preview() {
    const id = ++asked;
    const status = $("[data-preview-status]");
    const created = await create();
    if (id !== asked) return;
    if (!created) {
      status.textContent = "No preview until the definition is corrected (see the form).";
      $("[data-preview-params]").replaceChildren();
      $("[data-preview-parts]").replaceChildren();
      $("[data-try]").hidden = true;
      return;
    }
    try {
      const problem = await fetchExerciseProblem(created.code, { seed });
      if (id !== asked) return;
      status.textContent = `${problem.title || "Untitled"}: the problem of seed ${problem.seed}.`;
      showParams($("[data-preview-params]"), problem.params, spec());
      $("[data-preview-parts]").replaceChildren(...problem.parts.map((part) => element("li", {}, part.label)));
      const url = new URL(created.url, window.location.href);
      url.searchParams.set("seed", String(problem.seed));
      $("[data-try]").href = url.href;
      $("[data-try]").hidden = false;
    } catch (error) {
      if (id === asked) status.textContent = error instanceof ApiError ? error.detail : String(error);
    }
  }

  const schedulePreview = () => {
    clearTimeout(timer);
    timer = setTimeout(preview, PREVIEW_DELAY_MS);
  };

  function showCreated(created) {
    const section = $("[data-created]");
    $("[data-link]").href = created.url;
    $("[data-link]").textContent = created.url;
    $("[data-embed]").value = created.embed;
    $("[data-scorm]").href = created.scorm;
    $("[data-copied]").textContent = "";
    section.hidden = false;
    section.focus();
  }

  try {
    models = await fetchExerciseModels();
  } catch (error) {
    showFieldProblems(form, [{ field: null, detail: error instanceof ApiError ? error.detail : String(error) }]);
    return;
  }
  select.replaceChildren(...models.map((entry) => element("option", { value: entry.model }, entry.name)));
  showModel();
  select.addEventListener("change", () => {
    showModel();
    $("[data-created]").hidden = true;
  });
  form.addEventListener("input", () => {
    $("[data-created]").hidden = true;
    schedulePreview();
  });
  form.addEventListener("change", schedulePreview);
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    clearTimeout(timer);
    const created = await create();
    if (created) showCreated(created);
  });
  $("[data-reseed]").addEventListener("click", () => {
    seed = drawSeed();
    preview();
  });
  $("[data-copy]").addEventListener("click", async () => {
    const snippet = $("[data-embed]");
    try {
      await navigator.clipboard.writeText(snippet.value);
      $("[data-copied]").textContent = "Copied.";
    } catch {
      snippet.select();
      $("[data-copied]").textContent = "Selected: press Ctrl+C (⌘C) to copy.";
    }
  });
  preview();
}
