//! Jerk-limited, time-optimal motion: the triple integrator x''' = j, |j| ≤ j_max,
//! optionally |a| ≤ a_max and |v| ≤ v_max, from (x0, v0, a0) to rest at x_target.
//!
//! Like the double integrator's core, nothing here knows about HTTP. A [`Problem`] is
//! valid by construction; [`solve()`] returns the [`Solution`] as its list of
//! constant-jerk [`Arc`]s (see [the `solve` module](mod@solve) for the math, the
//! numerics and the degenerate cases); the shared [`Arcs`](crate::control::Arcs)
//! interface evaluates it.

mod certificate;
mod jerk_only;
mod limited;
mod problem;
mod solution;
pub mod solve;
mod trajectory;

pub use certificate::JerkCostate;
pub use problem::{Parameter, Problem, ProblemError};
pub(crate) use solution::advance;
pub use solution::{Solution, SolveError};
pub use solve::solve;
pub use trajectory::{Arc, JerkColumns, JerkState, Samples, State};
