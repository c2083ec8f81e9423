// page/start.js — a model's start values and its inputs' ranges, from the parameter table
// (/js/spec.js, passed in): the page holds no range or default of its own. Called at mount.

/** The start: each parameter's example from the table, as typed text; "" where it has none. */
export function startValues(specs, names) {
  return Object.fromEntries(names.map((name) => [name, specs[name]?.example !== undefined ? String(specs[name].example) : ""]));
}

/** A slider's range and step: the table's slider range for the parameter. */
export function setSliderRange(slider, spec) {
  if (!slider || !spec?.slider) return;
  const { min, max, step } = spec.slider;
  Object.assign(slider, { min: String(min), max: String(max), step: String(step) });
}

/** A number box's bounds: the parameter's allowed range (type="number" boxes only). */
export function setNumberBounds(box, spec) {
  if (!box || box.type !== "number" || !spec || spec.min === undefined) return;
  Object.assign(box, { min: String(spec.min), max: String(spec.max) });
}

/** The unit beside a box, the table's (a parameter without one keeps what the page writes). */
export function setUnit(element, spec) {
  if (element && spec?.unit) element.textContent = spec.unit;
}
