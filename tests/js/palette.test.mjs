// The one palette: styles.css states each colour once per scheme (a second use is a var()
// reference), and a shaded region is its control's colour, faint.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { withAlpha } from "../../static/js/charts/palette.js";

const css = readFileSync(new URL("../../static/styles.css", import.meta.url), "utf8");

/** The custom properties declared in the first block that `opening` starts. */
function block(opening) {
  const start = css.indexOf(opening);
  assert.ok(start >= 0, opening);
  const body = css.slice(start, css.indexOf("}", css.indexOf("{", css.indexOf(":root", start)) + 1));
  return [...body.matchAll(/(--[\w-]+):\s*([^;]+);/g)].map(([, name, value]) => [name, value.trim().toLowerCase()]);
}

test("each colour is stated once in the light block and once in the dark one", () => {
  for (const opening of [":root {", "@media (prefers-color-scheme: dark)"]) {
    const byValue = new Map();
    for (const [name, value] of block(opening)) {
      if (!/^(#|rgb)/.test(value)) continue;
      byValue.set(value, [...(byValue.get(value) || []), name]);
    }
    const twice = [...byValue].filter(([, names]) => names.length > 1);
    assert.deepEqual(twice, [], `${opening}: colours stated more than once`);
  }
});

test("every colour a chart reads is declared in the light block", () => {
  const names = new Set(block(":root {").map(([name]) => name));
  for (const key of ["chart-bg", "chart-grid", "chart-axis", "chart-text", "chart-title", "c-minus", "c-plus", "c-curve", "c-x", "c-v", "c-switch", "c-marker-ring", "c-overlay", "c-overlay-x", "region-alpha"]) {
    assert.ok(names.has(`--${key}`), key);
  }
});

test("a region is its control's colour at the region alpha", () => {
  assert.equal(withAlpha("#d55e00", 0.09), "rgb(213 94 0 / 0.09)");
  assert.equal(withAlpha("#fff", 0.5), "rgb(255 255 255 / 0.5)");
  assert.equal(withAlpha("red", 0.5), "red");
});
