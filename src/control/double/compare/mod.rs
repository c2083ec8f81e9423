//! Other criteria at a chosen duration: minimum fuel, minimum energy and minimum jerk,
//! side by side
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
//! that arrives before T rests there (u = 0) until T (`schedule.rs`). One file per
//! schedule: `time_optimal.rs` (the solver's arcs, and the push-first orientation the
//! others are written in), `min_fuel.rs` (bang-off-bang) and `min_energy.rs` (the
//! clipped line), each with its formulas; `min_jerk.rs` (the quintic, u cubic in t, so
//! not a list of [`LinearArc`]s: a [`MinJerk`] of its own, present only where it fits).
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
mod min_jerk;
mod schedule;
mod time_optimal;

pub use min_jerk::{MinJerk, Quintic, least_duration};
pub use schedule::{Criterion, LinearArc, Schedule};

use super::problem::{Parameter, Problem};
use super::solution::SolveError;
use super::solve::solve;
use crate::control::Arcs;
use crate::control::ProblemParameter;
use schedule::{Piece, build};
use std::fmt;
use time_optimal::Reference;

/// The three schedules at one duration.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    pub t_min: f64,
    pub duration: f64,
    pub time_optimal: Schedule,
    pub min_fuel: Schedule,
    pub min_energy: Schedule,
    /// Least ∫u'² dt: a quintic, not arcs of linear u (`min_jerk.rs`).
    pub min_jerk: MinJerk,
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
    Unsupported { field: Parameter },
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
                field: Parameter::VTarget,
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
        return Err(CompareError::Unsupported {
            field: Parameter::VMax,
        });
    }
    if problem.target().v() != 0.0 {
        return Err(CompareError::Unsupported {
            field: Parameter::VTarget,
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
        build(criterion, method, start, target, duration, pieces).map_err(CompareError::Solve)
    };

    let time_optimal = time_optimal::schedule(&solution, target, duration);
    let min_jerk = min_jerk::min_jerk(problem, t_min, duration);

    if solution.arcs().is_empty() {
        // At the target: nothing to spend on any criterion.
        let rest = [Piece::constant(0.0, duration)];
        return Ok(Comparison {
            t_min,
            duration,
            time_optimal,
            min_fuel: schedule(Criterion::MinFuel, "rest at the target", &rest)?,
            min_energy: schedule(Criterion::MinEnergy, "rest at the target", &rest)?,
            min_jerk,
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
            min_jerk,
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
        min_jerk,
    })
}
