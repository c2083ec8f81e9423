//! bangbang's answers against independent computations in python: an mpmath enumeration and
//! Ruckig for the general double integrator, mpmath and Ruckig for the jerk-limited model,
//! scipy's LP and QP with a dual bound for the other criteria, and every exercise part of
//! every model from a drawn problem's parameters alone. The scripts are beside their
//! modules (`general.py` for `general.rs`), with what several share (`ruckig_move.py`,
//! `tally.py`); `driver.rs` runs them.
//!
//! They need python3 with `mpmath`, `ruckig` and `scipy` (`.ci/run` installs them in its
//! venv). Without them a test prints a notice and passes, unless `CI` is set: then it fails.

#[path = "../support/mod.rs"]
mod support;

mod axes;
mod certificate;
mod compare;
mod crane;
mod driver;
mod exercise;
mod general;
mod jerk;
mod oscillator;
mod readme;
