//! The swing-free crane's parameters (`/crane/solve`, `/crane/trajectory`).

use crate::http::contract::spec::{BOUND_MIN, STATE_LIMIT, Spec};
use crate::http::contract::spec::{FORMAT, model_operations};

pub static CRANE_X_TARGET: Spec = Spec::number("x_target", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m")
    .describe("The distance to move the trolley (m), not 0: from rest at 0 to rest at x_target, with no sway left.")
    .example(10.0)
    .slider(-30.0, 30.0, 0.5);
pub static CRANE_A_MAX: Spec = Spec::number("a_max", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("m/s²")
    .describe("The trolley's acceleration bound a_max (m/s²), > 0.")
    .example(1.0)
    .slider(0.1, 5.0, 0.1);
pub static LENGTH: Spec = Spec::number("length", BOUND_MIN, STATE_LIMIT)
    .absent("omega is given instead; exactly one of length and omega is required")
    .unit("m")
    .describe("The rope length L (m), > 0: the pendulum's frequency is ω = √(g/L), g = 9.80665 m/s². Give length or omega, not both. With length the trajectory adds theta = q/L.")
    .example(5.0)
    .slider(0.5, 30.0, 0.5);
pub static CRANE_OMEGA: Spec = Spec::number("omega", BOUND_MIN, STATE_LIMIT)
    .absent("length is given instead; exactly one of length and omega is required")
    .unit("rad/s")
    .describe("The pendulum's frequency ω (rad/s), > 0. Give length or omega, not both.");
pub static CRANE_FORMAT: Spec = FORMAT.describe(
    "json, or csv (header t,p,v,q,w,u, and theta when length is given; one row per sample).",
);

pub(crate) const CRANE_PROBLEM: [&Spec; 4] = [&CRANE_X_TARGET, &CRANE_A_MAX, &LENGTH, &CRANE_OMEGA];

model_operations!("crane": CRANE_PROBLEM, format: CRANE_FORMAT => CRANE_SOLVE, CRANE_TRAJECTORY, CRANE_FIGURE);
