//! The oscillator's state, and its motion along an arc: the state at any time and the
//! samples come from the shared [`Arcs`] interface.

use super::solve::Solution;
use crate::control::arc::{self, Arcs, model_state};

model_state! {
    /// The oscillator's position `x` and velocity `v`.
    OscillatorState,
    /// The columns of sampled [`OscillatorState`]s.
    OscillatorColumns,
    { x, v }
}

/// An oscillator arc: constant control `u` = ±u_max, the state (x, v) at both ends.
pub type Arc = arc::Arc<OscillatorState>;
/// The oscillator's state at an instant and the control applied from it.
pub type State = arc::Sample<OscillatorState>;
/// Columnar samples: `t`, `state.x`, `state.v`, and `u`, the control applied from `t`.
pub type Samples = arc::Samples<OscillatorState>;

/// (x, v) at time `t` within `arc`: the rotation by ω·(t − t_start) about (u/ω², 0) in
/// the (x, v/ω) plane, forward from the start in the arc's first half and backward
/// from its end in the second, so both ends are met exactly.
pub fn rotate(arc: &Arc, t: f64, omega: f64) -> OscillatorState {
    let center = arc.u / (omega * omega);
    let midpoint = arc.t_start + 0.5 * (arc.t_end - arc.t_start);
    let (from, tau) = if t <= midpoint {
        (arc.start, t - arc.t_start)
    } else {
        (arc.end, t - arc.t_end)
    };
    let (sin, cos) = (omega * tau).sin_cos();
    let (dx, y) = (from.x - center, from.v / omega);
    let x = center + dx.mul_add(cos, y * sin);
    let y = y.mul_add(cos, -dx * sin);
    OscillatorState { x, v: omega * y }
}

impl Arcs for Solution {
    type State = OscillatorState;

    fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    fn state_on(&self, arc: &Arc, t: f64) -> OscillatorState {
        rotate(arc, t, self.problem().omega())
    }

    fn at_rest(&self) -> OscillatorState {
        OscillatorState {
            x: self.problem().x0(),
            v: self.problem().v0(),
        }
    }
}
