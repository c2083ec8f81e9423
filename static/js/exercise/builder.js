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
const detailOf = (error) => (error instanceof ApiError ? error.detail : String(error));

/** The builder's state: the models, the one picked, its settable parameters, the preview's seed. */
class Builder {
  constructor(root, models) {
    this.root = root;
    this.form = root.querySelector("form[data-builder]");
    this.models = models;
    this.model = models[0];
    this.names = [];
    this.seed = drawSeed();
    this.asked = 0;
    this.timer = 0;
  }

  $(selector) {
    return this.root.querySelector(selector);
  }

  get spec() {
    return OPERATIONS[this.model.operation] || {};
  }

  showModel(name) {
    this.model = this.models.find((entry) => entry.model === name) || this.models[0];
    this.names = settableParams(this.spec);
    showPartChoices(this.$("[data-parts]"), this.model.parts);
    showParamRows(this.$("[data-params]"), this.names, this.spec);
  }

  /** POSTs the form's definition: the answer, or null (its problems shown) when it is refused. */
  async create() {
    const { definition, problems } = definitionOf(this.model.model, this.names, builderValues(this.form));
    showFieldProblems(this.form, problems);
    if (problems.length > 0) return null;
    try {
      return await createExercise(definition);
    } catch (error) {
      showFieldProblems(this.form, [{ field: error instanceof ApiError ? error.parameter : null, detail: detailOf(error) }]);
      return null;
    }
  }

  clearPreview(text) {
    this.$("[data-preview-status]").textContent = text;
    this.$("[data-preview-params]").replaceChildren();
    this.$("[data-preview-parts]").replaceChildren();
    this.$("[data-try]").hidden = true;
  }

  /** A random problem of the definition (the newest asked wins). */
  async preview() {
    const id = ++this.asked;
    const created = await this.create();
    if (id !== this.asked) return;
    if (!created) {
      this.clearPreview("No preview until the definition is corrected (see the form).");
      return;
    }
    try {
      const problem = await fetchExerciseProblem(created.code, { seed: this.seed });
      if (id !== this.asked) return;
      this.$("[data-preview-status]").textContent = `${problem.title || "Untitled"}: the problem of seed ${problem.seed}.`;
      showParams(this.$("[data-preview-params]"), problem.params, this.spec);
      this.$("[data-preview-parts]").replaceChildren(...problem.parts.map((part) => element("li", {}, part.label)));
      const url = new URL(created.url, window.location.href);
      url.searchParams.set("seed", String(problem.seed));
      this.$("[data-try]").href = url.href;
      this.$("[data-try]").hidden = false;
    } catch (error) {
      if (id === this.asked) this.clearPreview(detailOf(error));
    }
  }

  schedulePreview() {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.preview(), PREVIEW_DELAY_MS);
  }

  showCreated(created) {
    const section = this.$("[data-created]");
    this.offerToCourse(created.code);
    this.$("[data-link]").href = created.url;
    this.$("[data-link]").textContent = created.url;
    this.$("[data-embed]").value = created.embed;
    this.$("[data-scorm]").href = created.scorm;
    this.$("[data-copied]").textContent = "";
    section.hidden = false;
    section.focus();
  }

  /** In an LTI deep-linking launch (the server's bangbang-session and bangbang-deep-link meta
   *  tags), "Add to course" posts the session and the code to /lti/deep-link, which answers the
   *  platform. */
  offerToCourse(code) {
    const session = this.root.querySelector('meta[name="bangbang-session"]')?.content;
    const deepLink = this.root.querySelector('meta[name="bangbang-deep-link"]')?.content === "true";
    const form = this.$("[data-deep-link]");
    if (!form || !session || !deepLink) return;
    form.elements.session.value = session;
    form.elements.code.value = code;
    form.hidden = false;
  }

  async copySnippet() {
    const snippet = this.$("[data-embed]");
    try {
      await navigator.clipboard.writeText(snippet.value);
      this.$("[data-copied]").textContent = "Copied.";
    } catch {
      snippet.select();
      this.$("[data-copied]").textContent = "Selected: press Ctrl+C (⌘C) to copy.";
    }
  }

  listen() {
    const select = this.$("#builder-model");
    const created = this.$("[data-created]");
    select.addEventListener("change", () => {
      this.showModel(select.value);
      created.hidden = true;
    });
    this.form.addEventListener("input", () => {
      created.hidden = true;
      this.schedulePreview();
    });
    this.form.addEventListener("change", () => this.schedulePreview());
    this.form.addEventListener("submit", async (event) => {
      event.preventDefault();
      clearTimeout(this.timer);
      const answer = await this.create();
      if (answer) this.showCreated(answer);
    });
    this.$("[data-reseed]").addEventListener("click", () => {
      this.seed = drawSeed();
      this.preview();
    });
    this.$("[data-copy]").addEventListener("click", () => this.copySnippet());
  }
}

export async function mount(root) {
  const status = root.querySelector("[data-builder-status]");
  let models;
  try {
    models = await fetchExerciseModels();
  } catch (error) {
    status.setAttribute("role", "alert");
    status.textContent = detailOf(error);
    return;
  }
  const builder = new Builder(root, models);
  root.querySelector("#builder-model").replaceChildren(...models.map((entry) => element("option", { value: entry.model }, entry.name)));
  builder.showModel(models[0].model);
  // Shown whole once built, so that nothing moves under the reader as it fills in.
  status.remove();
  builder.form.hidden = false;
  root.querySelector("[data-preview-panel]").hidden = false;
  builder.listen();
  builder.preview();
}
