// exercise/builder-form.js — the builder's inputs for one model: a checkbox per part, and per
// parameter how it is set (drawn from a range, fixed, or not used) with its boxes, each with room
// for the API's error about it; and the errors shown beside the field they name. DOM only.

import { richText } from "../format.js";
import { clearProblems, element } from "./form.js";
import { defaultSetting, modesOf } from "./definition.js";

const MODE_WORDS = { range: "drawn from a range", fixed: "fixed", none: "not used" };

/** The checkboxes of `parts` in `box`, all checked. */
export function showPartChoices(box, parts) {
  box.replaceChildren(...parts.map((part) => element("label", { class: "exercise-choice" },
    element("input", { type: "checkbox", name: "ask", value: part.ask, checked: true }),
    ` ${part.label}${part.unit ? ` (${part.unit})` : ""}`)));
}

function box(name, labelledBy, value, entry) {
  return element("input", {
    name, class: "number", type: "text", inputmode: "decimal", autocomplete: "off", value: String(value),
    "aria-labelledby": labelledBy, "aria-describedby": `error-param-${name.replace(/^[a-z]+-/, "")}`,
    "data-min": entry.min, "data-max": entry.max,
  });
}

/** One parameter's row: its name and unit, its mode and its boxes. */
function paramRow(name, entry) {
  const setting = defaultSetting(name, entry ? { [name]: entry } : {});
  const nameId = `param-${name}-name`;
  const words = (text, id) => element("span", { class: "builder-param-word", id }, text);
  const mode = element("select", { name: `mode-${name}`, "aria-labelledby": `${nameId} param-${name}-how` },
    ...modesOf(entry).map((value) => element("option", { value, selected: value === setting.mode }, MODE_WORDS[value])));
  const row = element("div", { class: "builder-param", "data-param": name, "data-mode": setting.mode },
    element("span", { class: "builder-param-name", id: nameId }, richText(name), entry.unit ? ` (${entry.unit})` : ""),
    element("span", { class: "visually-hidden", id: `param-${name}-how` }, "is"),
    mode,
    element("span", { class: "builder-param-range" },
      words("from", `param-${name}-from`), box(`min-${name}`, `${nameId} param-${name}-from`, setting.min, entry),
      words("to", `param-${name}-to`), box(`max-${name}`, `${nameId} param-${name}-to`, setting.max, entry)),
    element("span", { class: "builder-param-fixed" },
      words("=", `param-${name}-eq`), box(`value-${name}`, `${nameId} param-${name}-eq`, setting.value, entry)),
    element("p", { class: "exercise-field-error", id: `error-param-${name}`, "data-error-for": `ranges.${name} fixed.${name} ${name}`, hidden: true }));
  mode.addEventListener("change", () => {
    row.dataset.mode = mode.value;
  });
  return row;
}

/** The rows of the parameters `names` of the table `spec` in `container`. */
export function showParamRows(container, names, spec) {
  container.replaceChildren(...names.map((name) => paramRow(name, spec[name])));
}

/** The form's values by name, the checked parts as the list "ask". */
export function builderValues(form) {
  const values = { ask: [] };
  for (const [name, value] of new FormData(form)) {
    if (name === "ask") values.ask.push(String(value));
    else values[name] = String(value);
  }
  return values;
}

/** Shows each of `problems` ([{ field, detail }], fields as the API names them) beside its field
 *  (one no field takes goes to the form's general box); clears the rest. */
export function showFieldProblems(form, problems) {
  clearProblems(form, "[data-error-for]", "[aria-invalid]");
  for (const { field, detail } of problems) {
    const note = form.querySelector(`[data-error-for~="${CSS.escape(field || "")}"]`) || form.querySelector('[data-error-for=""]');
    note.textContent = note.textContent ? `${note.textContent} ${detail}` : detail;
    note.hidden = false;
    const holder = note.closest(".builder-param, .builder-field");
    for (const input of holder ? holder.querySelectorAll("input, select") : []) {
      if (input.type !== "checkbox") input.setAttribute("aria-invalid", "true");
    }
  }
}
