//! What a model gives the exercises: the parts a teacher may ask, and for one problem
//! the exact answer of each part, why it is so, and the values common slips give.

use crate::control::Arcs;
use crate::http::contract::error::ApiError;
use crate::http::contract::params::Params;
use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};
use utoipa::ToSchema;

/// The shape of a part's answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PartKind {
    /// A number, right within the exercise's relative tolerance.
    Number,
    /// A whole number, right when equal.
    Count,
    /// `+` or `-`, right when the same.
    Sign,
    /// A phase-plane point `{x, v}`, each coordinate within the tolerance relative to
    /// the larger of its own magnitude and the start's.
    Point,
}

/// One part a model can ask.
#[derive(Debug, Serialize, ToSchema)]
pub struct Part {
    /// Its name in `ask`, in the answers and in the page's input names.
    pub ask: &'static str,
    pub kind: PartKind,
    /// What it asks, in words.
    pub label: &'static str,
    /// The unit of its value, if it has one.
    #[schema(required = true)]
    pub unit: Option<&'static str>,
}

impl Part {
    /// A number, in `unit`.
    pub const fn number(ask: &'static str, label: &'static str, unit: &'static str) -> Part {
        Part {
            ask,
            kind: PartKind::Number,
            label,
            unit: Some(unit),
        }
    }

    /// A whole number of something, without a unit.
    pub const fn count(ask: &'static str, label: &'static str) -> Part {
        Part {
            ask,
            kind: PartKind::Count,
            label,
            unit: None,
        }
    }

    /// The least time, which every model asks first (`label` says to what).
    pub const fn t_final(label: &'static str) -> Part {
        Part::number("t_final", label, "s")
    }
}

/// The answers of a model's exercise for the problem in `params`: none for a start at
/// the target (there is nothing to ask), else those `ask` reads off the solution.
pub fn answered<P, S: Arcs>(
    params: &mut Params,
    problem: fn(&mut Params) -> Result<P, ApiError>,
    solved: fn(&P) -> Result<S, ApiError>,
    ask: fn(&P, &S) -> Vec<Answer>,
) -> Result<Vec<Answer>, ApiError> {
    let problem = problem(params)?;
    let solution = solved(&problem)?;
    if solution.t_final() <= 0.0 {
        return Ok(Vec::new());
    }
    Ok(ask(&problem, &solution))
}

/// How many times the control switches.
pub const SWITCHES: Part = Part::count("switches", "How many times the control switches");

/// An answer's value, in the part's shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Number(f64),
    Count(u64),
    /// True for `+`.
    Sign(bool),
    Point {
        x: f64,
        v: f64,
    },
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match *self {
            Value::Number(number) => serializer.serialize_f64(number),
            Value::Count(count) => serializer.serialize_u64(count),
            Value::Sign(positive) => serializer.serialize_str(if positive { "+" } else { "-" }),
            Value::Point { x, v } => {
                let mut point = serializer.serialize_struct("Point", 2)?;
                point.serialize_field("x", &x)?;
                point.serialize_field("v", &v)?;
                point.end()
            }
        }
    }
}

/// The exact answer of one part for one problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Answer {
    pub ask: &'static str,
    pub value: Value,
    /// The scale each coordinate's tolerance is relative to, beyond its own magnitude
    /// (the start's magnitude for a point; 0 otherwise).
    pub scale: [f64; 2],
    /// Why the answer is what it is, in a sentence or two.
    pub why: String,
    /// Values a common slip gives, with what that slip is.
    pub slips: Vec<(Value, String)>,
}

impl Answer {
    /// A part whose tolerance is relative to its own magnitude alone.
    pub fn new(ask: &'static str, value: Value, why: String) -> Answer {
        Answer {
            ask,
            value,
            scale: [0.0, 0.0],
            why,
            slips: Vec::new(),
        }
    }

    /// With a slip: a value a common mistake gives, and what that mistake is.
    pub fn slip(mut self, value: f64, what: &str) -> Answer {
        self.slips.push((Value::Number(value), what.to_owned()));
        self
    }
}

/// A number for a sentence: three decimals, the minus sign as typeset.
pub fn shown(value: f64) -> String {
    let text = format!("{value:.3}");
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().any(|b| b.is_ascii_digit() && b != b'0') => format!("−{rest}"),
        Some(rest) => rest.to_owned(),
        None => text,
    }
}

/// How often something happens, in words: "never", "once", "twice", "3 times".
pub fn how_often(count: usize) -> String {
    match count {
        0 => "never".to_owned(),
        1 => "once".to_owned(),
        2 => "twice".to_owned(),
        n => format!("{n} times"),
    }
}

/// How often the control changes, and when: "never", "once, at t = 1.000 s".
pub fn switched(count: usize, times: impl Iterator<Item = f64>) -> String {
    match count {
        0 => how_often(0),
        _ => format!("{}, at {}", how_often(count), instants(times)),
    }
}

/// Instants for a sentence: "t = 1.000 s", "t = 1.000, 2.000 and 3.000 s".
pub fn instants(times: impl Iterator<Item = f64>) -> String {
    let shown: Vec<String> = times.map(shown).collect();
    match shown.as_slice() {
        [] => String::new(),
        [one] => format!("t = {one} s"),
        [init @ .., last] => format!("t = {} and {last} s", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_is_written_in_its_parts_shape() {
        let json = |value: Value| serde_json::to_string(&value).unwrap();
        assert_eq!(json(Value::Number(2.5)), "2.5");
        assert_eq!(json(Value::Count(3)), "3");
        assert_eq!(json(Value::Sign(false)), "\"-\"");
        assert_eq!(
            json(Value::Point { x: 1.0, v: -0.5 }),
            r#"{"x":1.0,"v":-0.5}"#
        );
    }

    #[test]
    fn a_number_in_a_sentence_has_three_decimals_and_a_true_minus() {
        assert_eq!(shown(-2.36604), "−2.366");
        assert_eq!(shown(1.0), "1.000");
        assert_eq!(shown(-0.0001), "0.000");
        assert_eq!(
            instants([1.0, 2.5, 3.0].into_iter()),
            "t = 1.000, 2.500 and 3.000 s"
        );
        assert_eq!(how_often(2), "twice");
    }
}
