//! Other criteria at a chosen duration: minimum fuel and minimum energy, side by side
//! with the time-optimal schedule.
//!
//! Bang-bang is the answer to one question only, "how fast?". Fix the duration T
//! instead and ask for the least fuel ∫|u| dt or the least energy ∫u² dt, and the
//! answers change: minimum fuel pushes, coasts and brakes (bang-off-bang); minimum
//! energy is not bang-bang at all, its control is a straight line in t, clipped by the
//! bounds. As T shrinks to the minimum time t_min all three become the time-optimal
//! schedule, the only one that arrives that early.
//!
//! # The problem
//!
//! ẍ = u, −b ≤ u ≤ a (a = u_max > 0, b = −u_min > 0), from (x0, v0) to rest at xT at the
//! time T ≥ t_min, with no velocity limit. With d = xT − x0 the two terminal conditions
//! are linear in u:
//!
//! ```text
//! ∫₀ᵀ u dt = −v0,        ∫₀ᵀ (T − t)·u dt = d − v0·T.
//! ```
//!
//! Each [`Schedule`] is a list of [`LinearArc`]s, u linear in t on each (constant for a
//! bang or a coast), contiguous over [0, T] and ending at the target at T; a schedule
//! that arrives before T rests there (u = 0) until T. One file per schedule:
//! `time_optimal.rs` (the solver's arcs, and the push-first orientation the others are
//! written in), `min_fuel.rs` (bang-off-bang) and `min_energy.rs` (the clipped line),
//! each with its formulas.
//!
//! # Degenerate cases
//!
//! * **The start is the target**: every schedule rests; t_final = 0.
//! * **T = t_min**: all three schedules are the time-optimal one, arc for arc.
//! * **T within rounding of t_min**: the formulas stay exact (no cancellation);
//!   `tests/compare.rs` checks every arc's end, and the target at T, to 1e-12 of the
//!   problem's scale, down to one rounding unit above t_min.
//! * **T < t_min, or T not finite**: [`CompareError::Duration`], carrying t_min.
//! * **Velocity limits, or a target not at rest**: [`CompareError::Unsupported`],
//!   naming the field.
//! * **An answer beyond the `f64` range** (or an intermediate that is not a number):
//!   [`CompareError::Solve`], never an infinity or a wrong schedule.

mod min_energy;
mod min_fuel;
mod time_optimal;

use super::problem::{Field, Problem};
use super::solve::{SolveError, solve};
use super::trajectory::Samples;
use std::fmt;
use time_optimal::Reference;

/// A piece of a schedule on which the control is linear in t, from `u_start` at
/// `t_start` to `u_end` at `t_end` (equal for a bang, a coast or a rest).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearArc {
    pub u_start: f64,
    pub u_end: f64,
    pub t_start: f64,
    pub t_end: f64,
    pub x_start: f64,
    pub v_start: f64,
    pub x_end: f64,
    pub v_end: f64,
}

impl LinearArc {
    fn duration(&self) -> f64 {
        self.t_end - self.t_start
    }

    /// The slope du/dt (0 on an arc of zero length).
    fn slope(&self) -> f64 {
        let h = self.duration();
        if h > 0.0 {
            (self.u_end - self.u_start) / h
        } else {
            0.0
        }
    }

    /// (x, v, u) at time `t` within the arc, integrated exactly: forward from the start
    /// in the first half, backward from the end in the second, so both ends are met.
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let k = self.slope();
        let midpoint = self.t_start + 0.5 * self.duration();
        if t <= midpoint {
            let tau = t - self.t_start;
            let (u, v) = (self.u_start, self.v_start);
            (
                self.x_start + tau * (v + tau * (0.5 * u + tau * k / 6.0)),
                v + tau * (u + 0.5 * k * tau),
                u + k * tau,
            )
        } else {
            let tau = self.t_end - t;
            let (u, v) = (self.u_end, self.v_end);
            (
                self.x_end - tau * (v - tau * (0.5 * u - tau * k / 6.0)),
                v - tau * (u - 0.5 * k * tau),
                u - k * tau,
            )
        }
    }

    /// ∫|u| dt over the arc (u may cross zero inside it).
    fn fuel(&self) -> f64 {
        let (p, q, h) = (self.u_start, self.u_end, self.duration());
        if p * q >= 0.0 {
            0.5 * h * (p + q).abs()
        } else {
            0.5 * h * (p * p + q * q) / (p - q).abs()
        }
    }

    /// ∫u² dt over the arc.
    fn energy(&self) -> f64 {
        let (p, q, h) = (self.u_start, self.u_end, self.duration());
        h * (p * p + p * q + q * q) / 3.0
    }

    /// Whether the arc is a rest: no control and no motion.
    fn rests(&self) -> bool {
        self.u_start == 0.0 && self.u_end == 0.0 && self.v_start == 0.0 && self.v_end == 0.0
    }
}

/// Which criterion a schedule minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// The arrival time t_final (bang-bang), then rest.
    TimeOptimal,
    /// ∫|u| dt over [0, T].
    MinFuel,
    /// ∫u² dt over [0, T].
    MinEnergy,
}

impl Criterion {
    /// The name the API uses.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::TimeOptimal => "time_optimal",
            Criterion::MinFuel => "min_fuel",
            Criterion::MinEnergy => "min_energy",
        }
    }
}

/// One schedule over [0, T]: its arcs, and how they were found.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    criterion: Criterion,
    method: &'static str,
    duration: f64,
    start: (f64, f64),
    arcs: Vec<LinearArc>,
}

impl Schedule {
    pub fn criterion(&self) -> Criterion {
        self.criterion
    }

    /// How the schedule was computed, in a few words.
    pub fn method(&self) -> &'static str {
        self.method
    }

    /// The arcs, contiguous from 0 to T; empty when T = 0 at the target.
    pub fn arcs(&self) -> &[LinearArc] {
        &self.arcs
    }

    /// The arrival time: the end of the last arc that moves or pushes (0 at the target).
    pub fn t_final(&self) -> f64 {
        self.arcs
            .iter()
            .rev()
            .find(|arc| !arc.rests())
            .map_or(0.0, |arc| arc.t_end)
    }

    /// ∫|u| dt over [0, T].
    pub fn fuel(&self) -> f64 {
        self.arcs.iter().map(LinearArc::fuel).sum()
    }

    /// ∫u² dt over [0, T].
    pub fn energy(&self) -> f64 {
        self.arcs.iter().map(LinearArc::energy).sum()
    }

    /// The largest |u|.
    pub fn peak_u(&self) -> f64 {
        self.arcs
            .iter()
            .map(|arc| arc.u_start.abs().max(arc.u_end.abs()))
            .fold(0.0, f64::max)
    }

    /// (x, v, u) at time `t`, clamped to [0, T]; u at T is the last arc's final value.
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.duration)
        };
        match self
            .arcs
            .iter()
            .find(|arc| t < arc.t_end)
            .or(self.arcs.last())
        {
            Some(arc) => arc.state_at(t),
            None => (self.start.0, self.start.1, 0.0),
        }
    }

    /// `n` samples evenly spaced over [0, T] plus every arc boundary exactly (an
    /// interior grid time within rounding of one is replaced by it), strictly
    /// ascending; at a boundary the control is the next arc's. `n` below 2 is taken as
    /// 2; a schedule of no arcs (T = 0) is the single point t = 0.
    pub fn sample(&self, n: usize) -> Samples {
        let mut samples = Samples::default();
        let mut push = |t: f64, (x, v, u): (f64, f64, f64)| {
            samples.t.push(t);
            samples.x.push(x);
            samples.v.push(v);
            samples.u.push(u);
        };
        let duration = self.duration;
        if self.arcs.is_empty() {
            push(0.0, self.state_at(0.0));
            return samples;
        }
        let n = n.max(2);
        let last = (n - 1) as f64;
        let snap = 4.0 * f64::EPSILON * duration;
        let boundaries: Vec<&LinearArc> = self.arcs[1..]
            .iter()
            .filter(|arc| 0.0 < arc.t_start && arc.t_start < duration)
            .collect();
        let at_boundary = |arc: &LinearArc| (arc.x_start, arc.v_start, arc.u_start);
        let mut next = 0;
        let mut previous = f64::NEG_INFINITY;
        for i in 0..n {
            let mut t = if i + 1 == n {
                duration
            } else {
                duration * (i as f64 / last)
            };
            let interior = 0 < i && i + 1 < n;
            let mut state = None;
            while let Some(arc) = boundaries.get(next) {
                let t_boundary = arc.t_start;
                if t_boundary <= previous {
                    next += 1;
                } else if interior && (t - t_boundary).abs() <= snap {
                    t = t_boundary;
                    state = Some(at_boundary(arc));
                    next += 1;
                    break;
                } else if t > t_boundary {
                    push(t_boundary, at_boundary(arc));
                    previous = t_boundary;
                    next += 1;
                } else {
                    break;
                }
            }
            push(t, state.unwrap_or_else(|| self.state_at(t)));
            previous = t;
        }
        samples
    }
}

/// The three schedules at one duration.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    pub t_min: f64,
    pub duration: f64,
    pub time_optimal: Schedule,
    pub min_fuel: Schedule,
    pub min_energy: Schedule,
}

impl Comparison {
    /// The schedules in the API's order.
    pub fn schedules(&self) -> [&Schedule; 3] {
        [&self.time_optimal, &self.min_fuel, &self.min_energy]
    }
}

/// Why a comparison could not be made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CompareError {
    /// The duration is below the minimum time (or not a finite number).
    Duration { duration: f64, t_min: f64 },
    /// The problem has a part these criteria are not solved for.
    Unsupported { field: Field },
    /// An answer that does not fit in an `f64`.
    Solve(SolveError),
}

impl CompareError {
    /// The parameter the error is about, if one.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            CompareError::Duration { .. } => Some("duration"),
            CompareError::Unsupported { field } => Some(field.name()),
            CompareError::Solve(_) => None,
        }
    }
}

impl fmt::Display for CompareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompareError::Duration { duration, t_min } => write!(
                f,
                "duration must be at least the minimum time t_min = {t_min} s: no schedule \
                 reaches the target sooner (got {duration})"
            ),
            CompareError::Unsupported {
                field: Field::VTarget,
            } => write!(
                f,
                "v_target must be 0: the criteria are compared for a target at rest"
            ),
            CompareError::Unsupported { field } => write!(
                f,
                "{} is not supported by the comparison: the criteria are compared without velocity limits",
                field.name()
            ),
            CompareError::Solve(err) => err.fmt(f),
        }
    }
}

impl std::error::Error for CompareError {}

/// The time-optimal, minimum-fuel and minimum-energy schedules from the problem's start
/// to its target (at rest, no velocity limits) at `duration` ≥ t_min. The formulas are
/// in the module documentation of each schedule's file.
///
/// ```
/// use bangbang::control::{Problem, double::compare::compare};
/// let problem = Problem::new(-10.0, 0.0, 1.0)?;
/// // t_min = 2·√10 ≈ 6.32; at 10 s the least energy is the cubic, u = 0.6 − 0.12·t.
/// let comparison = compare(&problem, 10.0).expect("10 s is enough");
/// let energy = comparison.min_energy.energy();
/// assert!((energy - 1.2).abs() < 1e-12);
/// assert!(comparison.min_fuel.fuel() < comparison.time_optimal.fuel());
/// assert!(compare(&problem, 6.0).is_err());
/// # Ok::<(), bangbang::control::ProblemError>(())
/// ```
pub fn compare(problem: &Problem, duration: f64) -> Result<Comparison, CompareError> {
    if problem.limits().is_some() {
        return Err(CompareError::Unsupported { field: Field::VMax });
    }
    if problem.target().v() != 0.0 {
        return Err(CompareError::Unsupported {
            field: Field::VTarget,
        });
    }
    let solution = solve(problem).map_err(CompareError::Solve)?;
    let t_min = solution.t_final();
    if !(duration.is_finite() && duration >= t_min) {
        return Err(CompareError::Duration { duration, t_min });
    }
    let start = (problem.x0(), problem.v0());
    let target = problem.target().x();
    let schedule = |criterion, method, pieces: &[Piece]| {
        build(criterion, method, start, target, duration, pieces)
    };

    let time_optimal = time_optimal::schedule(&solution, target, duration);

    if solution.arcs().is_empty() {
        // At the target: nothing to spend on any criterion.
        let rest = [Piece::constant(0.0, duration)];
        return Ok(Comparison {
            t_min,
            duration,
            time_optimal,
            min_fuel: schedule(Criterion::MinFuel, "rest at the target", &rest)?,
            min_energy: schedule(Criterion::MinEnergy, "rest at the target", &rest)?,
        });
    }

    if duration == t_min {
        // Only the time-optimal schedule arrives this early.
        let only = |criterion| Schedule {
            criterion,
            method: "the time-optimal schedule: at T = t_min no other arrives",
            ..time_optimal.clone()
        };
        return Ok(Comparison {
            t_min,
            duration,
            min_fuel: only(Criterion::MinFuel),
            min_energy: only(Criterion::MinEnergy),
            time_optimal,
        });
    }
    let reference = Reference::new(problem, &solution, duration);
    let (fuel_method, fuel_pieces) = min_fuel::pieces(problem, &reference, duration);
    let min_fuel = schedule(Criterion::MinFuel, fuel_method, &fuel_pieces)?;
    let energy_pieces = min_energy::pieces(problem, &reference, duration);
    let min_energy = schedule(
        Criterion::MinEnergy,
        "u = clamp(c1 + c2·t) (Pontryagin), in closed form for its saturation pattern \
         (none, start, end, both): exact to rounding, no iteration",
        &energy_pieces,
    )?;
    Ok(Comparison {
        t_min,
        duration,
        time_optimal,
        min_fuel,
        min_energy,
    })
}

/// A piece before it is placed: linear control from `u_start` to `u_end` over
/// `duration`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Piece {
    u_start: f64,
    u_end: f64,
    duration: f64,
}

impl Piece {
    fn constant(u: f64, duration: f64) -> Piece {
        Piece::linear(u, u, duration)
    }

    fn linear(u_start: f64, u_end: f64, duration: f64) -> Piece {
        Piece {
            u_start,
            u_end,
            duration,
        }
    }

    /// The piece in the other orientation (u → −u); a coast stays +0, not −0.
    fn mirrored(self, sign: f64) -> Piece {
        Piece::linear(
            sign * self.u_start + 0.0,
            sign * self.u_end + 0.0,
            self.duration,
        )
    }
}

/// Places the pieces from the start: each arc integrated exactly from the one before;
/// pieces of no (or, by rounding, negative) duration left out; the last arc that moves
/// ending exactly at the target, every arc after it resting there, the last ending
/// exactly at T.
fn build(
    criterion: Criterion,
    method: &'static str,
    (x0, v0): (f64, f64),
    target: f64,
    duration: f64,
    pieces: &[Piece],
) -> Result<Schedule, CompareError> {
    let mut arcs: Vec<LinearArc> = Vec::with_capacity(pieces.len());
    let (mut t, mut x, mut v) = (0.0, x0, v0);
    if pieces.iter().any(|piece| {
        [piece.u_start, piece.u_end, piece.duration]
            .iter()
            .any(|value| value.is_nan())
    }) {
        // Not an input's fault: refused rather than answered wrong.
        return Err(CompareError::Solve(SolveError::Overflow {
            quantity: "an intermediate of the schedule",
        }));
    }
    for piece in pieces.iter().filter(|piece| piece.duration > 0.0) {
        let (p, q) = (piece.u_start, piece.u_end);
        let t_end = (t + piece.duration).min(duration);
        let h = t_end - t;
        if h <= 0.0 {
            continue;
        }
        let x_end = x + h * (v + h * (2.0 * p + q) / 6.0);
        let v_end = v + h * (p + q) / 2.0;
        arcs.push(LinearArc {
            u_start: p,
            u_end: q,
            t_start: t,
            t_end,
            x_start: x,
            v_start: v,
            x_end,
            v_end,
        });
        (t, x, v) = (t_end, x_end, v_end);
    }
    if let Some(last) = arcs.last_mut() {
        last.t_end = duration;
    }
    if let Some(moving) = arcs
        .iter()
        .rposition(|arc| !(arc.u_start == 0.0 && arc.u_end == 0.0 && arc.v_start == 0.0))
    {
        arcs[moving].x_end = target;
        arcs[moving].v_end = 0.0;
        for arc in &mut arcs[moving + 1..] {
            (arc.x_start, arc.v_start, arc.x_end, arc.v_end) = (target, 0.0, target, 0.0);
        }
    }
    let finite = arcs.iter().all(|arc| {
        [
            arc.u_start,
            arc.u_end,
            arc.t_start,
            arc.t_end,
            arc.x_start,
            arc.v_start,
            arc.x_end,
            arc.v_end,
        ]
        .iter()
        .all(|value| value.is_finite())
    });
    if !finite {
        return Err(CompareError::Solve(SolveError::Overflow {
            quantity: "a state of the schedule",
        }));
    }
    Ok(Schedule {
        criterion,
        method,
        duration,
        start: (x0, v0),
        arcs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_arc_meets_both_ends_and_integrates_fuel_across_zero() {
        let arc = LinearArc {
            u_start: 2.0,
            u_end: -2.0,
            t_start: 1.0,
            t_end: 3.0,
            x_start: 0.0,
            v_start: 0.0,
            // x = t² − t³/6 (τ from the start): x(2) = 4 − 8/6, v(2) = 0.
            x_end: 4.0 - 8.0 / 6.0,
            v_end: 0.0,
        };
        assert_eq!(arc.state_at(1.0), (0.0, 0.0, 2.0));
        assert_eq!(arc.state_at(3.0), (4.0 - 8.0 / 6.0, 0.0, -2.0));
        // |u| is two triangles of height 2 and base 1; u² integrates to 8/3.
        assert!((arc.fuel() - 2.0).abs() < 1e-15);
        assert!((arc.energy() - 8.0 / 3.0).abs() < 1e-15);
    }
}
