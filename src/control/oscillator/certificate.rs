//! The oscillator's certificate: the costate that proves an answer optimal.
//!
//! # The math
//!
//! With the state (x, v), A = [[0, 1], [−ω², 0]] and B = (0, 1), the costate obeys
//! λ̇x = ω²·λv and λ̇v = −λx, so σ = λv is a sinusoid of period 2π/ω:
//! σ(t) = c·sin(ω·(τ − t)) and λx(t) = c·ω·cos(ω·(τ − t)), zero at τ and every π/ω
//! from it: the control switches every π/ω. H = 1 + λx·v + λv·(u − ω²·x).
//!
//! * **Switches** (the first at t1, where the velocity is v1): τ = t1 and, from
//!   H(t1) = 1 + λx(t1)·v1 = 0, c = −1/(ω·v1). On the k-th arc after the first, which
//!   starts at the switch s_k = t1 + (k − 1)·π/ω, σ is evaluated as
//!   (−1)^(k−1)·c·sin(ω·(s_k − t)), so that it is zero at the switch instants as the
//!   solver computed them.
//! * **No switch** (a start on the switching curve, one arc of length T ≤ π/ω under u):
//!   any zero τ with ω·τ ∈ [ω·T, π] keeps σ's sign over the arc, and H(0) = 0 gives
//!   c = −1/D(τ) with D(τ) = ω·v0·cos ωτ + (u − ω²·x0)·sin ωτ. σ has the sign opposite
//!   to u when u·D(τ) > 0; u·D is a sinusoid in ωτ, and the τ in that range where it is
//!   largest is taken.

use super::solve::Solution;
use super::trajectory::Arc;
use crate::control::Arcs;
use crate::control::certificate::{Costate, Uncertified, representable};
use std::f64::consts::PI;

/// The oscillator's costate along one answer: σ(t) = c·sin(ω·(τ − t)), with the switch
/// instants after τ as the solver computed them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OscillatorCostate<'a> {
    omega: f64,
    c: f64,
    tau: f64,
    /// The arcs that start at the switches after the first (each π/ω after the one
    /// before).
    later: &'a [Arc],
}

impl Solution {
    /// The costate that certifies this answer (module documentation), or why there is
    /// none: a certificate's entries are always finite ([`representable`]).
    pub fn certificate(&self) -> Result<OscillatorCostate<'_>, Uncertified> {
        representable(self.costate()?, self.t_final())
    }

    fn costate(&self) -> Result<OscillatorCostate<'_>, Uncertified> {
        let problem = self.problem();
        let omega = problem.omega();
        let arcs = self.arcs();
        let Some(first) = arcs.first() else {
            return Err(Uncertified::AtTarget);
        };
        if arcs.len() > 1 {
            return Ok(OscillatorCostate {
                omega,
                c: -1.0 / (omega * first.end.v),
                tau: first.t_end,
                later: &arcs[2..],
            });
        }
        let u = first.u;
        let (p, q) = (
            u * omega * problem.v0(),
            u * (u - omega * omega * problem.x0()),
        );
        // u·D(θ) = p·cos θ + q·sin θ is largest at atan2(q, p); within [ωT, π] the
        // best is that angle or the nearer end.
        let low = (omega * first.t_end).min(PI);
        let peak = q.atan2(p);
        let theta = [peak, low, PI]
            .into_iter()
            .filter(|theta| (low..=PI).contains(theta))
            .fold((low, f64::NEG_INFINITY), |best, theta| {
                let value = p * theta.cos() + q * theta.sin();
                if value > best.1 { (theta, value) } else { best }
            })
            .0;
        let d =
            omega * problem.v0() * theta.cos() + (u - omega * omega * problem.x0()) * theta.sin();
        Ok(OscillatorCostate {
            omega,
            c: -1.0 / d,
            tau: theta / omega,
            later: &[],
        })
    }
}

impl Costate<2> for OscillatorCostate<'_> {
    const STATE: [&'static str; 2] = ["x", "v"];
    const SWITCHING_FUNCTION: &'static str = "lambda_v";

    fn initial(&self) -> [f64; 2] {
        self.at(0.0).0
    }

    fn sigma_rate(&self, t: f64) -> f64 {
        -self.at(t).0[0]
    }

    fn piece_length(&self) -> f64 {
        PI / (8.0 * self.omega)
    }

    fn at(&self, t: f64) -> ([f64; 2], f64) {
        // The last switch at or before t (τ itself when none of the later ones is).
        let passed = self.later.partition_point(|arc| arc.t_start <= t);
        let (zero, sign) = match passed.checked_sub(1) {
            None => (self.tau, 1.0),
            Some(k) => (self.later[k].t_start, if k % 2 == 0 { -1.0 } else { 1.0 }),
        };
        let (sin, cos) = (self.omega * (zero - t)).sin_cos();
        let sigma = sign * self.c * sin;
        ([sign * self.c * self.omega * cos, sigma], sigma)
    }
}
