//! The control core: the time-optimal problem, its exact solution and its samples.
//!
//! Nothing here knows about HTTP. A [`Problem`] is valid by construction; [`solve()`]
//! returns the closed-form [`Solution`], a list of constant-control arcs (see [the
//! `solve` module](mod@solve) for the textbook case and the [`general`] module for any
//! target, asymmetric bounds and velocity limits: the math, the numerics and the
//! degenerate cases); [`Solution::state_at`] and [`Solution::sample`] evaluate it.
//! [`time_to_go`] is the minimum time alone, and [`field`] the time-to-go over a grid
//! with its exact isochrones. [`jerk`] is the jerk-limited problem (the triple
//! integrator), in the same style. [`compare`] puts the minimum-fuel and minimum-energy
//! schedules beside the time-optimal one at a chosen duration.

pub mod compare;
pub mod crane;
mod dd;
pub mod field;
pub mod general;
pub mod jerk;
pub mod oscillator;
mod problem;
mod sampler;
pub mod simulate;
pub mod solve;
mod trajectory;

pub use problem::{ControlBounds, Field, PhaseState, Problem, ProblemError, VelocityLimits};
pub use solve::{Arc, Case, MAX_ARCS, Piece, Solution, SolveError, Switch, solve, time_to_go};
pub use trajectory::{CurvePoints, PathBox, Samples, State};
