// page/model-charts.js — the chart panels of a model's page (the oscillator's, the crane's): a
// panel's markup with its canvas, and the download menus of those with a server figure of the
// same name (page/downloads.js). Nothing runs at import time.

import { Downloads } from "./downloads.js";

/** A chart panel of a model's page: its caption, its canvas (`data-chart=name`) in a box of
 *  class `box`, and with `download` a slot for its download menu (page/downloads.js), laid
 *  over the panel's top right corner so it takes no height from the chart. */
export function chartHtml(name, title, caption, { box = "model-canvas-box", download = false } = {}) {
  return `<figure class="panel model-chart model-chart-${name}${download ? " has-downloads" : ""}">
      <figcaption><span class="model-chart-title">${title}</span> <span class="model-chart-sub">${caption}</span></figcaption>
      <div class="${box}"><canvas data-chart="${name}" role="img" aria-label="${title}"></canvas></div>
      ${download ? `<div class="downloads-slot" data-downloads="${name}"></div>` : ""}
    </figure>`;
}

/** The download menus of a model's charts that have a server figure of the same name. */
export function modelDownloads(section, model, names) {
  return new Downloads(section, {
    charts: names.map((name) => [section.querySelector(`[data-downloads="${name}"]`), name, section.querySelector(`canvas[data-chart="${name}"]`).getAttribute("aria-label")]),
    share: null,
    base: `/${model}`,
    file: `bangbang-${model}`,
  });
}
