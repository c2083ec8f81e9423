//! The double integrator's problem, read from its parameters, which `/solve`,
//! `/trajectory`, `/field`, `/compare`, `/figure` and the batch share; and the errors
//! every model's problem and solver map to ([`refused`], [`unrepresentable`]). Each other
//! model reads its problem in its own endpoint file.

use super::error::{ApiError, ProblemKind};
use super::params::Params;
use super::spec;
use crate::control::double::{ControlBounds, PhaseState, Problem, VelocityLimits};
use crate::control::problem::{ProblemError, ProblemParameter};

/// Reads the problem's parameters (those of [`spec::SOLVE`] before `curve`) into a
/// [`Problem`]: u_min defaults to −u_max, the target to rest at the origin, v_min to
/// −v_max, and v_min is refused without v_max.
pub fn problem_params(params: &mut Params) -> Result<Problem, ApiError> {
    let [x0, v0] = params.numbers_of([&spec::X0, &spec::V0])?;
    let start = PhaseState::start(x0, v0).map_err(refused)?;
    problem_from(params, start)
}

/// The problem's parameters after the start (u_max to v_min), read into a [`Problem`]
/// from `start`, with the defaults and rules of [`problem_params`].
pub fn problem_from(params: &mut Params, start: PhaseState) -> Result<Problem, ApiError> {
    let u_max = params.number(&spec::U_MAX)?;
    let [u_min, x_target, v_target, v_max, v_min] = params.optional_numbers_of([
        &spec::U_MIN,
        &spec::X_TARGET,
        &spec::V_TARGET,
        &spec::V_MAX,
        &spec::V_MIN,
    ])?;
    if v_min.is_some() && v_max.is_none() {
        return Err(ApiError::parameter(
            ProblemKind::OutOfRange,
            spec::V_MIN.name,
            "v_min is allowed only together with v_max (give v_max, or leave v_min out)",
        ));
    }
    let target = PhaseState::target(
        x_target.unwrap_or_else(|| spec::number_default(&spec::X_TARGET)),
        v_target.unwrap_or_else(|| spec::number_default(&spec::V_TARGET)),
    )
    .map_err(refused)?;
    let bounds = ControlBounds::new(u_min.unwrap_or(-u_max), u_max).map_err(refused)?;
    let limits = v_max
        .map(|v_max| VelocityLimits::new(v_min.unwrap_or(-v_max), v_max))
        .transpose()
        .map_err(refused)?;
    Problem::general(start, target, bounds, limits).map_err(refused)
}

/// The double integrator's problem solved; an answer too large to represent is a 422.
pub fn solved(problem: &Problem) -> Result<crate::control::double::Solution, ApiError> {
    crate::control::double::solve(problem).map_err(|err| unrepresentable(&err))
}

/// A model's problem refused by its core: 422 naming the parameter, with the core's
/// reason (every model's problem error says what is allowed).
pub fn refused<P: ProblemParameter>(err: ProblemError<P>) -> ApiError {
    ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
}

/// An answer that floating point cannot hold: 422 with the core's reason.
pub fn unrepresentable(err: &dyn std::fmt::Display) -> ApiError {
    ApiError::new(ProblemKind::Unrepresentable, err.to_string())
}
