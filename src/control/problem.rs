//! The error every model's problem is refused with: which parameter, and the rule it
//! broke. Each model names its parameters (an enum implementing [`ProblemParameter`])
//! and aliases `ProblemError<its Parameter>`; the checks that raise the common rules
//! are in `numeric::checks`.

use std::fmt;

/// A parameter of a model's problem, as the API spells it.
pub trait ProblemParameter: Copy + fmt::Debug {
    /// The parameter's name in the API (`x0`, `u_max`, …).
    fn name(self) -> &'static str;
}

/// Why a model's problem could not be built: which parameter, and the rule it broke.
#[derive(Debug, Clone, PartialEq)]
pub enum ProblemError<P> {
    /// The parameter is NaN or infinite.
    NotFinite { field: P, value: f64 },
    /// A bound that must be strictly positive is zero or negative.
    NotPositive { field: P, value: f64 },
    /// A bound that must be strictly negative is zero or positive.
    NotNegative { field: P, value: f64 },
    /// A rule of the model's own, which ties the parameter to the others (a target
    /// within the limits, a rope length whose frequency is a number, a move that goes
    /// somewhere); `message` says what is allowed.
    Rule {
        field: P,
        value: f64,
        message: String,
    },
}

impl<P: Copy> ProblemError<P> {
    /// The parameter the error is about.
    pub fn field(&self) -> P {
        self.subject().0
    }

    /// The value it was given.
    pub fn value(&self) -> f64 {
        self.subject().1
    }

    /// The parameter and its value, which every kind of error names.
    fn subject(&self) -> (P, f64) {
        match self {
            ProblemError::NotFinite { field, value }
            | ProblemError::NotPositive { field, value }
            | ProblemError::NotNegative { field, value }
            | ProblemError::Rule { field, value, .. } => (*field, *value),
        }
    }
}

impl<P: ProblemParameter> fmt::Display for ProblemError<P> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProblemError::NotFinite { field, value } => {
                write!(f, "{} must be a finite number (got {value})", field.name())
            }
            ProblemError::NotPositive { field, value } => {
                write!(f, "{} must be greater than 0 (got {value})", field.name())
            }
            ProblemError::NotNegative { field, value } => {
                write!(f, "{} must be less than 0 (got {value})", field.name())
            }
            ProblemError::Rule { message, .. } => f.write_str(message),
        }
    }
}

impl<P: ProblemParameter> std::error::Error for ProblemError<P> {}
