// Outside a model's own files, one file of static/ names the models: the registry,
// js/page/models.js. Every other script, stylesheet and page part iterates it or takes the model's
// key as a value, so adding a model is its own files plus one line there. A model's own files are
// named after its key (jerk-page.js, charts/crane-drawing.js, models/oscillator.html, crane.css).
// Read are the code of scripts and stylesheets and the tags of pages (their attributes: ids,
// links, data-for), not comments (which may give a model as an example) nor a page's prose (the
// double integrator's theory may speak of an oscillator); "least jerk" and its kin are the
// /compare schedule's criterion, not the model.
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { basename, join } from "node:path";
import { test } from "node:test";
import { MODELS } from "../../static/js/page/models.js";

const STATIC = new URL("../../static/", import.meta.url).pathname;
const REGISTRY = "js/page/models.js";
const KEYS = MODELS.map((model) => model.key).filter(Boolean);

const spaces = (text) => text.replace(/[^\n]/g, " ");

/** The text of a script, stylesheet or page with its comments as spaces (lines kept). */
export function withoutComments(text) {
  return text
    .replace(/<!--[\s\S]*?-->/g, spaces)
    .replace(/\/\*[\s\S]*?\*\//g, spaces)
    .replace(/(^|[^:"'`\\])\/\/[^\n]*/g, (match, before) => before + spaces(match.slice(before.length)));
}

/** A page's tags only: the text between them as spaces (lines kept). */
export function tagsOf(page) {
  return withoutComments(page).replace(/>[^<]*</g, (text) => `>${spaces(text.slice(1, -1))}<`);
}

/** Each line of `text` that names one of `keys`: as a word ("/jerk/solve", data-for="crane",
 *  .lede-oscillator) or as the end of a name (fetchCrane), the /compare criterion aside. */
export function namings(text, keys, { page = false } = {}) {
  const capitalized = keys.map((key) => key[0].toUpperCase() + key.slice(1));
  const word = new RegExp(`\\b(${keys.join("|")})\\b`, "i");
  const camel = new RegExp(`[a-z](${capitalized.join("|")})`);
  return (page ? tagsOf(text) : withoutComments(text))
    .replace(/\b(min|least|minimum|infinite)[-_\s]?jerk/gi, "")
    // The charts' frame and ticks (charts/base.js paintAxes) are a chart's axes, not the model.
    .replace(/\bpaintAxes\b/g, "")
    .split("\n")
    .flatMap((line, index) => (word.test(line) || camel.test(line) ? [{ line: index + 1, text: line.trim() }] : []));
}

/** The scripts, stylesheets and pages under `dir` (not the vendored libraries). */
function sources(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return entry.name === "vendor" ? [] : sources(path);
    return /\.(js|mjs|css|html)$/.test(entry.name) ? [path] : [];
  });
}

/** A model's own file: its name starts with the model's key ("crane-page.js", "jerk.css"). */
const isOwn = (path) => KEYS.some((key) => basename(path).startsWith(`${key}-`) || basename(path).startsWith(`${key}.`));

test("the check finds a model named in code and markup, and passes comments and the criterion", () => {
  const keys = ["jerk", "crane"];
  const named = [
    'import { fetchCrane } from "./api.js";',
    'getJson("/jerk/solve", params);',
    '.lede-crane { display: none; }',
    '<p data-for="jerk">',
    'const key = "crane";',
  ];
  for (const line of named) assert.equal(namings(line, keys).length, 1, line);
  const unnamed = [
    "// the crane at distance 0",
    "/* the jerk model's section */",
    "<!-- the crane's parts -->",
    'const s = { min_jerk: 1, jerk_cost: 2 }; // least-jerk',
    '<li>least jerk</li> <span class="swatch-min-jerk"></span>',
    'fetch("http://localhost/solve"); const cranes = 2; const leastJerk = 3;',
  ];
  for (const line of unnamed) assert.deepEqual(namings(line, keys), [], line);
  // In a page, its tags are read and its prose is not.
  assert.deepEqual(namings('<p>An undamped oscillator, limited jerk.</p>', keys, { page: true }), []);
  assert.equal(namings('<a href="/?model=crane">the load</a>', keys, { page: true }).length, 1);
});

test("no shared file of static/ but the registry names a model", () => {
  assert.ok(KEYS.length >= 3, `the registry's keys: ${KEYS}`);
  const found = sources(STATIC)
    .filter((path) => path.slice(STATIC.length) !== REGISTRY && !isOwn(path))
    .flatMap((path) => namings(readFileSync(path, "utf8"), KEYS, { page: path.endsWith(".html") }).map(({ line, text }) => `${path.slice(STATIC.length)}:${line}: ${text.slice(0, 120)}`));
  assert.deepEqual(found, []);
});
