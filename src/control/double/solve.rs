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

use super::problem::{PhaseState, Problem};
use super::solution::{Solution, SolveError, check_finite};
use super::trajectory::{Arc, DoubleState};
use crate::control::numeric::units::Units;

/// Solves the problem exactly (to rounding). See the module documentation for the
/// formulas and the degenerate cases.
///
/// ```
/// use bangbang::control::{Arcs, Problem, solve};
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
            start: DoubleState { x: x0, v: v0 },
            end: DoubleState { x: 0.0, v: 0.0 },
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
            start: DoubleState { x: x0, v: v0 },
            end: DoubleState {
                x: x_switch,
                v: v_switch,
            },
        },
        Arc {
            u: -first,
            t_start: t_switch,
            t_end: t_final,
            start: DoubleState {
                x: x_switch,
                v: v_switch,
            },
            end: DoubleState { x: 0.0, v: 0.0 },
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
/// use bangbang::control::{Arcs, Problem, solve, time_to_go};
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
    pub(crate) fn new(problem: &Problem, reach: PhaseState) -> Clock {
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
