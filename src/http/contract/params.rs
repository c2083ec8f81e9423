//! Strict request parameters, shared by `GET` query strings and `POST` JSON bodies.
//!
//! Both sources become one [`Params`]: a set of named raw values, read once each with
//! the same rules whichever way they came. Reading is strict: a duplicate or unknown
//! name, a missing required value, a wrong type, a non-finite or out-of-range number
//! are all client errors that name the parameter and say what is allowed.

use super::error::{ApiError, ProblemKind};
use super::spec::{Kind, Operation, Spec};
use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use axum::http::{HeaderMap, StatusCode, header};
use serde::de::{Deserialize, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use std::fmt;

/// Largest accepted request body (the batch route has its own).
pub const BODY_LIMIT_BYTES: usize = 16 * 1024;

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

/// A request type read from the parameters of one operation, with the strict rules
/// above. [`FromQuery`] and [`FromJson`] extract it from a `GET` query string or a
/// `POST` JSON body, rejecting with the API's problem+json error.
pub trait FromParams: Sized {
    /// The operation whose parameters these are.
    const OPERATION: &'static Operation;
    /// Reads every parameter (each at most once) and builds the request.
    fn from_params(params: &mut Params) -> Result<Self, ApiError>;
}

/// A request read from a `GET` query string.
#[derive(Debug)]
pub struct FromQuery<T>(pub T);

impl<S: Send + Sync, T: FromParams> FromRequestParts<S> for FromQuery<T> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        let mut params = Params::from_query(parts.uri.query(), T::OPERATION)?;
        T::from_params(&mut params).map(FromQuery)
    }
}

/// A request read from a `POST` JSON body (a query string is refused: a POST takes its
/// parameters in the body).
#[derive(Debug)]
pub struct FromJson<T>(pub T);

impl<S: Send + Sync, T: FromParams> FromRequest<S> for FromJson<T> {
    type Rejection = ApiError;

    async fn from_request(request: Request, state: &S) -> Result<Self, ApiError> {
        let params = json_body_params(request, state, T::OPERATION).await?;
        let mut params = params;
        T::from_params(&mut params).map(FromJson)
    }
}

/// The parameters of a `POST` body, for `operation`; the body limit's 413 and the
/// framework's body errors become problem+json.
pub async fn json_body_params<S: Send + Sync>(
    request: Request,
    state: &S,
    operation: &Operation,
) -> Result<Params, ApiError> {
    refuse_query(&request)?;
    let headers = request.headers().clone();
    let body = body_bytes(request, state, BODY_LIMIT_BYTES).await?;
    Params::from_json_body(&headers, &body, operation)
}

/// A POST takes its parameters in the body: a query string is an unknown parameter.
pub fn refuse_query(request: &Request) -> Result<(), ApiError> {
    if let Some(name) = request
        .uri()
        .query()
        .and_then(|query| form_urlencoded::parse(query.as_bytes()).next())
        .map(|(name, _)| name.into_owned())
    {
        return Err(ApiError::parameter(
            ProblemKind::UnknownParameter,
            &name,
            format!(
                "a POST takes its parameters in the JSON body, not the query string (got {name} in the query)"
            ),
        ));
    }
    Ok(())
}

/// A request's body, whose route allows at most `limit` bytes; the body limit's 413 and
/// the framework's body errors become problem+json.
pub async fn body_bytes<S: Send + Sync>(
    request: Request,
    state: &S,
    limit: usize,
) -> Result<Bytes, ApiError> {
    Bytes::from_request(request, state)
        .await
        .map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::new(
                    ProblemKind::PayloadTooLarge,
                    format!("the request body is larger than {limit} bytes"),
                )
            } else {
                ApiError::new(
                    ProblemKind::MalformedRequest,
                    format!("the request body could not be read: {rejection}"),
                )
            }
        })
}

/// A JSON object read as an ordered list of entries, so duplicate keys can be seen
/// (a map would silently keep the last).
struct Entries(Vec<(String, serde_json::Value)>);

impl<'de> Deserialize<'de> for Entries {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Entries, D::Error> {
        deserializer.deserialize_map(EntriesVisitor)
    }
}

struct EntriesVisitor;

impl<'de> Visitor<'de> for EntriesVisitor {
    type Value = Entries;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON object")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Entries, A::Error> {
        let mut entries = Vec::with_capacity(map.size_hint().unwrap_or(4).min(64));
        while let Some(entry) = map.next_entry::<String, serde_json::Value>()? {
            entries.push(entry);
        }
        Ok(Entries(entries))
    }
}

/// A [`Visitor`]'s methods for the JSON scalars, each answering `$wrong(kind)`: for a
/// visitor that accepts one shape of value and says what else it got.
macro_rules! other_json_values {
    ($wrong:path) => {
        fn visit_bool<E>(self, _: bool) -> Result<Self::Value, E> {
            Ok($wrong("a boolean"))
        }
        fn visit_i64<E>(self, _: i64) -> Result<Self::Value, E> {
            Ok($wrong("a number"))
        }
        fn visit_u64<E>(self, _: u64) -> Result<Self::Value, E> {
            Ok($wrong("a number"))
        }
        fn visit_f64<E>(self, _: f64) -> Result<Self::Value, E> {
            Ok($wrong("a number"))
        }
        fn visit_str<E>(self, _: &str) -> Result<Self::Value, E> {
            Ok($wrong("a string"))
        }
        fn visit_unit<E>(self) -> Result<Self::Value, E> {
            Ok($wrong("null"))
        }
    };
}
pub(crate) use other_json_values;

/// A JSON value that should be an object of parameters: its entries in order (so a
/// duplicate key is seen and refused), or what kind of value it was instead.
#[derive(Debug, Clone, PartialEq)]
pub enum JsonItem {
    Object(Vec<(String, serde_json::Value)>),
    NotAnObject(&'static str),
}

impl<'de> Deserialize<'de> for JsonItem {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<JsonItem, D::Error> {
        struct ItemVisitor;
        impl<'de> Visitor<'de> for ItemVisitor {
            type Value = JsonItem;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a JSON value")
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<JsonItem, A::Error> {
                let Entries(entries) = EntriesVisitor.visit_map(map)?;
                Ok(JsonItem::Object(entries))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JsonItem, A::Error> {
                while seq.next_element::<IgnoredAny>()?.is_some() {}
                Ok(JsonItem::NotAnObject("an array"))
            }
            other_json_values!(JsonItem::NotAnObject);
        }
        deserializer.deserialize_any(ItemVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::http::contract::spec::{self, Spec};

    static SMALL_X: Spec = Spec {
        kind: Kind::Number {
            min: -10.0,
            max: 10.0,
        },
        ..spec::X0
    };
    static FEW_SAMPLES: Spec = Spec {
        kind: Kind::Count { min: 2, max: 10 },
        ..spec::SAMPLES
    };
    static ALLOWED: Operation = Operation {
        name: "test",
        params: &[&SMALL_X, &FEW_SAMPLES, &spec::FORMAT],
    };

    fn json_headers() -> HeaderMap {
        let mut headers = HeaderMap::new();
        headers.insert(header::CONTENT_TYPE, "application/json".parse().unwrap());
        headers
    }

    #[test]
    fn a_duplicate_json_key_is_rejected() {
        let err =
            Params::from_json_body(&json_headers(), br#"{"x0":1,"x0":2}"#, &ALLOWED).unwrap_err();
        assert_eq!(err.kind, ProblemKind::DuplicateParameter);
        assert_eq!(err.parameter.as_deref(), Some("x0"));
    }

    #[test]
    fn query_text_and_json_numbers_follow_the_same_rules() {
        for query in ["x0=NaN", "x0=inf", "x0=-infinity", "x0=11"] {
            let mut params = Params::from_query(Some(query), &ALLOWED).unwrap();
            let err = params.number(&SMALL_X).unwrap_err();
            assert_eq!(err.kind, ProblemKind::OutOfRange, "{query}");
        }
        let mut params = Params::from_query(Some("x0=abc"), &ALLOWED).unwrap();
        assert_eq!(
            params.number(&SMALL_X).unwrap_err().kind,
            ProblemKind::InvalidType
        );
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"x0":"1"}"#, &ALLOWED).unwrap();
        assert_eq!(
            params.number(&SMALL_X).unwrap_err().kind,
            ProblemKind::InvalidType
        );
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"x0":-2.5}"#, &ALLOWED).unwrap();
        assert_eq!(params.number(&SMALL_X), Ok(-2.5));
    }

    #[test]
    fn a_whole_valued_json_float_is_a_count() {
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"samples":8.0}"#, &ALLOWED).unwrap();
        assert_eq!(params.optional_count(&FEW_SAMPLES), Ok(Some(8)));
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"samples":8.5}"#, &ALLOWED).unwrap();
        let err = params.optional_count(&FEW_SAMPLES).unwrap_err();
        assert_eq!(err.kind, ProblemKind::OutOfRange);
    }

    static LEVELS: Spec = Spec {
        kind: Kind::Numbers {
            min: 1.0,
            max: 10.0,
            max_len: 3,
        },
        ..spec::ISOCHRONES
    };
    static WITH_LEVELS: Operation = Operation {
        name: "test",
        params: &[&LEVELS],
    };

    #[test]
    fn a_list_of_numbers_is_comma_separated_in_a_query_and_an_array_in_json() {
        let mut params = Params::from_query(Some("isochrones=1,2.5,%204"), &WITH_LEVELS).unwrap();
        assert_eq!(
            params.optional_numbers(&LEVELS),
            Ok(Some(vec![1.0, 2.5, 4.0]))
        );
        let mut params = Params::from_query(Some("isochrones="), &WITH_LEVELS).unwrap();
        assert_eq!(params.optional_numbers(&LEVELS), Ok(Some(vec![])));
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"isochrones":[1,2.5]}"#, &WITH_LEVELS)
                .unwrap();
        assert_eq!(params.optional_numbers(&LEVELS), Ok(Some(vec![1.0, 2.5])));
        for (query, kind) in [
            ("isochrones=1,,2", ProblemKind::InvalidType),
            ("isochrones=1,x", ProblemKind::InvalidType),
            ("isochrones=0.5", ProblemKind::OutOfRange),
            ("isochrones=1,NaN", ProblemKind::OutOfRange),
            ("isochrones=1,2,3,4", ProblemKind::OutOfRange),
        ] {
            let mut params = Params::from_query(Some(query), &WITH_LEVELS).unwrap();
            let err = params.optional_numbers(&LEVELS).unwrap_err();
            assert_eq!(
                (err.kind, err.parameter.as_deref()),
                (kind, Some("isochrones")),
                "{query}"
            );
        }
        for body in [r#"{"isochrones":2}"#, r#"{"isochrones":[1,"2"]}"#] {
            let mut params =
                Params::from_json_body(&json_headers(), body.as_bytes(), &WITH_LEVELS).unwrap();
            let err = params.optional_numbers(&LEVELS).unwrap_err();
            assert_eq!(err.kind, ProblemKind::InvalidType, "{body}");
        }
    }

    #[test]
    fn counts_must_be_whole_numbers_in_range() {
        for (query, kind) in [
            ("samples=1", ProblemKind::OutOfRange),
            ("samples=2.5", ProblemKind::OutOfRange),
            ("samples=-3", ProblemKind::OutOfRange),
            ("samples=ten", ProblemKind::InvalidType),
        ] {
            let mut params = Params::from_query(Some(query), &ALLOWED).unwrap();
            let err = params.optional_count(&FEW_SAMPLES).unwrap_err();
            assert_eq!(err.kind, kind, "{query}");
        }
    }
}
