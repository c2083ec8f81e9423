//! A jerk-limited solution as the solver returns it: its constant-jerk arcs, the
//! pieces they are built from, and the exact motion under constant jerk.

use super::problem::Problem;
use std::fmt;

/// A piece of the trajectory under constant jerk `j`, from `t_start` to `t_end`, with
/// the state (x, v, a) at both ends. `j` is ±j_max, or 0 while a limit holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc {
    pub j: f64,
    pub t_start: f64,
    pub t_end: f64,
    pub x_start: f64,
    pub v_start: f64,
    pub a_start: f64,
    pub x_end: f64,
    pub v_end: f64,
    pub a_end: f64,
}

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
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub(super) problem: Problem,
    pub(super) arcs: Vec<Arc>,
}

impl Solution {
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The constant-jerk pieces, contiguous from 0 to t_final; empty at the target.
    pub fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    /// Minimum time to reach rest at the target.
    pub fn t_final(&self) -> f64 {
        self.arcs.last().map_or(0.0, |arc| arc.t_end)
    }

    /// The instants at which the jerk changes, ascending.
    pub fn switch_times(&self) -> impl Iterator<Item = f64> + '_ {
        self.arcs.windows(2).map(|pair| pair[0].t_end)
    }

    /// Number of jerk changes: at most 2 without limits, at most 8 with them
    /// (two of them braking).
    pub fn switches(&self) -> usize {
        self.arcs.len().saturating_sub(1)
    }

    /// The profile's name: one sign per arc, `+`, `-` or `0` for its jerk (`+-+`,
    /// `+0-0-0+`, …), or `rest` when there are no arcs.
    pub fn profile(&self) -> String {
        if self.arcs.is_empty() {
            return "rest".to_owned();
        }
        self.arcs
            .iter()
            .map(|arc| match arc.j {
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
