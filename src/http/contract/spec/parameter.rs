//! What a parameter is: its kind, default and slider range ([`Spec`]), an operation's
//! list of them ([`Operation`]), and how each is rendered for the parser's messages,
//! the OpenAPI document and the page.

use crate::control::simulate::Param;
use serde_json::{Value, json};
use utoipa::openapi::path::{Parameter, ParameterBuilder, ParameterIn};
use utoipa::openapi::schema::{ObjectBuilder, Schema, SchemaType, Type};
use utoipa::openapi::{RefOr, Required};

/// What values a parameter takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A finite number in [min, max].
    Number { min: f64, max: f64 },
    /// A whole number in [min, max].
    Count { min: u64, max: u64 },
    /// One of these words.
    Choice(&'static [&'static str]),
    /// `true` or `false`.
    Flag,
    /// Text of at most this many characters.
    Text { max_len: usize },
    /// A list of at most `max_len` finite numbers, each in [min, max]: comma-separated
    /// in a query (`1,2.5,4`; empty for none), an array in JSON.
    Numbers { min: f64, max: f64, max_len: usize },
    /// A JSON array (in a POST body only) of 1 to `max_len` objects, each of `item`'s
    /// parameters with its rules.
    Objects {
        item: &'static Operation,
        max_len: usize,
    },
}

/// A parameter's default, when it has one that a client could also send.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DefaultValue {
    Number(f64),
    Count(u64),
    Choice(&'static str),
    Flag(bool),
}

/// A range for the page's slider: the usual part of the allowed range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slider {
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

/// One parameter, stated once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    pub name: &'static str,
    pub kind: Kind,
    pub required: bool,
    /// The default a client could send; `None` when absent means something no value
    /// says (no limit, a derived value) or the parameter is required.
    pub default: Option<DefaultValue>,
    /// What an absent optional parameter means when that is not a value, in words.
    pub absent: Option<&'static str>,
    pub unit: &'static str,
    pub description: &'static str,
    /// An example value: the OpenAPI document's, and the page's start value (the page starts
    /// each model on its parameters' examples, and leaves a parameter without one empty).
    pub example: Option<f64>,
    pub slider: Option<Slider>,
}

impl Spec {
    pub(crate) const fn number(name: &'static str, min: f64, max: f64) -> Spec {
        Spec::of(name, Kind::Number { min, max })
    }

    /// A parameter of any kind, optional, with nothing else said yet.
    pub const fn of(name: &'static str, kind: Kind) -> Spec {
        Spec {
            name,
            kind,
            required: false,
            default: None,
            absent: None,
            unit: "",
            description: "",
            example: None,
            slider: None,
        }
    }

    pub(crate) const fn required(mut self) -> Spec {
        self.required = true;
        self
    }

    pub(crate) const fn default(mut self, default: DefaultValue) -> Spec {
        self.default = Some(default);
        self
    }

    pub(crate) const fn absent(mut self, meaning: &'static str) -> Spec {
        self.absent = Some(meaning);
        self
    }

    pub(crate) const fn unit(mut self, unit: &'static str) -> Spec {
        self.unit = unit;
        self
    }

    pub(crate) const fn describe(mut self, description: &'static str) -> Spec {
        self.description = description;
        self
    }

    pub(crate) const fn example(mut self, example: f64) -> Spec {
        self.example = Some(example);
        self
    }

    pub(crate) const fn slider(mut self, min: f64, max: f64, step: f64) -> Spec {
        self.slider = Some(Slider { min, max, step });
        self
    }

    /// The same number parameter as a list of at most `max_len` values (one per item
    /// of a list parameter), with the same range. A list has no default value: a
    /// default of 0 becomes "0 on every axis" in words.
    pub(crate) const fn listed(self, max_len: usize) -> Spec {
        let Kind::Number { min, max } = self.kind else {
            return self;
        };
        let absent = match (self.absent, self.default) {
            (Some(absent), _) => Some(absent),
            (None, Some(DefaultValue::Number(0.0))) => Some("0 on every axis"),
            _ => None,
        };
        Spec {
            kind: Kind::Numbers { min, max, max_len },
            default: None,
            absent,
            ..self
        }
    }

    /// A number parameter of the simulation, with the core's range.
    pub(crate) const fn simulation(param: Param) -> Spec {
        let (min, max) = match param.range() {
            Some(range) => (range.min, range.max),
            None => (f64::MIN, f64::MAX),
        };
        Spec::number(param.name(), min, max)
    }

    /// The description with the unit and what absence means, as the spec shows it.
    fn full_description(&self) -> String {
        let mut text = self.description.to_owned();
        if let Some(absent) = self.absent {
            text.push_str(&format!(" Absent: {absent}."));
        }
        text
    }

    /// The JSON Schema of one value.
    fn value_schema(&self) -> Schema {
        let mut builder = ObjectBuilder::new();
        builder = match self.kind {
            Kind::Number { min, max } => builder
                .schema_type(SchemaType::new(Type::Number))
                .format(Some(utoipa::openapi::SchemaFormat::KnownFormat(
                    utoipa::openapi::KnownFormat::Double,
                )))
                .minimum(Some(min))
                .maximum(Some(max)),
            Kind::Count { min, max } => builder
                .schema_type(SchemaType::new(Type::Integer))
                .minimum(Some(min as f64))
                .maximum(Some(max as f64)),
            Kind::Choice(words) => builder
                .schema_type(SchemaType::new(Type::String))
                .enum_values(Some(words.iter().copied())),
            Kind::Flag => builder.schema_type(SchemaType::new(Type::Boolean)),
            Kind::Text { max_len } => builder
                .schema_type(SchemaType::new(Type::String))
                .max_length(Some(max_len)),
            Kind::Objects { item, max_len } => {
                return Schema::Array(
                    utoipa::openapi::schema::ArrayBuilder::new()
                        .items(utoipa::openapi::schema::ArrayItems::RefOrSchema(Box::new(
                            item.schema(),
                        )))
                        .min_items(Some(1))
                        .max_items(Some(max_len))
                        .build(),
                );
            }
            Kind::Numbers { min, max, max_len } => {
                let item = ObjectBuilder::new()
                    .schema_type(SchemaType::new(Type::Number))
                    .format(Some(utoipa::openapi::SchemaFormat::KnownFormat(
                        utoipa::openapi::KnownFormat::Double,
                    )))
                    .minimum(Some(min))
                    .maximum(Some(max))
                    .build();
                // No default: a list's absence means what `absent` says.
                return Schema::Array(
                    utoipa::openapi::schema::ArrayBuilder::new()
                        .items(utoipa::openapi::schema::ArrayItems::RefOrSchema(Box::new(
                            RefOr::T(Schema::Object(item)),
                        )))
                        .max_items(Some(max_len))
                        .build(),
                );
            }
        };
        if let Some(default) = self.default {
            builder = builder.default(Some(default_json(default)));
        }
        builder.build().into()
    }
}

/// The default of a number parameter that has one (0 otherwise; the unit tests check
/// that every caller's spec has one).
pub fn number_default(spec: &Spec) -> f64 {
    match spec.default {
        Some(DefaultValue::Number(value)) => value,
        _ => 0.0,
    }
}

/// The default of a count parameter.
pub fn count_default(spec: &Spec) -> u64 {
    match spec.default {
        Some(DefaultValue::Count(value)) => value,
        _ => 0,
    }
}

/// The default of a choice parameter.
pub fn choice_default(spec: &Spec) -> &'static str {
    match spec.default {
        Some(DefaultValue::Choice(word)) => word,
        _ => "",
    }
}

/// The default of a flag parameter.
pub fn flag_default(spec: &Spec) -> bool {
    matches!(spec.default, Some(DefaultValue::Flag(true)))
}

fn default_json(default: DefaultValue) -> Value {
    match default {
        DefaultValue::Number(value) => json!(value),
        DefaultValue::Count(value) => json!(value),
        DefaultValue::Choice(word) => json!(word),
        DefaultValue::Flag(value) => json!(value),
    }
}

/// How many specs `parts` hold together.
pub const fn total(parts: &[&[&'static Spec]]) -> usize {
    let mut count = 0;
    let mut index = 0;
    while index < parts.len() {
        count += parts[index].len();
        index += 1;
    }
    count
}

/// `parts` one after another (`N` is their [`total`]): an operation's parameters from a
/// problem's list, which several operations share, and the operation's own.
pub const fn joined<const N: usize>(parts: &[&[&'static Spec]]) -> [&'static Spec; N] {
    assert!(total(parts) == N && N > 0);
    let mut out = [parts[0][0]; N];
    let (mut at, mut part) = (0, 0);
    while part < parts.len() {
        let mut index = 0;
        while index < parts[part].len() {
            out[at] = parts[part][index];
            at += 1;
            index += 1;
        }
        part += 1;
    }
    out
}

/// An operation's parameter list made of parts, each written once:
/// `params![PROBLEM, [&CURVE, &CERTIFICATE]]`.
macro_rules! params {
    ($($part:expr),+ $(,)?) => {{
        const PARTS: &[&[&$crate::http::contract::spec::Spec]] = &[$(&$part),+];
        const JOINED: [&$crate::http::contract::spec::Spec;
            $crate::http::contract::spec::total(PARTS)] = $crate::http::contract::spec::joined(PARTS);
        &JOINED
    }};
}
pub(crate) use params;

/// A model's three operations, `<slug>/solve`, `<slug>/trajectory` and `<slug>/figure`,
/// each its problem's parameters and then its own: the solve `certificate` (after the
/// model's `curve` where it has one), the trajectory `samples`, its `format` and
/// `certificate`, the figure the image's `width`, `height` and `theme`.
macro_rules! model_operations {
    (
        $slug:literal: $problem:ident $(+ $curve:ident)?, format: $format:ident
        => $solve:ident, $trajectory:ident, $figure:ident
    ) => {
        pub static $solve: $crate::http::contract::spec::Operation =
            $crate::http::contract::spec::Operation {
                name: concat!($slug, "/solve"),
                params: $crate::http::contract::spec::params![
                    $problem,
                    [$(&$curve,)? &$crate::http::contract::spec::CERTIFICATE]
                ],
            };
        pub static $trajectory: $crate::http::contract::spec::Operation =
            $crate::http::contract::spec::Operation {
                name: concat!($slug, "/trajectory"),
                params: $crate::http::contract::spec::params![
                    $problem,
                    [
                        &$crate::http::contract::spec::SWITCH_SAMPLES,
                        &$format,
                        &$crate::http::contract::spec::CERTIFICATE,
                    ]
                ],
            };
        pub static $figure: $crate::http::contract::spec::Operation =
            $crate::http::contract::spec::Operation {
                name: concat!($slug, "/figure"),
                params: $crate::http::contract::spec::params![
                    $problem,
                    $crate::http::contract::spec::FRAME
                ],
            };
    };
}
pub(crate) use model_operations;

/// One operation's parameters, in the order the API documents them.
#[derive(Debug, PartialEq)]
pub struct Operation {
    pub name: &'static str,
    pub params: &'static [&'static Spec],
}

impl Operation {
    /// The names this operation accepts.
    pub fn names(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.params.iter().map(|spec| spec.name)
    }

    /// The spec of a parameter this operation accepts.
    pub fn spec(&self, name: &str) -> Option<&'static Spec> {
        self.params.iter().copied().find(|spec| spec.name == name)
    }

    /// The OpenAPI query parameters of the GET form.
    pub fn parameters(&self) -> Vec<Parameter> {
        self.params
            .iter()
            .map(|spec| {
                let mut builder = ParameterBuilder::new()
                    .name(spec.name)
                    .parameter_in(ParameterIn::Query)
                    .description(Some(spec.full_description()))
                    .required(if spec.required {
                        Required::True
                    } else {
                        Required::False
                    })
                    .schema(Some(spec.value_schema()));
                if let Kind::Numbers { .. } = spec.kind {
                    // A list in a query is one comma-separated value: `isochrones=1,2.5,4`.
                    builder = builder
                        .style(Some(utoipa::openapi::path::ParameterStyle::Form))
                        .explode(Some(false));
                }
                if let Some(example) = spec.example {
                    builder = builder.example(Some(json!(example)));
                }
                builder.build()
            })
            .collect()
    }

    /// The JSON Schema of the POST body: one object of these parameters.
    pub fn schema(&self) -> RefOr<Schema> {
        let mut builder = ObjectBuilder::new()
            .schema_type(SchemaType::new(Type::Object))
            .additional_properties(Some(
                utoipa::openapi::schema::AdditionalProperties::FreeForm(false),
            ));
        for spec in self.params {
            let mut property = spec.value_schema();
            match &mut property {
                Schema::Object(object) => object.description = Some(spec.full_description()),
                Schema::Array(array) => array.description = Some(spec.full_description()),
                _ => {}
            }
            if let (Schema::Object(object), Some(example)) = (&mut property, spec.example) {
                object.examples = vec![json!(example)];
            }
            builder = builder.property(spec.name, property);
            if spec.required {
                builder = builder.required(spec.name);
            }
        }
        builder.build().into()
    }

    /// The page's view of the operation: `{name: {min, max, ...}}`.
    pub(crate) fn page_json(&self) -> Value {
        let mut map = serde_json::Map::new();
        for spec in self.params {
            let mut entry = serde_json::Map::new();
            match spec.kind {
                Kind::Number { min, max } => {
                    entry.insert("type".into(), json!("number"));
                    entry.insert("min".into(), json!(min));
                    entry.insert("max".into(), json!(max));
                }
                Kind::Count { min, max } => {
                    entry.insert("type".into(), json!("integer"));
                    entry.insert("min".into(), json!(min));
                    entry.insert("max".into(), json!(max));
                }
                Kind::Choice(words) => {
                    entry.insert("type".into(), json!("choice"));
                    entry.insert("choices".into(), json!(words));
                }
                Kind::Flag => {
                    entry.insert("type".into(), json!("boolean"));
                }
                Kind::Text { max_len } => {
                    entry.insert("type".into(), json!("text"));
                    entry.insert("max_length".into(), json!(max_len));
                }
                Kind::Numbers { min, max, max_len } => {
                    entry.insert("type".into(), json!("numbers"));
                    entry.insert("min".into(), json!(min));
                    entry.insert("max".into(), json!(max));
                    entry.insert("max_items".into(), json!(max_len));
                }
                Kind::Objects { item, max_len } => {
                    entry.insert("type".into(), json!("objects"));
                    entry.insert("items".into(), item.page_json());
                    entry.insert("max_items".into(), json!(max_len));
                }
            }
            entry.insert("required".into(), json!(spec.required));
            if let Some(default) = spec.default {
                entry.insert("default".into(), default_json(default));
            }
            if let Some(absent) = spec.absent {
                entry.insert("absent".into(), json!(absent));
            }
            entry.insert("unit".into(), json!(spec.unit));
            entry.insert("description".into(), json!(spec.description));
            if let Some(example) = spec.example {
                entry.insert("example".into(), json!(example));
            }
            if let Some(slider) = spec.slider {
                entry.insert(
                    "slider".into(),
                    json!({"min": slider.min, "max": slider.max, "step": slider.step}),
                );
            }
            map.insert(spec.name.into(), Value::Object(entry));
        }
        Value::Object(map)
    }
}

// |x|, |v| ≤ 1e12 and bounds in [1e-12, 1e12] keep every answer in the allowed domain a
// finite f64 (the core itself takes any finite input).
pub(crate) const STATE_LIMIT: f64 = 1e12;
pub(crate) const BOUND_MIN: f64 = 1e-12;
