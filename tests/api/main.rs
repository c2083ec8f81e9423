//! API tests against the real server on port 0: one binary, one module per concern.

mod batch;
mod caching;
mod compare;
mod crane;
mod embed;
mod errors;
mod field;
mod helpers;
mod jerk;
mod oscillator;
mod service;
mod solve;
mod trajectory;
