//! The checks that make a model's problem valid by construction: a number is finite, a
//! bound is strictly positive. Each model names its fields and its error; the rules are
//! stated once, here.

/// A field of a model's problem, and the errors that name it.
pub(crate) trait ProblemField: Copy {
    /// The model's problem error.
    type Error;
    /// `value` (NaN or infinite) is not a number the field takes.
    fn not_finite(self, value: f64) -> Self::Error;
    /// `value` is zero or negative where the field is a bound.
    fn not_positive(self, value: f64) -> Self::Error;
}

/// `value`, if it is finite.
pub(crate) fn finite<F: ProblemField>(field: F, value: f64) -> Result<f64, F::Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(field.not_finite(value))
    }
}

/// `value`, if it is finite and greater than 0.
pub(crate) fn positive<F: ProblemField>(field: F, value: f64) -> Result<f64, F::Error> {
    if finite(field, value)? > 0.0 {
        Ok(value)
    } else {
        Err(field.not_positive(value))
    }
}
