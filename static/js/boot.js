// boot.js — the page's one script. It fetches the simulator's modules (about 100 KB of script
// for the double integrator) once the page has painted its first content, so that on a slow
// phone link the text and the controls show first and the script does not compete with the
// stylesheet for the link. Modules do nothing when imported: each page is composed by its
// mount(root). Another model (?model=<key>, one of js/page/models.js) also mounts its own module,
// after app.js, once its own stylesheet (if it has one) is loaded.

import { linkStyles, modelOf, pointSections, showParts } from "./page/models.js";

const model = modelOf();
// Set before the first paint, so that what belongs to the double integrator (the welcome's
// chart, its theory and examples) is hidden by styles.css from the start rather than once the
// modules run, the model's own parts are shown, and the header's links lead to the model's own
// explanation.
if (model.key) {
  document.documentElement.dataset.model = model.key;
  showParts(document, model.key);
  pointSections(document, model.key);
}
let started = false;

function start() {
  if (started) return;
  started = true;
  const loaded = import("/app.js").then(({ mount }) => mount(document));
  const styled = model.styles ? linkStyles(document, model.styles) : null;
  if (model.module) {
    loaded.then(() => styled).then(() => import(model.module)).then(({ mount }) => mount(document));
  }
}

// The first contentful paint is the signal; a tab opened in the background paints nothing until
// shown, so the modules also start after a short while without it.
if ("PerformanceObserver" in window && PerformanceObserver.supportedEntryTypes?.includes("paint")) {
  new PerformanceObserver((entries, observer) => {
    if (entries.getEntriesByName("first-contentful-paint").length) {
      observer.disconnect();
      start();
    }
  }).observe({ type: "paint", buffered: true });
  setTimeout(start, 400);
} else {
  start();
}
