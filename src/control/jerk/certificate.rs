//! The jerk model's certificate: the costate that proves an answer optimal.
//!
//! # The math
//!
//! With the state (x, v, a), x''' = j and B = (0, 0, 1), the costate obeys λ̇x = 0,
//! λ̇v = −λx, λ̇a = −λv: σ = λa is a quadratic in t, so without limits the jerk
//! switches at most twice. H = 1 + λx·v + λv·a + λa·j.
//!
//! * **Two switches** t1 < t2: σ(t) = k·(t − t1)·(t − t2), that is λx = 2k,
//!   λv = k·(t1 + t2 − 2t), and H(0) = 0 gives k = −1/g with
//!   g = 2·v0 + (t1 + t2)·a0 + t1·t2·j0.
//! * **One switch** t1, where the acceleration is a1: σ(t) = (t − t1)/a1 (λx = 0,
//!   λv = −1/a1). H(0) = 1 + λv·a0 + λa(0)·j0 = 1 − a1/a1 = 0. The costate is not unique
//!   there (a start on the switching surface); this one has σ's second root at
//!   infinity, and its sign is right because the last arc ends at rest:
//!   a1 = j0·(T − t1) has the sign of j0.
//! * **No switch**: λ = (0, 0, −1/j).
//!
//! An answer with a limit active (an arc of zero jerk at a limit, or a start outside
//! the limits, braked back first) has no certificate of this form.

use super::solution::Solution;
use crate::control::Arcs;
use crate::control::certificate::{Costate, Uncertified, representable};

/// The jerk model's costate along one answer: σ as a product of its roots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JerkCostate {
    /// σ = k·(t − t1)·(t − t2).
    TwoSwitches { k: f64, t1: f64, t2: f64 },
    /// σ = (t − t1)/a1.
    OneSwitch { t1: f64, a1: f64 },
    /// σ = −1/j throughout.
    Constant { j: f64 },
}

impl Solution {
    /// The costate that certifies this answer (module documentation), or why there is
    /// none: a certificate's entries are always finite ([`representable`]).
    pub fn certificate(&self) -> Result<JerkCostate, Uncertified> {
        representable(self.costate()?, self.t_final())
    }

    fn costate(&self) -> Result<JerkCostate, Uncertified> {
        let problem = self.problem();
        let arcs = self.arcs();
        let Some(first) = arcs.first() else {
            return Err(Uncertified::AtTarget);
        };
        let outside = |value: f64, limit: Option<f64>| limit.is_some_and(|l| value.abs() > l);
        if outside(problem.a0(), problem.a_max())
            || arcs.iter().any(|arc| arc.u == 0.0 && arc.start.a != 0.0)
        {
            return Err(Uncertified::StateLimit {
                limit: "acceleration",
            });
        }
        if outside(problem.v0(), problem.v_max()) || arcs.iter().any(|arc| arc.u == 0.0) {
            return Err(Uncertified::StateLimit { limit: "velocity" });
        }
        Ok(match arcs {
            [only] => JerkCostate::Constant { j: only.u },
            [one, _] => JerkCostate::OneSwitch {
                t1: one.t_end,
                a1: one.end.a,
            },
            [one, two, _] => {
                let (t1, t2) = (one.t_end, two.t_end);
                let g = 2.0 * first.start.v + (t1 + t2) * first.start.a + t1 * t2 * first.u;
                JerkCostate::TwoSwitches {
                    k: -1.0 / g,
                    t1,
                    t2,
                }
            }
            // More pieces of full jerk come only with limits (braking into them).
            _ => {
                return Err(Uncertified::StateLimit {
                    limit: "acceleration",
                });
            }
        })
    }
}

impl Costate<3> for JerkCostate {
    const STATE: [&'static str; 3] = ["x", "v", "a"];
    const SWITCHING_FUNCTION: &'static str = "lambda_a";

    fn initial(&self) -> [f64; 3] {
        self.at(0.0).0
    }

    fn sigma_rate(&self, t: f64) -> f64 {
        match *self {
            JerkCostate::TwoSwitches { k, t1, t2 } => k * ((t - t1) + (t - t2)),
            JerkCostate::OneSwitch { a1, .. } => 1.0 / a1,
            JerkCostate::Constant { .. } => 0.0,
        }
    }

    fn at(&self, t: f64) -> ([f64; 3], f64) {
        match *self {
            JerkCostate::TwoSwitches { k, t1, t2 } => {
                let sigma = k * (t - t1) * (t - t2);
                ([2.0 * k, k * ((t1 - t) + (t2 - t)), sigma], sigma)
            }
            JerkCostate::OneSwitch { t1, a1 } => {
                let sigma = (t - t1) / a1;
                ([0.0, -1.0 / a1, sigma], sigma)
            }
            JerkCostate::Constant { j } => ([0.0, 0.0, -1.0 / j], -1.0 / j),
        }
    }
}
