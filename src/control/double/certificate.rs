//! The double integrator's certificate: the costate that proves an answer optimal.
//!
//! # The math
//!
//! With the state (x, v), A = [[0, 1], [0, 0]] and B = (0, 1): λx is constant and
//! λv(t) = λv(0) − λx·t, so σ = λv is linear in t and the control switches at most once.
//! H = 1 + λx·v + λv·u.
//!
//! * **One switch** at t1, where the velocity is v1: σ(t) = (t − t1)/v1, that is
//!   λx = −1/v1 and λv(0) = −t1/v1. H(t1) = 1 + λx·v1 = 0, and H is constant.
//! * **No switch** (a start on the switching curve, one arc under u): λ = (0, −1/u), so
//!   σ = −1/u has the sign opposite to u throughout and H = 1 + σ·u = 0. The costate is
//!   not unique there; this one never vanishes.
//!
//! A coast at a velocity limit or a braking arc back into the limits has no certificate
//! of this form ([`Uncertified::StateLimit`]).

use super::solution::{Piece, Solution};
use crate::control::Arcs;
use crate::control::certificate::{Costate, Uncertified, representable};

/// The double integrator's costate along one answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DoubleCostate {
    /// σ(t) = (t − t1)/v1: one switch at t1, at velocity v1.
    Switching { t1: f64, v1: f64 },
    /// σ = −1/u throughout: one arc under u.
    Constant { u: f64 },
}

impl Solution {
    /// The costate that certifies this answer (module documentation), or why there is
    /// none: a certificate's entries are always finite ([`representable`]).
    pub fn certificate(&self) -> Result<DoubleCostate, Uncertified> {
        representable(self.costate()?, self.t_final())
    }

    fn costate(&self) -> Result<DoubleCostate, Uncertified> {
        let arcs = self.arcs();
        let Some(first) = arcs.first() else {
            return Err(Uncertified::AtTarget);
        };
        if self.pieces().any(|piece| piece != Piece::Bang) {
            return Err(Uncertified::StateLimit { limit: "velocity" });
        }
        Ok(match arcs.get(1) {
            Some(_) => DoubleCostate::Switching {
                t1: first.t_end,
                v1: first.end.v,
            },
            None => DoubleCostate::Constant { u: first.u },
        })
    }
}

impl Costate<2> for DoubleCostate {
    const STATE: [&'static str; 2] = ["x", "v"];
    const SWITCHING_FUNCTION: &'static str = "lambda_v";

    fn initial(&self) -> [f64; 2] {
        self.at(0.0).0
    }

    fn at(&self, t: f64) -> ([f64; 2], f64) {
        let (lambda_x, sigma) = match *self {
            DoubleCostate::Switching { t1, v1 } => (-1.0 / v1, (t - t1) / v1),
            DoubleCostate::Constant { u } => (0.0, -1.0 / u),
        };
        ([lambda_x, sigma], sigma)
    }

    fn sigma_rate(&self, _t: f64) -> f64 {
        match *self {
            DoubleCostate::Switching { v1, .. } => 1.0 / v1,
            DoubleCostate::Constant { .. } => 0.0,
        }
    }
}
