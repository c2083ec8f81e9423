//! The time-optimal solution of the harmonic oscillator, in closed form.
//!
//! # The math
//!
//! Work in the units where the bound's offset R = u_max/ω² is 1 and time is ω·t, and
//! write the state as the complex number z = (x + i·v/ω)/R. Under a constant control
//! u = σ·u_max (σ = ±1), z turns clockwise at unit rate about σ: after τ,
//! z = σ + (z_start − σ)·e^(−iτ). In the (x, v/ω) plane the arcs are circles about
//! (±R, 0).
//!
//! The costate is a sinusoid, so the optimal control is bang-bang with its switches
//! exactly π apart (π/ω in real time): a first arc of τ1 ∈ (0, π] under σ, then N − 1
//! arcs of exactly π, alternating, then a last arc of δ ∈ (0, π], N switches in all.
//! Integrating z' + i·z = i·u from z0 to 0 over that sequence gives
//!
//! ```text
//! 1 − σ·z0 = e^(iτ1)·(2N − e^(iδ))
//! ```
//!
//! so with ρ = |z0 − σ|, the distance from the start to the centre of its first arc,
//! |2N − e^(iδ)| = ρ: N is the integer with 2N − 1 < ρ ≤ 2N + 1 (**the number of
//! switches grows with the distance from the origin**, about ρ/2), and
//!
//! ```text
//! 8N·sin²(δ/2) = ρ² − (2N − 1)²      8N·cos²(δ/2) = (2N + 1)² − ρ²
//! e^(iτ1) = (1 − σ·z0)·(2N − e^(−iδ)) / ρ²
//! t_final = (τ1 + (N − 1)·π + δ)/ω
//! ```
//!
//! Both half-angle forms are computed from ρ² in double-double (`dd`), so δ keeps its
//! digits where ρ is close to an odd integer (δ near 0 or π), where the plain
//! arccosine would lose half of them. Of the two signs σ, exactly one gives τ1 in
//! [0, π] with ρ ≥ 2N − 1 (for a normal linear system an extremal that reaches the
//! target is the unique optimum); both are computed and the one that breaks these
//! conditions least is kept (on the switching curve both describe the same path).
//!
//! The switch points have a closed form too, so that none accumulates the rounding of
//! the ones before it: the k-th (k = 1 … N) is z_k = σ·(−1)^k·(2(N − k) + 1 − e^(iδ)).
//!
//! # The switching curve
//!
//! The arcs that end at the origin are the lower semicircle about (R, 0) under +u_max
//! and the upper one about (−R, 0) under −u_max; every π-arc maps a switch point to its
//! mirror image through the arc's centre, so the switching curve is the chain of
//! semicircles of radius R about (±(2k − 1)·R, 0), k = 1, 2, …: below the x axis for
//! x > 0 (the control switches to +u_max there), above it for x < 0 (to −u_max). Above
//! the curve u = −u_max, below it u = +u_max.
//!
//! # Degenerate cases and tolerances
//!
//! * **At rest at the origin** (x0 = v0 = 0 exactly): no arcs, t_final = 0.
//! * **On the switching curve or on the last arc**: τ1 or δ is 0; an arc shorter than
//!   4 rounding units of ω·t_final is rounding noise of this case and is dropped, its
//!   neighbour taking its end state (the path still starts at (x0, v0) and ends at 0).
//! * **Too far**: more than [`MAX_SWITCHES`] switches is an error that says how many
//!   it would take, before any arc is built.
//!
//! The times are accurate to a few rounding units of t_final and the states to a few
//! rounding units of the path's radius.

use super::problem::Problem;
use super::trajectory::{Arc, OscillatorState};
use crate::control::arc::Solved;
use crate::control::numeric::dd::Dd;
use std::f64::consts::PI;
use std::fmt;

/// The most switches a solution may have.
pub const MAX_SWITCHES: u64 = 100_000;

/// The low part of π in double-double (π − PI).
const PI_LO: f64 = 1.2246467991473532e-16;

/// One semicircle of the switching curve in the (x, v/ω) plane: centre (x_center, 0),
/// radius `radius` (m), on the side where v has the sign of −u; `u` is the control
/// that a path crossing it switches to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwitchingArc {
    pub u: f64,
    pub x_center: f64,
    pub radius: f64,
}

/// Why there is no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveError {
    /// The start needs more than [`MAX_SWITCHES`] switches: about `switches` of them
    /// (exact below 2^52).
    TooManySwitches { switches: f64 },
    /// u_max/ω² is not a positive finite `f64`.
    Overflow,
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::TooManySwitches { switches } => write!(
                f,
                "this start (x0, v0) needs {switches} switches, more than the {MAX_SWITCHES} \
                 answered: start closer to the origin, or raise u_max or lower omega"
            ),
            SolveError::Overflow => {
                write!(f, "u_max/omega² is outside the range of a 64-bit float")
            }
        }
    }
}

impl std::error::Error for SolveError {}

/// The time-optimal solution of an oscillator [`Problem`]: its arcs, contiguous from 0
/// to t_final. Everything else is derived from them.
pub type Solution = Solved<Problem, OscillatorState>;

impl Solution {
    /// The switching curve's semicircles, on both sides, out to |x| ≥ |x0| + |z0 − σ|
    /// (the farthest the path reaches), nearest the origin first, alternating sides.
    pub fn switching_curve(&self) -> Vec<SwitchingArc> {
        let problem = self.problem;
        let radius = problem.u_max() / (problem.omega() * problem.omega());
        let reach = match self.arcs.first() {
            Some(_) => {
                let a = problem.x0() / radius;
                let b = problem.v0() / (problem.omega() * radius);
                a.abs() + a.hypot(b) + 1.0
            }
            None => 2.0,
        };
        let count = ((reach / 2.0).ceil() as usize).clamp(1, MAX_SWITCHES as usize + 4);
        let mut curve = Vec::with_capacity(2 * count);
        for k in 0..count {
            let center = (2 * k + 1) as f64 * radius;
            curve.push(SwitchingArc {
                u: problem.u_max(),
                x_center: center,
                radius,
            });
            curve.push(SwitchingArc {
                u: -problem.u_max(),
                x_center: -center,
                radius,
            });
        }
        curve
    }
}

/// The solution for one sign σ of the first arc, in normalized units.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    sigma: f64,
    n: f64,
    tau1: f64,
    /// sin(δ/2), cos(δ/2), normalized.
    half_delta: (f64, f64),
    delta: f64,
    /// How far the conditions τ1 ∈ [0, π] and ρ ≥ 2N − 1 are broken (0 when they hold).
    defect: f64,
}

impl Candidate {
    fn total(&self) -> f64 {
        self.tau1 + (self.n - 1.0) * PI + self.delta
    }
}

/// (2N ± 1)² exactly (for 2N + 1 < 2^53), in double-double.
fn odd_square(odd: f64) -> Dd {
    Dd::from(odd) * Dd::from(odd)
}

/// The candidate for sign `sigma` from the normalized start a + i·b, or the
/// approximate count of switches when it is beyond 2^52.
fn candidate(a: f64, b: f64, sigma: f64) -> Result<Candidate, f64> {
    // 1 − σ·z0 = p + i·q.
    let p = Dd::diff(1.0, sigma * a);
    let q = -sigma * b;
    let rho2 = p * p + Dd::from(q) * Dd::from(q);
    let rho = rho2.value().sqrt();
    if rho.is_nan() || rho >= 4.0e15 {
        return Err(if rho.is_finite() {
            (rho / 2.0).round()
        } else {
            rho
        });
    }
    let mut n = if rho <= 1.0 {
        1.0
    } else {
        ((rho - 1.0) / 2.0).ceil().max(1.0)
    };
    // The rounding of ρ can put N one off; the double-double residuals settle it.
    let mut below = rho2 - odd_square(2.0 * n - 1.0);
    if n > 1.0 && below.value() <= 0.0 {
        n -= 1.0;
        below = rho2 - odd_square(2.0 * n - 1.0);
    }
    let mut above = odd_square(2.0 * n + 1.0) - rho2;
    if above.value() < 0.0 {
        n += 1.0;
        below = rho2 - odd_square(2.0 * n - 1.0);
        above = odd_square(2.0 * n + 1.0) - rho2;
    }
    let scale = rho2.value().max(f64::MIN_POSITIVE);
    let mut defect = (-below.value()).max(0.0) / scale;
    let (s, c) = (below.value().max(0.0).sqrt(), above.value().max(0.0).sqrt());
    let norm = s.hypot(c);
    let (s, c) = if norm > 0.0 {
        (s / norm, c / norm)
    } else {
        (0.0, 1.0)
    };
    let delta = 2.0 * s.atan2(c);
    let (cos_delta, sin_delta) = (c.mul_add(c, -s * s), 2.0 * s * c);
    // e^(iτ1) ∝ (p + i·q)·(A + i·B) with A = 2N − cos δ, B = sin δ.
    let big_a = Dd::from(2.0 * n) - Dd::from(cos_delta);
    let re = p * big_a - Dd::from(q) * Dd::from(sin_delta);
    let im = p * sin_delta + big_a * q;
    let mut tau1 = im.value().atan2(re.value());
    if tau1 < 0.0 {
        let (to_zero, to_pi) = (-tau1, tau1 + PI);
        defect += to_zero.min(to_pi);
        tau1 = if to_zero <= to_pi { 0.0 } else { PI };
    }
    Ok(Candidate {
        sigma,
        n,
        tau1,
        half_delta: (s, c),
        delta,
        defect,
    })
}

/// The better of the two candidates: the one that breaks the conditions least, and
/// where both hold to rounding (the switching curve) the shorter.
fn best(a: f64, b: f64) -> Result<Candidate, SolveError> {
    let plus = candidate(a, b, 1.0);
    let minus = candidate(a, b, -1.0);
    match (plus, minus) {
        (Ok(plus), Ok(minus)) => {
            let tolerance = 64.0 * f64::EPSILON;
            Ok(if plus.defect <= tolerance && minus.defect <= tolerance {
                if plus.total() <= minus.total() {
                    plus
                } else {
                    minus
                }
            } else if plus.defect <= minus.defect {
                plus
            } else {
                minus
            })
        }
        (Err(count), Err(_)) | (Err(count), Ok(_)) | (Ok(_), Err(count)) => {
            Err(SolveError::TooManySwitches { switches: count })
        }
    }
}

/// τ1 + k·π in double-double, divided by ω.
fn time_of(tau1: f64, k: f64, omega: f64) -> f64 {
    ((Dd::from(tau1) + Dd { hi: PI, lo: PI_LO } * k) / omega).value()
}

/// Solves an oscillator [`Problem`] in closed form (see the module documentation).
///
/// ```
/// use bangbang::control::Arcs;
/// use bangbang::control::oscillator::{Problem, solve};
/// use std::f64::consts::PI;
/// // From (2, 0) with ω = u_max = 1: the lower semicircle about (1, 0), in π.
/// let solution = solve(&Problem::new(2.0, 0.0, 1.0, 1.0)?)?;
/// assert!((solution.t_final() - PI).abs() < 1e-14);
/// assert_eq!(solution.switches(), 0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn solve(problem: &Problem) -> Result<Solution, SolveError> {
    let (omega, u_max) = (problem.omega(), problem.u_max());
    let radius = u_max / omega / omega;
    if !(radius.is_finite() && radius > 0.0) {
        return Err(SolveError::Overflow);
    }
    if problem.x0() == 0.0 && problem.v0() == 0.0 {
        return Ok(Solution {
            problem: *problem,
            arcs: Vec::new(),
        });
    }
    let a = problem.x0() / radius;
    let b = problem.v0() / (omega * radius);
    let chosen = best(a, b)?;
    let total = chosen.total();
    let noise = 4.0 * f64::EPSILON * total;
    let first = chosen.tau1 > noise;
    let last = chosen.delta > noise;
    let switches =
        (chosen.n - 2.0 + f64::from(u8::from(first)) + f64::from(u8::from(last))).max(0.0);
    if switches > MAX_SWITCHES as f64 {
        return Err(SolveError::TooManySwitches { switches });
    }
    let n = chosen.n as usize;
    let sigma = chosen.sigma;
    let (s, c) = chosen.half_delta;
    let (one_minus_cos, sin_delta) = (2.0 * s * s, 2.0 * s * c);
    // The k-th switch point, k = 1 … N, in physical units.
    let switch_point = |k: usize| {
        let sign = if k.is_multiple_of(2) { sigma } else { -sigma };
        let re = sign * ((2 * (n - k)) as f64 + one_minus_cos);
        let im = -sign * sin_delta;
        (radius * re, omega * radius * im)
    };
    let t_final = time_of(chosen.tau1, chosen.n - 1.0, omega) + chosen.delta / omega;
    let mut arcs = Vec::with_capacity(n + 1);
    // Arc j (0 … N) runs under σ·(−1)^j from switch point j (the start for j = 0) to
    // switch point j + 1 (the origin for j = N). Each arc starts where the one before
    // ended, so every switch's time and point is computed once.
    let (mut t_start, (mut x_start, mut v_start)) = (0.0, (problem.x0(), problem.v0()));
    for j in 0..=n {
        let u = if j.is_multiple_of(2) { sigma } else { -sigma } * u_max;
        let (x_end, v_end) = if j == n {
            (0.0, 0.0)
        } else {
            switch_point(j + 1)
        };
        let t_end = if j == n {
            t_final
        } else {
            time_of(chosen.tau1, j as f64, omega)
        };
        arcs.push(Arc {
            u,
            t_start,
            t_end,
            start: OscillatorState {
                x: x_start,
                v: v_start,
            },
            end: OscillatorState { x: x_end, v: v_end },
        });
        (t_start, x_start, v_start) = (t_end, x_end, v_end);
    }
    if !first && arcs.len() > 1 {
        let dropped = arcs.remove(0);
        arcs[0].t_start = 0.0;
        arcs[0].start = dropped.start;
    }
    if !last
        && arcs.len() > 1
        && let Some(dropped) = arcs.pop()
        && let Some(previous) = arcs.last_mut()
    {
        previous.t_end = dropped.t_end;
        previous.end = OscillatorState::default();
    }
    Ok(Solution {
        problem: *problem,
        arcs,
    })
}
