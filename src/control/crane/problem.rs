//! The crane problem: the distance to move, the trolley's acceleration bound and the
//! pendulum's frequency (from the rope length or given), each valid by construction.

use crate::control::numeric::checks::{finite, positive};
use crate::control::problem::ProblemParameter;

/// Standard gravity (m/s²), for ω = √(g/L).
pub const G: f64 = 9.80665;

/// The fields of a crane [`Problem`], used to name which one an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    XTarget,
    AMax,
    Length,
    Omega,
}

impl ProblemParameter for Parameter {
    fn name(self) -> &'static str {
        match self {
            Parameter::XTarget => "x_target",
            Parameter::AMax => "a_max",
            Parameter::Length => "length",
            Parameter::Omega => "omega",
        }
    }
}

/// Why a crane [`Problem`] could not be built: which field, and the rule it broke.
pub type ProblemError = crate::control::problem::ProblemError<Parameter>;

/// A swing-free, time-optimal move of a crane: the trolley p'' = u, |u| ≤ a_max,
/// carries a load whose offset q = L·θ obeys q'' + ω²·q = −u. From rest at p = 0 with
/// no sway to rest at p = x_target with no sway (q = q' = 0), in least time.
/// `x_target` is finite and non-zero; a_max and ω are positive and finite; the rope
/// length is kept when it was given (for θ = q/L).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    x_target: f64,
    a_max: f64,
    omega: f64,
    length: Option<f64>,
}

impl Problem {
    /// The pendulum given by its rope length L (m): ω = √(g/L).
    ///
    /// ```
    /// use bangbang::control::crane::Problem;
    /// let problem = Problem::with_length(2.0, 1.0, 9.80665)?;
    /// assert_eq!(problem.omega(), 1.0);
    /// assert!(Problem::with_length(0.0, 1.0, 1.0).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_length(x_target: f64, a_max: f64, length: f64) -> Result<Problem, ProblemError> {
        let x_target = target(x_target)?;
        let a_max = positive(Parameter::AMax, a_max)?;
        let length = positive(Parameter::Length, length)?;
        let omega = (G / length).sqrt();
        if !(omega.is_finite() && omega > 0.0) {
            return Err(ProblemError::Rule {
                field: Parameter::Length,
                value: length,
                message: format!(
                    "length {length} gives a pendulum frequency sqrt(g/length) outside the range of a 64-bit float"
                ),
            });
        }
        Ok(Problem {
            x_target,
            a_max,
            omega,
            length: Some(length),
        })
    }

    /// The pendulum given by its frequency ω (rad/s).
    pub fn with_omega(x_target: f64, a_max: f64, omega: f64) -> Result<Problem, ProblemError> {
        Ok(Problem {
            x_target: target(x_target)?,
            a_max: positive(Parameter::AMax, a_max)?,
            omega: positive(Parameter::Omega, omega)?,
            length: None,
        })
    }

    pub fn x_target(&self) -> f64 {
        self.x_target
    }

    pub fn a_max(&self) -> f64 {
        self.a_max
    }

    /// The pendulum's frequency ω (rad/s).
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// The rope length, when the problem was given by it.
    pub fn length(&self) -> Option<f64> {
        self.length
    }
}

fn target(x_target: f64) -> Result<f64, ProblemError> {
    if finite(Parameter::XTarget, x_target)? == 0.0 {
        Err(ProblemError::Rule {
            field: Parameter::XTarget,
            value: x_target,
            message: "x_target must not be 0: there is no move".to_owned(),
        })
    } else {
        Ok(x_target)
    }
}
