//! One third-order axis from rest to rest: x⃛ = j with |j| ≤ j_max, a_min ≤ a ≤ a_max,
//! v_min ≤ v ≤ v_max, from x0 to x_target.
//!
//! Moving forward over d > 0 (backward is the mirror image: a_max ↔ −a_min, v_max ↔
//! −v_min), the fastest move rises to a peak velocity p, cruises there if p is the
//! velocity limit, and comes back to rest. A rise from 0 to p at jerk J under an
//! acceleration limit A lasts
//!
//! ```text
//! τ(p, A) = p/A + A/J  when p·J ≥ A² (the limit is reached and held),
//!           2·√(p/J)   otherwise,
//! ```
//!
//! and, its acceleration being symmetric in time, covers p·τ/2. The rise is limited by
//! a_max and the fall by −a_min, so without a cruise the move covers
//! D(p) = p·(τ(p, a_max) + τ(p, −a_min))/2, which is increasing and convex in p. If
//! D(v_max) ≤ d the peak is v_max and the cruise lasts (d − D(v_max))/v_max; otherwise p
//! is the root of D(p) = d, below the root (d·√J/2)^(2/3) of the move with no
//! acceleration limit (τ(p, A) ≥ 2√(p/J)), found by Newton's method from that upper bound, which for
//! a convex increasing D descends onto the root without overshooting.
//!
//! Every time T ≥ the least time is reached by the same move slowed down: time scaled
//! by k = T/t_min, so each duration is k times longer and each jerk k³ times smaller;
//! the velocities fall by k, the accelerations by k², and no limit is passed. So an axis
//! at rest at both ends has no blocked span.

use super::problem::Axis;

use super::solution::Pieces;

/// The rise from 0 to `p` under jerk `j` and acceleration limit `a`: the jerk phase,
/// the plateau at the limit (0 when not reached), its duration.
fn rise(p: f64, j: f64, a: f64) -> (f64, f64, f64) {
    if p * j >= a * a {
        let tj = a / j;
        let plateau = p / a - tj;
        (tj, plateau, 2.0 * tj + plateau)
    } else {
        let tj = (p / j).sqrt();
        (tj, 0.0, 2.0 * tj)
    }
}

/// The distance covered without cruise through peak `p`, and its derivative in p.
fn distance(p: f64, j: f64, up: f64, down: f64) -> (f64, f64) {
    let slope = |a: f64| {
        if p * j >= a * a {
            1.0 / a
        } else {
            1.0 / (p * j).sqrt()
        }
    };
    let (_, _, t_up) = rise(p, j, up);
    let (_, _, t_down) = rise(p, j, down);
    let d = 0.5 * p * (t_up + t_down);
    (
        d,
        0.5 * (t_up + t_down) + 0.5 * p * (slope(up) + slope(down)),
    )
}

/// The limits of the move forward: jerk, rise acceleration, fall acceleration, velocity,
/// and the move's direction and length.
fn forward(axis: &Axis) -> (f64, f64, f64, f64, f64, f64) {
    let d = axis.x_target - axis.x0;
    if d >= 0.0 {
        (axis.j_max, axis.a_max, -axis.a_min, axis.v_max, 1.0, d)
    } else {
        (axis.j_max, -axis.a_min, axis.a_max, -axis.v_min, -1.0, -d)
    }
}

/// The least-time profile (empty when the axis is already at its target).
pub(super) fn fastest(axis: &Axis) -> Pieces {
    let (j, up, down, v_max, sign, d) = forward(axis);
    if d == 0.0 {
        return Pieces::default();
    }
    let (reach_at_limit, _) = distance(v_max, j, up, down);
    let (peak, cruise) = if v_max.is_finite() && reach_at_limit <= d {
        (v_max, (d - reach_at_limit) / v_max)
    } else {
        (peak(d, j, up, down).min(v_max), 0.0)
    };
    let (tj_up, plateau_up, _) = rise(peak, j, up);
    let (tj_down, plateau_down, _) = rise(peak, j, down);
    let pieces = [
        (j, tj_up),
        (0.0, plateau_up),
        (-j, tj_up),
        (0.0, cruise),
        (-j, tj_down),
        (0.0, plateau_down),
        (j, tj_down),
    ];
    pieces
        .into_iter()
        .filter(|&(_, duration)| duration > 0.0)
        .map(|(jerk, duration)| (if jerk == 0.0 { 0.0 } else { sign * jerk }, duration))
        .collect()
}

/// The peak velocity of a move over `d` with no cruise. Below the velocity at which the
/// first acceleration limit is reached (p = A²/J for the smaller A) neither is, and
/// D(p) = 2·p^(3/2)/√J; above the second's both are, and D is a quadratic in p; between
/// them one is, and D is a quartic in q = √p, increasing and convex for q > 0, solved by
/// Newton's method from the root without acceleration limits, which lies above.
fn peak(d: f64, j: f64, up: f64, down: f64) -> f64 {
    let unlimited = (j.sqrt() * d * 0.5).powf(2.0 / 3.0);
    let (small, large) = if up <= down { (up, down) } else { (down, up) };
    let first = small * small / j;
    let second = large * large / j;
    if d <= distance(first, j, up, down).0 {
        return unlimited;
    }
    if second.is_finite() && d >= distance(second, j, up, down).0 {
        let c2 = 0.5 * (1.0 / up + 1.0 / down);
        let c1 = 0.5 * (up + down) / j;
        return 2.0 * d / (c1 + c1.mul_add(c1, 4.0 * c2 * d).sqrt());
    }
    // D = q⁴/(2A) + q³/√J + q²·A/(2J) with A the smaller limit.
    let (k4, k3, k2) = (0.5 / small, 1.0 / j.sqrt(), 0.5 * small / j);
    let mut q = unlimited.sqrt();
    for _ in 0..64 {
        let f = q * q * (q * (q * k4 + k3) + k2) - d;
        let slope = q * (q * (4.0 * q * k4 + 3.0 * k3) + 2.0 * k2);
        let next = q - f / slope;
        if next >= q || !next.is_finite() {
            break;
        }
        q = next;
    }
    q * q
}

/// The least-time profile `fastest`, lasting `least`, slowed to last exactly `t`.
pub(super) fn slowed(fastest: &Pieces, least: f64, t: f64) -> Pieces {
    if least == 0.0 || t == least {
        return *fastest;
    }
    let k = t / least;
    let jerk_scale = 1.0 / (k * k * k);
    fastest
        .iter()
        .map(|&(jerk, duration)| (jerk * jerk_scale, duration * k))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(d: f64, v_max: f64, a_max: f64, a_min: f64) -> Axis {
        Axis {
            x0: 1.0,
            v0: 0.0,
            x_target: 1.0 + d,
            v_target: 0.0,
            v_max,
            v_min: -v_max,
            a_max,
            a_min,
            j_max: 5.0,
        }
    }

    fn end(axis: &Axis, pieces: &Pieces) -> (f64, f64, f64, f64) {
        pieces
            .iter()
            .fold((axis.x0, 0.0, 0.0, 0.0), |(x, v, a, t), &(j, d)| {
                (
                    x + d * (v + d * (0.5 * a + j * d / 6.0)),
                    v + d * (a + 0.5 * j * d),
                    a + j * d,
                    t + d,
                )
            })
    }

    #[test]
    fn the_symmetric_move_matches_the_jerk_model_and_every_move_ends_at_rest() {
        for (d, v_max, a_max) in [
            (3.0, 1.0, 2.0),
            (-4.0, 10.0, 1.0),
            (0.01, 1.0, 2.0),
            (50.0, 3.0, 0.5),
        ] {
            let axis = axis(d, v_max, a_max, -a_max);
            let problem = crate::control::jerk::Problem::general(
                axis.x0,
                0.0,
                0.0,
                axis.j_max,
                axis.x_target,
                Some(a_max),
                Some(v_max),
            )
            .expect("a valid problem");
            let jerk = crate::control::jerk::solve(&problem).expect("solved");
            let least = crate::control::Arcs::t_final(&jerk);
            let mine: f64 = fastest(&axis).iter().map(|&(_, d)| d).sum();
            assert!(
                (mine - least).abs() <= 1e-13 * least,
                "{d}: {mine} vs the jerk model's {least}"
            );
            for t in [least, 1.7 * least] {
                let pieces = slowed(&fastest(&axis), mine, t);
                let (x, v, a, total) = end(&axis, &pieces);
                assert!((total - t).abs() <= 1e-13 * t, "{d}: {total} vs {t}");
                assert!(
                    (x - axis.x_target).abs() <= 1e-12 * (1.0 + d.abs()),
                    "{d}: x {x}"
                );
                assert!(
                    v.abs() <= 1e-12 * v_max.max(1.0) && a.abs() <= 1e-12 * a_max,
                    "{d}: {v} {a}"
                );
            }
        }
    }
}
