//! Sampling a jerk-limited solution: the state at any time, and evenly spaced samples
//! with every switch instant included exactly.

use super::solution::{Arc, Solution, advance};
use crate::control::numeric::sampler;

/// The state and the jerk applied from that instant on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub x: f64,
    pub v: f64,
    pub a: f64,
    /// The jerk applied from this instant (0 once at rest at the target).
    pub j: f64,
}

/// Columnar samples of a trajectory: `t[i]`, `x[i]`, `v[i]`, `a[i]`, and `j[i]`, the
/// jerk applied from `t[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    pub t: Vec<f64>,
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub j: Vec<f64>,
}

impl Samples {
    fn with_capacity(n: usize) -> Samples {
        Samples {
            t: Vec::with_capacity(n),
            x: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
            a: Vec::with_capacity(n),
            j: Vec::with_capacity(n),
        }
    }

    fn push(&mut self, t: f64, state: State) {
        self.t.push(t);
        self.x.push(state.x);
        self.v.push(state.v);
        self.a.push(state.a);
        self.j.push(state.j);
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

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
        let j = self.j * scale;
        if t <= midpoint {
            let start = (
                self.x_start * scale,
                self.v_start * scale,
                self.a_start * scale,
            );
            advance(start, j, t - self.t_start)
        } else {
            let end = (self.x_end * scale, self.v_end * scale, self.a_end * scale);
            advance(end, j, t - self.t_end)
        }
    }

    /// The instants inside the arc where v = 0 (where x turns), at most two: the roots
    /// of v_start + a_start·τ + j·τ²/2, in the stable form, computed in units where
    /// |a_start| or √|j·v_start| is 1 so no square overflows.
    pub(crate) fn turning_times(&self) -> [Option<f64>; 2] {
        let (v, a, j) = (self.v_start, self.a_start, self.j);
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

impl Solution {
    /// The state at time `t`, clamped to [0, t_final] (NaN is taken as 0).
    pub fn state_at(&self, t: f64) -> State {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.t_final())
        };
        let arcs = self.arcs();
        let Some(arc) = arcs.iter().find(|arc| t < arc.t_end).or(arcs.last()) else {
            let problem = self.problem();
            return State {
                x: problem.x0(),
                v: problem.v0(),
                a: problem.a0(),
                j: 0.0,
            };
        };
        let (x, v, a) = arc.state_at(t);
        let j = if t >= self.t_final() { 0.0 } else { arc.j };
        State { x, v, a, j }
    }

    /// `n` samples evenly spaced over [0, t_final], plus every instant where one arc
    /// ends and the next begins, exactly (an interior grid time within rounding of one
    /// is replaced by it), strictly ascending. At the target the trajectory is the
    /// single point t = 0. `n` below 2 is taken as 2.
    pub fn sample(&self, n: usize) -> Samples {
        let arcs = self.arcs();
        let mut samples = Samples::with_capacity(n.max(2) + arcs.len());
        let boundaries = arcs.iter().skip(1).map(|arc| {
            (
                arc.t_start,
                State {
                    x: arc.x_start,
                    v: arc.v_start,
                    a: arc.a_start,
                    j: arc.j,
                },
            )
        });
        sampler::sample(
            n,
            self.t_final(),
            !arcs.is_empty(),
            boundaries,
            |t| self.state_at(t),
            |t, state| samples.push(t, state),
        );
        samples
    }
}
