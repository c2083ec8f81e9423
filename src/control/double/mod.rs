//! The double integrator ẍ = u, u_min ≤ u ≤ u_max, optionally v_min ≤ v ≤ v_max: its
//! time-optimal control from a start (x0, v0) to a target state, exactly.
//!
//! A [`Problem`] is valid by construction; [`solve()`] returns the closed-form
//! [`Solution`], a list of constant-control arcs (see [the `solve` module](mod@solve)
//! for the textbook case and the [`general`] module for any target, asymmetric bounds
//! and velocity limits: the math, the numerics and the degenerate cases);
//! the shared [`Arcs`](crate::control::Arcs) interface evaluates it. [`time_to_go`] is the
//! minimum time alone, and [`field`] the time-to-go over a grid with its exact
//! isochrones. [`compare`] puts the minimum-fuel and minimum-energy schedules beside the
//! time-optimal one at a chosen duration.

mod certificate;
pub mod compare;
pub mod field;
pub mod general;
mod problem;
mod solution;
pub mod solve;
mod trajectory;

pub use certificate::DoubleCostate;
pub use problem::{ControlBounds, Parameter, PhaseState, Problem, ProblemError, VelocityLimits};
pub use solution::{Case, MAX_ARCS, Piece, Solution, SolveError, Switch};
pub use solve::{solve, time_to_go};
pub use trajectory::{Arc, CurvePoints, DoubleColumns, DoubleState, PathBox, Samples, State};
