//! The problem: a start state and an actuator bound, valid by construction.

use std::fmt;

/// A time-optimal control problem for the double integrator ẍ = u, |u| ≤ `u_max`:
/// drive the state from (`x0`, `v0`) to the origin (0, 0) in minimum time.
///
/// A `Problem` can only be built through [`Problem::new`], which rejects non-finite
/// numbers and a bound that is not strictly positive, so every solver that takes a
/// `Problem` can rely on those facts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    x0: f64,
    v0: f64,
    u_max: f64,
}

/// The fields of a [`Problem`], used to name which one an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    X0,
    V0,
    UMax,
}

impl Field {
    /// The parameter name as the API spells it.
    pub fn name(self) -> &'static str {
        match self {
            Field::X0 => "x0",
            Field::V0 => "v0",
            Field::UMax => "u_max",
        }
    }
}

/// Why a [`Problem`] could not be built: which field, and the rule it broke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ProblemError {
    /// The field is NaN or infinite.
    NotFinite { field: Field, value: f64 },
    /// `u_max` is zero or negative: the actuator must be able to push.
    NonPositiveBound { value: f64 },
}

impl ProblemError {
    /// The field the error is about.
    pub fn field(&self) -> Field {
        match self {
            ProblemError::NotFinite { field, .. } => *field,
            ProblemError::NonPositiveBound { .. } => Field::UMax,
        }
    }
}

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProblemError::NotFinite { field, value } => {
                write!(f, "{} must be a finite number (got {value})", field.name())
            }
            ProblemError::NonPositiveBound { value } => {
                write!(f, "u_max must be greater than 0 (got {value})")
            }
        }
    }
}

impl std::error::Error for ProblemError {}

impl Problem {
    /// Builds a problem, checking that `x0` and `v0` are finite and that `u_max` is
    /// finite and strictly positive.
    ///
    /// ```
    /// use bangbang::control::Problem;
    /// assert!(Problem::new(8.0, 2.0, 3.0).is_ok());
    /// assert!(Problem::new(8.0, 2.0, 0.0).is_err());
    /// assert!(Problem::new(f64::NAN, 2.0, 3.0).is_err());
    /// ```
    pub fn new(x0: f64, v0: f64, u_max: f64) -> Result<Problem, ProblemError> {
        for (field, value) in [(Field::X0, x0), (Field::V0, v0), (Field::UMax, u_max)] {
            if !value.is_finite() {
                return Err(ProblemError::NotFinite { field, value });
            }
        }
        if u_max <= 0.0 {
            return Err(ProblemError::NonPositiveBound { value: u_max });
        }
        Ok(Problem { x0, v0, u_max })
    }

    /// Initial position.
    pub fn x0(&self) -> f64 {
        self.x0
    }

    /// Initial velocity.
    pub fn v0(&self) -> f64 {
        self.v0
    }

    /// Actuator bound: the control takes values in [−u_max, u_max].
    pub fn u_max(&self) -> f64 {
        self.u_max
    }
}
