// exercise/solution.js — after the check, the solution: for the double integrator the usual
// charts (the phase plane with the path and the switching curve, x and v over time, u(t)) from
// GET /solve, played by the page's Player; for the other models the server's own figures of the
// case that the registry (page/models.js) names (SVG, the dark ones in a dark scheme). Only
// called once the answers are checked.

import { fetchSolution } from "../api.js";
import { idealOf } from "../arcs.js";
import { MODELS } from "../page/models.js";
import { Player } from "../player.js";
import { element } from "./form.js";

function figureQuery(params, extra) {
  const query = new URLSearchParams();
  for (const [name, value] of Object.entries({ ...params, ...extra })) query.set(name, String(value));
  return query.toString();
}

/** The figures of `operation` for `params` in `box`. */
function showFigures(box, operation, params) {
  const key = operation.replace(/\/?solve$/, "");
  const base = `/${key}/figure`;
  const figures = MODELS.find((model) => model.key === key)?.figures || [];
  box.replaceChildren(...figures.map(([name, alt]) => {
    const light = `${base}/${name}.svg?${figureQuery(params, { width: 520, height: 260 })}`;
    const dark = `${base}/${name}.svg?${figureQuery(params, { width: 520, height: 260, theme: "dark" })}`;
    return element("picture", {},
      element("source", { media: "(prefers-color-scheme: dark)", srcset: dark }),
      element("img", { src: light, alt, width: 520, height: 260, "data-figure": name }));
  }));
  box.hidden = false;
}

/** The double integrator's solution on `charts`, looping a few times (held still under
 *  reduced motion, at the target). */
async function playCharts(root, charts, params) {
  const answer = await fetchSolution({ ...params, curve: true });
  root.querySelector("[data-times]").hidden = false;
  const phase = charts.phaseCharts[0];
  phase.holdView(false);
  charts.setIdeal(idealOf(answer));
  phase.canvas.setAttribute("aria-label", "Phase plane: the optimal path from the start to the target, and the switching curve");
  const player = new Player((time) => charts.setTime(time), () => {});
  player.setDuration(answer.t_final);
  if (window.matchMedia("(prefers-reduced-motion: reduce)").matches) player.seek(answer.t_final);
  else player.play();
  return answer;
}

/** Plays the solution of the checked problem: `operation` is the model's solve operation
 *  (/exercise/models), `charts` the double integrator's ChartSet (or null). */
export async function playSolution(root, operation, params, charts) {
  root.querySelector(".exercise-solution").hidden = false;
  root.querySelector("[data-later]").hidden = true;
  if (operation === "solve" && charts) return playCharts(root, charts, params);
  showFigures(root.querySelector("[data-figures]"), operation, params);
  return null;
}
