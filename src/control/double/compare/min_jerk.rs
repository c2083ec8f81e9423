//! The minimum-jerk schedule: least ∫u'(t)² dt at the duration T, from (x0, v0) to
//! rest at x_T, starting and ending with u = 0 (Flash and Hogan, 1985).
//!
//! # The quintic
//!
//! The Euler–Lagrange equation of ∫(x''')² dt is x⁽⁶⁾ = 0, so x is a quintic; its six
//! coefficients are fixed by x, v and u at both ends. With τ = t/T, D = x_T − x0 and
//! w = v0·T, u(0) = 0 removes the τ² term and
//!
//! ```text
//! x = x0 + w·τ + a3·τ³ + a4·τ⁴ + a5·τ⁵,
//! a3 = 10D − 6w,  a4 = 8w − 15D,  a5 = 6D − 3w
//! ```
//!
//! (x(1) = x_T, x'(1) = 0 and x''(1) = 0 are three linear equations in a3, a4, a5).
//! Read backward from the end, with σ = 1 − τ, the same quintic is
//! x = x_T + b3·σ³ + b4·σ⁴ + b5·σ⁵ with b3 = 4w − 10D, b4 = 15D − 7w, b5 = 3w − 6D;
//! the samples use the forward form on the first half and the backward form on the
//! second, so both ends are met to rounding (the end exactly at rest). Then
//!
//! ```text
//! u = (6a3·τ + 12a4·τ² + 20a5·τ³)/T²,   u' = (6a3 + 24a4·τ + 60a5·τ²)/T³,
//! ```
//!
//! and fuel, energy and jerk cost are integrals of polynomials, in closed form:
//! ∫u² dt = T⁻³·∫₀¹(c1τ + c2τ² + c3τ³)² dτ, ∫u'² dt = T⁻⁵·∫₀¹(d1 + d2τ + d3τ²)² dτ,
//! ∫|u| dt the sum of |Δv| between the roots of u.
//!
//! # Where it fits
//!
//! The quintic ignores the bounds. Its extreme u are at the ends (where u = 0) or at the
//! roots in (0, 1) of 10a5·τ² + 4a4·τ + a3 (closed form), so whether it fits
//! u_min ≤ u ≤ u_max is decided exactly. When it does not, there are no columns, and
//! `least_duration` is the least T at which it fits.
//!
//! Writing u = D·p(τ)/T² + v0·q(τ)/T with p = 60τ(1 − τ)(1 − 2τ), |p| ≤ 10/√3, and
//! q = −36τ + 96τ² − 60τ³, |q| < 4 on [0, 1], |u| ≤ 6|D|/T² + 4|v0|/T, so every
//! T ≥ T_hi = (4|v0| + √(16v0² + 24·m·|D|))/(2m), m = min(u_max, −u_min), fits: that is
//! the proven upper end. Every T < t_min fails (a fitting quintic would be an admissible
//! control arriving before the minimum time), and so does t_min itself unless the start
//! is the target (the only admissible control there is bang-bang, which jumps at 0). With
//! v0 = 0, u ∝ D/T², so the peak falls as 1/T² and the fitting durations are [T*, ∞);
//! with D = 0, u ∝ v0/T and likewise.
//!
//! With both nonzero the peak is not monotone in T (for one τ the constraint is a
//! quadratic in s = 1/T that may dip and recover), and the fitting durations can be two
//! intervals with a gap between them (x0 = −8.27, v0 = 4.13, u_max = 0.347,
//! u_min = −4.52: [2.94, 10.03] and [12.89, ∞)). Their ends are where an interior
//! extreme of u touches a bound c ∈ {u_max, u_min}: ∂u/∂τ = D·p'·s + v0·q' = 0 and
//! u = c. Eliminating s = −v0·q'/(D·p') leaves one polynomial of degree 7 in τ,
//!
//! ```text
//! p·q'² − q·q'·p' − k·p'² = 0,   k = c·D/v0²,
//! ```
//!
//! whose roots in (0, 1) (isolated between the roots of its derivatives, each found by
//! bisection) give every candidate end T = 1/s. Between consecutive candidates the fit
//! is the same throughout, so one test per gap finds the first fitting one, and a
//! bisection to adjacent `f64`s between the gaps on either side of its left end gives
//! the least fitting T, as `fits` decides it. As a guard against a root lost to
//! rounding (a double root, where the extreme touches a bound without crossing), a scan
//! of [t_min, T_hi] at `SCAN` points with the same bisection is also run, and the least
//! of the two fitting durations is the answer. `tests/oracle/compare.rs` checks it
//! against the same construction in mpmath at 40 digits.

use crate::control::arc::Sample;
use crate::control::double::problem::Problem;
use crate::control::double::trajectory::{DoubleState, Samples};
use crate::control::numeric::sampler;

/// The points of the scan over [t_min, T_hi] before the bisection.
const SCAN: usize = 256;

/// The minimum-jerk quintic at one duration, whether or not it fits the bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quintic {
    pub x0: f64,
    pub v0: f64,
    pub target: f64,
    pub duration: f64,
    /// The coefficients of τ³, τ⁴, τ⁵ in x (forward, from the start).
    pub a: [f64; 3],
    /// The coefficients of σ³, σ⁴, σ⁵ in x − x_T (backward, from the end).
    pub b: [f64; 3],
}

impl Quintic {
    pub fn new(x0: f64, v0: f64, target: f64, duration: f64) -> Quintic {
        let d = target - x0;
        let w = v0 * duration;
        Quintic {
            x0,
            v0,
            target,
            duration,
            a: [10.0 * d - 6.0 * w, 8.0 * w - 15.0 * d, 6.0 * d - 3.0 * w],
            b: [4.0 * w - 10.0 * d, 15.0 * d - 7.0 * w, 3.0 * w - 6.0 * d],
        }
    }

    /// (x, v, u) at time `t` in [0, T].
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let big_t = self.duration;
        if big_t <= 0.0 {
            return (self.x0, self.v0, 0.0);
        }
        let tau = (t / big_t).clamp(0.0, 1.0);
        let u = self.u_at(tau);
        if tau <= 0.5 {
            let [a3, a4, a5] = self.a;
            let x = self.x0
                + self.v0 * t.clamp(0.0, big_t)
                + tau.powi(3) * (a3 + tau * (a4 + tau * a5));
            let v = self.v0 + tau * tau * (3.0 * a3 + tau * (4.0 * a4 + tau * 5.0 * a5)) / big_t;
            (x, v, u)
        } else {
            let s = 1.0 - tau;
            let [b3, b4, b5] = self.b;
            let x = self.target + s.powi(3) * (b3 + s * (b4 + s * b5));
            let v = -s * s * (3.0 * b3 + s * (4.0 * b4 + s * 5.0 * b5)) / big_t;
            (x, v, u)
        }
    }

    /// `n` samples evenly spaced over [0, T] (the only arc boundaries are its ends);
    /// T = 0 is the single point t = 0.
    pub fn sample(&self, n: usize) -> Samples {
        let mut samples = Samples::default();
        sampler::sample(
            n,
            self.duration,
            self.duration > 0.0,
            std::iter::empty(),
            |t| self.state_at(t),
            |t, (x, v, u)| {
                let state = DoubleState { x, v };
                samples.push(t, Sample { state, u });
            },
        );
        samples
    }

    /// u at τ = t/T.
    fn u_at(&self, tau: f64) -> f64 {
        let [a3, a4, a5] = self.a;
        tau * (6.0 * a3 + tau * (12.0 * a4 + tau * 20.0 * a5)) / (self.duration * self.duration)
    }

    /// v − v0 at τ (T·Δv = 3a3τ² + 4a4τ³ + 5a5τ⁴).
    fn dv_at(&self, tau: f64) -> f64 {
        let [a3, a4, a5] = self.a;
        tau * tau * (3.0 * a3 + tau * (4.0 * a4 + tau * 5.0 * a5)) / self.duration
    }

    /// The least and greatest u over [0, T]: at the ends (0) and at the roots of u'.
    pub fn u_range(&self) -> (f64, f64) {
        let [a3, a4, a5] = self.a;
        let mut low: f64 = 0.0;
        let mut high: f64 = 0.0;
        for tau in roots_in_unit(10.0 * a5, 4.0 * a4, a3) {
            let u = self.u_at(tau);
            low = low.min(u);
            high = high.max(u);
        }
        (low, high)
    }

    /// The largest |u|.
    pub fn peak_u(&self) -> f64 {
        let (low, high) = self.u_range();
        high.max(-low)
    }

    /// Whether u stays within [u_min, u_max].
    pub fn fits(&self, u_min: f64, u_max: f64) -> bool {
        let (low, high) = self.u_range();
        low >= u_min && high <= u_max
    }

    /// ∫|u| dt: |Δv| summed between the roots of u (τ = 0 and those of
    /// 10a5·τ² + 6a4·τ + 3a3).
    pub fn fuel(&self) -> f64 {
        let [a3, a4, a5] = self.a;
        let mut knots = vec![0.0];
        knots.extend(roots_in_unit(10.0 * a5, 6.0 * a4, 3.0 * a3));
        knots.push(1.0);
        knots
            .windows(2)
            .map(|pair| (self.dv_at(pair[1]) - self.dv_at(pair[0])).abs())
            .sum()
    }

    /// ∫u² dt = T⁻³·∫₀¹(c1τ + c2τ² + c3τ³)² dτ.
    pub fn energy(&self) -> f64 {
        let [a3, a4, a5] = self.a;
        let (c1, c2, c3) = (6.0 * a3, 12.0 * a4, 20.0 * a5);
        let integral = c1 * c1 / 3.0
            + c2 * c2 / 5.0
            + c3 * c3 / 7.0
            + c1 * c2 / 2.0
            + 2.0 * c1 * c3 / 5.0
            + c2 * c3 / 3.0;
        integral / self.duration.powi(3)
    }

    /// ∫u'² dt = T⁻⁵·∫₀¹(d1 + d2τ + d3τ²)² dτ.
    pub fn jerk_cost(&self) -> f64 {
        let [a3, a4, a5] = self.a;
        let (d1, d2, d3) = (6.0 * a3, 24.0 * a4, 60.0 * a5);
        let integral =
            d1 * d1 + d2 * d2 / 3.0 + d3 * d3 / 5.0 + d1 * d2 + 2.0 * d1 * d3 / 3.0 + d2 * d3 / 2.0;
        integral / self.duration.powi(5)
    }
}

/// The roots of a·τ² + b·τ + c strictly inside (0, 1), in ascending order, by the
/// cancellation-free form; a linear or constant polynomial handled apart.
fn roots_in_unit(a: f64, b: f64, c: f64) -> Vec<f64> {
    let mut roots = Vec::with_capacity(2);
    if a == 0.0 {
        if b != 0.0 {
            roots.push(-c / b);
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            if q != 0.0 {
                roots.push(q / a);
                roots.push(c / q);
            } else {
                roots.push(0.0);
            }
        }
    }
    roots.retain(|tau| tau.is_finite() && 0.0 < *tau && *tau < 1.0);
    roots.sort_by(f64::total_cmp);
    roots
}

/// The minimum-jerk schedule at one duration: the quintic when it fits, otherwise the
/// least duration at which it would.
#[derive(Debug, Clone, PartialEq)]
pub struct MinJerk {
    pub quintic: Quintic,
    pub fits: bool,
    /// The least fitting duration, when the requested one does not fit (None if the
    /// search overflowed).
    pub least_duration: Option<f64>,
    pub method: &'static str,
}

/// The minimum-jerk schedule of `problem` at `duration` (≥ `t_min`).
pub fn min_jerk(problem: &Problem, t_min: f64, duration: f64) -> MinJerk {
    let (x0, v0, target) = (problem.x0(), problem.v0(), problem.target().x());
    let (u_min, u_max) = (problem.u_min(), problem.u_max());
    let quintic = Quintic::new(x0, v0, target, duration);
    if quintic.fits(u_min, u_max) {
        return MinJerk {
            quintic,
            fits: true,
            least_duration: None,
            method: "the quintic of Flash and Hogan in closed form (x⁽⁶⁾ = 0, with x, v \
                     and u fixed at both ends); its peak |u| is within the bounds",
        };
    }
    MinJerk {
        quintic,
        fits: false,
        least_duration: least_duration(x0, v0, target, u_min, u_max, t_min),
        method: "no schedule: the minimum-jerk quintic at this duration leaves the \
                 bounds u_min ≤ u ≤ u_max (its peak |u| is too large); least_duration \
                 is the least duration at which it fits",
    }
}

/// The least T > 0 at which the quintic fits (see the module documentation): the least
/// of the candidates' answer and a scan's, both refined by bisection to adjacent `f64`s.
/// None if even the proven upper end T_hi does not fit in `f64` (an overflow).
pub fn least_duration(
    x0: f64,
    v0: f64,
    target: f64,
    u_min: f64,
    u_max: f64,
    t_min: f64,
) -> Option<f64> {
    let fits = |t: f64| t > 0.0 && Quintic::new(x0, v0, target, t).fits(u_min, u_max);
    let m = u_max.min(-u_min);
    let d = target - x0;
    let mut high = (4.0 * v0.abs() + (16.0 * v0 * v0 + 24.0 * m * d.abs()).sqrt()) / (2.0 * m);
    // The bound is proven; rounding at the boundary is allowed for by a little slack.
    for _ in 0..8 {
        if fits(high) {
            break;
        }
        high *= 1.0 + 1e-9;
    }
    if !high.is_finite() || !fits(high) {
        return None;
    }
    let scanned = by_scan(&fits, t_min.max(0.0).min(high), high);
    let touched = if d != 0.0 && v0 != 0.0 {
        by_touching(&fits, d, v0, [u_max, u_min], high)
    } else {
        None
    };
    Some(touched.map_or(scanned, |t| t.min(scanned)))
}

/// The first fitting point of a scan of [low, high] (high fits) at `SCAN` points,
/// refined by bisection against the point before it.
fn by_scan(fits: &impl Fn(f64) -> bool, low: f64, high: f64) -> f64 {
    let step = (high - low) / SCAN as f64;
    let point = |i: usize| {
        if i == SCAN {
            high
        } else {
            low + step * i as f64
        }
    };
    if fits(low) {
        return low;
    }
    let first = (1..=SCAN).find(|&i| fits(point(i))).unwrap_or(SCAN);
    bisect(fits, point(first - 1), point(first))
}

/// The least fitting T from the durations at which an interior extreme of u touches a
/// bound (the module documentation's polynomial), or None if no gap between them fits
/// or the least is not bracketed by a failing gap below it.
fn by_touching(
    fits: &impl Fn(f64) -> bool,
    d: f64,
    v0: f64,
    bounds: [f64; 2],
    high: f64,
) -> Option<f64> {
    let mut ends: Vec<f64> = bounds
        .iter()
        .flat_map(|&c| touching_durations(d, v0, c))
        .filter(|&t| t < high)
        .collect();
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    ends.push(high);
    let mut below = 0.5 * ends[0];
    if fits(below) {
        return None;
    }
    for pair in ends.windows(2) {
        let inside = pair[0] + 0.5 * (pair[1] - pair[0]);
        if fits(inside) {
            return Some(bisect(fits, below, inside));
        }
        below = inside;
    }
    None
}

/// The durations 1/s at which ∂u/∂τ = 0 and u = c at one τ in (0, 1), D and v0 nonzero.
fn touching_durations(d: f64, v0: f64, c: f64) -> Vec<f64> {
    const P: [f64; 4] = [0.0, 60.0, -180.0, 120.0];
    const Q: [f64; 4] = [0.0, -36.0, 96.0, -60.0];
    const DP: [f64; 3] = [60.0, -360.0, 360.0];
    const DQ: [f64; 3] = [-36.0, 192.0, -180.0];
    let k = c * d / (v0 * v0);
    if !k.is_finite() {
        return Vec::new();
    }
    // Integer coefficients: exact in f64.
    let first = multiply(&P, &multiply(&DQ, &DQ));
    let second = multiply(&Q, &multiply(&DQ, &DP));
    let third = multiply(&DP, &DP);
    let touching: Vec<f64> = (0..first.len())
        .map(|i| first[i] - second[i] - k * third.get(i).copied().unwrap_or(0.0))
        .collect();
    roots_of_polynomial_in_unit(&touching)
        .into_iter()
        .filter_map(|tau| {
            let s = -v0 * horner(&DQ, tau) / (d * horner(&DP, tau));
            let t = 1.0 / s;
            (s > 0.0 && t.is_finite()).then_some(t)
        })
        .collect()
}

/// The product of two polynomials (coefficients in ascending powers).
fn multiply(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut product = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            product[i + j] += x * y;
        }
    }
    product
}

fn horner(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |sum, c| sum * x + c)
}

/// The real roots in (0, 1) of a polynomial (ascending powers), ascending: between
/// consecutive roots of its derivative it is monotone, so each such piece holds at most
/// one root, found by bisection. A root where the polynomial touches zero without
/// changing sign is found only if it is hit exactly.
fn roots_of_polynomial_in_unit(coefficients: &[f64]) -> Vec<f64> {
    let degree = coefficients.iter().rposition(|&c| c != 0.0).unwrap_or(0);
    if degree == 0 {
        return Vec::new();
    }
    let derivative: Vec<f64> = (1..=degree).map(|i| i as f64 * coefficients[i]).collect();
    let mut knots = vec![0.0];
    knots.extend(roots_of_polynomial_in_unit(&derivative));
    knots.push(1.0);
    let value = |x: f64| horner(&coefficients[..=degree], x);
    let mut roots = Vec::new();
    for pair in knots.windows(2) {
        let (mut low, mut high) = (pair[0], pair[1]);
        let (f_low, f_high) = (value(low), value(high));
        if f_high == 0.0 && high < 1.0 {
            roots.push(high);
            continue;
        }
        if !(f_low.signum() != f_high.signum() && f_low != 0.0) {
            continue;
        }
        loop {
            let mid = low + 0.5 * (high - low);
            if !(low < mid && mid < high) {
                break;
            }
            if value(mid).signum() == f_low.signum() {
                low = mid;
            } else {
                high = mid;
            }
        }
        roots.push(low + 0.5 * (high - low));
    }
    roots
}

/// Bisection to adjacent `f64`s between `below` (not fitting) and `above` (fitting):
/// the fitting end.
fn bisect(fits: &impl Fn(f64) -> bool, mut below: f64, mut above: f64) -> f64 {
    for _ in 0..2100 {
        let mid = below + 0.5 * (above - below);
        if !(below < mid && mid < above) {
            break;
        }
        if fits(mid) {
            above = mid;
        } else {
            below = mid;
        }
    }
    above
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rest_to_rest_quintic_has_the_textbook_peak() {
        // Rest to rest, D = 1, T = 1: x = 10τ³ − 15τ⁴ + 6τ⁵, peak u = 10/√3 at
        // τ = (3 − √3)/6; ∫u'² = 720 (Flash and Hogan's cost of the unit move).
        let quintic = Quintic::new(0.0, 0.0, 1.0, 1.0);
        assert!((quintic.peak_u() - 10.0 / 3f64.sqrt()).abs() < 1e-12);
        assert!((quintic.jerk_cost() - 720.0).abs() < 1e-9);
        assert_eq!(quintic.state_at(1.0), (1.0, 0.0, 0.0));
    }

    #[test]
    fn the_least_duration_of_a_start_with_a_gap_is_the_first_interval_s_start() {
        // Fits on [2.938, 10.030] and from 12.892 on (mpmath, tests/oracle/compare.rs):
        // asked in the gap, the least fitting duration is the first interval's start.
        let (x0, v0, u_max, u_min) = (
            -8.267612530060838,
            4.12551146693589,
            0.346565479699567,
            -4.517087895933316,
        );
        let least = least_duration(x0, v0, 0.0, u_min, u_max, 0.0).expect("finite");
        assert!((least - 2.938460395669296).abs() < 1e-12, "{least}");
        let fits = |t: f64| Quintic::new(x0, v0, 0.0, t).fits(u_min, u_max);
        assert!(fits(least) && !fits(11.0) && fits(13.0));
    }
}
