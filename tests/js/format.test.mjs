// The page's writing of numbers: three decimals, a true minus sign, no sign on a zero.
import assert from "node:assert/strict";
import { test } from "node:test";
import { MINUS, fixed3, quantity, signedControl, tick } from "../../static/js/format.js";

test("three decimals with a true minus, and a value that rounds to zero has no sign", () => {
  assert.equal(fixed3(4.066013009061856), "4.066");
  assert.equal(fixed3(-3), `${MINUS}3.000`);
  assert.equal(fixed3(-0.0004), "0.000");
  assert.equal(fixed3(NaN), "—");
  assert.equal(fixed3(null), "—");
});

test("a quantity carries its unit; a control carries its sign", () => {
  assert.equal(quantity(2.3663398378642615, "s"), "2.366 s");
  assert.equal(signedControl(3), "+3.000 m/s²");
  assert.equal(signedControl(-1.5), `${MINUS}1.500 m/s²`);
  assert.equal(signedControl(0), "0.000 m/s²");
});

test("tick labels use as many decimals as their step needs, and exponents for the extremes", () => {
  assert.equal(tick(2, 1), "2");
  assert.equal(tick(0.5, 0.5), "0.5");
  assert.equal(tick(-0.25, 0.05), `${MINUS}0.25`);
  assert.equal(tick(-0, 0.1), "0.0");
  assert.match(tick(2e6, 1e6), /^2(\.0+)?e\+6$/);
  assert.match(tick(3e-5, 1e-5), new RegExp(`^3(\\.0+)?e${MINUS}5$`));
});
