//! The checks that make a model's problem valid by construction: a number is finite, a
//! bound is strictly positive (or strictly negative). Each model names its parameters;
//! the rules are stated once, here, and refused with the one [`ProblemError`].

use crate::control::problem::ProblemError;

/// `value`, if it is finite.
pub(crate) fn finite<P>(field: P, value: f64) -> Result<f64, ProblemError<P>> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ProblemError::NotFinite { field, value })
    }
}

/// `value`, if it is finite and greater than 0.
pub(crate) fn positive<P: Copy>(field: P, value: f64) -> Result<f64, ProblemError<P>> {
    if finite(field, value)? > 0.0 {
        Ok(value)
    } else {
        Err(ProblemError::NotPositive { field, value })
    }
}

/// `value`, if it is finite and less than 0.
pub(crate) fn negative<P: Copy>(field: P, value: f64) -> Result<f64, ProblemError<P>> {
    if finite(field, value)? < 0.0 {
        Ok(value)
    } else {
        Err(ProblemError::NotNegative { field, value })
    }
}
