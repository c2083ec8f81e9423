//! The control core: the time-optimal problem, its exact solution and its samples.
//!
//! Nothing here knows about HTTP. A [`Problem`] is valid by construction; [`solve()`]
//! returns the closed-form [`Solution`] (see [the `solve` module](mod@solve) for the math and
//! the degenerate cases); [`Solution::state_at`] and [`Solution::sample`] evaluate it.

mod dd;
mod general;
mod problem;
pub mod simulate;
pub mod solve;
mod trajectory;

pub use problem::{ControlBounds, Field, PhaseState, Problem, ProblemError, VelocityLimits};
pub use solve::{Arc, Case, MAX_ARCS, Piece, Solution, SolveError, Switch, solve};
pub use trajectory::{CurvePoints, PathBox, Samples, State};
