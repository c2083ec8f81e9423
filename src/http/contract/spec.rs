//! Every request parameter, stated once.
//!
//! A [`Spec`] holds a parameter's name, type, range, default, unit, description,
//! example and (for the page) slider range. Each operation lists its specs in an
//! [`Operation`]. From that one statement come the strict parser's rules and its error
//! messages ([`super::params`]), the OpenAPI parameters and request-body schemas
//! ([`Operation::parameters`], [`Operation::schema`]) and the page's ranges (the ES
//! module served at `/js/spec.js`, [`page_module`]). The simulation's ranges are the
//! core's own ([`Param::range`]), read here rather than written again.

use crate::control::simulate::{MAX_SAMPLES, MAX_SEED, Param, Settings};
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
}

/// A parameter's default, when it has one that a client could also send.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Default {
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
    pub default: Option<Default>,
    /// What an absent optional parameter means when that is not a value, in words.
    pub absent: Option<&'static str>,
    pub unit: &'static str,
    pub description: &'static str,
    pub example: Option<f64>,
    pub slider: Option<Slider>,
}

impl Spec {
    const fn number(name: &'static str, min: f64, max: f64) -> Spec {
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

    const fn required(mut self) -> Spec {
        self.required = true;
        self
    }

    const fn default(mut self, default: Default) -> Spec {
        self.default = Some(default);
        self
    }

    const fn absent(mut self, meaning: &'static str) -> Spec {
        self.absent = Some(meaning);
        self
    }

    const fn unit(mut self, unit: &'static str) -> Spec {
        self.unit = unit;
        self
    }

    const fn describe(mut self, description: &'static str) -> Spec {
        self.description = description;
        self
    }

    const fn example(mut self, example: f64) -> Spec {
        self.example = Some(example);
        self
    }

    const fn slider(mut self, min: f64, max: f64, step: f64) -> Spec {
        self.slider = Some(Slider { min, max, step });
        self
    }

    /// A number parameter of the simulation, with the core's range.
    const fn simulation(param: Param) -> Spec {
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
        Some(Default::Number(value)) => value,
        _ => 0.0,
    }
}

/// The default of a count parameter.
pub fn count_default(spec: &Spec) -> u64 {
    match spec.default {
        Some(Default::Count(value)) => value,
        _ => 0,
    }
}

/// The default of a choice parameter.
pub fn choice_default(spec: &Spec) -> &'static str {
    match spec.default {
        Some(Default::Choice(word)) => word,
        _ => "",
    }
}

/// The default of a flag parameter.
pub fn flag_default(spec: &Spec) -> bool {
    matches!(spec.default, Some(Default::Flag(true)))
}

fn default_json(default: Default) -> Value {
    match default {
        Default::Number(value) => json!(value),
        Default::Count(value) => json!(value),
        Default::Choice(word) => json!(word),
        Default::Flag(value) => json!(value),
    }
}

/// One operation's parameters, in the order the API documents them.
#[derive(Debug)]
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
    fn page_json(&self) -> Value {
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

// The problem (/solve, /trajectory). |x|, |v| ≤ 1e12 and u in [1e-12, 1e12] keep every
// answer in the allowed domain a finite f64 (the core itself takes any finite input).
const STATE_LIMIT: f64 = 1e12;
const BOUND_MIN: f64 = 1e-12;

/// The page's ranges of x0 and v0 (also the default grid of /field).
const X0_SLIDER: Slider = Slider {
    min: -10.0,
    max: 10.0,
    step: 0.1,
};
const V0_SLIDER: Slider = Slider {
    min: -5.0,
    max: 5.0,
    step: 0.1,
};

pub static X0: Spec = Spec::number("x0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m")
    .describe("Initial position x0 (m).")
    .example(8.0)
    .slider(X0_SLIDER.min, X0_SLIDER.max, X0_SLIDER.step);
pub static V0: Spec = Spec::number("v0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m/s")
    .describe("Initial velocity v0 (m/s).")
    .example(2.0)
    .slider(V0_SLIDER.min, V0_SLIDER.max, V0_SLIDER.step);
pub static U_MAX: Spec = Spec::number("u_max", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("m/s²")
    .describe("Upper control bound u_max (m/s²): the largest push, > 0.")
    .example(3.0)
    .slider(1.0, 50.0, 0.5);
pub static U_MIN: Spec = Spec::number("u_min", -STATE_LIMIT, -BOUND_MIN)
    .absent("−u_max (symmetric bounds)")
    .unit("m/s²")
    .describe("Lower control bound u_min (m/s²), < 0: the strongest push the other way.")
    .slider(-50.0, -0.5, 0.5);
pub static X_TARGET: Spec = Spec::number("x_target", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(0.0))
    .unit("m")
    .describe("Target position (m).")
    .slider(-10.0, 10.0, 0.1);
pub static V_TARGET: Spec = Spec::number("v_target", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(0.0))
    .unit("m/s")
    .describe("Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.")
    .slider(-5.0, 5.0, 0.1);
pub static V_MAX: Spec = Spec::number("v_max", BOUND_MIN, STATE_LIMIT)
    .absent("no velocity limit")
    .unit("m/s")
    .describe("Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first.")
    .slider(0.5, 10.0, 0.1);
pub static V_MIN: Spec = Spec::number("v_min", -STATE_LIMIT, -BOUND_MIN)
    .absent("−v_max; allowed only with v_max")
    .unit("m/s")
    .describe("Lower velocity limit v_min (m/s), < 0; only together with v_max.")
    .slider(-10.0, -0.5, 0.1);
pub static CURVE: Spec = Spec::of("curve", Kind::Flag)
.default(Default::Flag(false))
.describe(
    "Also answer the switching curve through the target as arcs (switching_curve), for drawing it.",
);
pub static SAMPLES: Spec = Spec::of("samples", Kind::Count {
        min: 2,
        max: 10_000,
    })
.default(Default::Count(200))
.describe("Number of evenly spaced samples over [0, t_final]; every arc boundary (the switch instants) is added when it is not one of them.");
pub static FORMAT: Spec = Spec::of("format", Kind::Choice(&["json", "csv"]))
    .default(Default::Choice("json"))
    .describe("json, or csv (header t,x,v,u, one row per sample).");

/// The problem's parameters, shared by /solve, /trajectory and /simulate's start.
const PROBLEM: [&Spec; 8] = [
    &X0, &V0, &U_MAX, &U_MIN, &X_TARGET, &V_TARGET, &V_MAX, &V_MIN,
];

pub static SOLVE: Operation = Operation {
    name: "solve",
    params: &[
        PROBLEM[0], PROBLEM[1], PROBLEM[2], PROBLEM[3], PROBLEM[4], PROBLEM[5], PROBLEM[6],
        PROBLEM[7], &CURVE,
    ],
};

pub static TRAJECTORY: Operation = Operation {
    name: "trajectory",
    params: &[
        PROBLEM[0], PROBLEM[1], PROBLEM[2], PROBLEM[3], PROBLEM[4], PROBLEM[5], PROBLEM[6],
        PROBLEM[7], &SAMPLES, &FORMAT,
    ],
};

// The simulation: the core's ranges and defaults.
const IDEAL: Settings = Settings::new(0.0, 0.0, 1.0);

pub static SIM_X0: Spec = Spec::simulation(Param::X0)
    .required()
    .unit("m")
    .describe("Initial position x0 (m).")
    .example(8.0)
    .slider(-10.0, 10.0, 0.1);
pub static SIM_V0: Spec = Spec::simulation(Param::V0)
    .required()
    .unit("m/s")
    .describe("Initial velocity v0 (m/s).")
    .example(2.0)
    .slider(-5.0, 5.0, 0.1);
pub static SIM_U_MAX: Spec = Spec::simulation(Param::UMax)
    .required()
    .unit("m/s²")
    .describe("The actuator bound the controller assumes (m/s²): commands lie in [−u_max, u_max].")
    .example(3.0)
    .slider(1.0, 50.0, 0.5);
pub static SIM_X_TARGET: Spec = Spec::simulation(Param::XTarget)
    .default(Default::Number(IDEAL.x_target))
    .unit("m")
    .describe("Target position (m): the plant is translation-invariant, so the run is the one to the origin shifted by x_target.");
pub static CONTROLLER: Spec = Spec::of("controller", Kind::Choice(&[
        "open_loop",
        "switching_curve",
        "boundary_layer",
        "hybrid",
        "fhan",
    ]))
.default(Default::Choice(IDEAL.controller.name()))
.describe("The controller driving the plant: open_loop (the ideal schedule of /solve, played blind), switching_curve (u = −u_max·sign(σ), sampled and held), boundary_layer (u = −u_max·sat(σ/width) with damping), hybrid (the switching law, then critically damped linear feedback within handover_radius), fhan (Han's discrete time-optimal synthesis).");
pub static SAMPLE_PERIOD: Spec = Spec::simulation(Param::SamplePeriod)
    .default(Default::Number(IDEAL.sample_period))
    .unit("s")
    .describe("Controller sampling period h (s); the command is held between samples.");
pub static GAIN: Spec = Spec::simulation(Param::Gain)
    .default(Default::Number(IDEAL.gain))
    .describe("Actual / assumed authority: the plant receives gain·u.");
pub static DISTURBANCE: Spec = Spec::simulation(Param::Disturbance)
    .default(Default::Number(IDEAL.disturbance))
    .unit("m/s²")
    .describe("Constant acceleration acting on the plant (m/s²).");
pub static VISCOUS: Spec = Spec::simulation(Param::Viscous)
    .default(Default::Number(IDEAL.viscous))
    .unit("1/s")
    .describe("Viscous friction c in −c·v (1/s).");
pub static COULOMB: Spec = Spec::simulation(Param::Coulomb)
    .default(Default::Number(IDEAL.coulomb))
    .unit("m/s²")
    .describe("Coulomb friction μ in −μ·sign(v), also the static friction: at rest the mass sticks while |gain·u + disturbance| ≤ μ (m/s²).");
pub static DELAY: Spec = Spec::simulation(Param::Delay)
    .default(Default::Number(IDEAL.delay))
    .unit("s")
    .describe("Measurement delay (s), rounded to whole sample periods.");
pub static NOISE_STD: Spec = Spec::simulation(Param::NoiseStd)
    .default(Default::Number(IDEAL.noise_std))
    .describe("Standard deviation of the Gaussian noise added to the measured x and v.");
pub static SEED: Spec = Spec::of(
    "seed",
    Kind::Count {
        min: 0,
        max: MAX_SEED,
    },
)
.default(Default::Count(IDEAL.seed))
.describe("Seed of the noise: the same seed gives the same run.");
pub static RATE_LIMIT: Spec = Spec::simulation(Param::RateLimit)
    .absent("no limit")
    .unit("m/s³")
    .describe("Largest |du/dt| of the applied control (m/s³). The applied control starts from 0.");
pub static DURATION: Spec = Spec::simulation(Param::Duration)
    .absent("min(2·t_final + 2, 60) with t_final the ideal one")
    .unit("s")
    .describe("Simulated time (s).");
pub static TOLERANCE: Spec = Spec::simulation(Param::Tolerance)
    .default(Default::Number(IDEAL.tolerance))
    .describe("Radius of the goal region √(x² + v²) ≤ tolerance, for settle_time.");
pub static SIM_SAMPLES: Spec = Spec::of(
    "samples",
    Kind::Count {
        min: 2,
        max: MAX_SAMPLES as u64,
    },
)
.default(Default::Count(IDEAL.samples as u64))
.describe("Output points, evenly spaced over the duration, both ends included.");
pub static WIDTH: Spec = Spec::simulation(Param::Width)
    .default(Default::Number(IDEAL.width))
    .unit("m")
    .describe("Boundary-layer width in σ units (m); used by boundary_layer only.");
pub static HANDOVER_RADIUS: Spec = Spec::simulation(Param::HandoverRadius)
    .default(Default::Number(IDEAL.handover_radius))
    .describe("Hand-over radius in the (x, v) plane; used by hybrid only.");

pub static SIMULATE: Operation = Operation {
    name: "simulate",
    params: &[
        &SIM_X0,
        &SIM_V0,
        &SIM_U_MAX,
        &SIM_X_TARGET,
        &CONTROLLER,
        &SAMPLE_PERIOD,
        &GAIN,
        &DISTURBANCE,
        &VISCOUS,
        &COULOMB,
        &DELAY,
        &NOISE_STD,
        &SEED,
        &RATE_LIMIT,
        &DURATION,
        &TOLERANCE,
        &SIM_SAMPLES,
        &WIDTH,
        &HANDOVER_RADIUS,
    ],
};

// The jerk-limited problem (/jerk/solve, /jerk/trajectory). The same state range as the
// problem above; bounds in [1e-12, 1e12] keep every answer a finite f64.

pub static JERK_X0: Spec = Spec::number("x0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m")
    .describe("Initial position x0 (m).")
    .example(-1.0)
    .slider(-10.0, 10.0, 0.1);
pub static JERK_V0: Spec = Spec::number("v0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m/s")
    .describe("Initial velocity v0 (m/s).")
    .example(0.0)
    .slider(-5.0, 5.0, 0.1);
pub static A0: Spec = Spec::number("a0", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(0.0))
    .unit("m/s²")
    .describe("Initial acceleration a0 (m/s²).")
    .slider(-5.0, 5.0, 0.1);
pub static J_MAX: Spec = Spec::number("j_max", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("m/s³")
    .describe(
        "Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.",
    )
    .example(2.0)
    .slider(0.5, 50.0, 0.5);
pub static JERK_X_TARGET: Spec = Spec::number("x_target", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(0.0))
    .unit("m")
    .describe("Target position (m): the move ends there at rest (v = a = 0).")
    .slider(-10.0, 10.0, 0.1);
pub static A_MAX: Spec = Spec::number("a_max", BOUND_MIN, STATE_LIMIT)
    .absent("no acceleration limit")
    .unit("m/s²")
    .describe("Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does.")
    .slider(0.5, 20.0, 0.5);
pub static JERK_V_MAX: Spec = Spec::number("v_max", BOUND_MIN, STATE_LIMIT)
    .absent("no velocity limit")
    .unit("m/s")
    .describe("Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does.")
    .slider(0.5, 10.0, 0.1);
pub static JERK_SAMPLES: Spec = Spec {
    description: "Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.",
    ..SAMPLES
};
pub static JERK_FORMAT: Spec = Spec {
    description: "json, or csv (header t,x,v,a,j, one row per sample).",
    ..FORMAT
};

/// The jerk problem's parameters, shared by /jerk/solve and /jerk/trajectory.
const JERK_PROBLEM: [&Spec; 7] = [
    &JERK_X0,
    &JERK_V0,
    &A0,
    &J_MAX,
    &JERK_X_TARGET,
    &A_MAX,
    &JERK_V_MAX,
];

pub static JERK_SOLVE: Operation = Operation {
    name: "jerk/solve",
    params: &JERK_PROBLEM,
};

pub static JERK_TRAJECTORY: Operation = Operation {
    name: "jerk/trajectory",
    params: &[
        JERK_PROBLEM[0],
        JERK_PROBLEM[1],
        JERK_PROBLEM[2],
        JERK_PROBLEM[3],
        JERK_PROBLEM[4],
        JERK_PROBLEM[5],
        JERK_PROBLEM[6],
        &JERK_SAMPLES,
        &JERK_FORMAT,
    ],
};

// ---- /field (issue 9): the time-to-go over a grid, and its isochrones ----

/// The most nodes a field may have: nx·nv beyond it is refused.
pub const FIELD_MAX_CELLS: u64 = 250_000;

pub static FIELD_X0: Spec = Spec {
    required: false,
    absent: Some("no start; x0 and v0 go together"),
    description: "A start to mark (m): with v0, the answer adds its time-to-go (start) and the default levels add its level.",
    ..X0
};
pub static FIELD_V0: Spec = Spec {
    required: false,
    absent: Some("no start; x0 and v0 go together"),
    description: "The start's velocity (m/s), with x0.",
    ..V0
};
pub static X_FROM: Spec = Spec::number("x_from", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(X0_SLIDER.min))
    .unit("m")
    .describe("The grid's first position (m); the default is the page's range of x0.");
pub static X_TO: Spec = Spec::number("x_to", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(X0_SLIDER.max))
    .unit("m")
    .describe("The grid's last position (m), greater than x_from.");
pub static V_FROM: Spec = Spec::number("v_from", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(V0_SLIDER.min))
    .unit("m/s")
    .describe("The grid's first velocity (m/s); the default is the page's range of v0.");
pub static V_TO: Spec = Spec::number("v_to", -STATE_LIMIT, STATE_LIMIT)
    .default(Default::Number(V0_SLIDER.max))
    .unit("m/s")
    .describe("The grid's last velocity (m/s), greater than v_from.");
pub static NX: Spec = Spec::of("nx", Kind::Count { min: 2, max: 1001 })
    .default(Default::Count(101))
    .describe("Grid points along x, both ends included; nx·nv is at most 250000.");
pub static NV: Spec = Spec::of("nv", Kind::Count { min: 2, max: 1001 })
    .default(Default::Count(101))
    .describe("Grid points along v, both ends included; nx·nv is at most 250000.");
pub static ISOCHRONES: Spec = Spec::of(
    "isochrones",
    Kind::Numbers {
        min: BOUND_MIN,
        max: STATE_LIMIT,
        max_len: 32,
    },
)
.absent("up to 8 round levels up to the largest time-to-go at the grid's corners, and the start's level when x0 and v0 are given")
.unit("s")
.describe("The levels of time-to-go to draw (s): comma-separated in a query (isochrones=1,2.5,4; empty for none), an array in JSON.");

pub static FIELD: Operation = Operation {
    name: "field",
    params: &[
        &FIELD_X0,
        &FIELD_V0,
        PROBLEM[2],
        PROBLEM[3],
        PROBLEM[4],
        PROBLEM[5],
        PROBLEM[6],
        PROBLEM[7],
        &X_FROM,
        &X_TO,
        &V_FROM,
        &V_TO,
        &NX,
        &NV,
        &ISOCHRONES,
    ],
};

// ---- end of /field ----

// ---- /compare (issue 9): the other criteria at a chosen duration. The problem's
// parameters are those above; v_target and the velocity limits are stated again for
// what /compare does with them.

pub static COMPARE_V_TARGET: Spec = Spec {
    description: "Target velocity (m/s): the criteria are compared for a target at rest, so any value but 0 is refused (422 naming v_target).",
    ..V_TARGET
};
pub static COMPARE_V_MAX: Spec = Spec {
    absent: Some("no velocity limit, the only case /compare answers"),
    description: "Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_max).",
    ..V_MAX
};
pub static COMPARE_V_MIN: Spec = Spec {
    absent: Some("no velocity limit, the only case /compare answers"),
    description: "Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_min).",
    ..V_MIN
};
/// The duration of the comparison (not the simulation's [`DURATION`]).
pub static COMPARE_DURATION: Spec = Spec::number("duration", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("s")
    .describe("The duration T (s): every schedule ends at the target at rest at T. At least the minimum time t_min; a shorter one is refused (422 naming duration, with t_min in the detail).")
    .example(6.0);
pub static COMPARE_SAMPLES: Spec = Spec {
    description: "Number of evenly spaced samples of each schedule over [0, duration]; every arc boundary (each switch instant) is added when it is not one of them.",
    ..SAMPLES
};

pub static COMPARE: Operation = Operation {
    name: "compare",
    params: &[
        &X0,
        &V0,
        &U_MAX,
        &U_MIN,
        &X_TARGET,
        &COMPARE_V_TARGET,
        &COMPARE_V_MAX,
        &COMPARE_V_MIN,
        &COMPARE_DURATION,
        &COMPARE_SAMPLES,
    ],
};

// ---- end of /compare.

/// Every operation the page may call.
pub static OPERATIONS: [&Operation; 7] = [
    &SOLVE,
    &TRAJECTORY,
    &SIMULATE,
    &JERK_SOLVE,
    &JERK_TRAJECTORY,
    &FIELD,
    &COMPARE,
];

/// The ES module served at `/js/spec.js`: `export const OPERATIONS = {solve: {x0:
/// {type, min, max, required, default?, absent?, unit, description, slider?}, …}, …};`
pub fn page_module() -> String {
    let mut operations = serde_json::Map::new();
    for operation in OPERATIONS {
        operations.insert(operation.name.into(), operation.page_json());
    }
    format!(
        "// Generated by the server from its parameter table (src/http/spec.rs): the ranges,\n\
         // defaults and units of every parameter, stated once.\n\
         export const OPERATIONS = {};\n",
        Value::Object(operations)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_operation_names_each_parameter_once() {
        for operation in OPERATIONS {
            let names: Vec<_> = operation.names().collect();
            for (index, name) in names.iter().enumerate() {
                assert!(!names[..index].contains(name), "{}: {name}", operation.name);
            }
        }
    }

    #[test]
    fn the_field_cell_limit_is_the_one_its_counts_describe() {
        for spec in [&NX, &NV] {
            assert!(spec.description.contains(&FIELD_MAX_CELLS.to_string()));
        }
    }

    #[test]
    fn sliders_and_defaults_lie_within_the_allowed_range() {
        for operation in OPERATIONS {
            for spec in operation.params {
                if let Kind::Number { min, max } = spec.kind {
                    assert!(min < max, "{}", spec.name);
                    if let Some(slider) = spec.slider {
                        assert!(min <= slider.min && slider.max <= max, "{}", spec.name);
                    }
                    if let Some(Default::Number(default)) = spec.default {
                        assert!((min..=max).contains(&default), "{}", spec.name);
                    }
                }
                assert!(!(spec.required && spec.default.is_some()), "{}", spec.name);
                // An optional parameter either has a default or says what absence means.
                assert!(
                    spec.required || spec.default.is_some() || spec.absent.is_some(),
                    "{}",
                    spec.name
                );
                // A default sits in its own kind.
                match (spec.kind, spec.default) {
                    (Kind::Number { .. }, Some(Default::Number(_)))
                    | (Kind::Count { .. }, Some(Default::Count(_)))
                    | (Kind::Choice(_), Some(Default::Choice(_)))
                    | (Kind::Flag, Some(Default::Flag(_)))
                    | (_, None) => {}
                    _ => panic!("{}: default of another kind", spec.name),
                }
            }
        }
    }
}
