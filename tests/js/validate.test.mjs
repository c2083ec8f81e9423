// The one client validator, checked against the server's own parameter table (the /js/spec.js
// that the Rust runner fetched from the application and named in BANGBANG_SPEC_JS): every
// number parameter of every operation accepts its bounds and refuses what lies beyond them,
// by name, as the API does.
import assert from "node:assert/strict";
import { test } from "node:test";
import { pathToFileURL } from "node:url";
import { boundText, checkSent, checkTyped } from "../../static/js/validate.js";

const SPEC_JS = process.env.BANGBANG_SPEC_JS;
const table = SPEC_JS ? (await import(pathToFileURL(SPEC_JS).href)).OPERATIONS : null;
const skip = table ? false : "BANGBANG_SPEC_JS is not set (run through cargo test --test browser js_unit)";

/** A value just beyond a bound, still a finite number. */
const beyond = (bound, direction) => (bound === 0 ? direction * 1e-3 : bound + direction * Math.max(Math.abs(bound) * 1e-3, 1e-15));

test("bounds are written as a reader writes them", () => {
  assert.equal(boundText(1e12), "10¹²");
  assert.equal(boundText(-1e-12), "−10⁻¹²");
  assert.equal(boundText(1000), "1000");
  assert.equal(boundText(0.001), "0.001");
  assert.equal(boundText(0), "0");
});

test("every number parameter accepts its bounds and refuses beyond them, naming itself", { skip }, () => {
  let checked = 0;
  for (const [operation, specs] of Object.entries(table)) {
    for (const [name, spec] of Object.entries(specs)) {
      if (spec.type !== "number") continue;
      for (const value of [spec.min, spec.max]) {
        assert.deepEqual(checkTyped(specs, { [name]: String(value) }, [name]), {}, `${operation}.${name} = ${value}`);
        assert.equal(checkSent(specs, { [name]: value }), null, `${operation}.${name} = ${value} sent`);
      }
      for (const value of [beyond(spec.min, -1), beyond(spec.max, 1)]) {
        if (!Number.isFinite(value)) continue;
        const typed = checkTyped(specs, { [name]: String(value) }, [name]);
        assert.ok(typed[name]?.includes(name), `${operation}.${name} = ${value}: ${JSON.stringify(typed)}`);
        const sent = checkSent(specs, { [name]: value });
        assert.equal(sent?.parameter, name, `${operation}.${name} = ${value} sent`);
      }
      checked += 1;
    }
  }
  assert.ok(checked >= 20, `only ${checked} number parameters in the table`);
});

test("a required field may not be empty; an optional one may", { skip }, () => {
  for (const [operation, specs] of Object.entries(table)) {
    for (const [name, spec] of Object.entries(specs)) {
      if (spec.type !== "number") continue;
      const problems = checkTyped(specs, { [name]: "" }, [name]);
      assert.equal(name in problems, spec.required, `${operation}.${name}`);
    }
  }
});

test("what is not a number says so, and a decimal comma is named", { skip }, () => {
  const specs = table.solve;
  const problems = checkTyped(specs, { x0: "1,5", v0: "abc", u_max: "0" }, ["x0", "v0", "u_max"]);
  assert.match(problems.x0, /decimal separator/);
  assert.match(problems.x0, /1\.5/);
  assert.match(problems.v0, /is not a number/);
  assert.match(problems.u_max, /greater than 0/);
  assert.match(problems.u_max, /“0”/);
  assert.match(checkTyped(specs, { u_min: "1" }, ["u_min"]).u_min, /less than 0/);
  assert.match(checkTyped(table.simulate, { controller: "pid" }, ["controller"]).controller, /one of/);
  assert.match(checkTyped(table.simulate, { seed: "1.5" }, ["seed"]).seed, /whole number/);
});

test("parameters sent by an embedding page: unknown names, non-numbers and null", { skip }, () => {
  const specs = table.solve;
  assert.equal(checkSent(specs, { u_maximum: 3 }).parameter, "u_maximum");
  assert.equal(checkSent(specs, { x0: "8" }).parameter, "x0");
  assert.equal(checkSent(specs, { x0: NaN }).parameter, "x0");
  assert.equal(checkSent(specs, { v_max: null }), null);
  assert.equal(checkSent(specs, { x0: null }).parameter, "x0");
  assert.equal(checkSent(specs, [1, 2]).parameter, null);
});
