//! The time-optimal swing-free crane move, and the two moves it lies between.
//!
//! # The math
//!
//! Work in the units where a_max = 1 and ω = 1 (time ω·t, length ℓ = a_max/ω²), with
//! the move mirrored so that it goes forward over D = |x_target|/ℓ. The system is
//! linear and normal, so by Pontryagin's principle the optimal control is
//! u = sign φ(t) with φ = a + b·t + c·sin t + d·cos t (the costate of the trolley and
//! of the pendulum), and any such extremal that reaches the target is the optimum. The
//! problem is symmetric under t ↦ T − t with u ↦ −u, so the optimum is antisymmetric
//! about T/2 = h. The profile is + − + − with durations h − r, r, r, h − r (switches
//! at h − r, h, h + r). The sway left at T vanishes when
//! ∫₀ʰ u(t)·sin(h − t) dt = 0, that is cos r = cos²(h/2), or
//!
//! ```text
//! sin(r/2) = |sin(h/2)|/√2,      r ∈ [0, π/2],
//! ```
//!
//! and the distance ∫₀ʰ u(t)·(T − 2t) dt is
//!
//! ```text
//! D = h² − 2r² = (h − √2·r)·(h + √2·r).
//! ```
//!
//! D(h) is increasing (its derivative 2h − 4r·r′ is ≥ 0 since |r′| ≤ 1 once h ≥ π;
//! below π it was checked on a dense grid), from D ≈ h⁴/24 near 0, so h is its one
//! root: Newton's method safeguarded by bisection in the bracket [√D, √(D + π²/2)]
//! (D ≤ h² and D ≥ h² − π²/2). The factor h − √2·r = 2·(y − √2·asin(|sin y|/√2)), with
//! y = h/2, cancels for a short move; below y = 0.1 it is taken from its Taylor series
//! (through y¹⁹, the series's remainder below a rounding unit), so t_final keeps
//! its digits down to the shortest moves.
//!
//! That extremal is the optimum for every distance: the tests fit the switching
//! function to its switches and check its sign everywhere, and compare t_final with a
//! linear-programming solution of the discretized problem. In this model (acceleration
//! bounded, no velocity limit) we found no distance at which backing up first pays.
//!
//! # One switch
//!
//! Where r = 0, that is when the half-move time h is a multiple of the period 2π, the
//! plain bang-bang move leaves no sway: D = (2πm)², one switch. A middle pair of arcs
//! shorter than 4 rounding units of ω·t_final is taken as that case and dropped.
//!
//! # The plain and the shaped move
//!
//! `bang_bang` ignores the load: + then −, each for √(|x_target|/a_max). From rest the
//! load's complex amplitude after it is (a_max/ω²)·(1 − e^(−iωh))², so the residual
//! sway is 4·(a_max/ω²)·sin²(√D/2). `zv_shaped` passes the same move through a
//! zero-vibration shaper (half the command now, half after half a period), which adds
//! π/ω. The time-optimal move takes no longer than the shaped one, which is feasible.

use super::problem::Problem;
use super::trajectory::{Arc, CraneState};
use crate::control::arc::Solved;
use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};
use std::fmt;

/// The plain bang-bang move that ignores the load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BangBang {
    pub t_final: f64,
    /// The amplitude of the sway q left after it (m).
    pub residual_sway: f64,
}

/// Why there is no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveError {
    /// A quantity of the answer (named) is outside the range of an `f64`.
    Overflow { quantity: &'static str },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Overflow { quantity } => write!(
                f,
                "the answer is too large to represent: {quantity} is outside the range of a 64-bit float"
            ),
        }
    }
}

impl std::error::Error for SolveError {}

/// The time-optimal swing-free move of a crane [`Problem`]: its arcs, contiguous from 0
/// to t_final.
pub type Solution = Solved<Problem, CraneState>;

impl Solution {
    /// The plain bang-bang move over the same distance.
    pub fn bang_bang(&self) -> BangBang {
        let problem = self.problem;
        let half = (problem.x_target().abs() / problem.a_max()).sqrt();
        let angle = problem.omega() * half;
        let offset = problem.a_max() / (problem.omega() * problem.omega());
        let sin = (0.5 * angle).sin();
        BangBang {
            t_final: 2.0 * half,
            residual_sway: 4.0 * offset * sin * sin,
        }
    }

    /// The time of the plain move passed through a zero-vibration shaper.
    pub fn zv_shaped_time(&self) -> f64 {
        self.bang_bang().t_final + PI / self.problem.omega()
    }
}

/// The coefficients of y³, y⁵, … y¹⁹ in y − √2·asin(sin(y)/√2).
const SERIES: [f64; 9] = [
    0.08333333333333333,
    0.014583333333333334,
    0.0012152777777777778,
    -0.00025094383818342154,
    -0.00011649152111391694,
    -1.608211114775785e-05,
    2.610483899010323e-06,
    1.7041780696772129e-06,
    2.929561869342217e-07,
];

/// r(h) = 2·asin(|sin(h/2)|/√2), the duration of each middle arc.
fn middle(h: f64) -> f64 {
    2.0 * ((0.5 * h).sin().abs() * FRAC_1_SQRT_2).asin()
}

/// h − √2·r(h), without cancellation.
fn gap(h: f64, r: f64) -> f64 {
    let y = 0.5 * h;
    if y < 0.1 {
        let y2 = y * y;
        let poly = SERIES
            .iter()
            .rev()
            .fold(0.0_f64, |acc, &coefficient| acc.mul_add(y2, coefficient));
        2.0 * y * y2 * poly
    } else {
        h - SQRT_2 * r
    }
}

/// D(h) − D and its derivative.
fn residual(h: f64, distance: f64) -> (f64, f64) {
    let r = middle(h);
    let value = gap(h, r) * (h + SQRT_2 * r) - distance;
    let y = 0.5 * h;
    let slope_r = y.sin().signum() * y.cos() * FRAC_1_SQRT_2 / (0.5 * r).cos();
    (value, 2.0 * h - 4.0 * r * slope_r)
}

/// The half-time h (normalized) of the optimal move over the normalized distance D.
fn half_time(distance: f64) -> f64 {
    let mut lo = distance.sqrt();
    let mut hi = (distance + 0.5 * PI * PI).sqrt();
    let mut h = if distance < 10.0 {
        (24.0 * distance).sqrt().sqrt().clamp(lo, hi)
    } else {
        lo
    };
    for _ in 0..200 {
        let (value, slope) = residual(h, distance);
        if value == 0.0 {
            return h;
        }
        if value > 0.0 {
            hi = h;
        } else {
            lo = h;
        }
        let newton = h - value / slope;
        let next = if slope > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - h).abs() <= 2.0 * f64::EPSILON * h || hi - lo <= 2.0 * f64::EPSILON * hi {
            return next;
        }
        h = next;
    }
    h
}

/// Advances a normalized state (P, V, Q, W) under μ for τ (negative: backward).
fn advance(state: CraneState, mu: f64, tau: f64) -> CraneState {
    let (sin, cos) = tau.sin_cos();
    let centered = state.q + mu;
    CraneState {
        p: state.p + tau * (state.v + 0.5 * mu * tau),
        v: state.v + mu * tau,
        q: centered.mul_add(cos, state.w * sin) - mu,
        w: state.w.mul_add(cos, -centered * sin),
    }
}

/// Solves a crane [`Problem`] (see the module documentation).
///
/// ```
/// use bangbang::control::Arcs;
/// use bangbang::control::crane::{Problem, solve};
/// // ω = 1, a_max = 1, over (2π)²: the plain move's half-time is one period, no sway.
/// let d = 4.0 * std::f64::consts::PI.powi(2);
/// let solution = solve(&Problem::with_omega(d, 1.0, 1.0)?)?;
/// assert_eq!(solution.switches(), 1);
/// let solution = solve(&Problem::with_omega(1.0, 1.0, 1.0)?)?;
/// assert_eq!(solution.switches(), 3);
/// assert!(solution.t_final() > solution.bang_bang().t_final);
/// assert!(solution.t_final() < solution.zv_shaped_time());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn solve(problem: &Problem) -> Result<Solution, SolveError> {
    let (a_max, omega) = (problem.a_max(), problem.omega());
    let unit = a_max / (omega * omega);
    if !(unit.is_finite() && unit > 0.0) {
        return Err(SolveError::Overflow {
            quantity: "a_max/omega²",
        });
    }
    let distance = problem.x_target().abs() / unit;
    if !(distance.is_finite() && distance > 0.0) {
        return Err(SolveError::Overflow {
            quantity: "the distance in units of a_max/omega²",
        });
    }
    let h = half_time(distance);
    let r = middle(h);
    let t_final = 2.0 * h / omega;
    if !(t_final.is_finite()) {
        return Err(SolveError::Overflow {
            quantity: "t_final",
        });
    }
    let sign = problem.x_target().signum();
    // Adding 0 turns a −0 of the mirrored rest state into 0.
    let scale = |state: CraneState| CraneState {
        p: sign * unit * state.p + 0.0,
        v: sign * a_max / omega * state.v + 0.0,
        q: sign * unit * state.q + 0.0,
        w: sign * a_max / omega * state.w + 0.0,
    };
    let rest = CraneState::default();
    let target = CraneState {
        p: distance,
        ..CraneState::default()
    };
    let one_switch = r <= 4.0 * f64::EPSILON * 2.0 * h;
    let mut normalized: Vec<(f64, f64, f64, CraneState, CraneState)> = Vec::with_capacity(4);
    if one_switch {
        let middle_state = advance(rest, 1.0, h);
        normalized.push((1.0, 0.0, h, rest, middle_state));
        normalized.push((-1.0, h, 2.0 * h, middle_state, target));
    } else {
        let first = h - r;
        let s1 = advance(rest, 1.0, first);
        let s2 = advance(s1, -1.0, r);
        let s3 = advance(target, -1.0, -first);
        normalized.push((1.0, 0.0, first, rest, s1));
        normalized.push((-1.0, first, h, s1, s2));
        normalized.push((1.0, h, h + r, s2, s3));
        normalized.push((-1.0, h + r, 2.0 * h, s3, target));
    }
    let mut arcs: Vec<Arc> = normalized
        .into_iter()
        .map(|(mu, start, end, from, to)| Arc {
            u: sign * mu * a_max,
            t_start: start / omega,
            t_end: end / omega,
            start: scale(from),
            end: scale(to),
        })
        .collect();
    if let Some(last) = arcs.last_mut() {
        last.end.p = problem.x_target();
    }
    Ok(Solution {
        problem: *problem,
        arcs,
    })
}
