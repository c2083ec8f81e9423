// exercise/answers.js — the student's answers, from the form's text to the shapes that
// POST /exercise/check takes (a number, a whole number, "+" or "-", or { x, v }), and the check's
// values written back for the page. Pure: the form hands in its values by input name.

import { MINUS, fixed3 } from "../format.js";

/** The names of a part's inputs: a point has two boxes, every other part one. */
export function inputNames(part) {
  return part.kind === "point" ? [`${part.ask}_x`, `${part.ask}_v`] : [part.ask];
}

/** A typed number: a decimal comma and the true minus sign are taken too; null if it is none. */
export function parseNumber(text) {
  if (typeof text !== "string") return null;
  const plain = text.trim().replace(MINUS, "-").replace(",", ".");
  if (plain === "" || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(plain)) return null;
  const value = Number(plain);
  return Number.isFinite(value) ? value : null;
}

/**
 * The answers of `parts` from `values` (input name → text): { answers, problems } where answers
 * holds every part given (one left empty is left out: the check counts it wrong) and problems
 * names each input whose text is not an answer of its kind, { name, detail }.
 */
export function answersOf(parts, values) {
  const answers = {};
  const problems = [];
  const number = (name, whole) => {
    const text = (values[name] ?? "").trim();
    if (text === "") return undefined;
    const value = parseNumber(text);
    if (value === null) problems.push({ name, detail: "Write a number, such as 2.5 or −1." });
    else if (whole && !Number.isInteger(value)) problems.push({ name, detail: "Write a whole number, such as 0, 1 or 2." });
    else return value;
    return undefined;
  };
  for (const part of parts) {
    if (part.kind === "sign") {
      const sign = values[part.ask];
      if (sign === "+" || sign === "-") answers[part.ask] = sign;
    } else if (part.kind === "point") {
      const [xName, vName] = inputNames(part);
      const [x, v] = [number(xName, false), number(vName, false)];
      const [xText, vText] = [xName, vName].map((name) => (values[name] ?? "").trim());
      if (x !== undefined && v !== undefined) answers[part.ask] = { x, v };
      else if ((xText === "") !== (vText === "")) {
        problems.push({ name: xText === "" ? xName : vName, detail: "Give both coordinates of the point, or neither." });
      }
    } else {
      const value = number(part.ask, part.kind === "count");
      if (value !== undefined) answers[part.ask] = value;
    }
  }
  return { answers, problems };
}

/** A value of a part's shape as the page writes it: "2.366 s", "+" as "+ (push forward)"… */
export function written(part, value) {
  if (value === null || value === undefined) return "no answer";
  if (part.kind === "sign") return value === "+" ? "+ (positive)" : `${MINUS} (negative)`;
  if (part.kind === "count") return String(value);
  const [xUnit, vUnit] = (part.unit || "").split(",").map((unit) => unit.trim());
  if (part.kind === "point") return `(${fixed3(value.x)}${xUnit ? ` ${xUnit}` : ""}, ${fixed3(value.v)}${vUnit ? ` ${vUnit}` : ""})`;
  return part.unit ? `${fixed3(value)} ${part.unit}` : fixed3(value);
}
