//! Sampling a jerk-limited solution: the state at any time, and evenly spaced samples
//! with every switch instant included exactly.

use super::solution::{Solution, advance};
use crate::control::arc::{self, Arcs, model_state};

model_state! {
    /// The jerk model's position `x`, velocity `v` and acceleration `a`.
    JerkState,
    /// The columns of sampled [`JerkState`]s.
    JerkColumns,
    { x, v, a }
}

impl JerkState {
    pub(crate) fn tuple(self) -> (f64, f64, f64) {
        (self.x, self.v, self.a)
    }

    pub(crate) fn from_tuple((x, v, a): (f64, f64, f64)) -> JerkState {
        JerkState { x, v, a }
    }
}

/// A piece of the trajectory under constant jerk `u` (±j_max, or 0 while a limit
/// holds), from `t_start` to `t_end`, with the state (x, v, a) at both ends.
pub type Arc = arc::Arc<JerkState>;
/// The state at an instant and the jerk applied from it (0 once at rest at the target).
pub type State = arc::Sample<JerkState>;
/// Columnar samples: `t`, the state's `x`, `v` and `a`, and `u`, the jerk applied from
/// each instant.
pub type Samples = arc::Samples<JerkState>;

impl Arc {
    /// (x, v, a) at time `t` within this arc, integrated exactly under constant jerk:
    /// forward from the start in the arc's first half, backward from its end in the
    /// second, so both ends are met exactly.
    ///
    /// Near the top of the f64 range a product inside the polynomial can overflow while
    /// the state is finite; then the same polynomial is evaluated on the state and jerk
    /// scaled by 1/16 (exact for numbers that large) and scaled back, clamped to the
    /// range (the solver checks that the path's extremes are inside it).
    #[inline]
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let (x, v, a) = self.integrate(t, 1.0);
        if (x + v + a).is_finite() {
            return (x, v, a);
        }
        let (x, v, a) = self.integrate(t, 1.0 / 16.0);
        let back = |value: f64| (value * 16.0).clamp(-f64::MAX, f64::MAX);
        (back(x), back(v), back(a))
    }

    #[inline(always)]
    fn integrate(&self, t: f64, scale: f64) -> (f64, f64, f64) {
        let midpoint = self.t_start + 0.5 * (self.t_end - self.t_start);
        let j = self.u * scale;
        if t <= midpoint {
            let start = self.start;
            let start = (start.x * scale, start.v * scale, start.a * scale);
            advance(start, j, t - self.t_start)
        } else {
            let end = self.end;
            let end = (end.x * scale, end.v * scale, end.a * scale);
            advance(end, j, t - self.t_end)
        }
    }

    /// The instants inside the arc where v = 0 (where x turns), at most two: the roots
    /// of v_start + a_start·τ + j·τ²/2, in the stable form, computed in units where
    /// |a_start| or √|j·v_start| is 1 so no square overflows.
    pub(crate) fn turning_times(&self) -> [Option<f64>; 2] {
        let (v, a, j) = (self.start.v, self.start.a, self.u);
        let duration = self.t_end - self.t_start;
        let inside = |tau: f64| (tau > 0.0 && tau < duration).then_some(self.t_start + tau);
        if j == 0.0 {
            return [if a == 0.0 { None } else { inside(-v / a) }, None];
        }
        let k = a.abs().max(j.abs().sqrt() * v.abs().sqrt());
        if k == 0.0 || !k.is_finite() {
            return [None, None];
        }
        let (a1, jv) = (a / k, (j / k) * (v / k));
        let disc = a1.mul_add(a1, -2.0 * jv);
        if disc < 0.0 {
            return [None, None];
        }
        let sign = if a1 < 0.0 { -1.0 } else { 1.0 };
        let q = -(a + sign * k * disc.sqrt());
        if q == 0.0 {
            return [None, None];
        }
        [inside(q / j), inside(2.0 * v / q)]
    }
}

impl Arcs for Solution {
    type State = JerkState;

    /// The constant-jerk pieces, contiguous from 0 to t_final; empty at the target.
    fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    fn state_on(&self, arc: &Arc, t: f64) -> JerkState {
        JerkState::from_tuple(arc.state_at(t))
    }

    fn at_rest(&self) -> JerkState {
        let problem = self.problem();
        JerkState {
            x: problem.x0(),
            v: problem.v0(),
            a: problem.a0(),
        }
    }
}
