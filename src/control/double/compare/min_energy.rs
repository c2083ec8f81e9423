//! The minimum-energy schedule: least ∫u² dt at the duration T.
//!
//! Pontryagin (or the Lagrangian of the two linear constraints) gives
//! u = clamp(c1 + c2·t, −b, a), and because the problem is convex any such control that
//! meets the terminal conditions is the unique optimum. For a decreasing line there are
//! four patterns, each solved in closed form from the two conditions:
//!
//! ```text
//! none saturated:  u(0) = (6d − 4v0T)/T²,  u(T) = (2v0T − 6d)/T²   (the cubic)
//! both:  a, ramp of width w centred at m, −b:   m = (bT − v0)/(a + b),
//!        w² = 24·(v0T + a(Tm − m²/2) − b(T − m)²/2 − d)/(a + b)
//! start: a until T − h, then linear to u(T):   h = 3(v0T + aT²/2 − d)/(v0 + aT)
//! end:   linear from u(0) to −b at g, then −b:  g = 3(bT²/2 − d)/(bT − v0)
//! ```
//!
//! and an increasing line is the mirror image. Written as they stand these cancel near
//! t_min (the numerators vanish with T − t_min), so the saturated patterns are
//! evaluated in the orientation where the time-optimal schedule pushes first, from its
//! push p, its brake q and the spare time s = T − t_min: with v0 = bq − ap and
//! d = bqp − ap²/2 + bq²/2 every numerator and denominator becomes a sum of positive
//! terms (the ramp's overshoot, for one, is s·(R + c·s/4)). Every pattern is evaluated
//! and the one whose shape is admissible (durations in [0, T], the line within the
//! bounds) is taken; at the borders between patterns two are admissible and agree. So
//! the answer is exact to rounding: there is no iteration. Near t_min the ramp is
//! narrow (w ∝ √s), and at T = t_min exactly the time-optimal schedule is returned.

use super::Piece;
use super::time_optimal::{Frame, Reference};
use crate::control::double::Problem;

/// The minimum-energy pieces: every saturation pattern of u = clamp(c1 + c2·t), and
/// the admissible one (the least violation of admissibility, which is 0 up to rounding
/// for the optimum).
///
/// The saturated patterns are written in the reference frame with the time-optimal
/// push p, brake q and spare time s = T − t_min (so v0 = bq − ap and
/// d = bqp − ap²/2 + bq²/2): each numerator and denominator is then a sum of positive
/// terms, and nothing cancels however close T is to t_min.
pub(super) fn pieces(problem: &Problem, reference: &Reference, duration: f64) -> Vec<Piece> {
    let t = duration;
    let mut best: Option<(f64, Vec<Piece>)> = None;
    let mut consider = |violation: f64, pieces: Vec<Piece>| {
        let violation = if violation.is_nan() {
            f64::INFINITY
        } else {
            violation
        };
        if best.as_ref().is_none_or(|(least, _)| violation < *least) {
            best = Some((violation, pieces));
        }
    };
    let (u_min, u_max) = (problem.u_min(), problem.u_max());
    let span = u_max - u_min;
    let outside = |u: f64, low: f64, high: f64| ((u - high).max(low - u) / span).max(0.0);
    let beyond = |time: f64| ((-time).max(time - t) / t).max(0.0);

    // None saturated: the cubic.
    let d = problem.target().x() - problem.x0();
    let v0 = problem.v0();
    let u_start = (6.0 * d - 4.0 * v0 * t) / (t * t);
    let u_end = (2.0 * v0 * t - 6.0 * d) / (t * t);
    consider(
        outside(u_start, u_min, u_max).max(outside(u_end, u_min, u_max)),
        vec![Piece::linear(u_start, u_end, t)],
    );

    let Reference {
        frame: Frame { a, b, sign },
        push: p,
        brake: q,
        spare: s,
        peak,
        ..
    } = *reference;
    let oriented = |pieces: &[Piece]| pieces.iter().map(|piece| piece.mirrored(sign)).collect();
    let c = 2.0 * a * (b / span);
    // Sums that recur: (v0 + aT) and (bT − v0), positive.
    let push_side = a * q + a * s + b * q;
    let brake_side = a * p + b * p + b * s;

    // Falling line, both ends saturated: a, a ramp of width w centred at m, −b; the
    // step at m overshoots by s·(R + c·s/4), and the ramp takes back (a + b)·w²/24.
    let m = p + b * s / span;
    let w = (24.0 * s * (peak + 0.25 * c * s) / span).sqrt();
    let (rise, fall) = (m - 0.5 * w, m + 0.5 * w);
    consider(
        beyond(rise).max(beyond(fall)),
        oriented(&[
            Piece::constant(a, rise),
            Piece::linear(a, -b, w),
            Piece::constant(-b, t - fall),
        ]),
    );
    // Rising line, both ends saturated: −b, a ramp, a.
    let m = push_side / span;
    let overshoot = (2.0 * a * a * p * q
        + 2.0 * a * a * p * s
        + 4.0 * a * b * p * q
        + 2.0 * a * b * p * s
        + a * b * s * s
        + 2.0 * b * b * p * q)
        / (2.0 * span);
    let w = (24.0 * overshoot / span).sqrt();
    let (rise, fall) = (m - 0.5 * w, m + 0.5 * w);
    consider(
        beyond(rise).max(beyond(fall)),
        oriented(&[
            Piece::constant(-b, rise),
            Piece::linear(-b, a, w),
            Piece::constant(a, t - fall),
        ]),
    );
    // Falling line saturated at the start: a until T − h, then linear to u(T) ≥ −b.
    let h =
        1.5 * (a * q * q + 2.0 * a * q * s + a * s * s + b * q * q + 2.0 * b * q * s) / push_side;
    let u_end = a - 2.0 * push_side / h;
    consider(
        beyond(h).max(outside(u_end, -b, a)),
        oriented(&[Piece::constant(a, t - h), Piece::linear(a, u_end, h)]),
    );
    // Falling line saturated at the end: linear from u(0) ≤ a to −b at g, then −b.
    let g =
        1.5 * (a * p * p + b * p * p + 2.0 * b * p * s + 2.0 * b * q * s + b * s * s) / brake_side;
    let u_start = 2.0 * brake_side / g - b;
    consider(
        beyond(g).max(outside(u_start, -b, a)),
        oriented(&[Piece::linear(u_start, -b, g), Piece::constant(-b, t - g)]),
    );
    // Rising line saturated at the start: −b until T − h, then linear to u(T) ≤ a.
    let h = 1.5
        * (a * p * p
            + 2.0 * a * p * q
            + 2.0 * a * p * s
            + b * p * p
            + 2.0 * b * p * q
            + 2.0 * b * p * s
            + b * s * s)
        / brake_side;
    let u_end = 2.0 * brake_side / h - b;
    consider(
        beyond(h).max(outside(u_end, -b, a)),
        oriented(&[Piece::constant(-b, t - h), Piece::linear(-b, u_end, h)]),
    );
    // Rising line saturated at the end: linear from u(0) ≥ −b to a at g, then a.
    let g = 1.5
        * (2.0 * a * p * q
            + 2.0 * a * p * s
            + a * q * q
            + 2.0 * a * q * s
            + a * s * s
            + 2.0 * b * p * q
            + b * q * q)
        / push_side;
    let u_start = a - 2.0 * push_side / g;
    consider(
        beyond(g).max(outside(u_start, -b, a)),
        oriented(&[Piece::linear(u_start, a, g), Piece::constant(a, t - g)]),
    );

    best.map(|(_, pieces)| pieces)
        .unwrap_or_default()
        .into_iter()
        .map(|piece| {
            Piece::linear(
                piece.u_start.clamp(u_min, u_max),
                piece.u_end.clamp(u_min, u_max),
                piece.duration.clamp(0.0, duration),
            )
        })
        .collect()
}
