//! The many-axes problem: 1 to 16 axes, each a start, a target and its limits, in one
//! order (every axis second order, or every axis third order), a synchronization and
//! an optional duration. Valid by construction: a refusal names the axis and the
//! parameter.

use crate::control::numeric::checks::{finite, negative, positive};
use crate::control::problem::{ProblemError, ProblemParameter};

/// The most axes a problem has.
pub const MAX_AXES: usize = 16;

/// A parameter of the problem, as the API spells it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    Axes,
    X0,
    V0,
    A0,
    XTarget,
    VTarget,
    ATarget,
    VMax,
    VMin,
    AMax,
    AMin,
    JMax,
    Synchronization,
    Duration,
}

impl ProblemParameter for Parameter {
    fn name(self) -> &'static str {
        match self {
            Parameter::Axes => "axes",
            Parameter::X0 => "x0",
            Parameter::V0 => "v0",
            Parameter::A0 => "a0",
            Parameter::XTarget => "x_target",
            Parameter::VTarget => "v_target",
            Parameter::ATarget => "a_target",
            Parameter::VMax => "v_max",
            Parameter::VMin => "v_min",
            Parameter::AMax => "a_max",
            Parameter::AMin => "a_min",
            Parameter::JMax => "j_max",
            Parameter::Synchronization => "synchronization",
            Parameter::Duration => "duration",
        }
    }
}

/// Why a problem could not be built: the axis (from 0) when the rule is one axis's,
/// and the parameter and rule.
#[derive(Debug, Clone, PartialEq)]
pub struct AxesError {
    pub axis: Option<usize>,
    pub error: ProblemError<Parameter>,
}

impl AxesError {
    pub(crate) fn rule(axis: Option<usize>, field: Parameter, value: f64, message: String) -> Self {
        AxesError {
            axis,
            error: ProblemError::Rule {
                field,
                value,
                message,
            },
        }
    }

    pub fn field(&self) -> Parameter {
        self.error.field()
    }
}

impl std::fmt::Display for AxesError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.axis {
            Some(axis) => write!(f, "axis {}: {}", axis + 1, self.error),
            None => write!(f, "{}", self.error),
        }
    }
}

impl std::error::Error for AxesError {}

/// One axis as given: every field but `x0` and `x_target` optional.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxisInput {
    pub x0: f64,
    pub v0: f64,
    pub a0: f64,
    pub x_target: f64,
    pub v_target: f64,
    pub a_target: f64,
    pub v_max: Option<f64>,
    pub v_min: Option<f64>,
    pub a_max: Option<f64>,
    pub a_min: Option<f64>,
    pub j_max: Option<f64>,
}

/// Second order: ẍ = a within [a_min, a_max], the double integrator. Third order:
/// x⃛ = j within ±j_max, the jerk model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    Second,
    Third,
}

/// How the axes are timed together.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Synchronization {
    /// Every axis arrives at the least common time.
    Time,
    /// Every axis follows one profile scaled, so the path is a straight line.
    Phase,
    /// Every axis in its own least time.
    None,
}

impl Synchronization {
    pub fn name(self) -> &'static str {
        match self {
            Synchronization::Time => "time",
            Synchronization::Phase => "phase",
            Synchronization::None => "none",
        }
    }
}

/// One axis, valid: limits as numbers, absent velocity (and, in third order,
/// acceleration) limits infinite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    pub x0: f64,
    pub v0: f64,
    pub x_target: f64,
    pub v_target: f64,
    pub v_max: f64,
    pub v_min: f64,
    pub a_max: f64,
    pub a_min: f64,
    /// Infinite in second order.
    pub j_max: f64,
}

/// A valid problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    axes: Vec<Axis>,
    order: Order,
    synchronization: Synchronization,
    duration: Option<f64>,
}

impl Problem {
    /// Checks every axis and the problem's own fields.
    pub fn new(
        inputs: &[AxisInput],
        synchronization: Synchronization,
        duration: Option<f64>,
    ) -> Result<Problem, AxesError> {
        if inputs.is_empty() || inputs.len() > MAX_AXES {
            return Err(AxesError::rule(
                None,
                Parameter::Axes,
                inputs.len() as f64,
                format!(
                    "axes must list from 1 to {MAX_AXES} axes (got {})",
                    inputs.len()
                ),
            ));
        }
        let order = if inputs[0].j_max.is_some() {
            Order::Third
        } else {
            Order::Second
        };
        let axes = inputs
            .iter()
            .enumerate()
            .map(|(k, input)| {
                axis(k, input, order).map_err(|error| AxesError {
                    axis: Some(k),
                    error,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let duration = duration
            .map(|d| positive(Parameter::Duration, d))
            .transpose()
            .map_err(|error| AxesError { axis: None, error })?;
        if duration.is_some() && synchronization == Synchronization::None {
            return Err(AxesError::rule(
                None,
                Parameter::Duration,
                duration.unwrap_or_default(),
                "duration needs synchronization time or phase: with none each axis takes its own least time"
                    .to_owned(),
            ));
        }
        Ok(Problem {
            axes,
            order,
            synchronization,
            duration,
        })
    }

    /// The same axes with another synchronization (and no duration for `none`).
    pub fn with_synchronization(&self, synchronization: Synchronization) -> Problem {
        Problem {
            synchronization,
            duration: self
                .duration
                .filter(|_| synchronization != Synchronization::None),
            ..self.clone()
        }
    }

    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    pub fn order(&self) -> Order {
        self.order
    }

    pub fn synchronization(&self) -> Synchronization {
        self.synchronization
    }

    pub fn duration(&self) -> Option<f64> {
        self.duration
    }
}

type AxisResult<T> = Result<T, ProblemError<Parameter>>;

fn rule(field: Parameter, value: f64, message: String) -> ProblemError<Parameter> {
    ProblemError::Rule {
        field,
        value,
        message,
    }
}

/// One axis checked: its numbers, its order (the first axis's), its limits.
fn axis(k: usize, input: &AxisInput, order: Order) -> AxisResult<Axis> {
    use Parameter as P;
    for (field, value) in [
        (P::X0, input.x0),
        (P::V0, input.v0),
        (P::A0, input.a0),
        (P::XTarget, input.x_target),
        (P::VTarget, input.v_target),
        (P::ATarget, input.a_target),
    ] {
        finite(field, value)?;
    }
    let v_max = input.v_max.map(|v| positive(P::VMax, v)).transpose()?;
    let v_min = input.v_min.map(|v| negative(P::VMin, v)).transpose()?;
    let a_max = input.a_max.map(|a| positive(P::AMax, a)).transpose()?;
    let a_min = input.a_min.map(|a| negative(P::AMin, a)).transpose()?;
    let j_max = input.j_max.map(|j| positive(P::JMax, j)).transpose()?;
    let v_max = v_max.unwrap_or(f64::INFINITY);
    let v_min = v_min.unwrap_or(-v_max);
    let (a_max, a_min, j_max) = match order {
        Order::Second => second_order(k, input, a_max, a_min)?,
        Order::Third => third_order(k, input, j_max, a_max, a_min)?,
    };
    let axis = Axis {
        x0: input.x0,
        v0: input.v0,
        x_target: input.x_target,
        v_target: input.v_target,
        v_max,
        v_min,
        a_max,
        a_min,
        j_max,
    };
    within_velocity(P::V0, axis.v0, &axis)?;
    within_velocity(P::VTarget, axis.v_target, &axis)?;
    Ok(axis)
}

fn second_order(
    k: usize,
    input: &AxisInput,
    a_max: Option<f64>,
    a_min: Option<f64>,
) -> AxisResult<(f64, f64, f64)> {
    use Parameter as P;
    if let Some(j) = input.j_max {
        return Err(rule(
            P::JMax,
            j,
            format!(
                "j_max is given on axis {} but not on axis 1: give j_max on every axis (third order) or on none (second order)",
                k + 1
            ),
        ));
    }
    for (field, value) in [(P::A0, input.a0), (P::ATarget, input.a_target)] {
        if value != 0.0 {
            return Err(rule(
                field,
                value,
                format!(
                    "{} needs third order: in second order (no j_max) the acceleration is the control, with no start or target value",
                    field.name()
                ),
            ));
        }
    }
    let Some(a_max) = a_max else {
        return Err(rule(
            P::AMax,
            f64::NAN,
            "a_max is required in second order (no j_max): it bounds the control".to_owned(),
        ));
    };
    Ok((a_max, a_min.unwrap_or(-a_max), f64::INFINITY))
}

fn third_order(
    k: usize,
    input: &AxisInput,
    j_max: Option<f64>,
    a_max: Option<f64>,
    a_min: Option<f64>,
) -> AxisResult<(f64, f64, f64)> {
    use Parameter as P;
    let Some(j_max) = j_max else {
        return Err(rule(
            P::JMax,
            f64::NAN,
            format!(
                "j_max is given on axis 1 but not on axis {}: give j_max on every axis (third order) or on none (second order)",
                k + 1
            ),
        ));
    };
    for (field, value) in [
        (P::V0, input.v0),
        (P::A0, input.a0),
        (P::VTarget, input.v_target),
        (P::ATarget, input.a_target),
    ] {
        if value != 0.0 {
            return Err(rule(
                field,
                value,
                format!(
                    "third order (j_max given) moves from rest to rest in this version, so {} must be 0; second order (no j_max) takes any v0 and v_target",
                    field.name()
                ),
            ));
        }
    }
    let a_max = a_max.unwrap_or(f64::INFINITY);
    Ok((a_max, a_min.unwrap_or(-a_max), j_max))
}

fn within_velocity(field: Parameter, v: f64, axis: &Axis) -> AxisResult<()> {
    if v > axis.v_max || v < axis.v_min {
        return Err(rule(
            field,
            v,
            format!(
                "{} must lie within the velocity limits [{}, {}] (got {v})",
                field.name(),
                axis.v_min,
                axis.v_max
            ),
        ));
    }
    Ok(())
}
