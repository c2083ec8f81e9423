//! The crane's certificate: the costate that proves a swing-free move optimal.
//!
//! # The math
//!
//! With the state (p, v, q, w), p'' = u and q'' + ω²·q = −u, B = (0, 1, 0, −1) and the
//! costate obeys λ̇p = 0, λ̇v = −λp, λ̇q = ω²·λw, λ̇w = −λq: λv is a line, λw a sinusoid
//! of frequency ω, and σ = λv − λw is a line plus a sinusoid. H = 1 + λp·v + λv·u +
//! λq·w − λw·(ω²·q + u).
//!
//! The move is antisymmetric about its middle switch t2 (switches at t2 ∓ r/ω and t2,
//! module `solve`), and so is σ: with s = ω·(t − t2),
//!
//! ```text
//! σ = α·(s − ρ·sin s),   ρ = r / sin r   (ρ = 1 when r = 0)
//! ```
//!
//! zero at s = 0 and s = ±r, and nowhere else (s = ρ·sin s has no other root, as
//! sin s / s falls on (0, π] and ρ ≤ π/2). That is λp = −α·ω, λv = α·s, λw = α·ρ·sin s
//! and λq = −α·ρ·ω·cos s. The move starts at rest, so H(0) = 1 + σ(0)·u0 = 0 gives
//! α = 1/(u0·(h − ρ·sin h)) with h = ω·t2. Where the plain move leaves no sway (one
//! switch, r = 0), σ has a triple zero at t2: the limit of the three-switch form.

use super::solve::Solution;
use crate::control::Arcs;
use crate::control::certificate::{Costate, Uncertified, representable};

/// The crane's costate along one move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CraneCostate {
    omega: f64,
    /// The middle switch, where σ's line crosses zero.
    t2: f64,
    alpha: f64,
    /// ω times the first switch's distance from the middle one.
    r: f64,
    rho: f64,
    /// λ(0), from the sine and cosine of h already taken for α.
    initial: [f64; 4],
}

/// r / sin r for r in [0, π/2], by its series near 0, where the quotient cancels.
fn r_over_sin(r: f64) -> f64 {
    if r < 1e-4 {
        1.0 + r * r / 6.0
    } else {
        r / r.sin()
    }
}

/// s − ρ·sin s with ρ = r / sin r, without the cancellation of its two terms near its
/// zeros s = ±r and near 0. Where |s| ≤ 2 it is s·(g(r) − g(s))/g(r) with g(x) = sin x/x,
/// and g(r) − g(s) = (r² − s²)·Σₖ (−1)ᵏ·hₖ/(2k+1)!, hₖ = Σⱼ r²ʲ·s²⁽ᵏ⁻¹⁻ʲ⁾ (every hₖ is a sum
/// of positive terms; 16 terms leave a remainder below a rounding unit). Beyond, |ρ·sin s|
/// ≤ π/2 < |s|, and the plain form loses at most a few bits.
fn sway_gap(s: f64, r: f64, rho: f64) -> f64 {
    if s.abs() > 2.0 {
        return s - rho * s.sin();
    }
    let (rr, ss) = (r * r, s * s);
    let (mut h, mut ss_power, mut factorial, mut sign, mut sum) = (0.0, 1.0, 1.0, -1.0, 0.0);
    for k in 1..=16 {
        // h_k = r²·h_{k−1} + s^{2(k−1)}, and (2k+1)! from (2k−1)!.
        h = rr * h + ss_power;
        ss_power *= ss;
        factorial *= f64::from(2 * k) * f64::from(2 * k + 1);
        sum += sign * h / factorial;
        sign = -sign;
    }
    let gap = (r - s.abs()) * (r + s.abs()) * sum;
    s * gap * rho
}

impl Solution {
    /// The costate that certifies this move (module documentation), or why there is
    /// none: a certificate's entries are always finite ([`representable`]).
    pub fn certificate(&self) -> Result<CraneCostate, Uncertified> {
        representable(self.costate()?, self.t_final())
    }

    fn costate(&self) -> Result<CraneCostate, Uncertified> {
        let omega = self.problem().omega();
        let arcs = self.arcs();
        let (Some(first), Some(middle)) = (arcs.first(), arcs.get(arcs.len() / 2)) else {
            return Err(Uncertified::AtTarget);
        };
        // The middle switch starts the second half; the first switch ends the first arc.
        let t2 = middle.t_start;
        let r = omega * (t2 - first.t_end);
        let rho = r_over_sin(r);
        let h = omega * t2;
        let (sin_h, cos_h) = h.sin_cos();
        let alpha = 1.0 / (first.u * sway_gap(h, r, rho));
        // λ(0) is λ(t) at s = −h (`at`'s formulas with sin s = −sin h, cos s = cos h).
        let initial = [
            -alpha * omega,
            -alpha * h,
            -alpha * rho * omega * cos_h,
            -alpha * rho * sin_h,
        ];
        Ok(CraneCostate {
            omega,
            t2,
            alpha,
            r,
            rho,
            initial,
        })
    }
}

impl Costate<4> for CraneCostate {
    const STATE: [&'static str; 4] = ["p", "v", "q", "w"];
    const SWITCHING_FUNCTION: &'static str = "lambda_v - lambda_w";

    fn initial(&self) -> [f64; 4] {
        self.initial
    }

    fn sigma_rate(&self, t: f64) -> f64 {
        let s = self.omega * (t - self.t2);
        self.alpha * self.omega * (1.0 - self.rho * s.cos())
    }

    fn piece_length(&self) -> f64 {
        std::f64::consts::PI / (8.0 * self.omega)
    }

    fn at(&self, t: f64) -> ([f64; 4], f64) {
        let s = self.omega * (t - self.t2);
        let (sin, cos) = s.sin_cos();
        let (alpha, rho) = (self.alpha, self.rho);
        let lambda = [
            -alpha * self.omega,
            alpha * s,
            -alpha * rho * self.omega * cos,
            alpha * rho * sin,
        ];
        (lambda, alpha * sway_gap(s, self.r, rho))
    }
}

#[cfg(test)]
mod tests {
    use super::{r_over_sin, sway_gap};

    /// The plain form, where its two terms do not cancel.
    #[test]
    fn sway_gap_is_the_plain_form_away_from_its_zeros() {
        for (s, r) in [
            (1.5_f64, 0.3),
            (-1.9, 0.7),
            (0.4, 1.5),
            (2.5, 1.0),
            (-3.0, 0.2),
        ] {
            let rho = r_over_sin(r);
            let plain: f64 = s - rho * s.sin();
            let gap = sway_gap(s, r, rho);
            assert!(
                (gap - plain).abs() <= 1e-14 * plain.abs(),
                "{s} {r}: {gap} {plain}"
            );
        }
    }

    /// Near 0 the gap is s·(s² − r²)/6 to relative order s², where the plain form is
    /// all rounding (the crane at 1e-14 rad of phase, say).
    #[test]
    fn sway_gap_keeps_its_digits_at_a_tiny_phase() {
        for (s, r) in [(4.3e-14, 1.2e-14), (-3.0e-9, 1.0e-9), (2.0e-5, 1.9e-5)] {
            let leading = s * (s * s - r * r) / 6.0;
            let gap = sway_gap(s, r, r_over_sin(r));
            assert!(
                (gap - leading).abs() <= 1e-9 * leading.abs(),
                "{s} {r}: {gap} {leading}"
            );
        }
        assert_eq!(sway_gap(-1.0e-9, 1.0e-9, r_over_sin(1.0e-9)), 0.0);
    }
}
