// Scales and ticks: the properties every chart relies on, for any span.
import assert from "node:assert/strict";
import { test } from "node:test";
import { interpolate, stepAt } from "../../static/js/charts/sampled.js";
import { extent, niceTicks, pad, scale } from "../../static/js/charts/scale.js";

test("ticks are round multiples of a 1-2-5 step, inside the range, about as many as asked", () => {
  for (const [min, max] of [[0, 1], [-3.7, 12.2], [1e-9, 3e-9], [-5e11, 5e11], [0.001, 0.0011], [-1, 0], [4.066, 4.23]]) {
    for (const count of [2, 3, 5, 8]) {
      const { step, values } = niceTicks(min, max, count);
      const mantissa = step / 10 ** Math.floor(Math.log10(step) + 1e-12);
      assert.ok([1, 2, 5, 10].some((m) => Math.abs(mantissa - m) < 1e-9), `step ${step}`);
      assert.ok(values.length >= 1 && values.length <= 2 * count + 2, `${values.length} ticks for ${count} on [${min}, ${max}]`);
      for (const value of values) {
        assert.ok(value >= min - step * 1e-9 && value <= max + step * 1e-9, `${value} in [${min}, ${max}]`);
        assert.ok(Math.abs(value / step - Math.round(value / step)) < 1e-6, `${value} a multiple of ${step}`);
      }
      for (let k = 1; k < values.length; k += 1) assert.ok(Math.abs(values[k] - values[k - 1] - step) <= step * 1e-9);
    }
  }
});

test("a chart that asks for at least three ticks gets them, and zero is written as zero", () => {
  for (const [min, max] of [[-1.02, 1.02], [0, 0.9], [-0.3, 2.9]]) {
    assert.ok(niceTicks(min, max, 2, 3).values.length >= 3, `[${min}, ${max}]`);
  }
  assert.ok(niceTicks(-0.3, 0.3, 3).values.some((value) => Object.is(value, 0)));
});

test("an empty or degenerate span gives one tick, not a loop", () => {
  assert.deepEqual(niceTicks(2, 2, 5).values, [2]);
  assert.deepEqual(niceTicks(0, NaN, 5).values, [0]);
});

test("a scale maps its domain's ends onto its range's ends, linearly", () => {
  const map = scale([-2, 6], [40, 440]);
  assert.equal(map(-2), 40);
  assert.equal(map(6), 440);
  assert.equal(map(2), 240);
  const flipped = scale([0, 10], [300, 20]);
  assert.equal(flipped(0), 300);
  assert.equal(flipped(10), 20);
});

test("the extent skips what is not finite, and padding never leaves a zero span", () => {
  assert.deepEqual(extent([[3, NaN, -1], null, [Infinity, 7]]), [-1, 7]);
  assert.deepEqual(pad([0, 10], 0.1), [-1, 11]);
  const [lo, hi] = pad([5, 5], 0.1);
  assert.ok(lo < 5 && hi > 5);
  assert.deepEqual(pad([Infinity, -Infinity], 0.1), [-1, 1]);
});

test("sampled series read linearly between samples and a held control as a step", () => {
  const t = [0, 1, 2, 4];
  assert.equal(interpolate(t, [0, 10, 20, 0], 1.5), 15);
  assert.equal(interpolate(t, [0, 10, 20, 0], 3), 10);
  assert.equal(interpolate(t, [0, 10, 20, 0], 9), 0);
  assert.equal(stepAt(t, [1, -1, 1, 0], 1.99), -1);
  assert.equal(stepAt(t, [1, -1, 1, 0], -5), 1);
});
