//! One second-order axis: ẍ = u with a_min ≤ u ≤ a_max and v_min ≤ v ≤ v_max, from
//! (x0, v0) to (x_target, v_target). Its least time, the spans of time in which it
//! cannot arrive (blocked), and a profile that arrives at any other given time.
//!
//! # Arriving at a given time T
//!
//! Write a = a_max, b = −a_min. For a cruise velocity w, let τ(p → q) be the time of a
//! full-effort velocity change ((q − p)/a up, (p − q)/b down) and δ(p → q) = (p + q)/2 ·
//! τ(p → q) its distance. The profile "change v0 → w at full effort, cruise at w, change
//! w → v_target at full effort" lasts T when the cruise lasts
//! t2(w) = T − τ(v0 → w) − τ(w → v_target) ≥ 0, and ends at
//!
//! ```text
//! X(w) = x0 + δ(v0 → w) + δ(w → v_target) + w·t2(w),      dX/dw = t2(w) ≥ 0.
//! ```
//!
//! The cruise velocities with t2 ≥ 0 inside the limits form an interval [w_lo, w_hi]
//! (t2 is concave in w), and X is nondecreasing on it: the positions reachable at T with
//! velocity v_target are exactly [X(w_lo), X(w_hi)] (the extremes are the profiles that
//! push, or brake, as long as they can). So T is feasible when it is at least
//! τ(v0 → v_target) and x_target lies in that interval, and then the profile is the w
//! with X(w) = x_target: on each of the three pieces that v0 and v_target cut w's range
//! into, X is a quadratic in w, solved in its cancellation-free form.
//!
//! # The least time and the blocked spans
//!
//! The ends of the feasible set of T are the times at which x_target is an extreme,
//! X(w_lo) or X(w_hi): the profiles with no cruise (t2 = 0, up then down or down then
//! up, each from a quadratic in the peak velocity, two roots each) or with a cruise at a
//! velocity limit. Their durations, sorted, cut T's range into spans that are wholly
//! feasible or wholly not; a test at each span's middle tells which. The first
//! duration is the least time; a span that is not feasible between two of them is
//! blocked: a synchronized move cannot end inside it.

use super::problem::Axis;

/// A span of time in which an axis cannot arrive.
pub type Blocked = (f64, f64);

use super::solution::Pieces;

/// The axis's least time, its blocked spans (ascending), and its fastest profile.
pub(super) fn timing(axis: &Axis) -> (f64, Vec<Blocked>, Pieces) {
    let mut candidates = extremal_profiles(axis);
    candidates.retain(|(t, _)| t.is_finite() && *t >= 0.0);
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    candidates.dedup_by(|a, b| a.0 == b.0);
    let Some(&(t_min, fastest)) = candidates.first() else {
        return (f64::INFINITY, Vec::new(), Pieces::default());
    };
    let mut blocked = Vec::new();
    for pair in candidates.windows(2) {
        let (lo, hi) = (pair[0].0, pair[1].0);
        let mid = lo + 0.5 * (hi - lo);
        if mid > lo && mid < hi && !feasible(axis, mid) {
            match blocked.last_mut() {
                Some((_, end)) if *end == lo => *end = hi,
                _ => blocked.push((lo, hi)),
            }
        }
    }
    (t_min, blocked, fastest)
}

/// The time of a full-effort velocity change from `p` to `q`.
fn tau(axis: &Axis, p: f64, q: f64) -> f64 {
    if q >= p {
        (q - p) / axis.a_max
    } else {
        (p - q) / -axis.a_min
    }
}

/// Its distance.
fn delta(axis: &Axis, p: f64, q: f64) -> f64 {
    0.5 * (p + q) * tau(axis, p, q)
}

/// The control of a full-effort change from `p` to `q`.
fn effort(axis: &Axis, p: f64, q: f64) -> f64 {
    if q >= p { axis.a_max } else { axis.a_min }
}

/// The profiles at which the target is an extreme of what the axis can reach, with their
/// durations: no cruise (a peak w ≥ max(v0, vf) or a trough w ≤ min(v0, vf), from a
/// quadratic in w², two roots each), or a cruise at a velocity limit.
///
/// With a peak, w² = (2ab·d + b·v0² + a·vf²)/(a + b), so w² − v0² = a·(2b·d + vf² − v0²)/(a + b)
/// and w² − vf² = b·(2a·d + v0² − vf²)/(a + b): the ramps (w − v0)/a and (w − vf)/b are
/// taken as these over a·(w + v0) and b·(w + vf) where that sum has no cancellation (the
/// start or target moving the way of the peak), since w − v0 itself cancels when v0 is
/// near the peak, and dividing it by a small bound would multiply its error. A trough is
/// the mirror image.
fn extremal_profiles(axis: &Axis) -> Vec<(f64, Pieces)> {
    let (a, b) = (axis.a_max, -axis.a_min);
    let (v0, vf) = (axis.v0, axis.v_target);
    let d = axis.x_target - axis.x0;
    let (hi, lo) = (v0.max(vf), v0.min(vf));
    let mut out = Vec::with_capacity(6);
    // (2b·d + vf² − v0²) and (2a·d + v0² − vf²), over (a + b), the difference of squares
    // as a product so that a small 2b·d is not lost beside two large squares.
    let squares = (vf - v0) * (vf + v0);
    let first = (2.0 * b * d + squares) / (a + b);
    let second = (2.0 * a * d - squares) / (a + b);
    // w² = v0² + a·first (a peak) and v0² − b·second (a trough).
    let up_down = v0 * v0 + a * first;
    let down_up = v0 * v0 - b * second;
    let ramp = |w: f64, v: f64, difference_of_squares: f64, bound: f64| {
        if v * w > 0.0 {
            difference_of_squares / (w + v)
        } else {
            (w - v).abs() / bound
        }
    };
    for (square, peak) in [(up_down, true), (down_up, false)] {
        if square < 0.0 {
            continue;
        }
        for w in [square.sqrt(), -square.sqrt()] {
            let (inside, t1, t3) = if peak {
                (
                    w >= hi && w <= axis.v_max,
                    ramp(w, v0, first, a),
                    ramp(w, vf, second, b),
                )
            } else {
                // Mirrored: v0² − w² = b·(2a·d + v0² − vf²)/(a + b), vf² − w² = a·(…)/(a + b).
                (
                    w <= lo && w >= axis.v_min,
                    ramp(w, v0, second, b),
                    ramp(w, vf, first, a),
                )
            };
            if inside {
                // Up then down through a peak, down then up through a trough (w may round
                // to v0 or vf, so the efforts come from the profile, not from w).
                let (up, down) = (axis.a_max, axis.a_min);
                let efforts = if peak { (up, down) } else { (down, up) };
                let pieces = [(efforts.0, t1), (efforts.1, t3)];
                out.push((t1 + t3, pieces.into_iter().filter(|p| p.1 > 0.0).collect()));
            }
        }
    }
    for w in [axis.v_max, axis.v_min] {
        if !w.is_finite() || w == 0.0 {
            continue;
        }
        let (t1, t3) = (tau(axis, v0, w), tau(axis, w, vf));
        let cruise = (d - delta(axis, v0, w) - delta(axis, w, vf)) / w;
        if cruise >= 0.0 && (w >= hi || w <= lo) {
            let pieces = [
                (effort(axis, v0, w), t1),
                (0.0, cruise),
                (effort(axis, w, vf), t3),
            ];
            out.push((
                t1 + t3 + cruise,
                pieces.into_iter().filter(|p| p.1 > 0.0).collect(),
            ));
        }
    }
    out
}

/// The cruise velocities whose profile lasts at most `t` (empty when `t` is shorter
/// than the direct velocity change).
fn cruise_range(axis: &Axis, t: f64) -> Option<(f64, f64)> {
    let (a, b) = (axis.a_max, -axis.a_min);
    let (v0, vf) = (axis.v0, axis.v_target);
    if t < tau(axis, v0, vf) {
        return None;
    }
    let w_hi = ((a * b * t + b * v0 + a * vf) / (a + b)).min(axis.v_max);
    let w_lo = ((a * v0 + b * vf - a * b * t) / (a + b)).max(axis.v_min);
    Some((w_lo.min(v0.min(vf)), w_hi.max(v0.max(vf))))
}

/// Where the profile through cruise velocity `w` ends when it lasts `t`.
fn reach(axis: &Axis, w: f64, t: f64) -> f64 {
    let (v0, vf) = (axis.v0, axis.v_target);
    let cruise = (t - tau(axis, v0, w) - tau(axis, w, vf)).max(0.0);
    axis.x0 + delta(axis, v0, w) + delta(axis, w, vf) + w * cruise
}

/// Whether the axis can arrive at exactly `t`.
pub(super) fn feasible(axis: &Axis, t: f64) -> bool {
    let Some((w_lo, w_hi)) = cruise_range(axis, t) else {
        return false;
    };
    let target = axis.x_target;
    let slack = 4.0 * f64::EPSILON * (axis.x0.abs() + target.abs() + (w_hi.abs() + w_lo.abs()) * t);
    reach(axis, w_lo, t) <= target + slack && target - slack <= reach(axis, w_hi, t)
}

/// The profile that arrives at exactly `t` (feasible, checked by the caller): its
/// (acceleration, duration) pieces.
pub(super) fn profile(axis: &Axis, t: f64) -> Pieces {
    let (v0, vf) = (axis.v0, axis.v_target);
    let Some((w_lo, w_hi)) = cruise_range(axis, t) else {
        return Pieces::default();
    };
    let w = cruise_velocity(axis, t, w_lo, w_hi);
    let (alpha1, alpha3) = (effort(axis, v0, w), effort(axis, w, vf));
    let (t1, t3) = ramps(axis, t, w, alpha1, alpha3);
    let t2 = (t - t1 - t3).max(0.0);
    [(alpha1, t1), (0.0, t2), (alpha3, t3)]
        .into_iter()
        .filter(|&(_, duration)| duration > 0.0)
        .collect()
}

/// The two ramps' durations, the cruise velocity near `w` solved again as u = w − c from
/// the nearer c of v0 and v_target, so that the short ramp is u over its bound with u
/// accurate to itself (w − c would cancel, and a small bound multiply the error). In u,
/// X − x_target = r + L·u + c₂·u² with c₂ = (1/α3 − 1/α1)/2 and, for c = v0,
/// r = x0 − x_target + T·v0 + (v0 − vf)²/(2α3), L = T + (v0 − vf)/α3; for c = vf,
/// r = x0 − x_target + T·vf − (v0 − vf)²/(2α1), L = T + (v0 − vf)/α1. The root is the one
/// where X increases (L + 2c₂·u = t2 ≥ 0).
fn ramps(axis: &Axis, t: f64, w: f64, alpha1: f64, alpha3: f64) -> (f64, f64) {
    let (v0, vf) = (axis.v0, axis.v_target);
    let dv = v0 - vf;
    let from_start = (w - v0).abs() <= (w - vf).abs();
    let gap = axis.x0 - axis.x_target;
    let (r, l) = if from_start {
        (gap + t * v0 + dv * dv / (2.0 * alpha3), t + dv / alpha3)
    } else {
        (gap + t * vf - dv * dv / (2.0 * alpha1), t + dv / alpha1)
    };
    let c2 = 0.5 * (1.0 / alpha3 - 1.0 / alpha1);
    let disc = l.mul_add(l, -4.0 * c2 * r).max(0.0).sqrt();
    let u = if c2 == 0.0 {
        -r / l
    } else if l >= 0.0 {
        -2.0 * r / (l + disc)
    } else {
        (disc - l) / (2.0 * c2)
    };
    let u = if u.is_finite() {
        u
    } else if from_start {
        w - v0
    } else {
        w - vf
    };
    let (t1, t3) = if from_start {
        (u / alpha1, (-dv - u) / alpha3)
    } else {
        ((u - dv) / alpha1, -u / alpha3)
    };
    (t1.max(0.0), t3.max(0.0))
}

/// The cruise velocity w in [w_lo, w_hi] with X(w) = x_target: the piece of w's range
/// that holds it (cut at v0 and v_target), then its quadratic.
fn cruise_velocity(axis: &Axis, t: f64, w_lo: f64, w_hi: f64) -> f64 {
    let target = axis.x_target;
    let mut cuts = [
        w_lo,
        axis.v0.clamp(w_lo, w_hi),
        axis.v_target.clamp(w_lo, w_hi),
        w_hi,
    ];
    cuts.sort_by(f64::total_cmp);
    for piece in cuts.windows(2) {
        let (lo, hi) = (piece[0], piece[1]);
        if reach(axis, hi, t) >= target || hi == w_hi {
            return piece_root(axis, t, lo, hi).clamp(lo, hi);
        }
    }
    w_hi
}

/// On one piece of w's range the accelerations are fixed: α1 from v0 to w, α3 from w to
/// v_target, and X(w) = c0 + c1·w + c2·w². Its root where X increases (t2 ≥ 0).
fn piece_root(axis: &Axis, t: f64, lo: f64, hi: f64) -> f64 {
    let (v0, vf) = (axis.v0, axis.v_target);
    let mid = lo + 0.5 * (hi - lo);
    let alpha1 = if mid >= v0 { axis.a_max } else { axis.a_min };
    let alpha3 = if vf >= mid { axis.a_max } else { axis.a_min };
    let c2 = 0.5 * (1.0 / alpha3 - 1.0 / alpha1);
    let c1 = t + v0 / alpha1 - vf / alpha3;
    let c0 = axis.x0 - axis.x_target - 0.5 * v0 * v0 / alpha1 + 0.5 * vf * vf / alpha3;
    if c2 == 0.0 {
        return if c1 == 0.0 { mid } else { -c0 / c1 };
    }
    let disc = (c1 * c1 - 4.0 * c2 * c0).max(0.0).sqrt();
    if c1 > 0.0 {
        -2.0 * c0 / (c1 + disc)
    } else {
        (disc - c1) / (2.0 * c2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(x0: f64, v0: f64, xf: f64, vf: f64, v_max: f64) -> Axis {
        Axis {
            x0,
            v0,
            x_target: xf,
            v_target: vf,
            v_max,
            v_min: -v_max,
            a_max: 2.0,
            a_min: -1.0,
            j_max: f64::INFINITY,
        }
    }

    /// Integrates the pieces exactly (constant acceleration).
    fn end(axis: &Axis, pieces: &Pieces) -> (f64, f64, f64) {
        pieces
            .iter()
            .fold((axis.x0, axis.v0, 0.0), |(x, v, t), &(u, d)| {
                (x + v * d + 0.5 * u * d * d, v + u * d, t + d)
            })
    }

    #[test]
    fn every_feasible_time_is_reached_and_the_least_matches_the_double_integrator() {
        let cases = [
            axis(0.0, 0.0, 3.0, 0.0, 1.0),
            axis(1.0, 0.5, -1.0, 0.0, 1.0),
            axis(0.0, 2.0, 0.5, 0.0, f64::INFINITY),
            axis(0.0, -1.5, 0.0, -1.0, 2.0),
            axis(0.0, 1.0, 3.0, 1.0, 1.5),
        ];
        for axis in cases {
            let (t_min, blocked, _) = timing(&axis);
            use crate::control::double::{ControlBounds, PhaseState, Problem, VelocityLimits};
            let limits = axis
                .v_max
                .is_finite()
                .then(|| VelocityLimits::new(axis.v_min, axis.v_max).expect("limits"));
            let problem = Problem::general(
                PhaseState::start(axis.x0, axis.v0).expect("start"),
                PhaseState::target(axis.x_target, axis.v_target).expect("target"),
                ControlBounds::new(axis.a_min, axis.a_max).expect("bounds"),
                limits,
            );
            let solution = crate::control::double::solve(&problem.expect("a valid problem"));
            let least = crate::control::Arcs::t_final(&solution.expect("solved"));
            assert!(
                (t_min - least).abs() <= 1e-12 * least.max(1.0),
                "{axis:?}: {t_min} vs {least}"
            );
            for t in [t_min, t_min * 1.3, t_min * 2.0 + 1.0] {
                if blocked.iter().any(|&(lo, hi)| t > lo && t < hi) {
                    continue;
                }
                let (x, v, total) = end(&axis, &profile(&axis, t));
                assert!(
                    (total - t).abs() <= 1e-12 * t,
                    "{axis:?} at {t}: lasts {total}"
                );
                assert!(
                    (x - axis.x_target).abs() <= 1e-12 * (1.0 + x.abs()),
                    "{axis:?} at {t}: x {x}"
                );
                assert!(
                    (v - axis.v_target).abs() <= 1e-12 * (1.0 + v.abs()),
                    "{axis:?} at {t}: v {v}"
                );
            }
        }
    }

    #[test]
    fn a_start_and_target_moving_backward_block_the_times_between_the_two_peaks() {
        // a = b = 1, v0 = v_target = −2, the target 1 behind: with a peak w = T/2 − 2 the
        // farthest reach is T²/4 − 2T, with a trough w = −2 − T/2 the nearest is
        // −2T − T²/4. The target is reachable from √20 − 4, until the farthest reach
        // passes it at 4 − √12, and again once it comes back at 4 + √12.
        let axis = Axis {
            a_max: 1.0,
            a_min: -1.0,
            ..axis(0.0, -2.0, -1.0, -2.0, f64::INFINITY)
        };
        let (t_min, blocked, _) = timing(&axis);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs();
        assert!(close(t_min, 20f64.sqrt() - 4.0), "{t_min}");
        assert_eq!(blocked.len(), 1, "{blocked:?}");
        assert!(close(blocked[0].0, 4.0 - 12f64.sqrt()), "{blocked:?}");
        assert!(close(blocked[0].1, 4.0 + 12f64.sqrt()), "{blocked:?}");
        assert!(feasible(&axis, 0.5 * (t_min + blocked[0].0)));
        assert!(!feasible(&axis, 1.0));
        assert!(feasible(&axis, 8.0));
    }
}
