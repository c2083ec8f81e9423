//! The parser: one [`Params`] from a query string, a JSON body or a batch item, read
//! once each by the strict rules of the module documentation.

use super::json::{Entries, JsonItem};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::spec::{self, Kind, Operation, Spec};
use axum::http::{HeaderMap, header};
use std::fmt;

/// A raw value as it arrived.
#[derive(Debug, Clone, PartialEq)]
enum Raw {
    /// From a query string: always text.
    Text(String),
    /// From a JSON body: a JSON value of any type.
    Json(serde_json::Value),
}

/// The allowed range of a number parameter, inclusive at both ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
}

impl Range {
    pub const fn new(min: f64, max: f64) -> Range {
        Range { min, max }
    }

    fn contains(self, value: f64) -> bool {
        value >= self.min && value <= self.max
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} to {}", Short(self.min), Short(self.max))
    }
}

/// A number as a person writes it: `1e12`, not `1000000000000`.
struct Short(f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude != 0.0 && !(1e-3..1e6).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// The parameters of one request, checked against the names the operation accepts.
#[derive(Debug)]
pub struct Params {
    entries: Vec<(String, Raw)>,
}

impl Params {
    /// Parses a query string (`None` is an empty one).
    pub fn from_query(query: Option<&str>, allowed: &Operation) -> Result<Params, ApiError> {
        let entries = form_urlencoded::parse(query.unwrap_or("").as_bytes())
            .map(|(name, value)| (name.into_owned(), Raw::Text(value.into_owned())))
            .collect();
        Params::checked(entries, allowed)
    }

    /// Parses a `POST` body: it must be declared `application/json` and hold one JSON
    /// object whose keys are parameter names.
    pub fn from_json_body(
        headers: &HeaderMap,
        body: &[u8],
        allowed: &Operation,
    ) -> Result<Params, ApiError> {
        if !is_json_content_type(headers) {
            return Err(ApiError::new(
                ProblemKind::UnsupportedMediaType,
                "a POST body must be a JSON object sent with Content-Type: application/json",
            ));
        }
        let Entries(entries) = serde_json::from_slice(body).map_err(|err| {
            ApiError::new(
                ProblemKind::MalformedRequest,
                format!("the body is not a valid JSON object of parameters: {err}"),
            )
        })?;
        let entries = entries
            .into_iter()
            .map(|(name, value)| (name, Raw::Json(value)))
            .collect();
        Params::checked(entries, allowed)
    }

    /// Reads one JSON value that should be an object of parameters (a batch item),
    /// with the same rules as a `POST` body.
    pub fn from_json_item(item: JsonItem, allowed: &Operation) -> Result<Params, ApiError> {
        match item {
            JsonItem::Object(entries) => Params::checked(
                entries
                    .into_iter()
                    .map(|(name, value)| (name, Raw::Json(value)))
                    .collect(),
                allowed,
            ),
            JsonItem::NotAnObject(kind) => Err(ApiError::new(
                ProblemKind::MalformedRequest,
                format!("an item must be a JSON object of parameters (got {kind})"),
            )),
        }
    }

    fn checked(entries: Vec<(String, Raw)>, allowed: &Operation) -> Result<Params, ApiError> {
        for (index, (name, _)) in entries.iter().enumerate() {
            if allowed.spec(name).is_none() {
                return Err(ApiError::parameter(
                    ProblemKind::UnknownParameter,
                    name,
                    format!(
                        "unknown parameter {}; this operation accepts: {}",
                        quoted(name),
                        allowed.names().collect::<Vec<_>>().join(", ")
                    ),
                ));
            }
            if entries[..index].iter().any(|(earlier, _)| earlier == name) {
                return Err(ApiError::parameter(
                    ProblemKind::DuplicateParameter,
                    name,
                    format!("{name} is given more than once; give each parameter once"),
                ));
            }
        }
        Ok(Params { entries })
    }

    fn take(&mut self, name: &str) -> Option<Raw> {
        let index = self.entries.iter().position(|(key, _)| key == name)?;
        Some(self.entries.swap_remove(index).1)
    }

    /// A required finite number within the spec's range.
    pub fn number(&mut self, spec: &Spec) -> Result<f64, ApiError> {
        let range = number_range(spec);
        match self.take(spec.name) {
            Some(raw) => parse_number(spec.name, raw, range),
            None => Err(ApiError::parameter(
                ProblemKind::MissingParameter,
                spec.name,
                format!("{} is required: a number from {range}", spec.name),
            )),
        }
    }

    /// An optional finite number within the spec's range.
    pub fn optional_number(&mut self, spec: &Spec) -> Result<Option<f64>, ApiError> {
        let range = number_range(spec);
        self.take(spec.name)
            .map(|raw| parse_number(spec.name, raw, range))
            .transpose()
    }

    /// A number per spec, in order: a required one must be given, any other falls back
    /// to its spec's default when absent.
    pub fn numbers_of<const N: usize>(&mut self, specs: [&Spec; N]) -> Result<[f64; N], ApiError> {
        let mut values = [0.0; N];
        for (value, spec) in values.iter_mut().zip(specs) {
            *value = if spec.required {
                self.number(spec)?
            } else {
                self.number_or_default(spec)?
            };
        }
        Ok(values)
    }

    /// An optional number per spec, in order (`None` for each one absent).
    pub fn optional_numbers_of<const N: usize>(
        &mut self,
        specs: [&Spec; N],
    ) -> Result<[Option<f64>; N], ApiError> {
        let mut values = [None; N];
        for (value, spec) in values.iter_mut().zip(specs) {
            *value = self.optional_number(spec)?;
        }
        Ok(values)
    }

    /// An optional number, or the spec's default when absent.
    pub fn number_or_default(&mut self, spec: &Spec) -> Result<f64, ApiError> {
        Ok(self
            .optional_number(spec)?
            .unwrap_or_else(|| spec::number_default(spec)))
    }

    /// An optional count, or the spec's default when absent.
    pub fn count_or_default(&mut self, spec: &Spec) -> Result<u64, ApiError> {
        Ok(self
            .optional_count(spec)?
            .unwrap_or_else(|| spec::count_default(spec)))
    }

    /// An optional flag, or the spec's default when absent.
    pub fn flag_or_default(&mut self, spec: &Spec) -> Result<bool, ApiError> {
        Ok(self
            .optional_flag(spec)?
            .unwrap_or_else(|| spec::flag_default(spec)))
    }

    /// An optional choice, or the spec's default when absent.
    pub fn choice_or_default(&mut self, spec: &Spec) -> Result<&'static str, ApiError> {
        Ok(self
            .optional_choice(spec)?
            .unwrap_or_else(|| spec::choice_default(spec)))
    }

    /// Whether a parameter was given (without reading it).
    pub fn has(&self, spec: &Spec) -> bool {
        self.entries.iter().any(|(key, _)| key == spec.name)
    }

    /// An optional `true` or `false` (JSON booleans, or those words in a query).
    pub fn optional_flag(&mut self, spec: &Spec) -> Result<Option<bool>, ApiError> {
        let name = spec.name;
        let Some(raw) = self.take(name) else {
            return Ok(None);
        };
        match &raw {
            Raw::Text(text) if text == "true" => Ok(Some(true)),
            Raw::Text(text) if text == "false" => Ok(Some(false)),
            Raw::Json(serde_json::Value::Bool(value)) => Ok(Some(*value)),
            _ => Err(ApiError::parameter(
                ProblemKind::InvalidType,
                name,
                format!("{name} must be true or false (got {})", display_raw(&raw)),
            )),
        }
    }

    /// An optional whole number within the spec's range.
    pub fn optional_count(&mut self, spec: &Spec) -> Result<Option<u64>, ApiError> {
        let name = spec.name;
        let (min, max) = match spec.kind {
            Kind::Count { min, max } => (min, max),
            _ => (0, u64::MAX),
        };
        let Some(raw) = self.take(name) else {
            return Ok(None);
        };
        // The message is built only on failure: a valid request allocates no error text.
        let fail = |kind| {
            ApiError::parameter(
                kind,
                name,
                format!(
                    "{name} must be a whole number from {min} to {max} (got {})",
                    display_raw(&raw)
                ),
            )
        };
        let value = match &raw {
            Raw::Text(text) => text.trim().parse::<u64>().ok(),
            // JSON has one number type: 1596.0 is the integer 1596 (as JSON Schema's
            // `integer` says), a whole-valued float is a count.
            Raw::Json(value) => value.as_u64().or_else(|| {
                value
                    .as_f64()
                    .filter(|f| f.fract() == 0.0 && (0.0..=u64::MAX as f64).contains(f))
                    .map(|f| f as u64)
            }),
        };
        match value {
            Some(value) if (min..=max).contains(&value) => Ok(Some(value)),
            Some(_) => Err(fail(ProblemKind::OutOfRange)),
            None => {
                let negative_or_fraction = match &raw {
                    Raw::Text(text) => text.trim().parse::<f64>().is_ok(),
                    Raw::Json(value) => value.is_number(),
                };
                Err(fail(if negative_or_fraction {
                    ProblemKind::OutOfRange
                } else {
                    ProblemKind::InvalidType
                }))
            }
        }
    }

    /// An optional list of numbers, each within the spec's range, at most the spec's
    /// length: comma-separated text in a query (an empty text is no numbers), an array
    /// in JSON.
    pub fn optional_numbers(&mut self, spec: &Spec) -> Result<Option<Vec<f64>>, ApiError> {
        let name = spec.name;
        let (range, max_len) = match spec.kind {
            Kind::Numbers { min, max, max_len } => (Range::new(min, max), max_len),
            _ => (Range::new(f64::MIN, f64::MAX), usize::MAX),
        };
        let Some(raw) = self.take(name) else {
            return Ok(None);
        };
        let items: Vec<Raw> = match &raw {
            Raw::Text(text) if text.trim().is_empty() => Vec::new(),
            Raw::Text(text) => text
                .split(',')
                .map(|item| Raw::Text(item.to_owned()))
                .collect(),
            Raw::Json(serde_json::Value::Array(values)) => {
                values.iter().cloned().map(Raw::Json).collect()
            }
            Raw::Json(_) => {
                return Err(ApiError::parameter(
                    ProblemKind::InvalidType,
                    name,
                    format!(
                        "{name} must be an array of numbers from {range} (got {})",
                        display_raw(&raw)
                    ),
                ));
            }
        };
        if items.len() > max_len {
            return Err(ApiError::parameter(
                ProblemKind::OutOfRange,
                name,
                format!(
                    "{name} may hold at most {max_len} numbers (got {})",
                    items.len()
                ),
            ));
        }
        items
            .into_iter()
            .map(|item| parse_number(name, item, range))
            .collect::<Result<Vec<f64>, ApiError>>()
            .map(Some)
    }

    /// An optional list of objects (a POST body's), each read as the parameters of the
    /// spec's item operation with the same rules. A fault inside item k is named
    /// `name[k].field` (k from 0, as in JSON).
    pub fn optional_objects(&mut self, spec: &Spec) -> Result<Option<Vec<Params>>, ApiError> {
        let name = spec.name;
        let Kind::Objects { item, max_len } = spec.kind else {
            return Ok(None);
        };
        let Some(raw) = self.take(name) else {
            return Ok(None);
        };
        let values = match raw {
            Raw::Json(serde_json::Value::Array(values)) => values,
            other => {
                return Err(ApiError::parameter(
                    ProblemKind::InvalidType,
                    name,
                    format!(
                        "{name} must be a JSON array of 1 to {max_len} objects, in a POST body (got {})",
                        display_raw(&other)
                    ),
                ));
            }
        };
        if values.is_empty() || values.len() > max_len {
            return Err(ApiError::parameter(
                ProblemKind::OutOfRange,
                name,
                format!(
                    "{name} must hold from 1 to {max_len} objects (got {})",
                    values.len()
                ),
            ));
        }
        values
            .into_iter()
            .enumerate()
            .map(|(index, value)| {
                let serde_json::Value::Object(object) = value else {
                    return Err(ApiError::parameter(
                        ProblemKind::InvalidType,
                        &format!("{name}[{index}]"),
                        format!(
                            "{name}[{index}] must be a JSON object of {}",
                            item.names().collect::<Vec<_>>().join(", ")
                        ),
                    ));
                };
                Params::checked(
                    object
                        .into_iter()
                        .map(|(key, value)| (key, Raw::Json(value)))
                        .collect(),
                    item,
                )
                .map_err(|error| error.inside(name, index))
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Some)
    }

    /// An optional text of at most the spec's length.
    pub fn optional_text(&mut self, spec: &Spec) -> Result<Option<String>, ApiError> {
        let name = spec.name;
        let max_len = match spec.kind {
            Kind::Text { max_len } => max_len,
            _ => usize::MAX,
        };
        let text = match self.take(name) {
            None => return Ok(None),
            Some(Raw::Text(text) | Raw::Json(serde_json::Value::String(text))) => text,
            Some(raw) => {
                return Err(ApiError::parameter(
                    ProblemKind::InvalidType,
                    name,
                    format!("{name} must be a string (got {})", display_raw(&raw)),
                ));
            }
        };
        if text.chars().count() > max_len {
            return Err(ApiError::parameter(
                ProblemKind::OutOfRange,
                name,
                format!("{name} may be at most {max_len} characters long"),
            ));
        }
        Ok(Some(text))
    }

    /// An optional choice among the spec's words.
    pub fn optional_choice(&mut self, spec: &Spec) -> Result<Option<&'static str>, ApiError> {
        let name = spec.name;
        let allowed: &[&'static str] = match spec.kind {
            Kind::Choice(words) => words,
            _ => &[],
        };
        let Some(raw) = self.take(name) else {
            return Ok(None);
        };
        let text = match &raw {
            Raw::Text(text) => Some(text.as_str()),
            Raw::Json(serde_json::Value::String(text)) => Some(text.as_str()),
            Raw::Json(_) => None,
        };
        let choices = allowed.join(", ");
        match text {
            Some(text) => allowed
                .iter()
                .find(|choice| **choice == text)
                .copied()
                .map(Some)
                .ok_or_else(|| {
                    ApiError::parameter(
                        ProblemKind::OutOfRange,
                        name,
                        format!("{name} must be one of: {choices} (got {})", quoted(text)),
                    )
                }),
            None => Err(ApiError::parameter(
                ProblemKind::InvalidType,
                name,
                format!(
                    "{name} must be a string, one of: {choices} (got {})",
                    display_raw(&raw)
                ),
            )),
        }
    }
}

fn number_range(spec: &Spec) -> Range {
    match spec.kind {
        Kind::Number { min, max } => Range::new(min, max),
        _ => Range::new(f64::MIN, f64::MAX),
    }
}

fn parse_number(name: &str, raw: Raw, range: Range) -> Result<f64, ApiError> {
    // The message is built only on failure: a valid request allocates no error text.
    let fail = |kind| {
        ApiError::parameter(
            kind,
            name,
            format!(
                "{name} must be a finite number from {range} (got {})",
                display_raw(&raw)
            ),
        )
    };
    let value = match &raw {
        Raw::Text(text) => text.trim().parse::<f64>().ok(),
        Raw::Json(value) => value.as_f64(),
    };
    match value {
        Some(value) if range.contains(value) => Ok(value),
        Some(_) => Err(fail(ProblemKind::OutOfRange)),
        None => Err(fail(ProblemKind::InvalidType)),
    }
}

/// The value as the client sent it, shortened, for error messages.
fn display_raw(raw: &Raw) -> String {
    let text = match raw {
        Raw::Text(text) => quoted(text),
        Raw::Json(value) => value.to_string(),
    };
    if text.chars().count() > 40 {
        let short: String = text.chars().take(40).collect();
        format!("{short}…")
    } else {
        text
    }
}

fn quoted(text: &str) -> String {
    let mut out = serde_json::Value::String(text.to_owned()).to_string();
    if out.chars().count() > 42 {
        out = out.chars().take(41).collect::<String>() + "…\"";
    }
    out
}

fn is_json_content_type(headers: &HeaderMap) -> bool {
    has_content_type(headers, "application/json")
}

/// Whether the body is declared as `media_type` (parameters such as `charset` aside).
pub fn has_content_type(headers: &HeaderMap, media_type: &str) -> bool {
    let Some(value) = headers
        .get(header::CONTENT_TYPE)
        .and_then(|value| value.to_str().ok())
    else {
        return false;
    };
    let essence = value.split(';').next().unwrap_or("").trim();
    essence.eq_ignore_ascii_case(media_type)
}
