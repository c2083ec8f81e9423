//! Sampling a solution: the state and control at any time, evenly spaced samples with
//! the switch instant included exactly, and points of the switching curve.

use super::solve::{Arc, Solution};

/// The state and the control applied from that instant on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub x: f64,
    pub v: f64,
    /// The control applied from this instant (0 once the origin is reached).
    pub u: f64,
}

/// Columnar samples of a trajectory, ready to be charted: `t[i]`, `x[i]`, `v[i]`, and
/// `u[i]`, the control applied from `t[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    pub t: Vec<f64>,
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    pub u: Vec<f64>,
}

impl Samples {
    fn with_capacity(n: usize) -> Samples {
        Samples {
            t: Vec::with_capacity(n),
            x: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
            u: Vec::with_capacity(n),
        }
    }

    fn push(&mut self, t: f64, state: State) {
        self.t.push(t);
        self.x.push(state.x);
        self.v.push(state.v);
        self.u.push(state.u);
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// Points (x, v) of the switching curve x = −v|v|/(2U), ordered by v ascending.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CurvePoints {
    pub x: Vec<f64>,
    pub v: Vec<f64>,
}

impl Solution {
    /// The state at time `t`, clamped to [0, t_final].
    ///
    /// Each arc is integrated exactly: forward from its start in its first half, and
    /// backward from its end in its second half, so both ends of every arc are met
    /// exactly. Products are ordered (u·τ first) so that no intermediate overflows
    /// unless the state itself does.
    pub fn state_at(&self, t: f64) -> State {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.t_final())
        };
        let Some(arc) = self.arc_at(t) else {
            let problem = self.problem();
            return State {
                x: problem.x0(),
                v: problem.v0(),
                u: 0.0,
            };
        };
        let (x, v) = arc.state_at(t);
        let u = if t >= self.t_final() { 0.0 } else { arc.u };
        State { x, v, u }
    }

    fn arc_at(&self, t: f64) -> Option<&Arc> {
        let arcs = self.arcs();
        arcs.iter().find(|arc| t < arc.t_end).or(arcs.last())
    }

    /// `n` samples evenly spaced over [0, t_final], plus the switch instant, exactly,
    /// when it is not already one of them (an interior grid time within rounding of it
    /// is replaced by it; the first and last never are). So the result has `n` or `n + 1`
    /// points, strictly ascending. A switch that rounds to t = 0 or to t_final (its arc
    /// lasts less than a rounding unit) adds no point. At the origin
    /// (t_final = 0) the trajectory is the single point t = 0. `n` below 2 is taken as 2.
    pub fn sample(&self, n: usize) -> Samples {
        let t_final = self.t_final();
        if self.arcs().is_empty() {
            let mut samples = Samples::with_capacity(1);
            samples.push(0.0, self.state_at(0.0));
            return samples;
        }
        let n = n.max(2);
        let last = (n - 1) as f64;
        let switch = self
            .switch()
            .map(|switch| switch.t)
            .filter(|&t| 0.0 < t && t < t_final);
        let snap = 4.0 * f64::EPSILON * t_final;
        let mut pending_switch = switch;
        let mut samples = Samples::with_capacity(n + 1);
        for i in 0..n {
            let mut t = t_final * (i as f64 / last);
            let interior = 0 < i && i < n - 1;
            if let Some(t_switch) = pending_switch {
                if interior && (t - t_switch).abs() <= snap {
                    t = t_switch;
                    pending_switch = None;
                } else if t > t_switch {
                    samples.push(t_switch, self.switch_state());
                    pending_switch = None;
                }
            }
            let state = if Some(t) == switch {
                self.switch_state()
            } else {
                self.state_at(t)
            };
            samples.push(t, state);
        }
        samples
    }

    /// The switch state with the second control, as [`Solution::state_at`] gives it.
    fn switch_state(&self) -> State {
        match (self.switch(), self.second_control()) {
            (Some(switch), Some(u)) => State {
                x: switch.x,
                v: switch.v,
                u,
            },
            _ => self.state_at(0.0),
        }
    }

    /// The largest |x| and |v| reached along the optimal trajectory.
    pub fn extent(&self) -> (f64, f64) {
        let mut x_max: f64 = 0.0;
        let mut v_max: f64 = 0.0;
        for arc in self.arcs() {
            x_max = x_max.max(arc.x_start.abs()).max(arc.x_end.abs());
            v_max = v_max.max(arc.v_start.abs()).max(arc.v_end.abs());
            // The velocity changes sign inside the arc: x peaks where v = 0.
            if arc.v_start * arc.v_end < 0.0 {
                let t_turn = arc.t_start + arc.v_start / (-arc.u);
                x_max = x_max.max(arc.state_at(t_turn).0.abs());
            }
        }
        (x_max, v_max)
    }

    /// `n` points of the switching curve for v in [−V, V], where V is chosen so that the
    /// curve spans the trajectory's extent in both x and v with a 15 % margin (capped
    /// where x or v would leave the f64 range, so every point is on the curve). `n` below 2 is taken as 2. At the origin the span is that of a unit
    /// braking distance, V = √(2·u_max). Written as √2·√u·√x, so that no u_max up to
    /// f64::MAX overflows on the way.
    pub fn switching_curve(&self, n: usize) -> CurvePoints {
        let u_max = self.problem().u_max();
        let (x_max, v_max) = self.extent();
        let reach = std::f64::consts::SQRT_2 * u_max.sqrt();
        // Beyond V = √(2·u_max·MAX) the curve's x is out of the f64 range.
        let x_limit = reach * f64::MAX.sqrt();
        let mut span = (v_max.max(reach * x_max.sqrt()) * 1.15)
            .min(x_limit)
            .min(f64::MAX);
        if span.is_nan() || span <= 0.0 {
            span = reach;
        }
        let n = n.max(2);
        let last = (n - 1) as f64;
        let mut points = CurvePoints {
            x: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
        };
        for i in 0..n {
            let v = span * (2.0 * (i as f64 / last) - 1.0);
            points.v.push(v);
            let x = -v.signum() * super::solve::braking_distance(v, u_max);
            points.x.push(x.clamp(-f64::MAX, f64::MAX));
        }
        points
    }
}

impl Arc {
    /// (x, v) at time `t` within this arc (exact integration under constant u).
    ///
    /// Near the top of the f64 range a product inside the formula can overflow while
    /// the state itself is finite (τ·(v + u·τ/2) is the distance travelled, which can
    /// exceed f64::MAX when x runs from −0.3·MAX to +0.8·MAX). Then the same formula is
    /// evaluated on the state and control scaled by 1/4, which is exact for numbers
    /// that large (unless u/4 is subnormal, where it costs a rounding unit), and the
    /// result is scaled back.
    #[inline]
    pub fn state_at(&self, t: f64) -> (f64, f64) {
        let (x, v) = self.integrate(t, 1.0);
        if (x + v).is_finite() {
            return (x, v);
        }
        self.state_at_scaled(t)
    }

    /// [`Arc::state_at`] near the top of the range, evaluated in quarter units. A state
    /// within a rounding unit of f64::MAX can still round past it when scaled back;
    /// the path of a solved problem is inside the range (the solver checks its
    /// extremes), so the result is clamped to it.
    #[cold]
    #[inline(never)]
    fn state_at_scaled(&self, t: f64) -> (f64, f64) {
        let (x, v) = self.integrate(t, 0.25);
        (
            (x * 4.0).clamp(-f64::MAX, f64::MAX),
            (v * 4.0).clamp(-f64::MAX, f64::MAX),
        )
    }

    /// Forward from the start in the arc's first half, backward from its end in the
    /// second, on x, v and u multiplied by `scale` (a power of two). Inlined, so the
    /// common call with scale 1 costs no multiplications.
    #[inline(always)]
    fn integrate(&self, t: f64, scale: f64) -> (f64, f64) {
        let u = self.u * scale;
        let midpoint = self.t_start + 0.5 * (self.t_end - self.t_start);
        if t <= midpoint {
            let tau = t - self.t_start;
            let (x_start, v_start) = (self.x_start * scale, self.v_start * scale);
            let du = u * tau;
            (x_start + tau * (v_start + 0.5 * du), v_start + du)
        } else {
            let tau = self.t_end - t;
            let (x_end, v_end) = (self.x_end * scale, self.v_end * scale);
            let du = u * tau;
            (x_end - tau * (v_end - 0.5 * du), v_end - du)
        }
    }
}
