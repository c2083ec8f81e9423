//! API tests against the real server on port 0: one binary, one module per concern.

#[path = "../support/mod.rs"]
mod support;

mod axes;
mod batch;
mod caching;
mod certificate;
mod compare;
mod crane;
mod embed;
mod errors;
mod exercise;
mod field;
mod figure;
mod jerk;
mod lti;
mod model_figures;
mod oscillator;
mod service;
mod simulate;
mod solve;
mod switching_figure;
mod trajectory;
