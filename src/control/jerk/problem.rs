//! The jerk-limited problem: a start state (x0, v0, a0), a target position, the jerk
//! bound and optional acceleration and velocity limits, each valid by construction.

use crate::control::numeric::checks::{finite, positive};
use crate::control::problem::ProblemParameter;

/// The fields of a jerk [`Problem`], used to name which one an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    X0,
    V0,
    A0,
    JMax,
    XTarget,
    AMax,
    VMax,
}

impl ProblemParameter for Parameter {
    fn name(self) -> &'static str {
        match self {
            Parameter::X0 => "x0",
            Parameter::V0 => "v0",
            Parameter::A0 => "a0",
            Parameter::JMax => "j_max",
            Parameter::XTarget => "x_target",
            Parameter::AMax => "a_max",
            Parameter::VMax => "v_max",
        }
    }
}

/// Why a jerk [`Problem`] could not be built: which field, and the rule it broke.
pub type ProblemError = crate::control::problem::ProblemError<Parameter>;

/// A time-optimal problem for the triple integrator x''' = j, |j| ≤ j_max, optionally
/// |a| ≤ a_max and |v| ≤ v_max: drive (x0, v0, a0) to rest (v = a = 0) at x_target in
/// minimum time. Every number is finite and every bound strictly positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    x0: f64,
    v0: f64,
    a0: f64,
    j_max: f64,
    x_target: f64,
    a_max: Option<f64>,
    v_max: Option<f64>,
}

impl Problem {
    /// Jerk only, to rest at the origin.
    ///
    /// ```
    /// use bangbang::control::jerk::Problem;
    /// assert!(Problem::new(1.0, 0.0, 0.0, 2.0).is_ok());
    /// assert!(Problem::new(1.0, 0.0, 0.0, 0.0).is_err());
    /// assert!(Problem::new(1.0, f64::NAN, 0.0, 2.0).is_err());
    /// ```
    pub fn new(x0: f64, v0: f64, a0: f64, j_max: f64) -> Result<Problem, ProblemError> {
        Problem::general(x0, v0, a0, j_max, 0.0, None, None)
    }

    /// The general problem: any target position, optional limits.
    pub fn general(
        x0: f64,
        v0: f64,
        a0: f64,
        j_max: f64,
        x_target: f64,
        a_max: Option<f64>,
        v_max: Option<f64>,
    ) -> Result<Problem, ProblemError> {
        Ok(Problem {
            x0: finite(Parameter::X0, x0)?,
            v0: finite(Parameter::V0, v0)?,
            a0: finite(Parameter::A0, a0)?,
            j_max: positive(Parameter::JMax, j_max)?,
            x_target: finite(Parameter::XTarget, x_target)?,
            a_max: a_max.map(|a| positive(Parameter::AMax, a)).transpose()?,
            v_max: v_max.map(|v| positive(Parameter::VMax, v)).transpose()?,
        })
    }

    pub fn x0(&self) -> f64 {
        self.x0
    }

    pub fn v0(&self) -> f64 {
        self.v0
    }

    pub fn a0(&self) -> f64 {
        self.a0
    }

    pub fn j_max(&self) -> f64 {
        self.j_max
    }

    pub fn x_target(&self) -> f64 {
        self.x_target
    }

    pub fn a_max(&self) -> Option<f64> {
        self.a_max
    }

    pub fn v_max(&self) -> Option<f64> {
        self.v_max
    }

    /// Whether the start is at rest (v0 = a0 = 0).
    pub fn starts_at_rest(&self) -> bool {
        self.v0 == 0.0 && self.a0 == 0.0
    }
}
