// axes-form.js — the many-axes page's sliders and number boxes: for each per-axis parameter of
// the table (x0, x_target, v_max, a_max, j_max) one row with a slider and a box for axis 1 and for
// axis 2, named "x0_1", "x0_2" as the trajectory names its columns. page/model-form.js does the
// rest (checks, messages, sliders and boxes kept together); this adds the lists: the API's GET
// form and the address take one comma list per parameter, "x0=0,1", so the address bar is the
// query the page sends. Second order is the absence of j_max, in the address as in the API.

import { Address } from "./page/address.js";
import { ModelForm } from "./page/model-form.js";

/** The per-axis parameters on the page, with their labels. */
export const PARAMETERS = [
  ["x0", "Start <var>x</var><sub>0</sub>"],
  ["x_target", "Target <var>x</var><sub>target</sub>"],
  ["v_max", "Velocity limit <var>v</var><sub>max</sub>"],
  ["a_max", "Acceleration limit <var>a</var><sub>max</sub>"],
  ["j_max", "Jerk limit <var>j</var><sub>max</sub>"],
];
/** The two axes of the plotter. */
export const AXES = [1, 2];
/** The start case: a plotter whose axes have limits of their own, so that the three
 *  synchronizations draw three different paths. */
const START = { x0: [0, 1], x_target: [3, -1], v_max: [1, 2], a_max: [2, 1], j_max: [5, 5] };
const JERK_NAMES = AXES.map((k) => `j_max_${k}`);

/** Each per-axis name ("v_max_2") with its parameter's entry of the table, the start as example. */
export function perAxisSpec(spec) {
  const entries = [];
  for (const [base] of PARAMETERS) {
    for (const k of AXES) entries.push([`${base}_${k}`, { ...spec[base], type: "number", example: START[base][k - 1] }]);
  }
  return Object.fromEntries(entries);
}

export const NAMES = PARAMETERS.flatMap(([base]) => AXES.map((k) => `${base}_${k}`));

/** The fields' HTML: a row per parameter, a slider and a box per axis. */
export function fieldsHtml(spec) {
  return PARAMETERS.map(([base, label]) => {
    const inputs = AXES.map((k) => {
      const id = `axes-${base}_${k}`;
      const name = `${base}_${k}`;
      const aria = `aria-labelledby="axes-${base}-label axes-${base}-axis-${k}" aria-describedby="${id}-error"`;
      return `<div class="axes-axis-inputs">
          <span class="axes-axis-name" id="axes-${base}-axis-${k}"><span class="visually-hidden">axis </span>${k}</span>
          <input type="range" name="${name}" id="${id}-range" data-range="${name}" ${aria}>
          <input type="text" class="number" name="${name}" id="${id}" data-param="${name}" inputmode="decimal" autocomplete="off" spellcheck="false" ${aria}>
        </div>`;
    }).join("");
    const errors = AXES.map((k) => `<p class="field-error" id="axes-${base}_${k}-error" data-error-for="${base}_${k}" hidden></p>`).join("");
    return `<div class="field axes-field" data-param-field="${base}">
        <div class="field-head"><span class="axes-field-label" id="axes-${base}-label">${label}</span> <span class="unit">${spec[base].unit}</span></div>
        <div class="axes-pair">${inputs}</div>
        ${errors}
      </div>`;
  }).join("");
}

/** Per-axis values as the API's lists: { x0_1: "0", x0_2: "1" } gives { x0: "0,1" }. */
export function listsOf(values) {
  const lists = {};
  for (const [base] of PARAMETERS) {
    const items = AXES.map((k) => values[`${base}_${k}`]);
    if (items.every((item) => item !== undefined && item !== "")) lists[base] = items.join(",");
  }
  return lists;
}

/** The API's lists over the axes: "x0=0,1" gives { x0_1: "0", x0_2: "1" }, and one value is
 *  every axis's; a parameter the search leaves out is left out. */
function spread(search) {
  const values = {};
  for (const [base] of PARAMETERS) {
    if (!search.has(base)) continue;
    const items = search.get(base).split(",");
    for (const k of AXES) values[`${base}_${k}`] = items.length === 1 ? items[0] : (items[k - 1] ?? "");
  }
  return values;
}

export class AxesForm extends ModelForm {
  /** `toggle` is the second-order checkbox; the rest as ModelForm's, but the address is written
   *  from the API's lists (listsOf), as the page sends them. */
  constructor(section, options, toggle) {
    super(section, { ...options, names: NAMES, optional: JERK_NAMES });
    this.toggle = toggle;
    toggle.checked = this.secondOrder;
    this.showOrder();
    // Commas kept as they are typed, "x0=0,1", so the address reads as the API's query.
    this.address = new Address((lists) => new URLSearchParams({ model: "axes", ...lists }).toString().replaceAll("%2C", ","));
    toggle.addEventListener("change", () => {
      this.secondOrder = toggle.checked;
      this.showOrder();
      this.request();
    });
  }

  /** An address with a case spreads its lists over the axes (one value is every axis's); a case
   *  without j_max is second order, and the jerk boxes keep their start values for the switch
   *  back. */
  readAddress(search) {
    const given = PARAMETERS.some(([base]) => search.has(base));
    this.secondOrder = given && !search.has("j_max");
    super.readAddress(new URLSearchParams(spread(search)));
    for (const name of JERK_NAMES) if (this.boxes[name].value === "") this.boxes[name].value = this.defaults[name];
  }

  /** A case given as the API's lists (a worked example's), as if typed, then solved. */
  loadLists(lists) {
    const search = new URLSearchParams(lists);
    this.secondOrder = !search.has("j_max");
    this.toggle.checked = this.secondOrder;
    this.showOrder();
    this.load(spread(search));
  }

  /** A case set from elsewhere (the dragged target, an example): the jerk boxes it leaves out
   *  keep their values (ModelForm would empty an optional box), for third order or the switch
   *  back to it. */
  load(values) {
    const kept = Object.fromEntries(JERK_NAMES.map((name) => [name, this.boxes[name].value]));
    super.load({ ...kept, ...values });
  }

  /** The jerk row is out of the form in second order. */
  showOrder() {
    const row = this.section.querySelector('[data-param-field="j_max"]');
    row.hidden = this.secondOrder;
    for (const name of JERK_NAMES) this.boxes[name].disabled = this.sliders[name].disabled = this.secondOrder;
  }

  values() {
    const values = super.values();
    if (this.secondOrder) for (const name of JERK_NAMES) delete values[name];
    return values;
  }
}
