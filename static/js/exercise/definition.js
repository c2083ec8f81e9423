// exercise/definition.js — the teacher's definition of an exercise, as POST /exercise takes it:
// each parameter's default way of being set, from the parameter table (/js/spec.js), and the
// form's values read back into { model, ask, ranges, fixed, step, tolerance, title }. Pure.

import { parseNumber } from "./answers.js";

/** The start's parameters and a crane's distance: drawn from a range unless the teacher says. */
const DRAWN = ["x0", "v0", "x_target"];

/** The parameters of a solve operation's table `spec` that an exercise can set: the numbers
 *  (not the toggles), the start first, then the table's order. */
export function settableParams(spec) {
  const numbers = Object.keys(spec).filter((name) => spec[name].type === "number" || spec[name].type === "integer");
  const start = ["x0", "v0", "a0"].filter((name) => numbers.includes(name));
  return [...start, ...numbers.filter((name) => !start.includes(name))];
}

/**
 * A parameter's default setting { mode: "range" | "fixed" | "none", min, max, value }: a required
 * start (or distance) is drawn from its slider's range; any other parameter with an example is
 * fixed at it (an optional one without an example is not used); values as the table writes them.
 */
export function defaultSetting(name, spec) {
  const entry = spec[name];
  const example = entry.example ?? entry.default;
  const slider = entry.slider;
  const setting = {
    mode: "none",
    min: slider ? slider.min : example !== undefined ? example - 1 : "",
    max: slider ? slider.max : example !== undefined ? example + 1 : "",
    value: example !== undefined ? example : slider ? slider.max : "",
  };
  if (entry.required && DRAWN.includes(name) && slider) setting.mode = "range";
  else if (entry.required || entry.example !== undefined) setting.mode = "fixed";
  return setting;
}

/** The ways a parameter may be set: a required one must be drawn or fixed. */
export function modesOf(entry) {
  return entry.required ? ["range", "fixed"] : ["range", "fixed", "none"];
}

/**
 * The definition of the form's `values` (input name → text; "ask" → the checked parts' list) for
 * the parameters `names`: { definition, problems: [{ field, detail }] } with the field named as
 * the API names it (ranges.x0, fixed.u_max, step, tolerance).
 */
export function definitionOf(model, names, values) {
  const problems = [];
  const number = (field, text) => {
    const value = parseNumber(text ?? "");
    if (value === null) problems.push({ field, detail: "Write a number here." });
    return value;
  };
  const definition = { model, ask: values.ask || [], ranges: {}, fixed: {} };
  for (const name of names) {
    const mode = values[`mode-${name}`];
    if (mode === "range") {
      const [lo, hi] = [number(`ranges.${name}`, values[`min-${name}`]), number(`ranges.${name}`, values[`max-${name}`])];
      if (lo !== null && hi !== null) {
        if (lo > hi) problems.push({ field: `ranges.${name}`, detail: "The range's first value must not exceed its second." });
        definition.ranges[name] = [lo, hi];
      }
    } else if (mode === "fixed") {
      const value = number(`fixed.${name}`, values[`value-${name}`]);
      if (value !== null) definition.fixed[name] = value;
    }
  }
  const step = number("step", values.step);
  if (step !== null) definition.step = step;
  const tolerance = number("tolerance", values.tolerance);
  if (tolerance !== null) definition.tolerance = tolerance;
  const title = (values.title ?? "").trim();
  if (title) definition.title = title;
  return { definition, problems };
}
