// exercise/form.js — the problem as the student reads it and answers it: the parameters (names
// typeset as on the page, values in the page's format with the table's units) and one input per
// asked part in form[data-exercise], named after the part (a sign as two radio buttons "+" and
// "-", a point as two boxes <ask>_x and <ask>_v), each with room for its error and, after the
// check, its result. Builds DOM only; play.js wires it.

import { MINUS, quantity, richText } from "../format.js";
import { inputNames } from "./answers.js";

/** An element `tag` with attributes `attrs` (a false or null one is left off) and children. */
export function element(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === false || value === null || value === undefined) continue;
    node.setAttribute(name, value === true ? "" : String(value));
  }
  node.append(...children);
  return node;
}

/** The start's parameters, in the order the pages write them. */
const START = ["x0", "v0", "a0"];

/** The parameters as <div><dt>name</dt><dd>value unit</dd></div> in `list` (a <dl>): the start
 *  (x0, v0, a0) first, then the others in the table's order (`spec`: the model's solve
 *  operation), then any the table does not list. */
export function showParams(list, params, spec) {
  const start = START.filter((name) => name in params);
  const names = [...start, ...Object.keys(spec).filter((name) => name in params && !start.includes(name)),
    ...Object.keys(params).filter((name) => !(name in spec) && !start.includes(name))];
  list.replaceChildren(...names.map((name) => element("div", { "data-param": name },
    element("dt", {}, richText(name)),
    element("dd", {}, quantity(params[name], spec[name]?.unit ?? "").trim()))));
}

/** A text box for a number, labelled by `label`, with its unit after it. */
function numberBox(name, label, unit, whole) {
  const id = `answer-${name}`;
  const box = element("input", {
    id, name, class: "number", type: "text", inputmode: whole ? "numeric" : "decimal", autocomplete: "off", spellcheck: "false",
    "aria-describedby": `error-${name}`,
  });
  return element("div", { class: "exercise-field" },
    element("label", { for: id }, label),
    element("span", { class: "exercise-box" }, box, unit ? element("span", { class: "exercise-unit" }, unit) : ""),
    element("p", { class: "exercise-field-error", id: `error-${name}`, hidden: true }));
}

/** One part's inputs, in a box that also takes its result (data-result). */
function partInputs(part) {
  const result = element("div", { class: "exercise-part-result", "data-part-result": part.ask, id: `result-${part.ask}`, hidden: true });
  if (part.kind === "sign") {
    const option = (value, words) => element("label", { class: "exercise-choice" },
      element("input", { type: "radio", name: part.ask, value }), ` ${words}`);
    return element("fieldset", { class: "exercise-part", "data-part": part.ask, "aria-describedby": result.id },
      element("legend", {}, part.label),
      element("div", { class: "exercise-choices" }, option("+", "+ (positive)"), option("-", `${MINUS} (negative)`)),
      result);
  }
  if (part.kind === "point") {
    const [xName, vName] = inputNames(part);
    const [xUnit, vUnit] = (part.unit || "").split(",").map((unit) => unit.trim());
    return element("fieldset", { class: "exercise-part exercise-point", "data-part": part.ask, "aria-describedby": result.id },
      element("legend", {}, part.label),
      element("div", { class: "exercise-pair" }, numberBox(xName, "x", xUnit, false), numberBox(vName, "v", vUnit, false)),
      result);
  }
  const field = numberBox(part.ask, part.label, part.unit, part.kind === "count");
  field.classList.add("exercise-part");
  field.dataset.part = part.ask;
  field.querySelector("input").setAttribute("aria-describedby", `error-${part.ask} ${result.id}`);
  field.append(result);
  return field;
}

/** The parts' inputs in `box`, in the problem's order. */
export function showParts(box, parts) {
  box.replaceChildren(...parts.map(partInputs));
}

/** The form's values by input name: the text of each box, the checked radio's value. */
export function formValues(form) {
  const values = {};
  for (const [name, value] of new FormData(form)) values[name] = String(value);
  return values;
}

/** Clears the problems a form shows: hides and empties every message box `boxes` (a selector)
 *  finds, and takes the marks off the inputs `invalid` finds. */
export function clearProblems(form, boxes, invalid) {
  for (const box of form.querySelectorAll(boxes)) {
    box.hidden = true;
    box.textContent = "";
  }
  for (const input of form.querySelectorAll(invalid)) input.removeAttribute("aria-invalid");
}

/** Shows `problems` ([{ name, detail }]) beside their inputs and clears the others'; focuses
 *  the first input at fault. */
export function showInputProblems(form, problems) {
  clearProblems(form, ".exercise-field-error", "input[aria-invalid]");
  for (const { name, detail } of problems) {
    const input = form.querySelector(`input[name="${name}"]`);
    const box = form.querySelector(`#error-${name}`);
    if (input) input.setAttribute("aria-invalid", "true");
    if (box) {
      box.textContent = detail;
      box.hidden = false;
    }
  }
  if (problems.length > 0) form.querySelector(`input[name="${problems[0].name}"]`)?.focus();
}
