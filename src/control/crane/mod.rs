//! The swing-free crane: a trolley p'' = u, |u| ≤ a_max, carrying a pendulum load
//! q'' + ω²·q = −u (q = L·θ, ω = √(g/L)), moved from rest to rest with no sway left, in
//! least time; beside it the plain bang-bang move and the zero-vibration shaped one.
//!
//! A [`Problem`] is valid by construction; [`solve()`] returns the [`Solution`] as its
//! list of [`Arc`]s (see [the `solve` module](mod@solve) for the math, the proof of
//! optimality and the degenerate cases); the shared
//! [`Arcs`](crate::control::Arcs) interface evaluates the move; [`Solution::sample_bang_bang`] samples the
//! plain bang-bang move and the swing it leaves.

mod certificate;
mod plain;
mod problem;
pub mod solve;
mod trajectory;

pub use certificate::CraneCostate;
pub use plain::WATCH_PERIODS;
pub use problem::{G, Parameter, Problem, ProblemError};
pub use solve::{BangBang, Solution, SolveError, solve};
pub use trajectory::{Arc, CraneColumns, CraneState, Samples, State};
