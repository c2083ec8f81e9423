//! The general problem: any target, asymmetric bounds, optional velocity limits.
//!
//! # The math
//!
//! ẍ = u with −b ≤ u ≤ a (a = u_max > 0, b = −u_min > 0), optionally
//! v_min ≤ v ≤ v_max, from (x0, v0) to (xT, vT) in minimum time. Under a constant
//! control u a state moves on the parabola v² − v_s² = 2u·(x − x_s). The states that
//! reach the target under one control form the **switching curve through the target**:
//!
//! ```text
//! x = Γ(v) = xT − (v² − vT²)/(2b)   for v ≥ vT   (braking into the target, u = −b)
//! x = Γ(v) = xT + (v² − vT²)/(2a)   for v ≤ vT   (pushing into the target, u = +a)
//! ```
//!
//! With D_b = x0 − xT + (v0² − vT²)/(2b) and D_a = x0 − xT − (v0² − vT²)/(2a) (the
//! start's offset from each half-parabola, extended), σ = x0 − Γ(v0) is D_b when
//! v0 ≥ vT and D_a when v0 < vT. Below the curve (σ < 0) the optimal control pushes
//! with +a, then brakes with −b; above it (σ > 0) the mirror image; on it (σ = 0) one
//! arc. With c = 2ab/(a + b), the push-first switch happens at the peak speed R, where
//!
//! ```text
//! R² = v0² − c·D_b = vT² − c·D_a,
//! t_push  = (R − v0)/a = −c·D_b / ((R + v0)·a),
//! t_brake = (R − vT)/b = −c·D_a / ((R + vT)·b),
//! x_switch = xT − (R² − vT²)/(2b) = xT + c·D_a/(2b).
//! ```
//!
//! The second form of each duration is the one used when v0 > 0 (resp. vT > 0), where the
//! first cancels. A state above the curve is solved as the mirror image (x → −x,
//! v → −v, a ↔ b, v_min ↔ −v_max) of one below it.
//!
//! **Velocity limits.** If R > v_max the push stops at v_max, the state coasts (u = 0)
//! at v_max, and brakes onto the target from the point where the braking half-parabola
//! crosses v_max: bang-coast-bang. The coast lasts (R² − v_max²)/(c·v_max), which is
//! the distance the unconstrained profile would have gained above v_max, covered at
//! v_max. A start velocity outside [v_min, v_max] is first **braked at full effort back
//! to the limit** (u = −b down to v_max, or +a up to v_min), and the optimal profile is
//! then solved from there. This is Ruckig's convention: it is the fastest way back into
//! the admissible set, though not a minimum-time solution of a problem that would let
//! the start stay outside. The target velocity must be within the limits (the
//! [`Problem`] checks it).
//!
//! # Numerics
//!
//! The problem is rescaled by powers of two (exactly) so that the larger bound is ≈ 1
//! and the largest of |x0|, |xT| and the braking distances v²/(2·min(a, b)) is ≈ 1.
//! Every cancellation of the general problem sits in D_a and D_b: σ near zero (a start
//! near the curve), D_a near zero (a target near the start's braking parabola). They
//! are formed as 2b·D_b = 2b·x0 − 2b·xT + v0² − vT² (and 2a·D_a = 2a·x0 − 2a·xT − v0² + vT²)
//! from error-free products (fused multiply-add gives each product's rounding error
//! exactly) summed with a compensated sum, so each is accurate to about a rounding unit
//! of itself. Everything else is written so that no two terms of opposite sign meet:
//! R² = v0² − c·D_b when v0 ≥ vT (D_b = σ < 0) and vT² − c·D_a otherwise, the durations
//! in the second form above when v0 > 0 (resp. vT > 0), R² − v0² = −c·D_b and
//! R² − vT² = −c·D_a exactly in algebra. A wrong case decision costs √|σ error|, which
//! at that accuracy is a rounding unit of t_final. The braking arc's end is carried as
//! a double-double (`Dd`, a private pair of f64) into the sums, so braking costs no accuracy. The last arc
//! ends exactly at the target, the braking arc exactly at the limit.
//!
//! # Degenerate cases
//!
//! * **The target equals the start** (exactly): no arcs, t_final = 0, profile `rest`.
//! * **A start on the curve** (σ = 0 in double-double): one arc straight into the
//!   target. A start within rounding of the curve gets its tiny switch (see the classic
//!   solver's note: snapping it onto the curve would not be exact).
//! * **A peak exactly at the limit** (R² = v_max²): no coast; the peak speed is clamped to
//!   v_max, so no rounding takes it past the limit.
//! * **A coast of zero length**, a push of zero length (a start at v_max below the
//!   curve), a brake of zero length (a target at v_max): an arc whose duration is
//!   exactly zero is left out. An arc whose duration is positive but below a rounding
//!   unit of its start time is kept: its state change is real.
//! * **A start already braked onto the target** (v0 > v_max with the target on the
//!   braking parabola at v_max): the braking arc alone, profile `brake_then_rest`.
//! * **Tiny and huge magnitudes**: handled by the rescaling. Bounds whose ratio is beyond
//!   about 1e150 can make an intermediate overflow; that is reported as
//!   [`SolveError::Overflow`], never as an infinity or a NaN.

use super::problem::Problem;
use super::solution::{EMPTY_ARC, MAX_ARCS, Solution, SolveError, check_finite};
use super::trajectory::{Arc, DoubleState};
use crate::control::numeric::dd::Dd;
use crate::control::numeric::units::Units;

/// A piece in scaled units: the control in original units (it is one of u_max, u_min,
/// 0 exactly), the scaled control, the duration, and the end state (scaled, in the
/// problem's orientation).
#[derive(Debug, Clone, Copy)]
struct Piece {
    u: f64,
    u_scaled: f64,
    duration: f64,
    x_end: f64,
    v_end: f64,
}

/// Up to [`MAX_ARCS`] pieces.
#[derive(Debug, Default)]
struct Pieces {
    items: [Option<Piece>; MAX_ARCS],
    len: usize,
    /// A duration or end state that is not a finite number (an intermediate overflowed
    /// at the extremes of the `f64` range).
    overflowed: bool,
}

/// Where the solver puts the pieces it finds: kept ([`Pieces`], for the arcs) or only
/// their durations summed ([`Duration`], for the time alone), by the same rule.
trait Sink {
    fn push(&mut self, piece: Piece);
}

/// A piece is kept unless its duration is exactly zero (or, by rounding, negative); one
/// that is not a finite number marks the answer as overflowed.
#[inline]
fn admit(piece: &Piece, overflowed: &mut bool) -> bool {
    if !(piece.duration.is_finite() && piece.x_end.is_finite() && piece.v_end.is_finite()) {
        *overflowed = true;
        false
    } else {
        piece.duration > 0.0
    }
}

impl Sink for Pieces {
    fn push(&mut self, piece: Piece) {
        if admit(&piece, &mut self.overflowed) && self.len < MAX_ARCS {
            self.items[self.len] = Some(piece);
            self.len += 1;
        }
    }
}

/// The pieces' durations summed in order, as [`arcs_from_pieces`] sums them.
#[derive(Debug, Default)]
struct Duration {
    total: f64,
    overflowed: bool,
}

impl Sink for Duration {
    #[inline]
    fn push(&mut self, piece: Piece) {
        if admit(&piece, &mut self.overflowed) {
            self.total += piece.duration;
        }
    }
}

impl Pieces {
    fn iter(&self) -> impl Iterator<Item = Piece> + '_ {
        self.items[..self.len].iter().flatten().copied()
    }
}

/// The scaled problem, in the orientation being solved.
#[derive(Debug, Clone, Copy)]
struct Oriented {
    xt: f64,
    vt: f64,
    /// Push magnitude (scaled) and its control in original units.
    a: f64,
    u_push: f64,
    /// Brake magnitude (scaled) and its control in original units.
    b: f64,
    u_brake: f64,
    /// The limit in the push direction (scaled), if any.
    v_limit: Option<f64>,
    /// +1, or −1 when this is the mirror image of the problem.
    sign: f64,
}

/// a·b as an unevaluated sum (p, e), exactly.
#[inline]
fn product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// The sum of `parts`, as if added in twice the precision (Ogita, Rump and Oishi's
/// Sum2): each addition's rounding error is recovered exactly and added back at the end.
#[inline]
fn compensated_sum(parts: &[f64]) -> f64 {
    let mut sum = 0.0;
    let mut error = 0.0;
    for &part in parts {
        let next = sum + part;
        let back = next - sum;
        error += (sum - (next - back)) + (part - back);
        sum = next;
    }
    sum + error
}

/// (D_a, D_b) for the start (x, v) — x a double-double, the braking arc's end — and
/// the target (xt, vt): 2b·D_b = 2b·(x − xt) + v² − vt², 2a·D_a = 2a·(x − xt) − v² + vt²,
/// from exact products by a compensated sum.
#[inline]
fn offsets(x: Dd, v: f64, xt: f64, vt: f64, a: f64, b: f64) -> (f64, f64) {
    let (v2, v2e) = product(v, v);
    let (t2, t2e) = product(vt, vt);
    let side = |u2: f64, sign: f64| {
        let (px, pxe) = product(u2, x.hi);
        let (pt, pte) = product(u2, xt);
        compensated_sum(&[
            px,
            -pt,
            sign * v2,
            -sign * t2,
            pxe,
            -pte,
            u2 * x.lo,
            sign * v2e,
            -sign * t2e,
        ]) / u2
    };
    (side(2.0 * a, -1.0), side(2.0 * b, 1.0))
}

/// The units the general solver works in for `problem` (see [`Units::for_general`]).
pub(crate) fn general_units(problem: &Problem) -> Units {
    let (start, target) = (problem.start(), problem.target());
    Units::for_general(
        problem.u_max(),
        -problem.u_min(),
        (start.x(), start.v()),
        (target.x(), target.v()),
    )
}

pub(crate) fn solve_general(problem: &Problem) -> Result<Solution, SolveError> {
    if problem.start() == problem.target() {
        return Ok(Solution::from_arcs(*problem, &[]));
    }
    let units = general_units(problem);
    let scaled = Scaled::new(problem, units);
    let mut pieces = Pieces::default();
    let start = problem.start();
    plan(
        &scaled,
        units.to_x(start.x()),
        units.to_v(start.v()),
        &mut pieces,
    )?;
    arcs_from_pieces(problem, &units, &pieces)
}

/// The problem's target, bounds and limits in the units of one [`Units`]: what the
/// solver needs besides the start. Every formula of the solver is homogeneous in the
/// units (each term of a sum, each side of a comparison, scales by the same power of
/// two), so the same start in any units whose values neither overflow nor underflow
/// gives the same pieces bit for bit: the field solves all its nodes in one set.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Scaled {
    units: Units,
    a: f64,
    b: f64,
    xt: f64,
    vt: f64,
    limits: Option<(f64, f64)>,
    u_max: f64,
    u_min: f64,
}

impl Scaled {
    pub(crate) fn new(problem: &Problem, units: Units) -> Scaled {
        let target = problem.target();
        Scaled {
            units,
            a: units.to_u(problem.u_max()),
            b: units.to_u(-problem.u_min()),
            xt: units.to_x(target.x()),
            vt: units.to_v(target.v()),
            limits: problem
                .limits()
                .map(|l| (units.to_v(l.v_min()), units.to_v(l.v_max()))),
            u_max: problem.u_max(),
            u_min: problem.u_min(),
        }
    }

    /// The minimum time from the start (x, v), given in these units: the pieces'
    /// durations summed in the order [`solve_general`] sums them and scaled back the
    /// same way, so it equals that solution's t_final bit for bit.
    #[inline]
    pub(crate) fn time_to_go(&self, x: f64, v: f64) -> Result<f64, SolveError> {
        if x == self.xt && v == self.vt {
            return Ok(0.0);
        }
        let mut duration = Duration::default();
        plan(self, x, v, &mut duration)?;
        if duration.overflowed {
            return Err(SolveError::Overflow {
                quantity: "an intermediate of the solution",
            });
        }
        let t_final = self.units.restore_t(duration.total);
        check_finite(t_final, "t_final")?;
        Ok(t_final)
    }
}

/// The minimum time alone, without building the arcs (see [`Scaled::time_to_go`]).
pub(crate) fn time_to_go_general(problem: &Problem) -> Result<f64, SolveError> {
    let units = general_units(problem);
    let start = problem.start();
    Scaled::new(problem, units).time_to_go(units.to_x(start.x()), units.to_v(start.v()))
}

/// The optimal pieces, in scaled units, from the start (x0, v0) (in the same units),
/// into `pieces`.
#[inline]
fn plan(s: &Scaled, x0: f64, v0: f64, pieces: &mut impl Sink) -> Result<(), SolveError> {
    let (u_max, u_min) = (s.u_max, s.u_min);
    let (a, b, xt, vt) = (s.a, s.b, s.xt, s.vt);
    let scaled_limits = s.limits;
    let mut x = Dd::from(x0);
    let mut v = v0;

    // Back into the limits at full effort first (Ruckig's convention).
    if let Some((v_min, v_max)) = scaled_limits {
        let limit = if v > v_max {
            Some((v_max, -b, u_min))
        } else if v < v_min {
            Some((v_min, a, u_max))
        } else {
            None
        };
        if let Some((limit, u_scaled, u)) = limit {
            // v² − v0² = 2u·(x − x0), and the duration is (v − v0)/u, both ≥ 0 here.
            let dv = Dd::diff(limit, v);
            x = x + dv * Dd::sum(limit, v) / (2.0 * u_scaled);
            pieces.push(Piece {
                u,
                u_scaled,
                duration: (dv / u_scaled).value(),
                x_end: x.value(),
                v_end: limit,
            });
            v = limit;
        }
    }

    if !(x.hi == xt && x.lo == 0.0 && v == vt) {
        let (d_a, d_b) = offsets(x, v, xt, vt, a, b);
        let sigma = if v >= vt { d_b } else { d_a };
        if !sigma.is_finite() {
            return Err(SolveError::Overflow { quantity: "σ" });
        }
        if sigma == 0.0 {
            let (u_scaled, u) = if v > vt { (-b, u_min) } else { (a, u_max) };
            pieces.push(Piece {
                u,
                u_scaled,
                duration: (vt - v) / u_scaled,
                x_end: xt,
                v_end: vt,
            });
        } else if sigma < 0.0 {
            let below = Oriented {
                xt,
                vt,
                a,
                u_push: u_max,
                b,
                u_brake: u_min,
                v_limit: scaled_limits.map(|(_, v_max)| v_max),
                sign: 1.0,
            };
            push_first(&below, x.value(), v, (d_a, d_b), pieces);
        } else {
            // The mirror image: x → −x, v → −v, a ↔ b, so D_a → −D_b and D_b → −D_a.
            let above = Oriented {
                xt: -xt,
                vt: -vt,
                a: b,
                u_push: u_min,
                b: a,
                u_brake: u_max,
                v_limit: scaled_limits.map(|(v_min, _)| -v_min),
                sign: -1.0,
            };
            push_first(&above, -x.value(), -v, (-d_b, -d_a), pieces);
        }
    }
    Ok(())
}

/// The optimal pieces from a start (x, v) below the curve (σ < 0) in the orientation
/// `o`, with that orientation's (D_a, D_b), appended to `pieces` with their end states
/// turned back to the problem's orientation.
#[inline]
fn push_first(o: &Oriented, x: f64, v: f64, (d_a, d_b): (f64, f64), pieces: &mut impl Sink) {
    let (a, b, xt, vt) = (o.a, o.b, o.xt, o.vt);
    let c = 2.0 * a * (b / (a + b));
    // R² as a sum of non-negative terms (σ < 0 is D_b when v ≥ vT, D_a otherwise); the
    // peak R is at least max(v0, vT, 0), which rounding may not undo.
    let floor = v.max(vt).max(0.0);
    let peak_squared = if v >= vt {
        v.mul_add(v, -c * d_b)
    } else {
        vt.mul_add(vt, -c * d_a)
    }
    .max(floor * floor);
    let sign = o.sign;

    if let Some(v_limit) = o.v_limit
        && peak_squared > v_limit * v_limit
    {
        // Bang-coast-bang: push to the limit, coast, brake onto the target. The coast
        // covers (R² − v_limit²)/c at v_limit, with R² − v_limit² written from the same
        // side as R² (v0² − v_limit² is exact where it cancels, by Sterbenz's lemma), so
        // a coast that is the whole path (a start and target at the limit) is exact.
        let coast = if v >= vt {
            (v - v_limit).mul_add(v + v_limit, -c * d_b)
        } else {
            (vt - v_limit).mul_add(vt + v_limit, -c * d_a)
        };
        let x_reach = x + (v_limit - v) * ((v_limit + v) / (2.0 * a));
        let x_leave = xt - (v_limit - vt) * ((v_limit + vt) / (2.0 * b));
        pieces.push(Piece {
            u: o.u_push,
            u_scaled: sign * a,
            duration: (v_limit - v) / a,
            x_end: sign * x_reach,
            v_end: sign * v_limit,
        });
        pieces.push(Piece {
            u: 0.0,
            u_scaled: 0.0,
            duration: coast / (c * v_limit),
            x_end: sign * x_leave,
            v_end: sign * v_limit,
        });
        pieces.push(Piece {
            u: o.u_brake,
            u_scaled: -sign * b,
            duration: (v_limit - vt) / b,
            x_end: sign * xt,
            v_end: sign * vt,
        });
        return;
    }

    let mut peak = peak_squared.sqrt();
    if let Some(v_limit) = o.v_limit {
        // R² ≤ v_limit² here; the root may not round past the limit.
        peak = peak.min(v_limit);
    }
    // R² − v0² = −c·D_b and R² − vT² = −c·D_a, with no cancellation.
    let push = if v > 0.0 {
        -c * d_b / ((peak + v) * a)
    } else {
        (peak - v) / a
    };
    let brake = if vt > 0.0 {
        -c * d_a / ((peak + vt) * b)
    } else {
        (peak - vt) / b
    };
    let x_switch = xt + c * d_a / (2.0 * b);
    pieces.push(Piece {
        u: o.u_push,
        u_scaled: sign * a,
        duration: push,
        x_end: sign * x_switch,
        v_end: sign * peak,
    });
    pieces.push(Piece {
        u: o.u_brake,
        u_scaled: -sign * b,
        duration: brake,
        x_end: sign * xt,
        v_end: sign * vt,
    });
}

/// The arcs in the problem's units: each value scaled back, the last arc ending
/// exactly at the target and the braking arc exactly at its limit. Fails when any
/// value, or the farthest point of an arc that turns, is beyond the `f64` range.
fn arcs_from_pieces(
    problem: &Problem,
    units: &Units,
    pieces: &Pieces,
) -> Result<Solution, SolveError> {
    if pieces.overflowed {
        return Err(SolveError::Overflow {
            quantity: "an intermediate of the solution",
        });
    }
    let target = problem.target();
    let mut arcs = [EMPTY_ARC; MAX_ARCS];
    let mut t = 0.0;
    let mut t_start = 0.0;
    let (mut x_start, mut v_start) = (problem.x0(), problem.v0());
    let (mut x_scaled, mut v_scaled) = (units.to_x(x_start), units.to_v(v_start));
    for (index, piece) in pieces.iter().enumerate() {
        t += piece.duration;
        let t_end = units.restore_t(t);
        let last = index + 1 == pieces.len;
        let (x_end, v_end) = if last {
            (target.x(), target.v())
        } else {
            (units.restore_x(piece.x_end), units.restore_v(piece.v_end))
        };
        check_finite(t_end, "t_final")?;
        check_finite(x_end, "x")?;
        check_finite(v_end, "v")?;
        if piece.u_scaled != 0.0 && v_scaled * piece.v_end < 0.0 {
            // The arc turns (v = 0) at its farthest point: x_s − v_s²/(2u).
            let turn = x_scaled - v_scaled * (v_scaled / (2.0 * piece.u_scaled));
            check_finite(units.restore_x(turn), "x")?;
        }
        arcs[index] = Arc {
            u: piece.u,
            t_start,
            t_end,
            start: DoubleState {
                x: x_start,
                v: v_start,
            },
            end: DoubleState { x: x_end, v: v_end },
        };
        (x_start, v_start, t_start) = (x_end, v_end, t_end);
        (x_scaled, v_scaled) = (piece.x_end, piece.v_end);
    }
    Ok(Solution::from_arcs(*problem, &arcs[..pieces.len]))
}
