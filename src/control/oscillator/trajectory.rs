//! Sampling an oscillator solution: the state at any time, and evenly spaced samples
//! with every switch instant included exactly.

use super::solve::{Arc, Solution};
use crate::control::numeric::sampler;

/// The state and the control applied from that instant on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub x: f64,
    pub v: f64,
    /// The control applied from this instant (0 once at rest at the origin).
    pub u: f64,
}

/// Columnar samples: `t[i]`, `x[i]`, `v[i]`, and `u[i]`, the control applied from `t[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    pub t: Vec<f64>,
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    pub u: Vec<f64>,
}

impl Samples {
    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

impl Arc {
    /// (x, v) at time `t` within this arc: the rotation by ω·(t − t_start) about
    /// (u/ω², 0) in the (x, v/ω) plane, forward from the start in the arc's first half
    /// and backward from its end in the second, so both ends are met exactly.
    pub fn state_at(&self, t: f64, omega: f64) -> (f64, f64) {
        let center = self.u / (omega * omega);
        let midpoint = self.t_start + 0.5 * (self.t_end - self.t_start);
        let (x, v, tau) = if t <= midpoint {
            (self.x_start, self.v_start, t - self.t_start)
        } else {
            (self.x_end, self.v_end, t - self.t_end)
        };
        let (sin, cos) = (omega * tau).sin_cos();
        let (dx, y) = (x - center, v / omega);
        let x = center + dx.mul_add(cos, y * sin);
        let y = y.mul_add(cos, -dx * sin);
        (x, omega * y)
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
                u: 0.0,
            };
        };
        let (x, v) = arc.state_at(t, self.problem().omega());
        let u = if t >= self.t_final() { 0.0 } else { arc.u };
        State { x, v, u }
    }

    /// `n` samples evenly spaced over [0, t_final] plus every switch instant, exactly
    /// (the shared sampler's rule); at the origin the single point t = 0.
    pub fn sample(&self, n: usize) -> Samples {
        let arcs = self.arcs();
        let mut samples = Samples {
            t: Vec::with_capacity(n + arcs.len()),
            x: Vec::with_capacity(n + arcs.len()),
            v: Vec::with_capacity(n + arcs.len()),
            u: Vec::with_capacity(n + arcs.len()),
        };
        sampler::sample(
            n,
            self.t_final(),
            !arcs.is_empty(),
            arcs.iter().skip(1).map(|arc| {
                let state = State {
                    x: arc.x_start,
                    v: arc.v_start,
                    u: arc.u,
                };
                (arc.t_start, state)
            }),
            |t| self.state_at(t),
            |t, state| {
                samples.t.push(t);
                samples.x.push(state.x);
                samples.v.push(state.v);
                samples.u.push(state.u);
            },
        );
        samples
    }
}
