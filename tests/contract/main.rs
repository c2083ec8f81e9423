//! The contract the server keeps with its clients and its operators: the committed
//! `openapi.yaml` checked by tools nobody here wrote (schemathesis, a YAML 1.1 reader, a
//! generated python client), and the hardening an operator counts on (timeouts, load
//! shedding, rate limits, graceful shutdown, security headers).
//!
//! The python tools come from `.ci/run`'s venv. Without them a test prints a notice and
//! passes, unless `CI` is set: then it fails.

#[path = "../support/mod.rs"]
mod support;

mod hardening;
mod schemathesis;
mod spec_tools;
