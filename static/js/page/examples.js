// page/examples.js — the worked examples: their numbers asked from the API when the browser is
// idle (the buttons work at once), and their "load" buttons, which put the example's start into
// the simulator.

import { ApiError, fetchSolution } from "../api.js";
import { quantity, signedControl } from "../format.js";

const UNITS = { t_final: "s", t_switch: "s", x_switch: "m", v_switch: "m/s" };

async function fill(article) {
  const params = { x0: article.dataset.x0, v0: article.dataset.v0, u_max: article.dataset.u_max };
  const solution = await fetchSolution(params);
  for (const element of article.querySelectorAll("[data-example-value]")) {
    const key = element.dataset.exampleValue;
    const value = solution[key];
    // Controls carry their sign, as in the results and the legends: "+3.000 m/s²".
    element.textContent = value === null || value === undefined ? "—" : UNITS[key] ? quantity(value, UNITS[key]) : signedControl(value);
  }
}

/** Runs `work` when the browser is idle (within a second at most). */
export function whenIdle(work) {
  if ("requestIdleCallback" in window) window.requestIdleCallback(() => work(), { timeout: 1000 });
  else setTimeout(work, 200);
}

/** `load(values)` puts an example's start into the simulator. */
export function mountExamples(root, load) {
  const articles = [...root.querySelectorAll("[data-example]")];
  whenIdle(() =>
    Promise.allSettled(articles.map(fill)).then((outcomes) => {
      const failed = outcomes.find((outcome) => outcome.status === "rejected");
      if (failed) {
        const detail = failed.reason instanceof ApiError ? failed.reason.detail : "unknown error";
        root.querySelector("#example-status").textContent = `The example values could not be computed: ${detail}`;
      }
      // For scripts and tests: every example's answer is in.
      document.documentElement.dataset.examples = failed ? "failed" : "filled";
    }),
  );
  for (const button of root.querySelectorAll("[data-load-example]")) {
    const article = root.querySelector(`[data-example="${button.dataset.loadExample}"]`);
    button.addEventListener("click", () => {
      load({ x0: article.dataset.x0, v0: article.dataset.v0, u_max: article.dataset.u_max });
      root.querySelector("#simulator").scrollIntoView({ block: "start" });
    });
  }
}
