//! An exercise's definition: which model, which parts, the ranges the problems are drawn
//! from. It is read strictly (every fault a 4xx naming the field), and written as its
//! code: the definition itself, encoded, so that no state is kept.

use super::parts::Part;
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::JsonItem;
use crate::http::contract::spec::{Kind, Spec};
use crate::http::exercise::Exercise;
use crate::http::models::{Model, exercised};
use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use serde_json::{Map, Value, json};

/// The tolerance when a definition gives none: 1 %.
pub const DEFAULT_TOLERANCE: f64 = 0.01;
/// The largest relative tolerance a definition may give.
pub const MAX_TOLERANCE: f64 = 0.5;
/// The longest title.
pub const MAX_TITLE_CHARS: usize = 120;
/// The most grid points a range may hold, so that a drawn index is exact.
const MAX_GRID_POINTS: f64 = 1e12;
/// The longest code read.
pub const MAX_CODE_CHARS: usize = 2048;
/// The code's version prefix.
const VERSION: &str = "1.";

/// A checked definition.
#[derive(Clone)]
pub struct Definition {
    pub model: &'static Model,
    /// The model's exercise: its parts and answers.
    pub exercise: &'static Exercise,
    /// The asked parts, in the order given.
    pub ask: Vec<&'static Part>,
    /// The drawn parameters with their ranges, in the model's parameter order.
    pub ranges: Vec<(&'static Spec, f64, f64)>,
    /// The fixed parameters, in the model's parameter order.
    pub fixed: Vec<(&'static Spec, f64)>,
    /// The grid the drawn values lie on.
    pub step: f64,
    /// The relative tolerance of a number.
    pub tolerance: f64,
    pub title: String,
}

impl std::fmt::Debug for Definition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.to_json().to_string())
    }
}

/// A 422 naming `field`, whose detail starts with the field when it does not name it.
fn invalid(field: &str, detail: impl Into<String>) -> ApiError {
    let detail = detail.into();
    let detail = if detail.contains(field) {
        detail
    } else {
        format!("{field}: {detail}")
    };
    ApiError::parameter(ProblemKind::OutOfRange, field, detail)
}

fn mistyped(field: &str, wanted: &str) -> ApiError {
    ApiError::parameter(
        ProblemKind::InvalidType,
        field,
        format!("{field} must be {wanted}"),
    )
}

/// The models that take exercises, by their exercise key.
pub fn model_keys() -> Vec<&'static str> {
    exercised().map(|(_, exercise)| exercise.key).collect()
}

/// The problem parameters of `model` a definition may range or fix: its solve's numbers.
pub fn numeric_specs(model: &Model) -> impl Iterator<Item = &'static Spec> {
    model.operations[0]
        .params
        .iter()
        .copied()
        .filter(|spec| matches!(spec.kind, Kind::Number { .. }))
}

impl Definition {
    /// Reads a definition from a JSON object's entries.
    pub fn read(item: JsonItem) -> Result<Definition, ApiError> {
        let JsonItem::Object(entries) = item else {
            return Err(ApiError::new(
                ProblemKind::MalformedRequest,
                "an exercise definition is a JSON object",
            ));
        };
        let mut fields = Fields::new(entries)?;
        let (model, exercise) = read_model(fields.take("model"))?;
        let ask = read_ask(model, exercise, fields.take("ask"))?;
        let step = read_step(fields.take("step"))?;
        let ranges = read_ranges(model, fields.take("ranges"), step)?;
        let fixed = read_fixed(model, fields.take("fixed"), &ranges)?;
        let tolerance = read_tolerance(fields.take("tolerance"))?;
        let title = read_title(model, fields.take("title"))?;
        let definition = Definition {
            model,
            exercise,
            ask,
            ranges,
            fixed,
            step,
            tolerance,
            title,
        };
        definition.require_every_parameter()?;
        Ok(definition)
    }

    /// Every required parameter of the model is drawn or fixed.
    fn require_every_parameter(&self) -> Result<(), ApiError> {
        for spec in numeric_specs(self.model).filter(|spec| spec.required) {
            if !self.names().any(|name| name == spec.name) {
                return Err(ApiError::parameter(
                    ProblemKind::MissingParameter,
                    "ranges",
                    format!(
                        "{} is required by the {}: give it a range in ranges or a value in fixed",
                        spec.name, self.model.name
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The names of the drawn and fixed parameters.
    pub fn names(&self) -> impl Iterator<Item = &'static str> + '_ {
        let drawn = self.ranges.iter().map(|(spec, _, _)| spec.name);
        drawn.chain(self.fixed.iter().map(|(spec, _)| spec.name))
    }

    /// The definition as canonical JSON, as its code holds it.
    pub fn to_json(&self) -> Value {
        let ranges: Map<String, Value> = self
            .ranges
            .iter()
            .map(|(spec, lo, hi)| (spec.name.to_owned(), json!([lo, hi])))
            .collect();
        let fixed: Map<String, Value> = self
            .fixed
            .iter()
            .map(|(spec, value)| (spec.name.to_owned(), json!(value)))
            .collect();
        json!({
            "model": self.exercise.key,
            "ask": self.ask.iter().map(|part| part.ask).collect::<Vec<_>>(),
            "ranges": ranges,
            "fixed": fixed,
            "step": self.step,
            "tolerance": self.tolerance,
            "title": self.title,
        })
    }

    /// The code: a version prefix, then in URL-safe base64 the definition as a JSON
    /// array, `[model, [part indices], ranges, fixed, step, tolerance, title]`.
    pub fn code(&self) -> String {
        let full = self.to_json();
        let parts = self.exercise.parts;
        let asked: Vec<usize> = self
            .ask
            .iter()
            .filter_map(|part| parts.iter().position(|other| other.ask == part.ask))
            .collect();
        let compact = json!([
            self.exercise.key,
            asked,
            full["ranges"],
            full["fixed"],
            self.step,
            self.tolerance,
            self.title,
        ]);
        format!("{VERSION}{}", URL_SAFE_NO_PAD.encode(compact.to_string()))
    }

    /// Reads a code back; any fault is a 422 naming `field` (`e`).
    pub fn decode(code: &str, field: &str) -> Result<Definition, ApiError> {
        let bad = |why: &str| invalid(field, format!("{field} is not an exercise code: {why}"));
        if code.len() > MAX_CODE_CHARS {
            return Err(bad(&format!("longer than {MAX_CODE_CHARS} characters")));
        }
        let body = code
            .strip_prefix(VERSION)
            .ok_or_else(|| bad("it does not start with 1."))?;
        let bytes = URL_SAFE_NO_PAD
            .decode(body)
            .map_err(|_| bad("not URL-safe base64"))?;
        let Ok(Value::Array(items)) = serde_json::from_slice::<Value>(&bytes) else {
            return Err(bad("not a JSON array"));
        };
        let [model, asked, ranges, fixed, step, tolerance, title]: [Value; 7] =
            items.try_into().map_err(|_| bad("not seven fields"))?;
        let parts = exercised()
            .find(|(_, exercise)| Some(exercise.key) == model.as_str())
            .map(|(_, exercise)| exercise.parts)
            .ok_or_else(|| bad("no such model"))?;
        let ask = asked
            .as_array()
            .ok_or_else(|| bad("no list of parts"))?
            .iter()
            .map(|index| {
                let index = index.as_u64().and_then(|i| usize::try_from(i).ok());
                index
                    .and_then(|i| parts.get(i))
                    .map(|part| Value::from(part.ask))
                    .ok_or_else(|| bad("no such part"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let entries = [
            ("model", model),
            ("ask", Value::Array(ask)),
            ("ranges", ranges),
            ("fixed", fixed),
            ("step", step),
            ("tolerance", tolerance),
            ("title", title),
        ];
        let entries = entries
            .into_iter()
            .map(|(name, value)| (name.to_owned(), value))
            .collect();
        Definition::read(JsonItem::Object(entries)).map_err(|err| {
            bad(&format!(
                "{}: {}",
                err.parameter.as_deref().unwrap_or("definition"),
                err.detail
            ))
        })
    }
}

/// A definition's top-level fields, each taken once; an unknown one is refused.
struct Fields(Vec<(String, Value)>);

const FIELDS: [&str; 7] = [
    "model",
    "ask",
    "ranges",
    "fixed",
    "step",
    "tolerance",
    "title",
];

impl Fields {
    fn new(entries: Vec<(String, Value)>) -> Result<Fields, ApiError> {
        for (index, (name, _)) in entries.iter().enumerate() {
            if !FIELDS.contains(&name.as_str()) {
                return Err(ApiError::parameter(
                    ProblemKind::UnknownParameter,
                    name,
                    format!(
                        "unknown field {name:?}; a definition has: {}",
                        FIELDS.join(", ")
                    ),
                ));
            }
            if entries[..index].iter().any(|(earlier, _)| earlier == name) {
                return Err(ApiError::parameter(
                    ProblemKind::DuplicateParameter,
                    name,
                    format!("{name} is given more than once"),
                ));
            }
        }
        Ok(Fields(entries))
    }

    /// The field's value; a null is an absent field.
    fn take(&mut self, name: &str) -> Option<Value> {
        let index = self.0.iter().position(|(key, _)| key == name)?;
        Some(self.0.swap_remove(index).1).filter(|value| !value.is_null())
    }
}

fn read_model(value: Option<Value>) -> Result<(&'static Model, &'static Exercise), ApiError> {
    let keys = model_keys().join(", ");
    let Some(value) = value else {
        return Err(ApiError::parameter(
            ProblemKind::MissingParameter,
            "model",
            format!("model is required: one of {keys}"),
        ));
    };
    let key = value
        .as_str()
        .ok_or_else(|| mistyped("model", &format!("one of {keys}")))?;
    exercised()
        .find(|(_, exercise)| exercise.key == key)
        .ok_or_else(|| {
            invalid(
                "model",
                format!("model must be one of {keys} (got {key:?})"),
            )
        })
}

fn read_ask(
    model: &Model,
    exercise: &'static Exercise,
    value: Option<Value>,
) -> Result<Vec<&'static Part>, ApiError> {
    let parts = exercise.parts;
    let names = parts
        .iter()
        .map(|part| part.ask)
        .collect::<Vec<_>>()
        .join(", ");
    let wanted = format!("a list of the {}'s parts: {names}", model.name);
    let Some(value) = value else {
        return Err(ApiError::parameter(
            ProblemKind::MissingParameter,
            "ask",
            format!("ask is required: {wanted}"),
        ));
    };
    let list = value.as_array().ok_or_else(|| mistyped("ask", &wanted))?;
    if list.is_empty() {
        return Err(invalid("ask", format!("ask must not be empty: {wanted}")));
    }
    let mut asked: Vec<&'static Part> = Vec::new();
    for item in list {
        let name = item.as_str().ok_or_else(|| mistyped("ask", &wanted))?;
        let part = parts.iter().find(|part| part.ask == name).ok_or_else(|| {
            invalid(
                "ask",
                format!("{name:?} is not a part of the {}; {wanted}", model.name),
            )
        })?;
        if asked.iter().any(|earlier| earlier.ask == name) {
            return Err(invalid("ask", format!("{name} is asked twice")));
        }
        asked.push(part);
    }
    Ok(asked)
}

fn read_number(field: &str, value: &Value) -> Result<f64, ApiError> {
    value
        .as_f64()
        .filter(|number| number.is_finite())
        .ok_or_else(|| mistyped(field, "a finite number"))
}

fn read_step(value: Option<Value>) -> Result<f64, ApiError> {
    let Some(value) = value else {
        return Err(ApiError::parameter(
            ProblemKind::MissingParameter,
            "step",
            "step is required: the grid the drawn values lie on (> 0), such as 0.5",
        ));
    };
    let step = read_number("step", &value)?;
    if step > 0.0 && step <= 1e6 {
        Ok(step)
    } else {
        Err(invalid(
            "step",
            format!("step must be in (0, 1e6] (got {step})"),
        ))
    }
}

/// The allowed range of a spec.
fn allowed(spec: &Spec) -> (f64, f64) {
    match spec.kind {
        Kind::Number { min, max } => (min, max),
        _ => (f64::NEG_INFINITY, f64::INFINITY),
    }
}

/// The spec of `name` among the model's problem parameters, or a 422 naming `field`.
fn problem_spec(model: &Model, name: &str, field: &str) -> Result<&'static Spec, ApiError> {
    numeric_specs(model)
        .find(|spec| spec.name == name)
        .ok_or_else(|| {
            let names: Vec<_> = numeric_specs(model).map(|spec| spec.name).collect();
            ApiError::parameter(
                ProblemKind::UnknownParameter,
                field,
                format!(
                    "{field}: {name} is not a parameter of the {}; it has: {}",
                    model.name,
                    names.join(", ")
                ),
            )
        })
}

/// `value` within the spec's allowed range, or a 422 naming `field`.
fn within(spec: &Spec, field: &str, value: f64) -> Result<f64, ApiError> {
    let (min, max) = allowed(spec);
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(invalid(
            field,
            format!("{field} must be within [{min}, {max}] (got {value})"),
        ))
    }
}

/// The entries of an optional JSON object field, in the model's parameter order.
fn entries(
    model: &Model,
    name: &str,
    value: Option<Value>,
) -> Result<Vec<(&'static Spec, Value)>, ApiError> {
    let Some(value) = value else {
        return Ok(Vec::new());
    };
    let Value::Object(map) = value else {
        return Err(mistyped(name, "an object of parameter names"));
    };
    let mut read = Vec::new();
    for (key, value) in map {
        let field = format!("{name}.{key}");
        read.push((problem_spec(model, &key, &field)?, value));
    }
    let order: Vec<_> = numeric_specs(model).collect();
    read.sort_by_key(|(spec, _)| order.iter().position(|other| std::ptr::eq(*other, *spec)));
    Ok(read)
}

fn read_ranges(
    model: &Model,
    value: Option<Value>,
    step: f64,
) -> Result<Vec<(&'static Spec, f64, f64)>, ApiError> {
    let mut ranges = Vec::new();
    for (spec, value) in entries(model, "ranges", value)? {
        let field = format!("ranges.{}", spec.name);
        let pair = value
            .as_array()
            .filter(|pair| pair.len() == 2)
            .ok_or_else(|| mistyped(&field, "a pair [min, max]"))?;
        let lo = within(spec, &field, read_number(&field, &pair[0])?)?;
        let hi = within(spec, &field, read_number(&field, &pair[1])?)?;
        if lo > hi {
            return Err(invalid(
                &field,
                format!("{field}: min {lo} is above max {hi}"),
            ));
        }
        let (first, last) = ((lo / step).ceil(), (hi / step).floor());
        if first > last {
            return Err(invalid(
                &field,
                format!("no multiple of step {step} lies in [{lo}, {hi}]"),
            ));
        }
        if last - first >= MAX_GRID_POINTS {
            return Err(invalid(
                &field,
                format!("[{lo}, {hi}] holds more than {MAX_GRID_POINTS} steps of {step}"),
            ));
        }
        ranges.push((spec, lo, hi));
    }
    Ok(ranges)
}

fn read_fixed(
    model: &Model,
    value: Option<Value>,
    ranges: &[(&'static Spec, f64, f64)],
) -> Result<Vec<(&'static Spec, f64)>, ApiError> {
    let mut fixed = Vec::new();
    for (spec, value) in entries(model, "fixed", value)? {
        let field = format!("fixed.{}", spec.name);
        if ranges
            .iter()
            .any(|(drawn, _, _)| std::ptr::eq(*drawn, spec))
        {
            return Err(invalid(
                &field,
                format!("{} is both drawn and fixed", spec.name),
            ));
        }
        fixed.push((spec, within(spec, &field, read_number(&field, &value)?)?));
    }
    Ok(fixed)
}

fn read_tolerance(value: Option<Value>) -> Result<f64, ApiError> {
    let Some(value) = value else {
        return Ok(DEFAULT_TOLERANCE);
    };
    let tolerance = read_number("tolerance", &value)?;
    if tolerance > 0.0 && tolerance <= MAX_TOLERANCE {
        Ok(tolerance)
    } else {
        Err(invalid(
            "tolerance",
            format!("tolerance must be in (0, {MAX_TOLERANCE}] (got {tolerance})"),
        ))
    }
}

fn read_title(model: &Model, value: Option<Value>) -> Result<String, ApiError> {
    let Some(value) = value else {
        return Ok(format!("Time-optimal control: the {}", model.name));
    };
    let title = value.as_str().ok_or_else(|| {
        mistyped(
            "title",
            &format!("text of at most {MAX_TITLE_CHARS} characters"),
        )
    })?;
    let title = title.trim();
    if title.is_empty() || title.chars().count() > MAX_TITLE_CHARS {
        return Err(invalid(
            "title",
            format!("title must be 1 to {MAX_TITLE_CHARS} characters"),
        ));
    }
    if title.chars().any(char::is_control) {
        return Err(invalid("title", "title must not hold control characters"));
    }
    Ok(title.to_owned())
}
