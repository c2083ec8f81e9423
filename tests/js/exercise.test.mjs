// The exercise pages' pure pieces: which problem the address asks for (and the drawn seed written
// into it), the answers read from the form's text, the score message's xAPI shape, the builder's
// definition, and the problem's plane (no path, no curve; a view with room for the switch).
import assert from "node:assert/strict";
import { test } from "node:test";
import { MAX_SEED, drawSeed, problemOf, searchWithSeed, seedOf } from "../../static/js/exercise/address.js";
import { answersOf, parseNumber, written } from "../../static/js/exercise/answers.js";
import { defaultSetting, definitionOf, modesOf, settableParams } from "../../static/js/exercise/definition.js";
import { invert, problemGeometry, problemIdeal, problemView, roundedText } from "../../static/js/exercise/plane.js";
import { ANSWERED, scoreMessage } from "../../static/js/exercise/statement.js";

test("a seed is a whole number from 0 to 2^32 − 1, and nothing else", () => {
  assert.equal(seedOf("0"), 0);
  assert.equal(seedOf("4294967295"), MAX_SEED);
  for (const text of ["4294967296", "-1", "1.5", "1e3", " 7", "", "abc", null]) assert.equal(seedOf(text), null, text);
});

test("the address names the code and a seed or a learner, the learner first", () => {
  assert.deepEqual(problemOf("?e=ABC&seed=12"), { e: "ABC", who: { seed: 12 } });
  assert.deepEqual(problemOf("?e=ABC&learner=s%201&seed=12"), { e: "ABC", who: { learner: "s 1" } });
  assert.deepEqual(problemOf("?e=ABC"), { e: "ABC", who: null });
  assert.deepEqual(problemOf("?e=ABC&seed=nope"), { e: "ABC", who: null });
  assert.deepEqual(problemOf("?seed=3"), { e: null, who: { seed: 3 } });
});

test("a drawn seed goes into the address, which then asks for the same problem", () => {
  const seed = drawSeed({ getRandomValues: (array) => { array[0] = 4000000000; return array; } });
  assert.equal(seed, 4000000000);
  const search = searchWithSeed("?e=ABC&learner=x", seed);
  assert.deepEqual(problemOf(search), { e: "ABC", who: { seed: 4000000000 } });
  // The real generator stays in range.
  for (let k = 0; k < 50; k += 1) {
    const drawn = drawSeed();
    assert.ok(Number.isInteger(drawn) && drawn >= 0 && drawn <= MAX_SEED, String(drawn));
  }
});

const PARTS = [
  { ask: "first_control", kind: "sign", label: "The first arc's control", unit: null },
  { ask: "t_switch", kind: "number", label: "The switch time", unit: "s" },
  { ask: "switches", kind: "count", label: "The number of switches", unit: null },
  { ask: "switch_point", kind: "point", label: "The switch point (x, v)", unit: "m, m/s" },
];

test("numbers are read as a student may type them", () => {
  assert.equal(parseNumber("2.5"), 2.5);
  assert.equal(parseNumber("\u22121,25"), -1.25);
  assert.equal(parseNumber(" .5 "), 0.5);
  assert.equal(parseNumber("1e-3"), 0.001);
  for (const text of ["", "1..2", "2 s", "--1", "Infinity", "0x10"]) assert.equal(parseNumber(text), null, text);
});

test("the answers take the shapes the check takes, and a part left empty is left out", () => {
  const { answers, problems } = answersOf(PARTS, {
    first_control: "-", t_switch: "2,37", switches: "1", switch_point_x: "1.2", switch_point_v: "\u22120.5",
  });
  assert.deepEqual(problems, []);
  assert.deepEqual(answers, { first_control: "-", t_switch: 2.37, switches: 1, switch_point: { x: 1.2, v: -0.5 } });
  assert.deepEqual(answersOf(PARTS, {}), { answers: {}, problems: [] });
});

test("an answer that is not of its kind is named, with what to write", () => {
  const { answers, problems } = answersOf(PARTS, { t_switch: "soon", switches: "1.5", switch_point_x: "3" });
  assert.deepEqual(answers, {});
  assert.deepEqual(problems.map((problem) => problem.name), ["t_switch", "switches", "switch_point_v"]);
});

test("the check's values are written with their units, signs and points as the page writes them", () => {
  assert.equal(written(PARTS[1], 2.3664), "2.366 s");
  assert.equal(written(PARTS[0], "-"), "\u2212 (negative)");
  assert.equal(written(PARTS[2], 3), "3");
  assert.equal(written(PARTS[3], { x: 1.2, v: -0.5 }), "(1.200 m, \u22120.500 m/s)");
  assert.equal(written(PARTS[1], null), "no answer");
});

test("the score message is an xAPI-shaped 'answered' statement with the receipt", () => {
  const checked = { score: 2, max: 3, scaled: 0.667, parts: [], receipt: "a.b.c" };
  const answers = { t_switch: 2.37 };
  const message = scoreMessage({ checked, url: "http://host/exercise/play?e=X&seed=1", title: "Stop the cart", answers });
  assert.equal(message.type, "bangbang:score");
  assert.equal(message.receipt, "a.b.c");
  assert.deepEqual(message.statement.verb, { id: ANSWERED, display: { "en-US": "answered" } });
  assert.equal(ANSWERED, "http://adlnet.gov/expapi/verbs/answered");
  assert.equal(message.statement.object.id, "http://host/exercise/play?e=X&seed=1");
  assert.deepEqual(message.statement.object.definition.name, { "en-US": "Stop the cart" });
  assert.deepEqual(message.statement.result, { score: { raw: 2, min: 0, max: 3, scaled: 0.667 }, success: false, response: JSON.stringify(answers) });
  const full = scoreMessage({ checked: { ...checked, score: 3, scaled: 1 }, url: "u", title: "t", answers });
  assert.equal(full.statement.result.success, true);
});

/** A table of the shape /js/spec.js has (not the server's: the cases here are about the rules). */
const SPEC = {
  certificate: { type: "boolean", required: false },
  u_max: { type: "number", required: true, example: 3, min: 1e-12, max: 1e12, slider: { min: 1, max: 50, step: 0.5 }, unit: "m/s²" },
  v0: { type: "number", required: true, example: 2, slider: { min: -5, max: 5, step: 0.1 }, unit: "m/s" },
  v_max: { type: "number", required: false, slider: { min: 0.5, max: 10, step: 0.1 }, unit: "m/s" },
  x0: { type: "number", required: true, example: 8, slider: { min: -10, max: 10, step: 0.1 }, unit: "m" },
  x_target: { type: "number", required: false, default: 0, slider: { min: -10, max: 10, step: 0.1 }, unit: "m" },
};

test("the builder sets the start from its sliders' range, fixes the rest at the examples, and leaves optional ones out", () => {
  assert.deepEqual(settableParams(SPEC), ["x0", "v0", "u_max", "v_max", "x_target"]);
  assert.deepEqual(defaultSetting("x0", SPEC), { mode: "range", min: -10, max: 10, value: 8 });
  assert.equal(defaultSetting("u_max", SPEC).mode, "fixed");
  assert.equal(defaultSetting("u_max", SPEC).value, 3);
  assert.equal(defaultSetting("v_max", SPEC).mode, "none");
  assert.equal(defaultSetting("x_target", SPEC).mode, "none");
  assert.deepEqual(modesOf(SPEC.x0), ["range", "fixed"]);
  assert.deepEqual(modesOf(SPEC.v_max), ["range", "fixed", "none"]);
});

test("the builder's form reads back as POST /exercise's definition, its mistakes named as the API names fields", () => {
  const names = ["x0", "v0", "u_max", "v_max"];
  const values = {
    ask: ["t_final"], "mode-x0": "range", "min-x0": "-10", "max-x0": "10", "mode-v0": "range", "min-v0": "\u22125", "max-v0": "5",
    "mode-u_max": "fixed", "value-u_max": "2", "mode-v_max": "none", "value-v_max": "oops", step: "0.5", tolerance: "0.01", title: "  Stop the cart ",
  };
  const { definition, problems } = definitionOf("double", names, values);
  assert.deepEqual(problems, []);
  assert.deepEqual(definition, {
    model: "double", ask: ["t_final"], ranges: { x0: [-10, 10], v0: [-5, 5] }, fixed: { u_max: 2 }, step: 0.5, tolerance: 0.01, title: "Stop the cart",
  });
  const wrong = definitionOf("double", names, { ...values, "max-x0": "-20", "value-u_max": "", step: "x", title: "" });
  assert.deepEqual(wrong.problems.map((problem) => problem.field), ["ranges.x0", "fixed.u_max", "step"]);
  assert.equal("title" in wrong.definition, false);
});

test("the problem's plane draws the start and the target, and no path, curve or switch of the answer", () => {
  const geometry = problemGeometry({ x0: 3.5, v0: -1, u_max: 2 }, SPEC);
  assert.deepEqual(geometry, { start: [3.5, -1], target: [0, 0], controls: [-2, 2], limits: null });
  const ideal = problemIdeal(geometry, null);
  assert.equal(ideal.curve, null);
  assert.deepEqual(ideal.path, { t: [0], x: [3.5], v: [-1], u: [] });
  assert.deepEqual(ideal.switches, []);
  // The student's own point is drawn where they put it.
  assert.deepEqual(problemIdeal(geometry, { x: 1, v: -2 }).switches, [{ t: 0, x: 1, v: -2 }]);
  assert.deepEqual(problemGeometry({ x0: 1, v0: 0, u_max: 2, v_max: 1.5 }, SPEC).limits, [-1.5, 1.5]);
});

test("the plane's view holds the sliders' box, the start, the target and the student's point", () => {
  const geometry = problemGeometry({ x0: 14, v0: -1, u_max: 2 }, SPEC);
  const view = problemView(geometry, SPEC, { x: 2, v: -7 });
  assert.ok(view.x[0] < -10 && view.x[1] > 14, JSON.stringify(view));
  assert.ok(view.v[0] < -7 && view.v[1] > 5, JSON.stringify(view));
});

test("a click's pixel goes back to the plane's coordinates, rounded to what a pixel tells apart", () => {
  const map = { domain: [-10, 10], range: [0, 400] };
  assert.equal(invert(map, 200), 0);
  assert.equal(invert(map, 300), 5);
  assert.equal(roundedText(1.23456, 0.05), "1.2");
  assert.equal(roundedText(-0.04, 0.5), "0");
  assert.equal(roundedText(3.14159, 0.004), "3.14");
  assert.equal(roundedText(3.14159, 0.0004), "3.142");
});
