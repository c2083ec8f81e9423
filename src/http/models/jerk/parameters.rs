//! The jerk-limited problem's parameters (`/jerk/solve`, `/jerk/trajectory`).

use crate::http::contract::spec::{BOUND_MIN, DefaultValue, STATE_LIMIT, Spec};
use crate::http::contract::spec::{FORMAT, model_operations};
use crate::http::contract::spec::{V0, X_TARGET, X0};

// The jerk-limited problem (/jerk/solve, /jerk/trajectory). The same state range as the
// problem above; bounds in [1e-12, 1e12] keep every answer a finite f64.

// The start is the double integrator's, from rest by default.
pub static JERK_V0: Spec = V0.example(0.0);
pub static A0: Spec = Spec::number("a0", -STATE_LIMIT, STATE_LIMIT)
    .default(DefaultValue::Number(0.0))
    .unit("m/s²")
    .describe("Initial acceleration a0 (m/s²).")
    .slider(-5.0, 5.0, 0.1);
pub static J_MAX: Spec = Spec::number("j_max", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("m/s³")
    .describe(
        "Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.",
    )
    .example(3.0)
    .slider(0.5, 50.0, 0.5);
pub static JERK_X_TARGET: Spec =
    X_TARGET.describe("Target position (m): the move ends there at rest (v = a = 0).");
pub static A_MAX: Spec = Spec::number("a_max", BOUND_MIN, STATE_LIMIT)
    .absent("no acceleration limit")
    .unit("m/s²")
    .describe("Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does.")
    .example(2.0)
    .slider(0.5, 20.0, 0.5);
pub static JERK_V_MAX: Spec = Spec::number("v_max", BOUND_MIN, STATE_LIMIT)
    .absent("no velocity limit")
    .unit("m/s")
    .describe("Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does.")
    .example(2.0)
    .slider(0.5, 10.0, 0.1);
pub static JERK_FORMAT: Spec =
    FORMAT.describe("json, or csv (header t,x,v,a,j, one row per sample).");

/// The jerk problem's parameters, shared by /jerk/solve and /jerk/trajectory.
pub(crate) const JERK_PROBLEM: [&Spec; 7] = [
    &X0,
    &JERK_V0,
    &A0,
    &J_MAX,
    &JERK_X_TARGET,
    &A_MAX,
    &JERK_V_MAX,
];

model_operations!("jerk": JERK_PROBLEM, format: JERK_FORMAT => JERK_SOLVE, JERK_TRAJECTORY, JERK_FIGURE);
