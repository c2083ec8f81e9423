//! The minimum-fuel schedule: least ∫|u| dt at the duration T.
//!
//! ∫|u| dt is the total variation of v. It is at least |v0|, and more only when the
//! velocity must first overshoot (or undershoot) to cover d in time. The least-fuel
//! velocity profile is flat-topped: one bang from v0 to a coast speed w, a coast, and
//! one bang from w to 0 that ends at T. In the orientation where the time-optimal
//! schedule pushes first (the mirror image x → −x, v → −v, a ↔ b otherwise), with R the
//! time-optimal peak speed, ΔT = T − t_min and c = 2ab/(a + b):
//!
//! ```text
//! push to w = R − e, coast, brake:  e² + c·ΔT·e − c·R·ΔT = 0,
//!     e = 2cRΔT / (cΔT + √(cΔT·(cΔT + 4R))),   coast = ΔT + 2e/c,
//! ```
//!
//! found from the time-optimal schedule by equating the distance and the duration,
//! written so that nothing cancels (e → 0 as T → t_min: the bang-bang schedule). This
//! holds while w ≥ v0. Past that (v0 > 0 and a long T) the fuel is |v0| whatever the
//! schedule does as long as v runs monotonically from v0 to 0, and **the minimum is not
//! unique**. The one returned brakes to w, coasts and brakes at the end, arriving at T:
//! w = (R − v0)(R + v0)/(c·(T − v0/b)), the continuation of the unique branch. A start
//! already on its braking parabola has w = 0: it brakes and then rests.

use super::Piece;
use super::time_optimal::{Frame, Reference};
use crate::control::double::Problem;

/// The minimum-fuel pieces: bang-off-bang, in the orientation where the time-optimal
/// schedule pushes first.
pub(super) fn pieces(
    problem: &Problem,
    reference: &Reference,
    duration: f64,
) -> (&'static str, Vec<Piece>) {
    let Reference {
        frame: Frame { a, b, sign },
        peak,
        push,
        spare,
        ..
    } = *reference;
    let v0 = sign * problem.v0();
    let c = 2.0 * a * (b / (a + b));
    let e = if spare == 0.0 || peak == 0.0 {
        0.0
    } else {
        let cs = c * spare;
        2.0 * cs * peak / (cs + (cs * (cs + 4.0 * peak)).sqrt())
    };
    let w = peak - e;
    // The push lasts (w − v0)/a = p − e/a, written so that a push much weaker than the
    // brake (R − v0 = a·p small beside v0) costs no accuracy.
    let push_time = push - e / a;
    // A start moving away (v0 ≤ 0) always pushes; at extreme magnitudes rounding can make
    // the difference above fall just below zero (found by fuzzing), which is a push of 0.
    let (method, pieces) = if push_time >= 0.0 || v0 <= 0.0 {
        (
            "bang-off-bang in closed form: push, coast, brake (the unique minimum)",
            [
                Piece::constant(a, push_time.max(0.0)),
                Piece::constant(0.0, spare + 2.0 * e / c),
                Piece::constant(-b, w / b),
            ],
        )
    } else {
        // v0 > 0 and the time is long: any monotone v from v0 to 0 costs |v0|.
        // The coast lasts T − v0/b; within rounding of t_min that may round to zero
        // or below, where w is at a border of its range [0, v0].
        // R² − v0² as a·p·(R + v0): R − v0 = a·p without cancellation.
        let (beyond_peak, coast) = (a * push * (peak + v0), duration - v0 / b);
        let w = if beyond_peak == 0.0 {
            0.0
        } else if coast > 0.0 {
            (beyond_peak / (c * coast)).clamp(0.0, v0)
        } else {
            v0
        };
        (
            "bang-off-bang in closed form: brake, coast, brake (one of many minima: any \
             monotone velocity from v0 to 0 costs |v0|)",
            [
                Piece::constant(-b, (v0 - w) / b),
                Piece::constant(0.0, duration - v0 / b),
                Piece::constant(-b, w / b),
            ],
        )
    };
    let mut pieces: Vec<Piece> = pieces.iter().map(|piece| piece.mirrored(sign)).collect();
    pieces.push(Piece::constant(0.0, duration));
    (method, pieces)
}
