//! Checking a student's answers against the exact ones: a number within the relative
//! tolerance, a count equal, a sign the same, a point within the tolerance on each
//! coordinate; with feedback that says why.

use super::definition::Definition;
use super::draw::Drawn;
use super::parts::{Answer, PartKind, Value};
use crate::http::contract::error::{ApiError, ProblemKind};
use serde::Serialize;
use utoipa::ToSchema;

/// The outcome of one part.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct PartResult {
    pub ask: &'static str,
    pub correct: bool,
    /// The exact answer, in the part's shape (a number, a count, "+"/"-", or {x, v}).
    #[schema(value_type = serde_json::Value)]
    pub expected: Value,
    /// The answer given, in the same shape; null when the part was left out.
    #[schema(value_type = serde_json::Value, required = true)]
    pub given: Option<Value>,
    /// Why the exact answer is what it is, and what a wrong one missed.
    pub feedback: String,
}

/// Reads the answers (`{"t_switch": 2.37, …}`) into one per asked part, in the asked
/// order; a part left out (or null) is `None`. A part not asked, or of the wrong shape, is
/// a 4xx naming `answers.<part>`.
pub fn read_answers(
    definition: &Definition,
    answers: serde_json::Value,
) -> Result<Vec<Option<Value>>, ApiError> {
    let serde_json::Value::Object(mut answers) = answers else {
        return Err(ApiError::parameter(
            ProblemKind::InvalidType,
            "answers",
            "answers must be an object of the asked parts and their values",
        ));
    };
    if let Some(name) = answers
        .keys()
        .find(|name| !definition.ask.iter().any(|part| part.ask == name.as_str()))
    {
        let asked: Vec<_> = definition.ask.iter().map(|part| part.ask).collect();
        return Err(ApiError::parameter(
            ProblemKind::UnknownParameter,
            &format!("answers.{name}"),
            format!(
                "answers.{name} is not asked; the parts asked are: {}",
                asked.join(", ")
            ),
        ));
    }
    definition
        .ask
        .iter()
        .map(|part| match answers.remove(part.ask) {
            None | Some(serde_json::Value::Null) => Ok(None),
            Some(value) => {
                read_value(part.kind, &format!("answers.{}", part.ask), &value).map(Some)
            }
        })
        .collect()
}

fn read_value(kind: PartKind, field: &str, value: &serde_json::Value) -> Result<Value, ApiError> {
    let number = |value: &serde_json::Value| value.as_f64().filter(|n| n.is_finite());
    let read = match kind {
        PartKind::Number => number(value).map(Value::Number),
        PartKind::Count => number(value)
            .filter(|n| *n >= 0.0 && n.fract() == 0.0 && *n <= 1e15)
            .map(|n| Value::Count(n as u64)),
        PartKind::Sign => match value.as_str() {
            Some("+") => Some(Value::Sign(true)),
            Some("-" | "−") => Some(Value::Sign(false)),
            _ => None,
        },
        PartKind::Point => match (
            value.get("x").and_then(number),
            value.get("v").and_then(number),
        ) {
            (Some(x), Some(v)) if value.as_object().is_some_and(|o| o.len() == 2) => {
                Some(Value::Point { x, v })
            }
            _ => None,
        },
    };
    read.ok_or_else(|| {
        let wanted = match kind {
            PartKind::Number => "a finite number",
            PartKind::Count => "a whole number ≥ 0",
            PartKind::Sign => "\"+\" or \"-\"",
            PartKind::Point => "an object {\"x\": number, \"v\": number}",
        };
        ApiError::parameter(
            ProblemKind::InvalidType,
            field,
            format!("{field} must be {wanted}, or null for no answer"),
        )
    })
}

/// Whether `given` is within `tolerance` of `expected`, relative to the larger of
/// `expected`'s magnitude and `scale`.
fn near(given: f64, expected: f64, scale: f64, tolerance: f64) -> bool {
    (given - expected).abs() <= tolerance * expected.abs().max(scale)
}

/// Whether a given answer is right.
pub fn is_correct(answer: &Answer, given: Value, tolerance: f64) -> bool {
    match (answer.value, given) {
        (Value::Number(expected), Value::Number(given)) => {
            near(given, expected, answer.scale[0], tolerance)
        }
        (Value::Count(expected), Value::Count(given)) => expected == given,
        (Value::Sign(expected), Value::Sign(given)) => expected == given,
        (Value::Point { x, v }, Value::Point { x: gx, v: gv }) => {
            near(gx, x, answer.scale[0], tolerance) && near(gv, v, answer.scale[1], tolerance)
        }
        _ => false,
    }
}

/// The feedback on one part.
fn feedback(answer: &Answer, given: Option<Value>, correct: bool, tolerance: f64) -> String {
    let Some(given) = given else {
        return format!("No answer given. {}", answer.why);
    };
    if correct {
        return format!("Right. {}", answer.why);
    }
    let slip = answer.slips.iter().find(|(value, _)| match (value, given) {
        (Value::Number(slip), Value::Number(given)) => near(given, *slip, 0.0, tolerance),
        (slip, given) => *slip == given,
    });
    match slip {
        Some((_, what)) => format!("Not quite: {what}. {}", answer.why),
        None => format!("Not quite. {}", answer.why),
    }
}

/// Every part checked, in the asked order.
pub fn check(definition: &Definition, drawn: &Drawn, given: &[Option<Value>]) -> Vec<PartResult> {
    drawn
        .answers
        .iter()
        .zip(given)
        .map(|(answer, given)| {
            let correct =
                given.is_some_and(|given| is_correct(answer, given, definition.tolerance));
            PartResult {
                ask: answer.ask,
                correct,
                expected: answer.value,
                given: *given,
                feedback: feedback(answer, *given, correct, definition.tolerance),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn number(value: f64) -> Answer {
        Answer::new("t_final", Value::Number(value), "why".to_owned()).slip(2.0 * value, "doubled")
    }

    #[test]
    fn a_number_is_right_within_the_relative_tolerance_only() {
        let answer = number(4.0);
        assert!(is_correct(&answer, Value::Number(4.039), 0.01));
        assert!(!is_correct(&answer, Value::Number(4.041), 0.01));
        assert!(!is_correct(&answer, Value::Count(4), 0.01));
    }

    #[test]
    fn a_point_is_right_relative_to_the_larger_of_itself_and_the_start() {
        let mut answer = Answer::new(
            "switch_point",
            Value::Point { x: 0.0, v: 2.0 },
            String::new(),
        );
        answer.scale = [10.0, 1.0];
        assert!(is_correct(
            &answer,
            Value::Point { x: 0.09, v: 2.019 },
            0.01
        ));
        assert!(!is_correct(&answer, Value::Point { x: 0.11, v: 2.0 }, 0.01));
        assert!(!is_correct(&answer, Value::Point { x: 0.0, v: 2.03 }, 0.01));
    }

    #[test]
    fn feedback_names_a_known_slip() {
        let answer = number(3.0);
        assert_eq!(
            feedback(&answer, Some(Value::Number(6.01)), false, 0.01),
            "Not quite: doubled. why"
        );
        assert_eq!(
            feedback(&answer, Some(Value::Number(9.0)), false, 0.01),
            "Not quite. why"
        );
        assert_eq!(feedback(&answer, None, false, 0.01), "No answer given. why");
        assert_eq!(
            feedback(&answer, Some(Value::Number(3.0)), true, 0.01),
            "Right. why"
        );
    }
}
