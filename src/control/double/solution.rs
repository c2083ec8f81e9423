//! A solution of the double integrator as the solvers return it: its list of
//! constant-control arcs, and what is derived from them (switches, controls, the case,
//! the profile's name). Sampling it is in `trajectory.rs`.

use super::problem::Problem;
use super::trajectory::{Arc, DoubleState};
use crate::control::arc::Arcs;
use std::fmt;

/// Where the start state lies relative to the switching curve through the target (after
/// the braking arc, when the start is faster than the limits allow).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    /// Already at the target: nothing to do.
    Origin,
    /// On the switching curve (or on a coast line into the target): one piece, no switch.
    OnCurve,
    /// σ > 0: brake first (u = u_min), then push (u = u_max).
    AboveCurve,
    /// σ < 0: push first (u = u_max), then brake (u = u_min).
    BelowCurve,
}

impl Case {
    /// The name the API uses.
    pub fn name(self) -> &'static str {
        match self {
            Case::Origin => "origin",
            Case::OnCurve => "on_curve",
            Case::AboveCurve => "above_curve",
            Case::BelowCurve => "below_curve",
        }
    }
}

/// An instant at which the control changes, and the state there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    pub t: f64,
    pub x: f64,
    pub v: f64,
}

/// The solver could not represent the answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveError {
    /// A quantity of the answer (named) is larger than the largest finite `f64`.
    Overflow { quantity: &'static str },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Overflow { quantity } => write!(
                f,
                "the answer is too large to represent: {quantity} exceeds the range of a 64-bit float"
            ),
        }
    }
}

impl std::error::Error for SolveError {}

/// The most pieces a solution has: a braking arc back into the velocity limits, then
/// push, coast and brake.
pub const MAX_ARCS: usize = 4;

/// The time-optimal solution of a [`Problem`]: its list of constant-control arcs,
/// contiguous from 0 to t_final. Everything else (switches, controls, the case, the
/// profile's name) is derived from the arcs.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    problem: Problem,
    arcs: [Arc; MAX_ARCS],
    arc_count: usize,
}

/// One word of a profile's name: what an arc does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Piece {
    /// Back into the velocity limits at full effort (the start was too fast).
    Brake,
    /// Full effort, u_max or u_min.
    Bang,
    /// u = 0 at a velocity limit.
    Coast,
}

impl Solution {
    pub(crate) fn from_arcs(problem: Problem, arcs: &[Arc]) -> Solution {
        let mut stored = [EMPTY_ARC; MAX_ARCS];
        let arc_count = arcs.len().min(MAX_ARCS);
        stored[..arc_count].copy_from_slice(&arcs[..arc_count]);
        Solution {
            problem,
            arcs: stored,
            arc_count,
        }
    }

    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The arcs, for [`Arcs::arcs`]: contiguous from 0 to t_final, empty at the target.
    pub(super) fn stored_arcs(&self) -> &[Arc] {
        &self.arcs[..self.arc_count]
    }

    /// Every instant at which the control changes, in order, with the state there. A
    /// boundary between two arcs of the same control (the braking arc and a first arc
    /// that brakes on) is not a switch.
    pub fn switches_iter(&self) -> impl Iterator<Item = Switch> + '_ {
        self.arcs().windows(2).filter_map(|pair| {
            (pair[0].u != pair[1].u).then_some(Switch {
                t: pair[0].t_end,
                x: pair[0].end.x,
                v: pair[0].end.v,
            })
        })
    }

    /// The first switch, if the control changes at all.
    pub fn switch(&self) -> Option<Switch> {
        self.switches_iter().next()
    }

    /// The control applied after the first switch (`None` when there is none).
    pub fn second_control(&self) -> Option<f64> {
        let first = self.first_control()?;
        self.arcs().iter().map(|arc| arc.u).find(|&u| u != first)
    }

    /// Whether the first arc brakes back into the velocity limits.
    fn brakes_first(&self) -> bool {
        match (self.problem.limits(), self.arcs().first()) {
            (Some(limits), Some(arc)) => !limits.contains(arc.start.v),
            _ => false,
        }
    }

    /// What each arc does, in order.
    pub fn pieces(&self) -> impl Iterator<Item = Piece> + '_ {
        let brakes_first = self.brakes_first();
        self.arcs().iter().enumerate().map(move |(index, arc)| {
            if index == 0 && brakes_first {
                Piece::Brake
            } else if arc.u == 0.0 {
                Piece::Coast
            } else {
                Piece::Bang
            }
        })
    }

    /// Where the start lies relative to the switching curve through the target, read
    /// off the arcs after the braking arc: none left is the target (or, after braking,
    /// on the curve), one is on the curve, else the first decides: pushing (or coasting
    /// at v_max, where pushing is not allowed) is below the curve, braking (or coasting
    /// at v_min) above it.
    pub fn case(&self) -> Case {
        let skip = usize::from(self.brakes_first());
        let rest = &self.arcs()[skip..];
        match rest {
            [] if skip == 0 => Case::Origin,
            [] | [_] => Case::OnCurve,
            [first, ..] => {
                let pushes = first.u > 0.0 || (first.u == 0.0 && first.start.v > 0.0);
                if pushes {
                    Case::BelowCurve
                } else {
                    Case::AboveCurve
                }
            }
        }
    }

    /// The profile's name: `rest` at the target, else its pieces joined by `_`, with
    /// `brake_then_` before the rest when the start was too fast: `bang`,
    /// `bang_bang`, `bang_coast_bang`, `coast_bang`, `brake_then_bang_bang`, ….
    pub fn profile(&self) -> &'static str {
        use Piece::{Bang, Brake, Coast};
        let mut pieces = [Bang; MAX_ARCS];
        let mut count = 0;
        for piece in self.pieces() {
            pieces[count] = piece;
            count += 1;
        }
        match &pieces[..count] {
            [] => "rest",
            [Bang] => "bang",
            [Coast] => "coast",
            [Bang, Bang] => "bang_bang",
            [Bang, Coast] => "bang_coast",
            [Coast, Bang] => "coast_bang",
            [Bang, Coast, Bang] => "bang_coast_bang",
            [Brake] => "brake_then_rest",
            [Brake, Bang] => "brake_then_bang",
            [Brake, Coast] => "brake_then_coast",
            [Brake, Bang, Bang] => "brake_then_bang_bang",
            [Brake, Bang, Coast] => "brake_then_bang_coast",
            [Brake, Coast, Bang] => "brake_then_coast_bang",
            [Brake, Bang, Coast, Bang] => "brake_then_bang_coast_bang",
            // No solve produces another sequence (a property test checks it).
            _ => "irregular",
        }
    }
}

pub(crate) const EMPTY_ARC: Arc = Arc {
    u: 0.0,
    t_start: 0.0,
    t_end: 0.0,
    start: DoubleState { x: 0.0, v: 0.0 },
    end: DoubleState { x: 0.0, v: 0.0 },
};

/// `Ok` when `value` is finite; otherwise the answer overflowed at `quantity`.
pub(crate) fn check_finite(value: f64, quantity: &'static str) -> Result<(), SolveError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SolveError::Overflow { quantity })
    }
}
