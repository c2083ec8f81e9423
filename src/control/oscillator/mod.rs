//! The harmonic oscillator x'' + ω²·x = u, |u| ≤ u_max, driven to rest at the origin in
//! least time: the textbook case where a second-order system needs more than one
//! switch, as many more as the start is far from rest.
//!
//! A [`Problem`] is valid by construction; [`solve()`] returns the closed-form
//! [`Solution`] as its list of [`Arc`]s (see [the `solve` module](mod@solve) for the
//! math and the degenerate cases); [`Solution::switching_curve`] is the chain of
//! semicircles where the control switches; the shared [`Arcs`](crate::control::Arcs)
//! interface evaluates the path.

mod certificate;
mod problem;
pub mod solve;
mod trajectory;

pub use certificate::OscillatorCostate;
pub use problem::{Parameter, Problem, ProblemError};
pub use solve::{MAX_SWITCHES, Solution, SolveError, SwitchingArc, solve};
pub use trajectory::{Arc, OscillatorColumns, OscillatorState, Samples, State, rotate};
