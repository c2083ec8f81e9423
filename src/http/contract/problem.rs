//! The models' problems, read from their parameters: the double integrator's, which
//! `/solve`, `/trajectory`, `/field`, `/compare`, `/figure` and the batch share, and the
//! jerk model's, the oscillator's and the crane's, which each model's operations (its
//! figures among them) share; and their solvers' failures as API errors.

use super::error::{ApiError, ProblemKind};
use super::params::Params;
use super::spec;
use crate::control::double::{ControlBounds, PhaseState, Problem, ProblemError, VelocityLimits};
use crate::control::{crane, jerk, oscillator};

/// Reads the problem's parameters (those of [`spec::SOLVE`] before `curve`) into a
/// [`Problem`]: u_min defaults to −u_max, the target to rest at the origin, v_min to
/// −v_max, and v_min is refused without v_max.
pub fn problem_params(params: &mut Params) -> Result<Problem, ApiError> {
    let x0 = params.number(&spec::X0)?;
    let v0 = params.number(&spec::V0)?;
    let start = PhaseState::start(x0, v0).map_err(invalid)?;
    problem_from(params, start)
}

/// The problem's parameters after the start (u_max to v_min), read into a [`Problem`]
/// from `start`, with the defaults and rules of [`problem_params`].
pub fn problem_from(params: &mut Params, start: PhaseState) -> Result<Problem, ApiError> {
    let u_max = params.number(&spec::U_MAX)?;
    let u_min = params.optional_number(&spec::U_MIN)?;
    let x_target = params.optional_number(&spec::X_TARGET)?;
    let v_target = params.optional_number(&spec::V_TARGET)?;
    let v_max = params.optional_number(&spec::V_MAX)?;
    let v_min = params.optional_number(&spec::V_MIN)?;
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
    .map_err(invalid)?;
    let bounds = ControlBounds::new(u_min.unwrap_or(-u_max), u_max).map_err(invalid)?;
    let limits = v_max
        .map(|v_max| VelocityLimits::new(v_min.unwrap_or(-v_max), v_max))
        .transpose()
        .map_err(invalid)?;
    Problem::general(start, target, bounds, limits).map_err(invalid)
}

/// The double integrator's problem solved; an answer too large to represent is a 422.
pub fn solved(problem: &Problem) -> Result<crate::control::double::Solution, ApiError> {
    crate::control::double::solve(problem)
        .map_err(|err| ApiError::new(ProblemKind::Unrepresentable, err.to_string()))
}

/// A part of the problem that could not be built: 422 naming its field.
fn invalid(err: ProblemError) -> ApiError {
    ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
}

/// Reads the jerk problem's parameters (those of [`spec::JERK_SOLVE`]).
pub fn jerk_problem(params: &mut Params) -> Result<jerk::Problem, ApiError> {
    let x0 = params.number(&spec::JERK_X0)?;
    let v0 = params.number(&spec::JERK_V0)?;
    let a0 = params
        .optional_number(&spec::A0)?
        .unwrap_or_else(|| spec::number_default(&spec::A0));
    let j_max = params.number(&spec::J_MAX)?;
    let x_target = params
        .optional_number(&spec::JERK_X_TARGET)?
        .unwrap_or_else(|| spec::number_default(&spec::JERK_X_TARGET));
    let a_max = params.optional_number(&spec::A_MAX)?;
    let v_max = params.optional_number(&spec::JERK_V_MAX)?;
    jerk::Problem::general(x0, v0, a0, j_max, x_target, a_max, v_max).map_err(|err| {
        ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
    })
}

/// The jerk problem solved; a failure of the solver is a 422 that says why.
pub fn jerk_solved(problem: &jerk::Problem) -> Result<jerk::Solution, ApiError> {
    jerk::solve(problem).map_err(|err| ApiError::new(ProblemKind::Unrepresentable, err.to_string()))
}

/// Reads the oscillator's parameters (those of [`spec::OSC_SOLVE`] before `curve`).
pub fn oscillator_problem(params: &mut Params) -> Result<oscillator::Problem, ApiError> {
    let x0 = params.number(&spec::OSC_X0)?;
    let v0 = params.number(&spec::OSC_V0)?;
    let omega = params.number(&spec::OMEGA)?;
    let u_max = params.number(&spec::OSC_U_MAX)?;
    oscillator::Problem::new(x0, v0, omega, u_max).map_err(|err| {
        ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
    })
}

/// The oscillator solved; a start needing too many switches is a 422 naming `x0`.
pub fn oscillator_solved(problem: &oscillator::Problem) -> Result<oscillator::Solution, ApiError> {
    oscillator::solve(problem).map_err(|err| match err {
        oscillator::SolveError::TooManySwitches { .. } => {
            ApiError::parameter(ProblemKind::OutOfRange, "x0", err.to_string())
        }
        oscillator::SolveError::Overflow => {
            ApiError::new(ProblemKind::Unrepresentable, err.to_string())
        }
    })
}

/// Reads the crane's parameters: exactly one of `length` and `omega`.
pub fn crane_problem(params: &mut Params) -> Result<crane::Problem, ApiError> {
    let x_target = params.number(&spec::CRANE_X_TARGET)?;
    let a_max = params.number(&spec::CRANE_A_MAX)?;
    let length = params.optional_number(&spec::LENGTH)?;
    let omega = params.optional_number(&spec::CRANE_OMEGA)?;
    let problem = match (length, omega) {
        (Some(length), None) => crane::Problem::with_length(x_target, a_max, length),
        (None, Some(omega)) => crane::Problem::with_omega(x_target, a_max, omega),
        (Some(_), Some(_)) => {
            return Err(ApiError::parameter(
                ProblemKind::OutOfRange,
                spec::LENGTH.name,
                "give one of length and omega, not both: omega = sqrt(9.80665/length)",
            ));
        }
        (None, None) => {
            return Err(ApiError::parameter(
                ProblemKind::MissingParameter,
                spec::LENGTH.name,
                "one of length (the rope length, m) and omega (the pendulum frequency, rad/s) is required",
            ));
        }
    };
    problem.map_err(|err| {
        ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
    })
}

/// The crane solved; an answer outside the range of an `f64` is a 422.
pub fn crane_solved(problem: &crane::Problem) -> Result<crane::Solution, ApiError> {
    crane::solve(problem)
        .map_err(|err| ApiError::new(ProblemKind::Unrepresentable, err.to_string()))
}
