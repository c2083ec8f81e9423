//! The time-to-go over a grid of starts, and its isochrones, computed exactly.
//!
//! # The field
//!
//! [`time_to_go_field`] evaluates the minimum time T(x, v) to the problem's target at
//! every node of a [`Grid`] by the solver's own computation without building the arcs
//! ([`time_to_go`]), in one set of units for the whole grid (the formulas are
//! homogeneous in the units), so each value is bit for bit the `t_final` of a solve
//! from that node.
//!
//! # The isochrones
//!
//! The level set {T = t} is the set of starts whose optimal path reaches the target in
//! time t. Every optimal path is one of the synthesis's few shapes, so [`isochrone`]
//! builds the level set by running those shapes backward from the target for a total
//! time t, not by contouring a grid. Write a = u_max, b = −u_min; "below" the switching
//! curve through the target the path pushes (+a), possibly coasts at v_max, and brakes
//! (−b) into the target; "above" it is the mirror image (x → −x, v → −v, a ↔ b,
//! v_max ↔ −v_min), solved by the same code. Below, with back(P, u, τ) the start of an
//! arc of control u and duration τ that ends at P:
//!
//! ```text
//! A (push, brake):  P(s) = back(back(target, −b, s), +a, t − s),   0 ≤ s ≤ min(t, s_max)
//! B (push, coast, brake), when t > s_max = (v_max − vT)/b:
//!                   P(c) = back(Q(c), +a, t − s_max − c),          0 ≤ c ≤ t − s_max
//! C (brake down to v_max, coast, brake):
//!                   P(c) = back(Q(c), −b, t − s_max − c),          t − s_max ≥ c ≥ 0
//! ```
//!
//! where Q(c) = (x_leave − v_max·c, v_max) is the point c seconds of coasting before the
//! point x_leave = xT − (v_max² − vT²)/(2b) where the braking parabola into the target
//! crosses v_max. Each is a parabola in its parameter (the start velocity is linear in
//! it, the position quadratic), so the isochrone is a chain of parabolic arcs: A runs
//! from the start of the single push arc of duration t (on the switching curve) to
//! the start of the single braking arc of duration t (with a limit, A, B and C together
//! do); the mirror image runs back. C is the region beyond the limit, where the solver
//! first brakes back to it (starts beyond the limit on A's mirror image brake on through
//! it, and are the same paths). Each arc is sampled at [`ARC_POINTS`] points evenly in
//! its parameter, its first point exactly at the corner where it begins, so every
//! corner is a point of the curve; the first point is repeated at the end, closing it.
//! Nothing is clipped to the grid.
//!
//! # A moving target (v_target ≠ 0): a time-to-go that jumps
//!
//! With the target moving, T is discontinuous. Say vT < 0 (the other sign is the mirror
//! image): a start just left of the switching curve where its velocity is at most 0 (the
//! push half for v < vT, the braking half for vT ≤ v ≤ 0, the target itself included)
//! passes beside the target and must loop round (push up to a positive speed and brake
//! back), while a start on the curve goes straight in. Then {T = t} is not a closed
//! curve: the part of family A near its push-arc end is not optimal (from there a shorter
//! path exists), and A's optimal part ends where it meets the switching curve (s =
//! max(−vT/b, min(−2vT/b, (a·t − 2vT)/(a + 2b))), the start at −R on the braking half or
//! on the push half, in closed form; on B the same condition is a quadratic). The curve
//! returned is then the **boundary of {T ≤ t}**: the level set, closed by the stretch of
//! the switching curve from the start of the push arc of duration t to that end point
//! (through the target when the end point is on the braking half). On that stretch T is
//! the time of the single arc along the curve, less than t, and jumps past t just off it.
//! With vT = 0 there is no such stretch and every point has T = t.
//!
//! # Degenerate cases
//!
//! * **A target at a velocity limit** (vT = v_max): s_max = 0, A is a point, and B starts
//!   on the coast line through the target.
//! * **A level at most 0, or not finite**: an error ([`FieldError::Level`]).
//! * **Huge values**: a point beyond the `f64` range is an error
//!   ([`FieldError::Overflow`]), never an infinity; within the API's ranges (|x|, |v|,
//!   t ≤ 1e12, bounds in [1e-12, 1e12]) none is.
//!
//! The problem's start is not used by [`isochrone`] and [`default_levels`]; the field
//! replaces it by each node.

use super::problem::{PhaseState, Problem};
use super::solve::{Clock, SolveError, time_to_go};
use super::trajectory::CurvePoints;
use std::fmt;

/// Points per parabolic arc of an isochrone (its first point included, the next arc's
/// first point not): enough that the chords look smooth at any zoom of the page.
pub const ARC_POINTS: usize = 32;

/// How many round levels [`default_levels`] chooses at most.
pub const DEFAULT_LEVELS: usize = 8;

/// Which axis of the grid an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    X,
    V,
}

/// Why a field or an isochrone could not be computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FieldError {
    /// A grid axis is not finite, not ascending, has fewer than 2 points, or spans
    /// more than the `f64` range.
    Axis { axis: Axis, reason: &'static str },
    /// A level that is not a finite number greater than 0.
    Level { value: f64 },
    /// A value of the answer is beyond the `f64` range.
    Overflow(SolveError),
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FieldError::Axis { axis, reason } => {
                let name = match axis {
                    Axis::X => "x",
                    Axis::V => "v",
                };
                write!(f, "the {name} axis of the grid {reason}")
            }
            FieldError::Level { value } => {
                write!(
                    f,
                    "a level must be a finite number greater than 0 (got {value})"
                )
            }
            FieldError::Overflow(err) => err.fmt(f),
        }
    }
}

impl std::error::Error for FieldError {}

impl From<SolveError> for FieldError {
    fn from(err: SolveError) -> FieldError {
        FieldError::Overflow(err)
    }
}

/// The nodes of a grid over the phase plane: `x` ascending from its first to its last
/// value, `v` likewise, both ends exact.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    x: Vec<f64>,
    v: Vec<f64>,
}

impl Grid {
    /// `nx` evenly spaced positions from `x_from` to `x_to` and `nv` velocities from
    /// `v_from` to `v_to`: each range finite and ascending, each count at least 2.
    pub fn new(
        (x_from, x_to): (f64, f64),
        nx: usize,
        (v_from, v_to): (f64, f64),
        nv: usize,
    ) -> Result<Grid, FieldError> {
        Ok(Grid {
            x: axis(Axis::X, x_from, x_to, nx)?,
            v: axis(Axis::V, v_from, v_to, nv)?,
        })
    }

    pub fn x(&self) -> &[f64] {
        &self.x
    }

    pub fn v(&self) -> &[f64] {
        &self.v
    }

    /// The four corners (x, v).
    fn corners(&self) -> [(f64, f64); 4] {
        let (x0, x1) = (self.x[0], self.x[self.x.len() - 1]);
        let (v0, v1) = (self.v[0], self.v[self.v.len() - 1]);
        [(x0, v0), (x1, v0), (x0, v1), (x1, v1)]
    }
}

fn axis(axis: Axis, from: f64, to: f64, n: usize) -> Result<Vec<f64>, FieldError> {
    let fail = |reason| Err(FieldError::Axis { axis, reason });
    if !(from.is_finite() && to.is_finite()) {
        return fail("must have finite ends");
    }
    if from >= to {
        return fail("must end above where it starts");
    }
    if n < 2 {
        return fail("must have at least 2 points");
    }
    let span = to - from;
    if !span.is_finite() {
        return fail("spans more than the range of a 64-bit float");
    }
    let last = (n - 1) as f64;
    Ok((0..n)
        .map(|i| {
            if i + 1 == n {
                to
            } else {
                from + span * (i as f64 / last)
            }
        })
        .collect())
}

/// The minimum time from every node of a grid, with its least and largest values.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeToGo {
    grid: Grid,
    /// Row-major: row i is v[i], column j is x[j].
    t_final: Vec<f64>,
    t_min: f64,
    t_max: f64,
}

impl TimeToGo {
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The minimum time from (`x[j]`, `v[i]`) at index i·nx + j.
    pub fn t_final(&self) -> &[f64] {
        &self.t_final
    }

    /// Row i, of velocity `v[i]`: the minimum time from (`x[j]`, `v[i]`) for every j.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> + '_ {
        self.t_final.chunks(self.grid.x.len())
    }

    pub fn t_min(&self) -> f64 {
        self.t_min
    }

    pub fn t_max(&self) -> f64 {
        self.t_max
    }
}

/// Grids of at least this many nodes are computed on every core.
const PARALLEL_NODES: usize = 8192;

/// Some rows of the field: their times, least and largest.
type Rows = Result<(Vec<f64>, f64, f64), FieldError>;

/// The minimum time to the problem's target from every node of `grid` (the problem's
/// own start is not used). Fails only when a time is beyond the `f64` range.
pub fn time_to_go_field(problem: &Problem, grid: Grid) -> Result<TimeToGo, FieldError> {
    let reach = |values: &[f64]| values.iter().fold(0.0_f64, |m, value| m.max(value.abs()));
    let clock = Clock::new(problem, node(reach(&grid.x), reach(&grid.v))?);
    let xs: Vec<f64> = grid.x.iter().map(|&x| clock.scale_x(x)).collect();
    // The rows of a large grid are shared out among the cores, in order; each node is the
    // same computation whichever thread does it, so the answer does not depend on it.
    let rows_of = |vs: &[f64]| -> Rows {
        let mut values = Vec::with_capacity(xs.len() * vs.len());
        let (mut low, mut high) = (f64::INFINITY, 0.0_f64);
        for &v in vs {
            let v = clock.scale_v(v);
            for &x in &xs {
                let t = clock.time_to_go(x, v)?;
                low = low.min(t);
                high = high.max(t);
                values.push(t);
            }
        }
        Ok((values, low, high))
    };
    let threads = if xs.len() * grid.v.len() >= PARALLEL_NODES {
        std::thread::available_parallelism().map_or(1, |n| n.get().min(grid.v.len()))
    } else {
        1
    };
    let parts: Vec<Rows> = if threads <= 1 {
        vec![rows_of(&grid.v)]
    } else {
        let chunk = grid.v.len().div_ceil(threads);
        std::thread::scope(|scope| {
            let handles: Vec<_> = grid
                .v
                .chunks(chunk)
                .map(|vs| scope.spawn(move || rows_of(vs)))
                .collect();
            handles
                .into_iter()
                .map(|handle| {
                    handle
                        .join()
                        .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
                })
                .collect()
        })
    };
    let mut t_final = Vec::with_capacity(xs.len() * grid.v.len());
    let (mut t_min, mut t_max) = (f64::INFINITY, 0.0_f64);
    for part in parts {
        let (values, low, high) = part?;
        t_final.extend(values);
        t_min = t_min.min(low);
        t_max = t_max.max(high);
    }
    Ok(TimeToGo {
        grid,
        t_final,
        t_min,
        t_max,
    })
}

/// A point of the grid as a start (the grid's values are finite by construction).
fn node(x: f64, v: f64) -> Result<PhaseState, FieldError> {
    PhaseState::start(x, v).map_err(|_| FieldError::Axis {
        axis: Axis::X,
        reason: "must have finite ends",
    })
}

/// Up to [`DEFAULT_LEVELS`] round levels (1, 2, 2.5 or 5 times a power of ten, and
/// their multiples) up to the largest time-to-go at the grid's corners.
pub fn default_levels(problem: &Problem, grid: &Grid) -> Result<Vec<f64>, FieldError> {
    let mut largest = 0.0_f64;
    for (x, v) in grid.corners() {
        largest = largest.max(time_to_go(&problem.with_start(node(x, v)?))?);
    }
    if largest <= 0.0 {
        return Ok(Vec::new());
    }
    let (mantissa, exponent) = round_step(largest / DEFAULT_LEVELS as f64);
    // k·m·10^e with 10^|e| exact: each level is the correctly rounded round number.
    let level = |k: usize| {
        let whole = k as f64 * mantissa;
        if exponent >= 0 {
            whole * 10f64.powi(exponent)
        } else {
            whole / 10f64.powi(-exponent)
        }
    };
    Ok((1..=DEFAULT_LEVELS)
        .map(level)
        .filter(|&t| t > 0.0 && t <= largest)
        .collect())
}

/// The least of 1, 2, 2.5, 5 (and 10) × 10^e that is at least `x` > 0, as (m, e).
fn round_step(x: f64) -> (f64, i32) {
    let exponent = (x.log10().floor() as i32).clamp(-300, 300);
    let power = 10f64.powi(exponent);
    for mantissa in [1.0, 2.0, 2.5, 5.0] {
        if mantissa * power >= x {
            return (mantissa, exponent);
        }
    }
    (1.0, exponent + 1)
}

/// The isochrone of level `t`: the closed curve of starts whose optimal path reaches
/// the problem's target in time t (with a moving target, the boundary of the starts
/// that reach it within t; see the module documentation), as points ordered along it,
/// the first repeated at the end.
pub fn isochrone(problem: &Problem, t: f64) -> Result<CurvePoints, FieldError> {
    if !(t.is_finite() && t > 0.0) {
        return Err(FieldError::Level { value: t });
    }
    let target = problem.target();
    let (a, b) = (problem.u_max(), -problem.u_min());
    let limits = problem.limits();
    let below = Side {
        xt: target.x(),
        vt: target.v(),
        a,
        b,
        limit: limits.map(|l| l.v_max()),
    };
    let above = Side {
        xt: -target.x(),
        vt: -target.v(),
        a: b,
        b: a,
        limit: limits.map(|l| -l.v_min()),
    };
    let mut points = Vec::with_capacity(12 * ARC_POINTS + 1);
    below.chain(t, &mut |x, v| points.push((x, v)));
    above.chain(t, &mut |x, v| points.push((-x, -v)));
    if let Some(&first) = points.first() {
        points.push(first);
    }
    if points
        .iter()
        .any(|(x, v)| !(x.is_finite() && v.is_finite()))
    {
        return Err(FieldError::Overflow(SolveError::Overflow {
            quantity: "a point of the isochrone",
        }));
    }
    Ok(CurvePoints {
        x: points.iter().map(|p| p.0).collect(),
        v: points.iter().map(|p| p.1).collect(),
    })
}

/// One side of the switching curve, oriented so that its paths push (+a) first and
/// brake (−b) last, with the velocity limit in the push direction.
#[derive(Debug, Clone, Copy)]
struct Side {
    xt: f64,
    vt: f64,
    a: f64,
    b: f64,
    limit: Option<f64>,
}

/// The start of an arc of control `u` and duration `tau` that ends at (x, v).
#[inline]
fn back((x, v): (f64, f64), u: f64, tau: f64) -> (f64, f64) {
    (x - tau * (v - 0.5 * u * tau), v - u * tau)
}

/// [`ARC_POINTS`] points of `arc` for its parameter from `from` (included) toward `to`
/// (excluded); nothing when the arc has no length.
fn sample(from: f64, to: f64, arc: impl Fn(f64) -> (f64, f64), emit: &mut impl FnMut(f64, f64)) {
    if from == to {
        return;
    }
    for k in 0..ARC_POINTS {
        let (x, v) = arc(from + (to - from) * (k as f64 / ARC_POINTS as f64));
        emit(x, v);
    }
}

impl Side {
    /// Emits this side's part of the isochrone of level t, from the start of the single
    /// push arc of duration t (included) to the start of the single braking arc of
    /// duration t (excluded: the other side begins there).
    fn chain(&self, t: f64, emit: &mut impl FnMut(f64, f64)) {
        let Side {
            xt,
            vt,
            a,
            b,
            limit,
        } = *self;
        let target = (xt, vt);
        let s_max = limit.map_or(f64::INFINITY, |l| (l - vt) / b);
        // A: push for t − s, brake for s. With vT < 0 it is optimal only past the
        // point where the push, run backward, would cross the switching curve.
        let a_end = t.min(s_max);
        let a_begin = if vt >= 0.0 {
            0.0
        } else {
            (-vt / b).max((-2.0 * vt / b).min((a * t - 2.0 * vt) / (a + 2.0 * b)))
        };
        let a_optimal = a_begin < a_end;
        let along_a = |s: f64| back(back(target, -b, s), a, t - s);
        // B and C: the coast at the limit, when t is long enough to reach it.
        let coast = limit.filter(|_| t > s_max).map(|l| Coast {
            l,
            x_leave: xt - (l - vt) * ((l + vt) / (2.0 * b)),
            total: t - s_max,
        });
        let b_begin = match coast {
            Some(coast) if !a_optimal && vt < 0.0 => coast.optimal_from(a, b, vt),
            _ => 0.0,
        };

        if vt < 0.0 {
            // Where the optimal part begins, on the switching curve: the stretch of the
            // curve from the push arc of duration t to it closes the curve.
            let (_, v_end) = if a_optimal {
                along_a(a_begin)
            } else if let Some(coast) = coast {
                back(coast.at(b_begin), a, coast.total - b_begin)
            } else {
                back(target, -b, t)
            };
            let push_branch = |tau: f64| back(target, a, tau);
            let brake_branch = |tau: f64| back(target, -b, tau);
            if v_end < vt {
                sample(t, ((vt - v_end) / a).min(t), push_branch, emit);
            } else {
                sample(t, 0.0, push_branch, emit);
                sample(0.0, ((v_end - vt) / b).max(0.0), brake_branch, emit);
            }
        }
        if a_optimal {
            sample(a_begin, a_end, along_a, emit);
        }
        if let Some(coast) = coast {
            let total = coast.total;
            sample(b_begin, total, |c| back(coast.at(c), a, total - c), emit);
            sample(total, 0.0, |c| back(coast.at(c), -b, total - c), emit);
        }
    }
}

/// The coast at the limit `l`: it ends at x_leave, where the braking parabola into the
/// target crosses the limit, and with it the path lasts `total` more than the push and
/// the brake alone.
#[derive(Debug, Clone, Copy)]
struct Coast {
    l: f64,
    x_leave: f64,
    total: f64,
}

impl Coast {
    /// The point `c` seconds of coasting before x_leave.
    fn at(&self, c: f64) -> (f64, f64) {
        (self.x_leave - self.l * c, self.l)
    }

    /// With vT < 0, the least coast c from which push (total − c), coast c, brake is
    /// optimal: the push, run backward from Q(c), crosses the switching curve at
    /// v = −R with R² = l² + κ·l·c (κ = 2ab/(a + b)), and the path is optimal when vT > −R
    /// or when the start is above −R: l − a·(total − c) + R > 0, a quadratic in R.
    fn optimal_from(&self, a: f64, b: f64, vt: f64) -> f64 {
        let Coast { l, total, .. } = *self;
        let kappa = 2.0 * a * (b / (a + b));
        let past_target = ((vt - l) * (vt + l) / (kappa * l)).max(0.0);
        let above_crossing = if 2.0 * l - a * total > 0.0 {
            0.0
        } else {
            // α·R² + R + γ = 0 with α = a/(κ·l), γ = l − a·total − a·l/κ < 0: the
            // positive root, in the form without cancellation.
            let alpha = a / (kappa * l);
            let gamma = l - a * total - a * l / kappa;
            let peak = -2.0 * gamma / (1.0 + (1.0 - 4.0 * alpha * gamma).sqrt());
            ((peak - l) * (peak + l) / (kappa * l)).max(0.0)
        };
        past_target.min(above_crossing).min(total)
    }
}
