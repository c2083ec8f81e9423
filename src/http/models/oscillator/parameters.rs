//! The harmonic oscillator's parameters (`/oscillator/solve`, `/oscillator/trajectory`).

use crate::http::contract::spec::{BOUND_MIN, CURVE, STATE_LIMIT, Spec, V0, X0};
use crate::http::contract::spec::{FORMAT, model_operations};

// The start is the double integrator's, over the wider range a circle covers.
pub static OSC_X0: Spec = X0
    .describe("Initial position x0 (m). A start needing more than 100000 switches is refused (422 naming x0, with the count).")
    .example(5.0)
    .slider(-20.0, 20.0, 0.1);
pub static OSC_V0: Spec = V0.example(0.0).slider(-20.0, 20.0, 0.1);
pub static OMEGA: Spec = Spec::number("omega", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("rad/s")
    .describe("Natural frequency ω (rad/s), > 0: the system is x'' + ω²·x = u.")
    .example(1.0)
    .slider(0.1, 5.0, 0.05);
pub static OSC_U_MAX: Spec = Spec::number("u_max", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("m/s²")
    .describe("Control bound u_max (m/s²), > 0: |u| ≤ u_max.")
    .example(1.0)
    .slider(0.1, 10.0, 0.1);
pub static OSC_CURVE: Spec = CURVE.describe("Add the switching curve: its semicircles in the (x, v/ω) plane, far enough to cover the start.");
pub static OSC_FORMAT: Spec = FORMAT.describe("json, or csv (header t,x,v,u, one row per sample).");

pub(crate) const OSC_PROBLEM: [&Spec; 4] = [&OSC_X0, &OSC_V0, &OMEGA, &OSC_U_MAX];

model_operations!("oscillator": OSC_PROBLEM + OSC_CURVE, format: OSC_FORMAT => OSC_SOLVE, OSC_TRAJECTORY, OSC_FIGURE);
