//! The closed-form time-optimal solution.
//!
//! # The math
//!
//! For ẍ = u with |u| ≤ U and the target (0, 0), the optimal control is bang-bang
//! (Pontryagin: the Hamiltonian is linear in u and the double integrator has no
//! singular arc), with at most one switch. Under a constant control u the state moves
//! on a parabola, x + v²/(2·(−u)) = const, so the only states that reach the origin
//! without a switch lie on the **switching curve**
//!
//! ```text
//! x = −v·|v| / (2U)
//! ```
//!
//! Let σ = x0 + v0·|v0|/(2U) and s = sign(σ). Above the curve (σ > 0) the first control
//! is −U, below it (σ < 0) +U: in both cases u₁ = −s·U and u₂ = +s·U. The first arc meets
//! the curve where, with r = √(s·U·x0 + v0²/2),
//!
//! ```text
//! v_switch = −s·r            x_switch = s·r²/(2U)
//! t_switch = (s·v0 + r)/U    t_final  = t_switch + r/U = (s·v0 + 2r)/U
//! ```
//!
//! For the worked example x0 = 8, v0 = 2, U = 3: σ = 8 + 4/6 > 0, r = √(24 + 2) = √26,
//! t_switch = (2 + √26)/3 ≈ 2.36634, t_final = (2 + 2√26)/3 ≈ 4.06601. Only when v0 = 0
//! does t_final equal 2·t_switch.
//!
//! # Numerics
//!
//! * `s·v0 + r` cancels when s·v0 < 0 and the state is near the curve. There
//!   r² − v0² = U·|σ|, so we use the stable forms r = √(U|σ| + v0²) and
//!   t_switch = |σ| / (r + |v0|); when s·v0 ≥ 0, r = √(U|σ|) and every term is positive.
//! * The problem is first rescaled by powers of two (exact in binary floating point) to
//!   units where U ≈ 1 and the larger of |x0| and the braking distance v0²/(2U) is ≈ 1,
//!   solved there, and scaled back. No intermediate value overflows or underflows unless
//!   the answer itself does, so inputs anywhere from 1e-300 to 1e300 are solved to
//!   rounding accuracy. An answer that does not fit in an `f64` is an error
//!   ([`SolveError::Overflow`]), never an infinity or a NaN.
//!
//! # Degenerate cases
//!
//! * **The origin** (x0 = v0 = 0, exactly): nothing to do; t_final = 0, no arcs.
//! * **On the curve**: σ is computed without cancellation (below), and the state is
//!   on the curve when σ is exactly 0. Then there is one arc, u = −sign(v0)·U, of length
//!   |v0|/U, and no switch. A state off the curve by a single rounding unit gets its
//!   (tiny) switch: where s·v0 > 0 that switch comes near the end and shortens nothing,
//!   but it adds 2√(|σ|/U) to t_final, which is far more than a rounding unit of
//!   t_final, so snapping such a state onto the curve would not be exact.
//! * **σ near zero**: σ = x0 + v0|v0|/(2U) cancels near the curve. The solver forms
//!   2U·σ = 2U·x0 + v0·|v0| from error-free products (fused multiply-add gives each
//!   product's rounding error exactly) and sums the four parts with a compensated sum,
//!   so σ is accurate to about one rounding unit of itself, not of x0.
//! * **Tiny and huge magnitudes**: handled by the rescaling above. A start state whose
//!   velocity is negligible next to its position (or the reverse) is solved as if the
//!   negligible part were zero, which is the rounded exact answer.

use super::problem::Problem;
use crate::control::numeric::units::Units;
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

/// A piece of the trajectory under constant control `u`, from `t_start` to `t_end`.
/// `u` is u_max, u_min, or 0 while coasting at a velocity limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc {
    pub u: f64,
    pub t_start: f64,
    pub t_end: f64,
    pub x_start: f64,
    pub v_start: f64,
    pub x_end: f64,
    pub v_end: f64,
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
    t_final: f64,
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
            t_final: stored[..arc_count].last().map_or(0.0, |arc| arc.t_end),
            arcs: stored,
            arc_count,
        }
    }

    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// Minimum time to reach the target.
    pub fn t_final(&self) -> f64 {
        self.t_final
    }

    /// The constant-control pieces, contiguous from 0 to t_final; empty at the target.
    pub fn arcs(&self) -> &[Arc] {
        &self.arcs[..self.arc_count]
    }

    /// Every instant at which the control changes, in order, with the state there. A
    /// boundary between two arcs of the same control (the braking arc and a first arc
    /// that brakes on) is not a switch.
    pub fn switches_iter(&self) -> impl Iterator<Item = Switch> + '_ {
        self.arcs().windows(2).filter_map(|pair| {
            (pair[0].u != pair[1].u).then_some(Switch {
                t: pair[0].t_end,
                x: pair[0].x_end,
                v: pair[0].v_end,
            })
        })
    }

    /// The first switch, if the control changes at all.
    pub fn switch(&self) -> Option<Switch> {
        self.switches_iter().next()
    }

    /// Number of control switches: 0, 1 or 2.
    pub fn switches(&self) -> u8 {
        self.switches_iter().count() as u8
    }

    /// The control applied from t = 0 (`None` at the target).
    pub fn first_control(&self) -> Option<f64> {
        self.arcs().first().map(|arc| arc.u)
    }

    /// The control applied after the first switch (`None` when there is none).
    pub fn second_control(&self) -> Option<f64> {
        let first = self.first_control()?;
        self.arcs().iter().map(|arc| arc.u).find(|&u| u != first)
    }

    /// Whether the first arc brakes back into the velocity limits.
    fn brakes_first(&self) -> bool {
        match (self.problem.limits(), self.arcs().first()) {
            (Some(limits), Some(arc)) => !limits.contains(arc.v_start),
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
                let pushes = first.u > 0.0 || (first.u == 0.0 && first.v_start > 0.0);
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
    x_start: 0.0,
    v_start: 0.0,
    x_end: 0.0,
    v_end: 0.0,
};

/// Solves the problem exactly (to rounding). See the module documentation for the
/// formulas and the degenerate cases.
///
/// ```
/// use bangbang::control::{solve, Problem};
/// let solution = solve(&Problem::new(8.0, 2.0, 3.0).unwrap()).unwrap();
/// let root26 = 26f64.sqrt();
/// assert!((solution.t_final() - (2.0 + 2.0 * root26) / 3.0).abs() < 1e-12);
/// assert_eq!(solution.first_control(), Some(-3.0));
/// ```
pub fn solve(problem: &Problem) -> Result<Solution, SolveError> {
    if problem.is_classic() {
        solve_classic(problem)
    } else {
        super::general::solve_general(problem)
    }
}

/// The textbook problem (rest at the origin, |u| ≤ U, no limits), by the closed form of
/// the module documentation.
fn solve_classic(problem: &Problem) -> Result<Solution, SolveError> {
    let (x0, v0, u_max) = (problem.x0(), problem.v0(), problem.u_max());
    if x0 == 0.0 && v0 == 0.0 {
        return Ok(Solution::from_arcs(*problem, &[]));
    }

    let units = Units::for_problem(x0, v0, u_max);
    let (x, v, u) = (units.to_x(x0), units.to_v(v0), units.to_u(u_max));

    let sigma = switching_function(x, v, u);
    if sigma == 0.0 {
        let t_final = units.restore_t(v.abs() / u);
        check_finite(t_final, "t_final")?;
        let arc = Arc {
            u: -v.signum() * u_max,
            t_start: 0.0,
            t_end: t_final,
            x_start: x0,
            v_start: v0,
            x_end: 0.0,
            v_end: 0.0,
        };
        return Ok(Solution::from_arcs(*problem, &[arc]));
    }

    let s = sigma.signum();
    let (r, t_switch) = classic_switch(sigma, v, u);
    let t_final_n = t_switch + r / u;
    let x_switch_n = s * r * (r / u) * 0.5;
    let v_switch_n = -s * r;

    let t_switch = units.restore_t(t_switch);
    let t_final = units.restore_t(t_final_n);
    let x_switch = units.restore_x(x_switch_n);
    let v_switch = units.restore_v(v_switch_n);
    check_finite(t_final, "t_final")?;
    check_finite(x_switch, "x_switch")?;
    check_finite(v_switch, "v_switch")?;

    if s * v > 0.0 {
        // The first arc turns (v = 0) at x = σ: the farthest point from the origin.
        check_finite(units.restore_x(sigma), "x")?;
    }

    let first = -s * u_max;
    let arcs = [
        Arc {
            u: first,
            t_start: 0.0,
            t_end: t_switch,
            x_start: x0,
            v_start: v0,
            x_end: x_switch,
            v_end: v_switch,
        },
        Arc {
            u: -first,
            t_start: t_switch,
            t_end: t_final,
            x_start: x_switch,
            v_start: v_switch,
            x_end: 0.0,
            v_end: 0.0,
        },
    ];
    Ok(Solution::from_arcs(*problem, &arcs))
}

/// r and t_switch of the classic closed form (scaled units, σ ≠ 0), in the stable
/// forms of the module documentation.
#[inline]
fn classic_switch(sigma: f64, v: f64, u: f64) -> (f64, f64) {
    if sigma.signum() * v >= 0.0 {
        let r = (u * sigma.abs()).sqrt();
        (r, (v.abs() + r) / u)
    } else {
        let r = (u * sigma.abs() + v * v).sqrt();
        (r, sigma.abs() / (r + v.abs()))
    }
}

/// The minimum time alone, without the arcs: the same computation as [`solve`] (the
/// same units, formulas and order of operations), so whenever `solve` succeeds this is
/// its `t_final()` exactly. It only checks that t_final itself is finite, so at the
/// extremes of the `f64` range it may answer where `solve` reports a position out of
/// range. The time-to-go field ([`super::field`]) asks it of every node.
///
/// ```
/// use bangbang::control::{solve, time_to_go, Problem};
/// let problem = Problem::new(8.0, 2.0, 3.0).unwrap();
/// assert_eq!(time_to_go(&problem), Ok(solve(&problem).unwrap().t_final()));
/// ```
pub fn time_to_go(problem: &Problem) -> Result<f64, SolveError> {
    if !problem.is_classic() {
        return super::general::time_to_go_general(problem);
    }
    let (x0, v0, u_max) = (problem.x0(), problem.v0(), problem.u_max());
    let units = Units::for_problem(x0, v0, u_max);
    classic_time_to_go(units, units.to_x(x0), units.to_v(v0), units.to_u(u_max))
}

/// The classic closed form's t_final from a scaled start, scaled back.
#[inline]
fn classic_time_to_go(units: Units, x: f64, v: f64, u: f64) -> Result<f64, SolveError> {
    if x == 0.0 && v == 0.0 {
        return Ok(0.0);
    }
    let sigma = switching_function(x, v, u);
    let t_final_n = if sigma == 0.0 {
        v.abs() / u
    } else {
        let (r, t_switch) = classic_switch(sigma, v, u);
        t_switch + r / u
    };
    let t_final = units.restore_t(t_final_n);
    check_finite(t_final, "t_final")?;
    Ok(t_final)
}

/// The minimum time toward one problem's target from many starts, in one set of units
/// chosen for the largest of them. Every formula of both solvers is homogeneous in the
/// units (each term of a sum and each side of a comparison scales by the same power of
/// two), so a start in these units gives the same time, bit for bit, as a solve in the
/// units chosen for that start alone, unless a value underflows (a start below about
/// 2^-1000 of the largest) — and the units are chosen once, not per start.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Clock {
    units: Units,
    law: Law,
}

#[derive(Debug, Clone, Copy)]
enum Law {
    Classic { u: f64 },
    General(super::general::Scaled),
}

impl Clock {
    /// Units for starts with |x| ≤ |reach.x| and |v| ≤ |reach.v|.
    pub(crate) fn new(problem: &Problem, reach: super::problem::PhaseState) -> Clock {
        if problem.is_classic() {
            let units = Units::for_problem(reach.x(), reach.v(), problem.u_max());
            Clock {
                units,
                law: Law::Classic {
                    u: units.to_u(problem.u_max()),
                },
            }
        } else {
            let units = super::general::general_units(&problem.with_start(reach));
            Clock {
                units,
                law: Law::General(super::general::Scaled::new(problem, units)),
            }
        }
    }

    pub(crate) fn scale_x(&self, x: f64) -> f64 {
        self.units.to_x(x)
    }

    pub(crate) fn scale_v(&self, v: f64) -> f64 {
        self.units.to_v(v)
    }

    /// The minimum time from (x, v), given in these units ([`Clock::scale_x`],
    /// [`Clock::scale_v`]).
    #[inline]
    pub(crate) fn time_to_go(&self, x: f64, v: f64) -> Result<f64, SolveError> {
        match &self.law {
            Law::Classic { u } => classic_time_to_go(self.units, x, v, *u),
            Law::General(scaled) => scaled.time_to_go(x, v),
        }
    }
}

/// σ = x + v|v|/(2u) for moderate (rescaled) values, accurate to about one rounding
/// unit of σ itself: 2u·x and v·|v| are split into their rounded values and exact errors
/// by fused multiply-adds, and the four parts are summed with a compensated (two-sum)
/// sum, so cancellation between the two terms loses nothing.
fn switching_function(x: f64, v: f64, u: f64) -> f64 {
    let two_u = 2.0 * u;
    let position = two_u * x;
    let position_error = two_u.mul_add(x, -position);
    let speed = v * v.abs();
    let speed_error = v.mul_add(v.abs(), -speed);
    let sum = position + speed;
    let back = sum - position;
    let sum_error = (position - (sum - back)) + (speed - back);
    (sum + (sum_error + position_error + speed_error)) / two_u
}

/// v²/(2U), ordered so that it overflows only when the result does (2U itself would
/// overflow for U above f64::MAX/2, |v|/U for tiny U), and underflows only where the
/// result is negligible.
pub(crate) fn braking_distance(v: f64, u: f64) -> f64 {
    let ratio = v.abs() / u;
    if ratio.is_finite() {
        (0.5 * v.abs()) * ratio
    } else {
        // u is tiny (below 1, often subnormal): |v|/u overflows where v²/(2u) may not.
        (0.5 * v.abs() * v.abs()) / u
    }
}

pub(crate) fn check_finite(value: f64, quantity: &'static str) -> Result<(), SolveError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SolveError::Overflow { quantity })
    }
}
