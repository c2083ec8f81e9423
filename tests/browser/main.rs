//! Browser end-to-end tests of the bangbang page: the real application (in-process, on a free
//! loopback port) driven in headless Chromium over WebDriver (fantoccini + chromedriver).
//!
//! Console errors are read from chromedriver's browser log (`goog:loggingPrefs`), which also
//! records CSP violations and failed loads, so the page needs no test hook for them. The only
//! hook the page has is `<html data-render-count>`, bumped after each chart repaint; tests wait
//! on it and on the DOM by polling, never by fixed sleeps.
//!
//! The front end's pure modules are tested with `node --test` from here too ([`js_unit`]).
//!
//! Without Chromium and chromedriver the tests print a notice and pass, except under `CI`,
//! where they fail. Screenshots go to `target/browser-artifacts/`.

#[path = "../support/mod.rs"]
mod support;

mod axe;
mod axes;
mod classroom;
mod compare;
mod crane;
mod double;
mod double_fields;
mod double_render;
mod downloads;
mod embed;
mod exercise;
mod exercise_builder;
mod exercise_frame;
mod exercise_scorm;
mod field;
mod first_screen;
mod harness;
mod jerk;
mod js_unit;
mod lighthouse;
mod manipulation;
mod model_pages;
mod options;
mod oscillator;
mod page;
mod panels;
mod real_world;
mod switching;
mod welcome;
