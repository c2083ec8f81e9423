//! Sampling a solution: the state and control at any time, evenly spaced samples with
//! the switch instant included exactly, and points of the switching curve.

use super::solution::Solution;
use crate::control::arc::{self, Arcs, model_state};

model_state! {
    /// The double integrator's position `x` and velocity `v`.
    DoubleState,
    /// The columns of sampled [`DoubleState`]s.
    DoubleColumns,
    { x, v }
}

/// A piece of the trajectory under constant control `u`, from `t_start` to `t_end`:
/// u_max, u_min, or 0 while coasting at a velocity limit.
pub type Arc = arc::Arc<DoubleState>;
/// The state at an instant and the control applied from it (0 once at the target).
pub type State = arc::Sample<DoubleState>;
/// Columnar samples of a trajectory, ready to be charted: `t`, the state's `x` and
/// `v`, and `u`, the control applied from each instant.
pub type Samples = arc::Samples<DoubleState>;

impl Arcs for Solution {
    type State = DoubleState;

    /// The constant-control pieces, contiguous from 0 to t_final; empty at the target.
    fn arcs(&self) -> &[Arc] {
        self.stored_arcs()
    }

    /// Each arc is integrated exactly: forward from its start in its first half, and
    /// backward from its end in its second half. Products are ordered (u·τ first) so
    /// that no intermediate overflows unless the state itself does.
    fn state_on(&self, arc: &Arc, t: f64) -> DoubleState {
        let (x, v) = arc.state_at(t);
        DoubleState { x, v }
    }

    fn at_rest(&self) -> DoubleState {
        let problem = self.problem();
        DoubleState {
            x: problem.x0(),
            v: problem.v0(),
        }
    }
}

/// Points (x, v) of the switching curve x = −v|v|/(2U), ordered by v ascending.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CurvePoints {
    pub x: Vec<f64>,
    pub v: Vec<f64>,
}

impl Solution {
    /// The largest |x| and |v| reached along the optimal trajectory.
    pub fn extent(&self) -> (f64, f64) {
        let mut x_max: f64 = 0.0;
        let mut v_max: f64 = 0.0;
        for arc in self.arcs() {
            x_max = x_max.max(arc.start.x.abs()).max(arc.end.x.abs());
            v_max = v_max.max(arc.start.v.abs()).max(arc.end.v.abs());
            // The velocity changes sign inside the arc: x peaks where v = 0.
            if arc.start.v * arc.end.v < 0.0 {
                let t_turn = arc.t_start + arc.start.v / (-arc.u);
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
        if !self.problem().is_classic() {
            return self.general_switching_curve(n);
        }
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

    /// The smallest box [x_lo, x_hi] × [v_lo, v_hi] holding the whole path and the
    /// target.
    pub fn path_box(&self) -> PathBox {
        let target = self.problem().target();
        let start = self.problem().start();
        let mut area = PathBox {
            x_lo: start.x().min(target.x()),
            x_hi: start.x().max(target.x()),
            v_lo: start.v().min(target.v()),
            v_hi: start.v().max(target.v()),
        };
        for arc in self.arcs() {
            area.include(arc.end.x, arc.end.v);
            if arc.u != 0.0 && arc.start.v * arc.end.v < 0.0 {
                let t_turn = arc.t_start + arc.start.v / (-arc.u);
                area.include(arc.state_at(t_turn).0, 0.0);
            }
        }
        area
    }

    /// The pieces of the switching curve through the target, each a constant-control
    /// arc that runs into the target side, spanning the path's box with a 15 % margin
    /// in velocity: the half-parabola under u_max that arrives at the target from
    /// below (v ≤ v_target), the one under u_min that arrives from above, and with
    /// velocity limits, the coast lines (u = 0) at v_min and v_max that lead onto them.
    /// A limit within twice that margin of the target's velocity is reached (so a
    /// picture that shows the limit shows the curve up to it, and its coast line); one
    /// further away is left beyond the curve's ends, which then keep the margin.
    /// Each arc starts at t = 0. Values beyond the f64 range are clamped to it.
    pub fn switching_curve_arcs(&self) -> Vec<Arc> {
        let problem = self.problem();
        let target = problem.target();
        let (xt, vt) = (target.x(), target.v());
        let (a, b) = (problem.u_max(), -problem.u_min());
        let area = self.path_box();
        let clamp = |value: f64| value.clamp(-f64::MAX, f64::MAX);
        // Γ(v) on each side of the target: xT ± (v − vT)(v + vT)/(2u), with v = vT
        // exactly at the target (where (v + vT)/(2u) may overflow for a tiny u).
        let offset = |v: f64, u: f64| {
            let dv = v - vt;
            if dv == 0.0 {
                0.0
            } else {
                dv * ((v + vt) / (2.0 * u))
            }
        };
        let x_on_push = |v: f64| clamp(xt + offset(v, a));
        let x_on_brake = |v: f64| clamp(xt - offset(v, b));
        let unit = (2.0 * a.min(b)).sqrt();
        // How far below the target the push branch must reach: to the path's lowest
        // velocity, and to where it passes the path's largest x.
        let below = (vt - area.v_lo)
            .max((vt * vt + 2.0 * a * (area.x_hi - xt).max(0.0)).sqrt() + vt)
            .max(0.0);
        let above = (area.v_hi - vt)
            .max((vt * vt + 2.0 * b * (xt - area.x_lo).max(0.0)).sqrt() - vt)
            .max(0.0);
        let margin = |span: f64| clamp(if span > 0.0 { span * 1.15 } else { unit });
        let mut v_lo = clamp(vt - margin(below));
        let mut v_hi = clamp(vt + margin(above));
        let limits = problem.limits();
        if let Some(limits) = limits {
            let near = |limit: f64, end: f64| (limit - vt).abs() <= 2.0 * (end - vt).abs();
            if near(limits.v_min(), v_lo) {
                v_lo = limits.v_min();
            }
            if near(limits.v_max(), v_hi) {
                v_hi = limits.v_max();
            }
        }
        let mut arcs = Vec::with_capacity(4);
        let arc = |u: f64, (x_start, v_start): (f64, f64), (x, v): (f64, f64), duration: f64| Arc {
            u,
            t_start: 0.0,
            t_end: clamp(duration),
            start: DoubleState {
                x: x_start,
                v: v_start,
            },
            end: DoubleState { x, v },
        };
        let low = (x_on_push(v_lo), v_lo);
        let high = (x_on_brake(v_hi), v_hi);
        if let Some(limits) = limits {
            let x_span = (area.x_hi - area.x_lo).max(unit);
            if v_lo == limits.v_min() && v_lo < vt {
                let far = clamp(low.0.max(area.x_hi) + 0.15 * x_span);
                arcs.push(arc(0.0, (far, v_lo), low, (low.0 - far) / v_lo));
            }
            if v_hi == limits.v_max() && v_hi > vt {
                let far = clamp(high.0.min(area.x_lo) - 0.15 * x_span);
                arcs.push(arc(0.0, (far, v_hi), high, (high.0 - far) / v_hi));
            }
        }
        arcs.push(arc(a, low, (xt, vt), (vt - v_lo) / a));
        arcs.push(arc(-b, high, (xt, vt), (v_hi - vt) / b));
        for arc in &mut arcs {
            arc.u = match arc.u {
                u if u > 0.0 => problem.u_max(),
                u if u < 0.0 => problem.u_min(),
                _ => 0.0,
            };
        }
        // At the extremes of the f64 range a piece can be out of reach (an intermediate
        // is not a number): it is left out rather than drawn wrong.
        arcs.retain(|arc| {
            [arc.t_end, arc.start.x, arc.start.v, arc.end.x, arc.end.v]
                .iter()
                .all(|value| value.is_finite())
        });
        arcs
    }

    /// [`Solution::switching_curve`] for the general problem: `n` points along the
    /// curve pieces of [`Solution::switching_curve_arcs`], ordered by v ascending (the
    /// coast line at v_min first, from its far end; the one at v_max last).
    fn general_switching_curve(&self, n: usize) -> CurvePoints {
        let n = n.max(2);
        let arcs = self.switching_curve_arcs();
        let mut points = CurvePoints {
            x: Vec::with_capacity(n + 4),
            v: Vec::with_capacity(n + 4),
        };
        // Near the top of the f64 range a point of a long branch can be out of reach
        // (an intermediate of the integration overflows): it is left out.
        let mut push = |x: f64, v: f64| {
            if x.is_finite() && v.is_finite() {
                points.x.push(x);
                points.v.push(v);
            }
        };
        let coast_low = arcs.iter().find(|arc| arc.u == 0.0 && arc.start.v < 0.0);
        let coast_high = arcs.iter().find(|arc| arc.u == 0.0 && arc.start.v > 0.0);
        let push_branch = arcs.iter().find(|arc| arc.u > 0.0);
        let brake_branch = arcs.iter().find(|arc| arc.u < 0.0);
        if let Some(coast) = coast_low {
            push(coast.start.x, coast.start.v);
        }
        // The push branch from its low end up to the target, then the brake branch from
        // the target up to its high end: v ascends along both.
        let half = (n / 2).max(2);
        if let Some(branch) = push_branch {
            for i in 0..half {
                let t = branch.t_end * (i as f64 / half as f64);
                let (x, v) = branch.state_at(t);
                push(x, v);
            }
        }
        if let Some(branch) = brake_branch {
            let rest = (n - half).max(2);
            for i in (0..rest).rev() {
                let t = branch.t_end * (i as f64 / (rest - 1) as f64);
                let (x, v) = branch.state_at(t);
                push(x, v);
            }
        }
        if let Some(coast) = coast_high {
            push(coast.start.x, coast.start.v);
        }
        points
    }
}

/// An axis-aligned box of the phase plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathBox {
    pub x_lo: f64,
    pub x_hi: f64,
    pub v_lo: f64,
    pub v_hi: f64,
}

impl PathBox {
    fn include(&mut self, x: f64, v: f64) {
        self.x_lo = self.x_lo.min(x);
        self.x_hi = self.x_hi.max(x);
        self.v_lo = self.v_lo.min(v);
        self.v_hi = self.v_hi.max(v);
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
            let (x_start, v_start) = (self.start.x * scale, self.start.v * scale);
            let du = u * tau;
            (x_start + tau * (v_start + 0.5 * du), v_start + du)
        } else {
            let tau = self.t_end - t;
            let (x_end, v_end) = (self.end.x * scale, self.end.v * scale);
            let du = u * tau;
            (x_end - tau * (v_end - 0.5 * du), v_end - du)
        }
    }
}
