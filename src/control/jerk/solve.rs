//! The time-optimal jerk-limited solution.
//!
//! # Jerk only, any start (at most two switches)
//!
//! Pontryagin's principle makes the optimal jerk bang-bang, j = ±J (J = j_max), and the
//! costate of the triple integrator is a quadratic in t, so it changes sign at most
//! twice: the jerk sequence is (s, −s, s) with durations t1, t2, t3 ≥ 0. Work in the
//! units of time that J = 1 gives, relative to the target, and mirrored so that s = +1:
//!
//! ```text
//! α = s·a0/J   β = s·v0/J   γ = s·(x0 − x_target)/J        (seconds, s², s³)
//! q = β − α²/2                  (the velocity where a jerk-(+1) arc through the start has a = 0)
//! c = γ − α·β + α³/3
//! ```
//!
//! Let A be the acceleration (in these units) at the first switch. The last arc ends at
//! rest, so it starts at a = −t3, v = t3²/2; along the middle arc (jerk −1) v + a²/2 is
//! constant, and along the first (jerk +1) v − a²/2 is; hence
//!
//! ```text
//! t1 = A − α        t3 = √(q + A²)        t2 = A + t3        t_final = 2A − α + 2·t3
//! ```
//!
//! and the position condition reduces (with t3² = q + A²) to
//!
//! ```text
//! F(A) = A³ + 2qA + c + t3³ = 0,         F'(A) = 3A² + 2q + 3A·t3.
//! ```
//!
//! Squaring t3³ = −(A³ + 2qA + c) gives the quartic q·A⁴ + 2c·A³ + q²·A² + 4qc·A + c² − q³ = 0
//! (a cubic when q = 0); its admissible root is the one with A ≥ A_lo, where
//! A_lo = α, or max(α, √−q) when q < 0 (t1 ≥ 0, t3 real, t2 ≥ 0). Rather than the
//! quartic's closed form (whose resolvent cubic loses digits near double roots), we
//! solve F = 0 directly: F is strictly increasing on [A_lo, ∞) (F' ≥ 0 there, shown by
//! squaring 3A² + 2q ≥ −3A·t3 for A < 0, and F' ≥ −q > 0 when q < 0), so there is a
//! root exactly when F(A_lo) ≤ 0: that is the test for the sign s (the **switching
//! surface** is F(A_lo) = 0). The root is bracketed (the upper end doubled until
//! F > 0) and found by Newton's method safeguarded by bisection, which converges to a
//! rounding unit of A in a handful of steps and never leaves the bracket. t3 is taken
//! as √((A − √−q)(A + √−q)) when q < 0, so a small t3 does not cancel.
//!
//! Before solving, the problem is rescaled by a power of two in time (exact), so that
//! max(|α|, √|β|, ∛|γ|) ≈ 1 and nothing overflows on the way unless the answer does.
//!
//! For rest to rest over d (α = β = 0, γ = −d/J): F = 2A³ − d/J, A = ∛(d/(2J)) and
//! t_final = 4A = ∛(32·d/J).
//!
//! # Degenerate cases
//!
//! * **At rest at the target** (x0 = x_target, v0 = a0 = 0 exactly): no arcs,
//!   t_final = 0.
//! * **On the switching surface**: the root is A = A_lo = α, t1 = 0: two arcs (−s, s).
//! * **On the last arc**: q = 0 and c = 0: A = α = −t3, t1 = t2 = 0: one arc.
//! * A duration below 4 rounding units of t_final is rounding noise of one of these
//!   cases and is dropped; adjacent arcs of the same jerk are merged.
//!
//! # Rest to rest with a_max and v_max: the 7-segment S-curve
//!
//! From rest over a distance d (direction s), with limits A (a_max) and V (v_max),
//! either absent (infinite): the acceleration phase to a peak velocity vp is jerk +J
//! for tj, 0 for tc, −J for tj, reaching vp = a_peak·(tj + tc) and covering half the
//! distance vp·(2·tj + tc) of a move without cruise; the whole move is
//!
//! ```text
//! jerk:  +J   0   −J   0   −J   0   +J
//! time:  tj   tc  tj   tv  tj   tc  tj          t_final = 4·tj + 2·tc + tv
//! ```
//!
//! * d ≥ D_V = V·(2·tj + tc) with the phase that reaches V (tj = A/J, tc = V/A − A/J
//!   when V·J ≥ A², else tj = √(V/J), tc = 0): the cruise tv = (d − D_V)/V.
//! * otherwise no cruise; when d ≥ 2A³/J² the acceleration limit is reached:
//!   tj = A/J and tc = (2d/A − 4tj²)/(3tj + √(tj² + 4d/A)) (the positive root of
//!   tc² + 3tj·tc + 2tj² − d/A = 0 in its cancellation-free form);
//! * otherwise neither: tj = ∛(d/(2J)), tc = 0 (the jerk-only answer above).
//!
//! j = 0 exactly on the arcs where |a| = a_max (tc) or |v| = v_max (tv).
//!
//! # Any start with the limits
//!
//! A start that is not at rest, with a limit, is solved by the `limited`
//! module (`src/control/jerk/limited.rs`): braking back inside the limits first when the start is
//! outside them (Ruckig's convention, documented there), then the fastest of the profile
//! families that can be optimal, each verified by integration.

use super::jerk_only::jerk_only;
use super::problem::Problem;
use super::solution::{MAX_PIECES, Pieces, Solution, SolveError, advance, held};
use super::trajectory::{Arc, JerkState};

/// Solves a jerk [`Problem`]: closed form from rest (the S-curve), the bracketed root
/// of F otherwise (see the module documentation).
///
/// ```
/// use bangbang::control::Arcs;
/// use bangbang::control::jerk::{Problem, solve};
/// // Rest to rest over d = 4 with j_max = 1: t_final = ∛(32·4) = ∛128.
/// let solution = solve(&Problem::new(-4.0, 0.0, 0.0, 1.0)?)?;
/// assert!((solution.t_final() - 128f64.cbrt()).abs() < 1e-12);
/// assert_eq!(solution.profile(), "+-+");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn solve(problem: &Problem) -> Result<Solution, SolveError> {
    let limited = problem.a_max().is_some() || problem.v_max().is_some();
    let pieces = if problem.starts_at_rest() {
        s_curve(problem)?
    } else if limited {
        super::limited::limited(problem)?
    } else {
        jerk_only(problem)?
    };
    let arcs = build(problem, &pieces)?;
    Ok(Solution {
        problem: *problem,
        arcs,
    })
}

/// The 7-segment S-curve from rest (module documentation); a0 = v0 = 0.
fn s_curve(problem: &Problem) -> Result<Pieces, SolveError> {
    let j = problem.j_max();
    let mut pieces = Pieces::default();
    let (x0, xt) = (problem.x0(), problem.x_target());
    if x0 == xt {
        return Ok(pieces);
    }
    let d = (0.5 * xt - 0.5 * x0).abs() * 2.0;
    let s = if xt > x0 { 1.0 } else { -1.0 };
    if !d.is_finite() {
        return Err(SolveError::Overflow {
            quantity: "the distance x_target − x0",
        });
    }
    // (tj, tc) of the phase from rest to a peak velocity v.
    let phase_to = |v: f64| match problem.a_max() {
        Some(a) if v * j >= a * a => (a / j, v / a - a / j),
        _ => ((v / j).sqrt(), 0.0),
    };
    let at_v_max = problem.v_max().and_then(|v| {
        let (tj, tc) = phase_to(v);
        let reach = v * (2.0 * tj + tc);
        (d >= reach).then(|| (tj, tc, (d - reach) / v))
    });
    let (tj, tc, cruise) = match at_v_max {
        Some(phase) => phase,
        None => match problem.a_max() {
            Some(a) if d >= 2.0 * a * (a / j) * (a / j) => {
                let tj = a / j;
                let tc =
                    (2.0 * d / a - 4.0 * tj * tj) / (3.0 * tj + tj.mul_add(tj, 4.0 * d / a).sqrt());
                (tj, tc.max(0.0), 0.0)
            }
            _ => ((d / (2.0 * j)).cbrt(), 0.0, 0.0),
        },
    };
    let jerk = s * j;
    for (jerk, duration) in [
        (jerk, tj),
        (0.0, tc),
        (-jerk, tj),
        (0.0, cruise),
        (-jerk, tj),
        (0.0, tc),
        (jerk, tj),
    ] {
        pieces.push(jerk, duration);
    }
    if !pieces.total().is_finite() {
        return Err(SolveError::Overflow {
            quantity: "t_final",
        });
    }
    Ok(pieces)
}

/// The arcs of the pieces: zero durations dropped, equal jerks merged; the first half
/// integrated forward from the start, the second half backward from rest at the target,
/// so both ends are met exactly and the rounding sits inside the middle arc.
fn build(problem: &Problem, pieces: &Pieces) -> Result<Vec<Arc>, SolveError> {
    let (merged, n) = merged(pieces);
    let merged = &merged[..n];
    let mut arcs = forward(problem, merged);
    backward(problem, merged, &mut arcs);
    join(&mut arcs);
    hold_limits(problem, &mut arcs);
    if !finite(&arcs) {
        return Err(SolveError::Overflow {
            quantity: "the state along the path",
        });
    }
    Ok(arcs)
}

/// The pieces with zero durations dropped and adjacent equal jerks merged, and how
/// many there are.
fn merged(pieces: &Pieces) -> ([(f64, f64); MAX_PIECES], usize) {
    let mut merged: [(f64, f64); MAX_PIECES] = [(0.0, 0.0); MAX_PIECES];
    let mut n = 0;
    for &(j, duration) in pieces.as_slice() {
        if duration <= 0.0 {
            continue;
        }
        if n > 0 && merged[n - 1].0 == j {
            merged[n - 1].1 += duration;
        } else {
            merged[n] = (j, duration);
            n += 1;
        }
    }
    (merged, n)
}

/// The arcs with their times, and the first half's states integrated forward from the
/// start; the second half starts at the middle arc's start with zero ends, which
/// [`backward`] fills in.
fn forward(problem: &Problem, merged: &[(f64, f64)]) -> Vec<Arc> {
    let middle = merged.len() / 2;
    let mut arcs = Vec::with_capacity(merged.len());
    let mut t = 0.0;
    let mut state = (problem.x0(), problem.v0(), problem.a0());
    for (index, &(j, duration)) in merged.iter().enumerate() {
        if j == 0.0 {
            state = held(state, problem.a_max(), problem.v_max());
        }
        let t_end = t + duration;
        let end = if index < middle {
            advance(state, j, duration)
        } else {
            (0.0, 0.0, 0.0)
        };
        arcs.push(Arc {
            u: j,
            t_start: t,
            t_end,
            start: JerkState::from_tuple(state),
            end: JerkState::from_tuple(end),
        });
        state = end;
        t = t_end;
    }
    arcs
}

/// The second half's states, integrated backward from rest at the target: every end,
/// and every start but the middle arc's.
fn backward(problem: &Problem, merged: &[(f64, f64)], arcs: &mut [Arc]) {
    let middle = merged.len() / 2;
    let mut state = (problem.x_target(), 0.0, 0.0);
    for index in (middle..merged.len()).rev() {
        let (j, duration) = merged[index];
        let arc = &mut arcs[index];
        arc.end = JerkState::from_tuple(state);
        if index > middle {
            if j == 0.0 {
                state = held(state, problem.a_max(), problem.v_max());
            }
            state = advance(state, j, -duration);
            arc.start = JerkState::from_tuple(state);
        }
    }
}

/// Each arc ends where the next starts.
fn join(arcs: &mut [Arc]) {
    for pair in 1..arcs.len() {
        arcs[pair - 1].end = arcs[pair].start;
    }
}

/// A j = 0 arc holds a limit: its acceleration is that limit exactly (±a_max on a
/// plateau, 0 on a cruise), whatever rounding the integration left, and so are its
/// neighbours' ends that touch it; on a cruise its velocity too.
fn hold_limits(problem: &Problem, arcs: &mut [Arc]) {
    let n = arcs.len();
    for index in 0..n {
        if arcs[index].u != 0.0 {
            continue;
        }
        let arc = arcs[index];
        let (_, v, a) = held(arc.start.tuple(), problem.a_max(), problem.v_max());
        pin(arcs, index, |state| state.a = a);
        if a == 0.0 {
            pin(arcs, index, |state| state.v = v);
        }
    }
}

/// `set` applied to both ends of arc `index` and to its neighbours' ends that touch it.
fn pin(arcs: &mut [Arc], index: usize, set: impl Fn(&mut JerkState)) {
    set(&mut arcs[index].start);
    set(&mut arcs[index].end);
    if index > 0 {
        set(&mut arcs[index - 1].end);
    }
    if let Some(next) = arcs.get_mut(index + 1) {
        set(&mut next.start);
    }
}

/// Whether every state at an arc's ends, and x where it turns inside an arc, is in
/// range.
fn finite(arcs: &[Arc]) -> bool {
    arcs.iter().all(|arc| {
        let ends = [
            arc.t_end,
            arc.start.x,
            arc.start.v,
            arc.start.a,
            arc.end.x,
            arc.end.v,
            arc.end.a,
        ];
        let turns = arc.turning_times().into_iter().flatten().map(|t| {
            let (x, v, a) = arc.integrate_plain(t);
            x + v + a
        });
        ends.into_iter().chain(turns).all(f64::is_finite)
    })
}

impl Arc {
    /// The state at `t` from the arc's start, with no fallback: non-finite when any
    /// intermediate leaves the f64 range (then the answer is refused as an overflow).
    fn integrate_plain(&self, t: f64) -> (f64, f64, f64) {
        advance(self.start.tuple(), self.u, t - self.t_start)
    }
}
