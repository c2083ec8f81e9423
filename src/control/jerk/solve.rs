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

use super::problem::Problem;
use crate::control::numeric::units::ldexp;
use std::fmt;

/// A piece of the trajectory under constant jerk `j`, from `t_start` to `t_end`, with
/// the state (x, v, a) at both ends. `j` is ±j_max, or 0 while a limit holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc {
    pub j: f64,
    pub t_start: f64,
    pub t_end: f64,
    pub x_start: f64,
    pub v_start: f64,
    pub a_start: f64,
    pub x_end: f64,
    pub v_end: f64,
    pub a_end: f64,
}

/// Why there is no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveError {
    /// A quantity of the answer (named) is larger than the largest finite `f64`.
    Overflow { quantity: &'static str },
    /// No profile family gave a path that integrates to rest at the target within the
    /// limits: a numerical failure (never expected; reported rather than answered
    /// wrongly).
    NoProfile,
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Overflow { quantity } => write!(
                f,
                "the answer is too large to represent: {quantity} exceeds the range of a 64-bit float"
            ),
            SolveError::NoProfile => write!(
                f,
                "no profile was found that reaches rest at the target within the limits \
                 (a numerical failure for these magnitudes)"
            ),
        }
    }
}

impl std::error::Error for SolveError {}

/// The time-optimal solution of a jerk [`Problem`]: its arcs, contiguous from 0 to
/// t_final. Everything else is derived from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    problem: Problem,
    arcs: Vec<Arc>,
}

impl Solution {
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The constant-jerk pieces, contiguous from 0 to t_final; empty at the target.
    pub fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    /// Minimum time to reach rest at the target.
    pub fn t_final(&self) -> f64 {
        self.arcs.last().map_or(0.0, |arc| arc.t_end)
    }

    /// The instants at which the jerk changes, ascending.
    pub fn switch_times(&self) -> impl Iterator<Item = f64> + '_ {
        self.arcs.windows(2).map(|pair| pair[0].t_end)
    }

    /// Number of jerk changes: at most 2 without limits, at most 8 with them
    /// (two of them braking).
    pub fn switches(&self) -> usize {
        self.arcs.len().saturating_sub(1)
    }

    /// The profile's name: one sign per arc, `+`, `-` or `0` for its jerk (`+-+`,
    /// `+0-0-0+`, …), or `rest` when there are no arcs.
    pub fn profile(&self) -> String {
        if self.arcs.is_empty() {
            return "rest".to_owned();
        }
        self.arcs
            .iter()
            .map(|arc| match arc.j {
                j if j > 0.0 => '+',
                j if j < 0.0 => '-',
                _ => '0',
            })
            .collect()
    }
}

/// Solves a jerk [`Problem`]: closed form from rest (the S-curve), the bracketed root
/// of F otherwise (see the module documentation).
///
/// ```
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

/// The most pieces a solution has: two of braking, seven of the profile.
const MAX_PIECES: usize = 9;

/// Up to [`MAX_PIECES`] (jerk, duration) pieces, in order.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Pieces {
    pieces: [(f64, f64); MAX_PIECES],
    len: usize,
}

impl Pieces {
    pub(crate) fn push(&mut self, j: f64, duration: f64) {
        if self.len < self.pieces.len() {
            self.pieces[self.len] = (j, duration);
            self.len += 1;
        }
    }

    pub(crate) fn as_slice(&self) -> &[(f64, f64)] {
        &self.pieces[..self.len]
    }

    pub(crate) fn total(&self) -> f64 {
        self.as_slice().iter().map(|&(_, d)| d).sum()
    }
}

fn log2_abs(value: f64) -> f64 {
    if value == 0.0 {
        f64::NEG_INFINITY
    } else {
        value.abs().log2()
    }
}

/// The mirrored, normalized start of the jerk-only problem for sign `s`.
#[derive(Debug, Clone, Copy)]
struct Frame {
    alpha: f64,
    q: f64,
    c: f64,
}

impl Frame {
    fn new(alpha: f64, beta: f64, gamma: f64) -> Frame {
        let inner = (-alpha / 3.0).mul_add(alpha, beta);
        Frame {
            alpha,
            q: (-0.5 * alpha).mul_add(alpha, beta),
            c: (-alpha).mul_add(inner, gamma),
        }
    }

    /// t3 = √(q + A²), without cancellation when q < 0.
    fn t3(&self, a: f64) -> f64 {
        let squared = if self.q < 0.0 {
            let r = (-self.q).sqrt();
            (a - r) * (a + r)
        } else {
            a.mul_add(a, self.q)
        };
        squared.max(0.0).sqrt()
    }

    fn lowest(&self) -> f64 {
        if self.q < 0.0 {
            self.alpha.max((-self.q).sqrt())
        } else {
            self.alpha
        }
    }

    /// F(A) and F'(A).
    fn residual(&self, a: f64) -> (f64, f64) {
        let t3 = self.t3(a);
        let f = a * a.mul_add(a, 2.0 * self.q) + self.c + t3 * t3 * t3;
        let df = 3.0 * a * (a + t3) + 2.0 * self.q;
        (f, df)
    }

    /// The root of F on [A_lo, ∞), given F(A_lo) ≤ 0.
    fn root(&self, lowest: f64) -> f64 {
        let mut lo = lowest;
        let mut hi = lowest.max(0.0) + 1.0;
        let mut grown = 0;
        while self.residual(hi).0 <= 0.0 && grown < 2200 {
            lo = hi;
            hi = 2.0 * hi + 1.0;
            grown += 1;
        }
        let mut a = hi;
        for _ in 0..200 {
            let (f, df) = self.residual(a);
            if f == 0.0 {
                return a;
            }
            if f > 0.0 {
                hi = a;
            } else {
                lo = a;
            }
            let mut next = a - f / df;
            if !(next > lo && next < hi) {
                next = lo + 0.5 * (hi - lo);
            }
            if next == a || (next - a).abs() <= 2.0 * f64::EPSILON * a.abs() {
                return next;
            }
            a = next;
        }
        a
    }
}

/// The jerk-only pieces (s, −s, s) from any start (module documentation).
pub(crate) fn jerk_only(problem: &Problem) -> Result<Pieces, SolveError> {
    let j = problem.j_max();
    let (x0, v0, a0, xt) = (problem.x0(), problem.v0(), problem.a0(), problem.x_target());
    let mut pieces = Pieces::default();
    if x0 == xt && v0 == 0.0 && a0 == 0.0 {
        return Ok(pieces);
    }
    // Time unit 2^k with max(|α|, √|β|, ∛|γ|) ≈ 1.
    let lj = j.log2();
    let lp = log2_abs(0.5 * x0 - 0.5 * xt) + 1.0;
    let exponent = (log2_abs(a0) - lj)
        .max((log2_abs(v0) - lj) / 2.0)
        .max((lp - lj) / 3.0);
    let k = if exponent.is_finite() {
        exponent.round() as i32
    } else {
        0
    };
    let alpha = ldexp(a0, -k) / j;
    let beta = ldexp(v0, -2 * k) / j;
    let gamma = (ldexp(x0, -3 * k) - ldexp(xt, -3 * k)) / j;
    if !(alpha.is_finite() && beta.is_finite() && gamma.is_finite()) {
        return Err(SolveError::Overflow {
            quantity: "t_final",
        });
    }
    let plus = Frame::new(alpha, beta, gamma);
    let minus = Frame::new(-alpha, -beta, -gamma);
    let (plus_lo, minus_lo) = (plus.lowest(), minus.lowest());
    let (f_plus, f_minus) = (plus.residual(plus_lo).0, minus.residual(minus_lo).0);
    let (s, frame, lowest) = if f_plus <= 0.0 && (f_minus > 0.0 || f_plus >= f_minus) {
        (1.0, plus, plus_lo)
    } else if f_minus <= 0.0 {
        (-1.0, minus, minus_lo)
    } else if f_plus <= f_minus {
        // Neither sign has a root only through rounding at the surface: take its point.
        (1.0, plus, plus_lo)
    } else {
        (-1.0, minus, minus_lo)
    };
    let a = if frame.residual(lowest).0 < 0.0 {
        frame.root(lowest)
    } else {
        lowest
    };
    let t3 = frame.t3(a);
    let mut durations = [(a - frame.alpha).max(0.0), (a + t3).max(0.0), t3];
    let unit = ldexp(1.0, k);
    let total: f64 = durations.iter().sum::<f64>() * unit;
    if !total.is_finite() {
        return Err(SolveError::Overflow {
            quantity: "t_final",
        });
    }
    let floor = 4.0 * f64::EPSILON * durations.iter().sum::<f64>();
    for duration in &mut durations {
        if *duration <= floor {
            *duration = 0.0;
        }
        *duration = ldexp(*duration, k);
    }
    let jerk = s * j;
    pieces.push(jerk, durations[0]);
    pieces.push(-jerk, durations[1]);
    pieces.push(jerk, durations[2]);
    Ok(pieces)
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

/// The state a j = 0 arc holds its limit in: a = ±a_max on a plateau; otherwise it
/// is a cruise, a = 0 and v = ±v_max. `state` is that state up to the rounding of the
/// arcs before it (which, on a long path, can be many rounding units of v_max).
#[inline]
pub(crate) fn held(
    state: (f64, f64, f64),
    a_max: Option<f64>,
    v_max: Option<f64>,
) -> (f64, f64, f64) {
    let (x, v, a) = state;
    match (a_max, v_max) {
        (Some(a_max), _) if a.abs() > 0.5 * a_max => (x, v, a_max.copysign(a)),
        (_, Some(v_max)) => (x, v_max.copysign(v), 0.0),
        _ => (x, v, 0.0),
    }
}

/// (x, v, a) after `tau` under jerk `j` from (x, v, a); a negative `tau` runs backward.
#[inline]
pub(crate) fn advance(state: (f64, f64, f64), j: f64, tau: f64) -> (f64, f64, f64) {
    let (x, v, a) = state;
    let da = j * tau;
    (
        x + tau * (v + tau * (0.5 * a + da / 6.0)),
        v + tau * (a + 0.5 * da),
        a + da,
    )
}

/// The arcs of the pieces: zero durations dropped, equal jerks merged; the first half
/// integrated forward from the start, the second half backward from rest at the target,
/// so both ends are met exactly and the rounding sits inside the middle arc.
fn build(problem: &Problem, pieces: &Pieces) -> Result<Vec<Arc>, SolveError> {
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
    let merged = &merged[..n];
    let mut arcs = Vec::with_capacity(n);
    let start = (problem.x0(), problem.v0(), problem.a0());
    let target = (problem.x_target(), 0.0, 0.0);
    let middle = n / 2;
    let mut t = 0.0;
    let mut state = start;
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
            j,
            t_start: t,
            t_end,
            x_start: state.0,
            v_start: state.1,
            a_start: state.2,
            x_end: end.0,
            v_end: end.1,
            a_end: end.2,
        });
        state = end;
        t = t_end;
    }
    // The second half, backward from the target.
    let mut state = target;
    for index in (middle..n).rev() {
        let (j, duration) = merged[index];
        let arc = &mut arcs[index];
        arc.x_end = state.0;
        arc.v_end = state.1;
        arc.a_end = state.2;
        if index > middle {
            if j == 0.0 {
                state = held(state, problem.a_max(), problem.v_max());
            }
            state = advance(state, j, -duration);
            arc.x_start = state.0;
            arc.v_start = state.1;
            arc.a_start = state.2;
        }
    }
    for pair in 1..n {
        let (x, v, a) = (arcs[pair].x_start, arcs[pair].v_start, arcs[pair].a_start);
        let previous = &mut arcs[pair - 1];
        previous.x_end = x;
        previous.v_end = v;
        previous.a_end = a;
    }
    // A j = 0 arc holds a limit: its acceleration is that limit exactly (±a_max on a
    // plateau, 0 on a cruise), whatever rounding the integration left.
    for index in 0..n {
        if arcs[index].j != 0.0 {
            continue;
        }
        let arc = arcs[index];
        let (_, v, a) = held(
            (arc.x_start, arc.v_start, arc.a_start),
            problem.a_max(),
            problem.v_max(),
        );
        let cruise = a == 0.0;
        arcs[index].a_start = a;
        arcs[index].a_end = a;
        if index > 0 {
            arcs[index - 1].a_end = a;
        }
        if index + 1 < n {
            arcs[index + 1].a_start = a;
        }
        if cruise {
            arcs[index].v_start = v;
            arcs[index].v_end = v;
            if index > 0 {
                arcs[index - 1].v_end = v;
            }
            if index + 1 < n {
                arcs[index + 1].v_start = v;
            }
        }
    }
    // Every state at an arc's ends, and x where it turns inside an arc, must be in range.
    let finite = arcs.iter().all(|arc| {
        let ends = [
            arc.t_end,
            arc.x_start,
            arc.v_start,
            arc.a_start,
            arc.x_end,
            arc.v_end,
            arc.a_end,
        ];
        let turns = arc.turning_times().into_iter().flatten().map(|t| {
            let (x, v, a) = arc.integrate_plain(t);
            x + v + a
        });
        ends.into_iter().chain(turns).all(f64::is_finite)
    });
    if !finite {
        return Err(SolveError::Overflow {
            quantity: "the state along the path",
        });
    }
    Ok(arcs)
}

impl Arc {
    /// The state at `t` from the arc's start, with no fallback: non-finite when any
    /// intermediate leaves the f64 range (then the answer is refused as an overflow).
    fn integrate_plain(&self, t: f64) -> (f64, f64, f64) {
        advance(
            (self.x_start, self.v_start, self.a_start),
            self.j,
            t - self.t_start,
        )
    }
}
