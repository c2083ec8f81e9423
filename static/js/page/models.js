// page/models.js — the page's models, stated once: the address's ?model= value, the name in the
// model switch, the page's headline, the module that composes its section (none for the double
// integrator, which is app.js itself), that section's own stylesheet, if any, and the server's
// figures (/<key>/figure/<name>.svg) that show a solution where the page's charts are not
// (an exercise's, after its check: [name, alt text]). boot.js, app.js,
// api.js's callers and each model's page read it; adding a model is a line here. This is the one
// shared file of static/ that names the models (tests/js/model-names.test.mjs keeps it so).

export const MODELS = [
  { key: "", name: "double integrator", hint: "one switch", module: null,
    headline: "Reach the origin in the least possible time" },
  { key: "jerk", name: "jerk-limited (S-curve)", hint: "the triple integrator", module: "/js/jerk-page.js",
    styles: "/jerk.css", headline: "Reach the target at rest in the least time",
    figures: [["motion", "Position, velocity and acceleration over time"], ["control", "The jerk over time"]] },
  { key: "oscillator", name: "harmonic oscillator", hint: "many switches", module: "/js/oscillator-page.js",
    headline: "Stop the oscillator in the least time",
    figures: [["phase", "Phase plane: the optimal path"], ["control", "The control over time"]] },
  { key: "crane", name: "swing-free crane", hint: "a trolley and its swinging load", module: "/js/crane-page.js",
    styles: "/crane.css", headline: "Move the load in least time, no sway left",
    figures: [["position", "The trolley's position over time"], ["sway", "The load's sway over time"]] },
  { key: "axes", name: "many axes", hint: "an xy plotter, synchronized", module: "/js/axes-page.js", styles: "/axes.css", headline: "Bring every axis to its target in least time", figures: [["path", "The tool's path in the plane of the first two axes"], ["motion", "The first two axes' velocities over time"]] },
];

/** The model the address asks for (the double integrator's for none or an unknown one). */
export function modelOf(search = window.location.search) {
  const key = new URLSearchParams(search).get("model") ?? "";
  return MODELS.find((model) => model.key === key) ?? MODELS[0];
}

/** Shows the parts of the page that are the model's (index.html's data-for="<key>"; styles.css
 *  shows a part marked data-shown once data-model is set, and hides the other models'). */
export function showParts(root, key) {
  for (const part of root.querySelectorAll("[data-for]")) {
    if (part.dataset.for === key) part.dataset.shown = "";
  }
}

/** Links a model's own stylesheet; the promise settles once it is loaded (or has failed, so the
 *  page is still composed). A linked sheet does not hold back the first paint as the head's does. */
export function linkStyles(root, href) {
  const link = root.createElement("link");
  Object.assign(link, { rel: "stylesheet", href });
  const loaded = new Promise((resolve) => {
    link.addEventListener("load", resolve, { once: true });
    link.addEventListener("error", resolve, { once: true });
  });
  root.head.append(link);
  return loaded;
}

/** The model switch (#model-switch, in index.html) for the model on screen: its name, and a
 *  link to each other one; and the page's headline for that model. */
export function writeSwitch(root, current) {
  const title = root.querySelector("#page-title");
  const model = MODELS.find((entry) => entry.key === current);
  if (title && model && title.textContent !== model.headline) title.textContent = model.headline;
  const nav = root.querySelector("#model-switch");
  if (!nav) return;
  const parts = MODELS.map((model) => {
    if (model.key === current) return `<strong aria-current="page">${model.name}</strong>`;
    return `<a href="/${model.key ? `?model=${model.key}` : ""}">${model.name}</a>`;
  });
  nav.innerHTML = `Model: ${parts.join(" · ")}`;
}

/** The simulator link of the header and the skip link, pointed at the model's section: the
 *  header names it as its neighbours are named ("Oscillator"), the skip link in a sentence. */
export function pointLinks(root, id, name) {
  const simulatorLink = root.querySelector('.nav-list a[href="#simulator"]');
  const title = name.charAt(0).toUpperCase() + name.slice(1);
  if (simulatorLink) Object.assign(simulatorLink, { href: `#${id}`, textContent: title });
  const skip = root.querySelector(".skip-link");
  if (skip) Object.assign(skip, { href: `#${id}`, textContent: `Skip to the ${name}` });
}

/** The header's links to the explanation (index.html's are the double integrator's) pointed at
 *  the model's own sections, #<key>-theory and so on. */
export function pointSections(root, key) {
  for (const part of ["theory", "examples", "faq"]) {
    const link = root.querySelector(`.nav-list a[href="#${part}"]`);
    if (link) link.href = `#${key}-${part}`;
  }
}

/** The steps of "How to use this page" (index.html's are the double integrator's) for a model. */
export function writeHowTo(root, stepsHtml) {
  const steps = root.querySelector("#how-to .steps");
  if (steps) steps.innerHTML = stepsHtml;
}

/** Puts a model's section in the simulator's place (the double integrator's), and returns it. */
export function replaceSimulator(root, id, html) {
  const section = document.createElement("section");
  section.id = id;
  section.className = `${id} model-page wrap`;
  section.setAttribute("aria-labelledby", `${id}-title`);
  section.innerHTML = html;
  const simulator = root.querySelector("#simulator");
  if (simulator) simulator.replaceWith(section);
  else root.querySelector("main")?.prepend(section);
  return section;
}
