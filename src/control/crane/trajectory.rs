//! The crane's state and its motion along an arc: the state at any time and the samples
//! come from the shared [`Arcs`] interface, with the rope's angle added where the rope
//! length is known.

use super::solve::Solution;
use crate::control::arc::{self, Arcs, model_state};

model_state! {
    /// The trolley's position `p` and velocity `v`, and the load's offset `q` and its
    /// rate `w`.
    CraneState,
    /// The columns of sampled [`CraneState`]s, and `theta` = q/L when the rope length
    /// is known (empty otherwise).
    CraneColumns,
    { p, v, q, w }
    extra { theta }
}

/// A piece of the move under constant trolley acceleration `u` = ±a_max (0 for the
/// free swing after the plain move), with the trolley's (p, v) and the load's
/// (q, w = q′) at both ends.
pub type Arc = arc::Arc<CraneState>;
/// The crane's state at an instant and the trolley's acceleration applied from it.
pub type State = arc::Sample<CraneState>;
/// Columnar samples: `t`, the state's columns, and `u`, the acceleration applied from
/// each instant.
pub type Samples = arc::Samples<CraneState>;

/// The state at time `t` within `arc`, integrated exactly under constant u: forward
/// from the start in the arc's first half, backward from its end in the second, so both
/// ends are met exactly.
pub(super) fn along(arc: &Arc, t: f64, omega: f64) -> CraneState {
    let midpoint = arc.t_start + 0.5 * (arc.t_end - arc.t_start);
    let (from, tau) = if t <= midpoint {
        (arc.start, t - arc.t_start)
    } else {
        (arc.end, t - arc.t_end)
    };
    from.after(arc.u, tau, omega)
}

impl CraneState {
    /// The state `tau` seconds later (or earlier, for `tau` < 0) under the constant
    /// trolley acceleration `u`, exactly: the trolley's parabola, and the load's rotation
    /// by ω·τ about its rest offset −u/ω² in the (q, w/ω) plane.
    pub fn after(self, u: f64, tau: f64, omega: f64) -> CraneState {
        let rest = -u / (omega * omega);
        let (sin, cos) = (omega * tau).sin_cos();
        let centered = self.q - rest;
        CraneState {
            p: self.p + tau * (self.v + 0.5 * u * tau),
            v: self.v + u * tau,
            q: rest + centered.mul_add(cos, self.w / omega * sin),
            w: self.w.mul_add(cos, -centered * omega * sin),
        }
    }
}

impl Solution {
    /// Fills in the rope's angle θ = q/L of `samples` when the rope length is known.
    pub(super) fn with_theta(&self, mut samples: Samples) -> Samples {
        if let Some(length) = self.problem().length() {
            let columns = &mut samples.state;
            columns.theta = columns.q.iter().map(|q| q / length).collect();
        }
        samples
    }
}

impl Arcs for Solution {
    type State = CraneState;

    /// The constant-acceleration pieces, contiguous from 0 to t_final: 4, or 2 where
    /// the plain move leaves no sway.
    fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    fn state_on(&self, arc: &Arc, t: f64) -> CraneState {
        along(arc, t, self.problem().omega())
    }

    fn at_rest(&self) -> CraneState {
        CraneState::default()
    }

    /// The shared sampler's samples, with θ = q/L when the rope length is known.
    fn sample(&self, n: usize) -> Samples {
        let samples = arc::sample_arcs(self.arcs(), self.t_final(), n, |t| self.state_at(t));
        self.with_theta(samples)
    }
}
