//! The jerk-only problem from any start: at most two switches, the jerk sequence
//! (s, −s, s), its durations from the bracketed root of F (the formulas are in [the
//! `solve` module](mod@super::solve)).

use super::problem::Problem;
use super::solution::{Pieces, SolveError};
use crate::control::numeric::units::ldexp;

fn log2_abs(value: f64) -> f64 {
    if value == 0.0 {
        f64::NEG_INFINITY
    } else {
        value.abs().log2()
    }
}

/// The mirrored, normalized start of the jerk-only problem for sign `s`.
#[derive(Debug, Clone, Copy)]
struct Frame {
    alpha: f64,
    q: f64,
    c: f64,
}

impl Frame {
    fn new(alpha: f64, beta: f64, gamma: f64) -> Frame {
        let inner = (-alpha / 3.0).mul_add(alpha, beta);
        Frame {
            alpha,
            q: (-0.5 * alpha).mul_add(alpha, beta),
            c: (-alpha).mul_add(inner, gamma),
        }
    }

    /// t3 = √(q + A²), without cancellation when q < 0.
    fn t3(&self, a: f64) -> f64 {
        let squared = if self.q < 0.0 {
            let r = (-self.q).sqrt();
            (a - r) * (a + r)
        } else {
            a.mul_add(a, self.q)
        };
        squared.max(0.0).sqrt()
    }

    fn lowest(&self) -> f64 {
        if self.q < 0.0 {
            self.alpha.max((-self.q).sqrt())
        } else {
            self.alpha
        }
    }

    /// F(A) and F'(A).
    fn residual(&self, a: f64) -> (f64, f64) {
        let t3 = self.t3(a);
        let f = a * a.mul_add(a, 2.0 * self.q) + self.c + t3 * t3 * t3;
        let df = 3.0 * a * (a + t3) + 2.0 * self.q;
        (f, df)
    }

    /// The root of F on [A_lo, ∞), given F(A_lo) ≤ 0.
    fn root(&self, lowest: f64) -> f64 {
        let mut lo = lowest;
        let mut hi = lowest.max(0.0) + 1.0;
        let mut grown = 0;
        while self.residual(hi).0 <= 0.0 && grown < 2200 {
            lo = hi;
            hi = 2.0 * hi + 1.0;
            grown += 1;
        }
        let mut a = hi;
        for _ in 0..200 {
            let (f, df) = self.residual(a);
            if f == 0.0 {
                return a;
            }
            if f > 0.0 {
                hi = a;
            } else {
                lo = a;
            }
            let mut next = a - f / df;
            if !(next > lo && next < hi) {
                next = lo + 0.5 * (hi - lo);
            }
            if next == a || (next - a).abs() <= 2.0 * f64::EPSILON * a.abs() {
                return next;
            }
            a = next;
        }
        a
    }
}

/// The jerk-only pieces (s, −s, s) from any start (module documentation).
pub(crate) fn jerk_only(problem: &Problem) -> Result<Pieces, SolveError> {
    let j = problem.j_max();
    let (x0, v0, a0, xt) = (problem.x0(), problem.v0(), problem.a0(), problem.x_target());
    let mut pieces = Pieces::default();
    if x0 == xt && v0 == 0.0 && a0 == 0.0 {
        return Ok(pieces);
    }
    // Time unit 2^k with max(|α|, √|β|, ∛|γ|) ≈ 1.
    let lj = j.log2();
    let lp = log2_abs(0.5 * x0 - 0.5 * xt) + 1.0;
    let exponent = (log2_abs(a0) - lj)
        .max((log2_abs(v0) - lj) / 2.0)
        .max((lp - lj) / 3.0);
    let k = if exponent.is_finite() {
        exponent.round() as i32
    } else {
        0
    };
    let alpha = ldexp(a0, -k) / j;
    let beta = ldexp(v0, -2 * k) / j;
    let gamma = (ldexp(x0, -3 * k) - ldexp(xt, -3 * k)) / j;
    if !(alpha.is_finite() && beta.is_finite() && gamma.is_finite()) {
        return Err(SolveError::Overflow {
            quantity: "t_final",
        });
    }
    let plus = Frame::new(alpha, beta, gamma);
    let minus = Frame::new(-alpha, -beta, -gamma);
    let (plus_lo, minus_lo) = (plus.lowest(), minus.lowest());
    let (f_plus, f_minus) = (plus.residual(plus_lo).0, minus.residual(minus_lo).0);
    let (s, frame, lowest) = if f_plus <= 0.0 && (f_minus > 0.0 || f_plus >= f_minus) {
        (1.0, plus, plus_lo)
    } else if f_minus <= 0.0 {
        (-1.0, minus, minus_lo)
    } else if f_plus <= f_minus {
        // Neither sign has a root only through rounding at the surface: take its point.
        (1.0, plus, plus_lo)
    } else {
        (-1.0, minus, minus_lo)
    };
    let a = if frame.residual(lowest).0 < 0.0 {
        frame.root(lowest)
    } else {
        lowest
    };
    let t3 = frame.t3(a);
    let mut durations = [(a - frame.alpha).max(0.0), (a + t3).max(0.0), t3];
    let unit = ldexp(1.0, k);
    let total: f64 = durations.iter().sum::<f64>() * unit;
    if !total.is_finite() {
        return Err(SolveError::Overflow {
            quantity: "t_final",
        });
    }
    let floor = 4.0 * f64::EPSILON * durations.iter().sum::<f64>();
    for duration in &mut durations {
        if *duration <= floor {
            *duration = 0.0;
        }
        *duration = ldexp(*duration, k);
    }
    let jerk = s * j;
    pieces.push(jerk, durations[0]);
    pieces.push(-jerk, durations[1]);
    pieces.push(jerk, durations[2]);
    Ok(pieces)
}
