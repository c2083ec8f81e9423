// validate.js — the one client-side check of parameters, driven by the server's parameter table
// (/js/spec.js, passed in as `specs`: { name: { type, min, max, required, unit, description,
// choices?, ... } }). The page, the jerk model and the embed all use it, so a field is refused
// on the client by the same rule, in the same words, as the API would refuse it; rules between
// fields (v_min only with v_max, say) stay with the API. Pure: no DOM, no fetch.

import { fixed3 } from "./format.js";

/** A decimal number as the API reads one: digits with an optional point and exponent. */
export const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

const SUPERSCRIPT = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹" };

/** A bound as a reader writes it: "10¹²", "−10⁻¹²", "1000", "0.001", "2⁵³ − 1". */
export function boundText(value) {
  if (value === Number.MAX_SAFE_INTEGER) return "2⁵³ − 1";
  const exponent = Math.log10(Math.abs(value));
  const sign = value < 0 ? "−" : "";
  if (Number.isInteger(exponent) && Math.abs(exponent) >= 4) return `${sign}10${String(exponent).replace(/./g, (c) => SUPERSCRIPT[c])}`;
  return fixed3(value).replace(/\.?0+$/, "") || "0";
}

/** What a parameter is, from its description: "Upper control bound u_max (m/s²): …" gives
 *  "upper control bound u_max". */
export function what(spec, name) {
  const text = (spec.description || name).replace(/ \(.*$/, "").replace(/[,:.].*$/, "");
  return text.replace(/^./, (c) => c.toLowerCase());
}

/** The allowed range in words: "10⁻¹² to 10¹² m/s²". */
export function rangeText(spec) {
  return `${boundText(spec.min)} to ${boundText(spec.max)}${spec.unit ? ` ${spec.unit}` : ""}`;
}

const quoted = (text) => `“${text.length > 24 ? `${text.slice(0, 24)}…` : text}”`;

/** What is wrong with a number of the table's range, or null. `shown` is how the user wrote it. */
function numberProblem(spec, name, value, shown) {
  const integer = spec.type === "integer";
  if (integer && !Number.isInteger(value)) return `${name} must be a whole number, and ${shown} is not.`;
  if (spec.min > 0 && value <= 0) return `The ${what(spec, name)} must be greater than 0, and ${shown} is not.`;
  if (spec.max < 0 && value >= 0) return `${name} must be less than 0, and ${shown} is not: it is a push or a speed the other way.`;
  if (!(value >= spec.min && value <= spec.max)) return `${name} must be from ${rangeText(spec)}; ${shown} is outside that range.`;
  return null;
}

/**
 * Checks values as typed (strings): { name: message } for each field in `names` that is wrong,
 * empty when all are valid. An empty field is wrong only when the table (or `required`) says it
 * is required; `examples` give the value a message suggests.
 */
export function checkTyped(specs, values, names = Object.keys(values), { required = [], examples = {} } = {}) {
  const problems = {};
  for (const name of names) {
    const spec = specs[name];
    if (!spec) continue;
    const text = String(values[name] ?? "").trim();
    const unit = spec.unit ? ` in ${spec.unit}` : "";
    if (text === "") {
      if (spec.required || required.includes(name)) problems[name] = `Enter ${what(spec, name)}, a number${unit}.`;
      continue;
    }
    if (spec.type === "choice") {
      if (!spec.choices.includes(text)) problems[name] = `${name} must be one of ${spec.choices.join(", ")}; ${quoted(text)} is not.`;
      continue;
    }
    if (/^[+-]?\d*,\d+$/.test(text)) {
      problems[name] = `${quoted(text)} is not a number: use a point as the decimal separator, as in ${text.replace(",", ".")}.`;
      continue;
    }
    if (!DECIMAL.test(text)) {
      const example = examples[name] ?? spec.example ?? spec.default ?? spec.slider?.min ?? 1;
      problems[name] = `${quoted(text)} is not a number. Enter ${what(spec, name)}${unit}, for example ${example}.`;
      continue;
    }
    const problem = numberProblem(spec, name, Number(text), quoted(text));
    if (problem) problems[name] = problem;
  }
  return problems;
}

/**
 * Checks parameters sent as values (a postMessage from an embedding page): { parameter,
 * detail } for the first wrong one, or null. Unknown names and non-numbers are refused; null
 * unsets an optional parameter.
 */
export function checkSent(specs, params) {
  if (typeof params !== "object" || params === null || Array.isArray(params)) {
    return { parameter: null, detail: "params must be an object of parameters" };
  }
  for (const [name, value] of Object.entries(params)) {
    const spec = specs[name];
    if (!spec) return { parameter: name, detail: `unknown parameter "${name}"; accepted: ${Object.keys(specs).join(", ")}` };
    if (value === null && !spec.required) continue;
    if (typeof value !== "number" || !Number.isFinite(value)) {
      return { parameter: name, detail: `${name} must be a finite number (got ${JSON.stringify(value)})` };
    }
    const problem = numberProblem(spec, name, value, String(value));
    if (problem) return { parameter: name, detail: problem };
  }
  return null;
}
