//! The oscillator problem: a start (x0, v0), the natural frequency ω and the bound
//! u_max, each valid by construction.

use crate::control::numeric::checks::{finite, positive};
use crate::control::problem::ProblemParameter;

/// The fields of an oscillator [`Problem`], used to name which one an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    X0,
    V0,
    Omega,
    UMax,
}

impl ProblemParameter for Parameter {
    fn name(self) -> &'static str {
        match self {
            Parameter::X0 => "x0",
            Parameter::V0 => "v0",
            Parameter::Omega => "omega",
            Parameter::UMax => "u_max",
        }
    }
}

/// Why an oscillator [`Problem`] could not be built: which field, and the rule it broke.
pub type ProblemError = crate::control::problem::ProblemError<Parameter>;

/// A time-optimal problem for the harmonic oscillator x'' + ω²·x = u, |u| ≤ u_max:
/// drive (x0, v0) to rest at the origin in minimum time. Every number is finite, ω and
/// u_max strictly positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    x0: f64,
    v0: f64,
    omega: f64,
    u_max: f64,
}

impl Problem {
    /// ```
    /// use bangbang::control::oscillator::Problem;
    /// assert!(Problem::new(1.0, 0.0, 2.0, 1.0).is_ok());
    /// assert!(Problem::new(1.0, 0.0, 0.0, 1.0).is_err());
    /// assert!(Problem::new(f64::NAN, 0.0, 1.0, 1.0).is_err());
    /// ```
    pub fn new(x0: f64, v0: f64, omega: f64, u_max: f64) -> Result<Problem, ProblemError> {
        Ok(Problem {
            x0: finite(Parameter::X0, x0)?,
            v0: finite(Parameter::V0, v0)?,
            omega: positive(Parameter::Omega, omega)?,
            u_max: positive(Parameter::UMax, u_max)?,
        })
    }

    pub fn x0(&self) -> f64 {
        self.x0
    }

    pub fn v0(&self) -> f64 {
        self.v0
    }

    pub fn omega(&self) -> f64 {
        self.omega
    }

    pub fn u_max(&self) -> f64 {
        self.u_max
    }
}
