// exercise/verdict.js — the check's answer on the page: beside each part, right or wrong, the
// exact value, the student's and the server's feedback; the score in the live region; the form
// locked (a checked problem stays checked: "Another problem" draws a new one).

import { element } from "./form.js";
import { written } from "./answers.js";

/** Shows `checked` (the POST /exercise/check answer) on the form of `parts`. */
export function showVerdict(root, parts, checked) {
  const byAsk = new Map(parts.map((part) => [part.ask, part]));
  for (const result of checked.parts) {
    const part = byAsk.get(result.ask) || { ask: result.ask, kind: "number", unit: "" };
    const box = root.querySelector(`[data-part-result="${result.ask}"]`);
    if (!box) continue;
    box.closest(".exercise-part")?.classList.add(result.correct ? "is-right" : "is-wrong");
    box.replaceChildren(
      element("p", { class: `exercise-verdict ${result.correct ? "right" : "wrong"}`, "data-verdict": result.correct ? "right" : "wrong" },
        element("span", { "aria-hidden": "true" }, result.correct ? "✓ " : "✗ "), result.correct ? "Right" : "Wrong"),
      element("p", { class: "exercise-values" },
        "Exact: ", element("strong", { "data-expected": "" }, written(part, result.expected)),
        " · yours: ", element("span", { "data-given": "" }, written(part, result.given))),
      ...(result.feedback ? [element("p", { class: "exercise-feedback" }, result.feedback)] : []));
    box.hidden = false;
  }
  for (const input of root.querySelectorAll("form[data-exercise] input")) {
    if (input.type === "radio") input.disabled = true;
    else input.readOnly = true;
  }
  const hint = root.querySelector("[data-hint]");
  if (hint) hint.hidden = true;
  const right = checked.parts.filter((result) => result.correct).length;
  root.querySelector("[data-score]").textContent =
    `Score ${checked.score} of ${checked.max}: ${right} ${right === 1 ? "part" : "parts"} right, ${checked.parts.length - right} wrong.`;
}
