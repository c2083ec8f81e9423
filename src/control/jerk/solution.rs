//! A jerk-limited solution as the solver returns it: its constant-jerk arcs, the
//! pieces they are built from, and the exact motion under constant jerk.

use super::problem::Problem;
use super::trajectory::JerkState;
use crate::control::arc::Solved;
use std::fmt;

/// Why there is no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveError {
    /// A quantity of the answer (named) is larger than the largest finite `f64`.
    Overflow { quantity: &'static str },
    /// No profile family gave a path that integrates to rest at the target within the
    /// limits: a numerical failure (never expected; reported rather than answered
    /// wrongly).
    NoProfile,
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Overflow { quantity } => write!(
                f,
                "the answer is too large to represent: {quantity} exceeds the range of a 64-bit float"
            ),
            SolveError::NoProfile => write!(
                f,
                "no profile was found that reaches rest at the target within the limits \
                 (a numerical failure for these magnitudes)"
            ),
        }
    }
}

impl std::error::Error for SolveError {}

/// The time-optimal solution of a jerk [`Problem`]: its arcs, contiguous from 0 to
/// t_final. Everything else is derived from them.
pub type Solution = Solved<Problem, JerkState>;

impl Solution {
    /// The profile's name: one sign per arc, `+`, `-` or `0` for its jerk (`+-+`,
    /// `+0-0-0+`, …), or `rest` when there are no arcs.
    pub fn profile(&self) -> String {
        if self.arcs.is_empty() {
            return "rest".to_owned();
        }
        self.arcs
            .iter()
            .map(|arc| match arc.u {
                j if j > 0.0 => '+',
                j if j < 0.0 => '-',
                _ => '0',
            })
            .collect()
    }
}

/// The most pieces a solution has: two of braking, seven of the profile.
pub(super) const MAX_PIECES: usize = 9;

/// Up to [`MAX_PIECES`] (jerk, duration) pieces, in order.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Pieces {
    pieces: [(f64, f64); MAX_PIECES],
    len: usize,
}

impl Pieces {
    pub(crate) fn push(&mut self, j: f64, duration: f64) {
        if self.len < self.pieces.len() {
            self.pieces[self.len] = (j, duration);
            self.len += 1;
        }
    }

    pub(crate) fn as_slice(&self) -> &[(f64, f64)] {
        &self.pieces[..self.len]
    }

    pub(crate) fn total(&self) -> f64 {
        self.as_slice().iter().map(|&(_, d)| d).sum()
    }
}

/// The state a j = 0 arc holds its limit in: a = ±a_max on a plateau; otherwise it
/// is a cruise, a = 0 and v = ±v_max. `state` is that state up to the rounding of the
/// arcs before it (which, on a long path, can be many rounding units of v_max).
#[inline]
pub(crate) fn held(
    state: (f64, f64, f64),
    a_max: Option<f64>,
    v_max: Option<f64>,
) -> (f64, f64, f64) {
    let (x, v, a) = state;
    match (a_max, v_max) {
        (Some(a_max), _) if a.abs() > 0.5 * a_max => (x, v, a_max.copysign(a)),
        (_, Some(v_max)) => (x, v_max.copysign(v), 0.0),
        _ => (x, v, 0.0),
    }
}

/// (x, v, a) after `tau` under jerk `j` from (x, v, a); a negative `tau` runs backward.
#[inline]
pub(crate) fn advance(state: (f64, f64, f64), j: f64, tau: f64) -> (f64, f64, f64) {
    let (x, v, a) = state;
    let da = j * tau;
    (
        x + tau * (v + tau * (0.5 * a + da / 6.0)),
        v + tau * (a + 0.5 * da),
        a + da,
    )
}
