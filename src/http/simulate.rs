//! `/simulate`: the closed-loop simulation of a real plant under a sampled controller.
//!
//! The handlers read the parameters with the shared strict parser, build a
//! [`SimConfig`] (which checks every range and the step count), run the simulation on
//! the blocking pool so a long run never stalls other requests, and answer the
//! downsampled trajectory with its metrics. The ranges are those of
//! [`Param::range`](crate::control::simulate::Param::range); a test checks that the
//! OpenAPI document states the same numbers.

use super::error::{ApiError, ProblemBody, ProblemKind};
use super::params::{Params, Range};
use super::solve::{json_params, json_response};
use crate::control::simulate::{
    Controller, MAX_SAMPLES, MAX_SEED, Param, Settings, SimConfig, SimError, Simulation, simulate,
};
use axum::body::Bytes;
use axum::extract::RawQuery;
use axum::extract::rejection::BytesRejection;
use axum::http::HeaderMap;
use axum::response::Response;
use serde::Serialize;
use utoipa::{IntoParams, ToSchema};
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// The parameters `/simulate` accepts.
pub const SIMULATE_PARAMS: &[&str] = &[
    "x0",
    "v0",
    "u_max",
    "controller",
    "sample_period",
    "gain",
    "disturbance",
    "viscous",
    "coulomb",
    "delay",
    "noise_std",
    "seed",
    "rate_limit",
    "duration",
    "tolerance",
    "samples",
    "width",
    "handover_radius",
];

const CONTROLLER_NAMES: [&str; 5] = [
    Controller::OpenLoop.name(),
    Controller::SwitchingCurve.name(),
    Controller::BoundaryLayer.name(),
    Controller::Hybrid.name(),
    Controller::Fhan.name(),
];

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new().routes(routes!(simulate_get, simulate_post))
}

/// The controller driving the plant; default `switching_curve`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControllerName {
    /// The ideal schedule of /solve, played blind (switch instants honoured exactly).
    OpenLoop,
    /// u = −u_max·sign(σ), σ = x + v|v|/(2·u_max), sampled and held.
    SwitchingCurve,
    /// u = −u_max·sat(σ/width).
    BoundaryLayer,
    /// The switching-curve law, then critically damped linear feedback once the state
    /// is within handover_radius of the origin.
    Hybrid,
    /// Han's discrete time-optimal synthesis function fhan with r = u_max and
    /// h0 = 2·sample_period.
    Fhan,
}

impl From<Controller> for ControllerName {
    fn from(controller: Controller) -> ControllerName {
        match controller {
            Controller::OpenLoop => ControllerName::OpenLoop,
            Controller::SwitchingCurve => ControllerName::SwitchingCurve,
            Controller::BoundaryLayer => ControllerName::BoundaryLayer,
            Controller::Hybrid => ControllerName::Hybrid,
            Controller::Fhan => ControllerName::Fhan,
        }
    }
}

/// The start state, the controller and the plant's departures from the ideal. Every
/// parameter but x0, v0 and u_max is optional; the defaults reproduce the ideal plant.
/// The number of steps, duration / sample_period, may not exceed 2000000 (250000 with
/// viscous or Coulomb friction).
#[derive(Debug, Clone, Copy, ToSchema, IntoParams)]
#[serde(deny_unknown_fields)]
#[into_params(parameter_in = Query)]
#[allow(dead_code)]
pub struct SimulateRequest {
    /// Initial position x0 (m).
    #[param(minimum = -1000, maximum = 1000, example = 8)]
    #[schema(minimum = -1000, maximum = 1000, example = 8)]
    x0: f64,
    /// Initial velocity v0 (m/s).
    #[param(minimum = -1000, maximum = 1000, example = 2)]
    #[schema(minimum = -1000, maximum = 1000, example = 2)]
    v0: f64,
    /// The actuator bound the controller assumes (m/s²): commands lie in [−u_max, u_max].
    #[param(minimum = 0.001, maximum = 1000, example = 3)]
    #[schema(minimum = 0.001, maximum = 1000, example = 3)]
    u_max: f64,
    #[param(inline, required = false)]
    #[schema(inline, required = false)]
    controller: ControllerName,
    /// Controller sampling period h (s); the command is held between samples.
    #[param(required = false, minimum = 0.00001, maximum = 1, default = 0.001)]
    #[schema(required = false, minimum = 0.00001, maximum = 1, default = 0.001)]
    sample_period: f64,
    /// Actual / assumed authority: the plant receives gain·u.
    #[param(required = false, minimum = 0, maximum = 10, default = 1)]
    #[schema(required = false, minimum = 0, maximum = 10, default = 1)]
    gain: f64,
    /// Constant acceleration acting on the plant (m/s²).
    #[param(required = false, minimum = -1000, maximum = 1000, default = 0)]
    #[schema(required = false, minimum = -1000, maximum = 1000, default = 0)]
    disturbance: f64,
    /// Viscous friction c in −c·v (1/s).
    #[param(required = false, minimum = 0, maximum = 1000, default = 0)]
    #[schema(required = false, minimum = 0, maximum = 1000, default = 0)]
    viscous: f64,
    /// Coulomb friction μ in −μ·sign(v), also the static friction: at rest the mass
    /// sticks while |gain·u + disturbance| ≤ μ (m/s²).
    #[param(required = false, minimum = 0, maximum = 1000, default = 0)]
    #[schema(required = false, minimum = 0, maximum = 1000, default = 0)]
    coulomb: f64,
    /// Measurement delay (s), rounded to whole sample periods.
    #[param(required = false, minimum = 0, maximum = 1, default = 0)]
    #[schema(required = false, minimum = 0, maximum = 1, default = 0)]
    delay: f64,
    /// Standard deviation of the Gaussian noise added to the measured x and v.
    #[param(required = false, minimum = 0, maximum = 1000, default = 0)]
    #[schema(required = false, minimum = 0, maximum = 1000, default = 0)]
    noise_std: f64,
    /// Seed of the noise: the same seed gives the same run.
    #[param(
        required = false,
        minimum = 0,
        maximum = 9007199254740991_u64,
        default = 0
    )]
    #[schema(
        required = false,
        minimum = 0,
        maximum = 9007199254740991_u64,
        default = 0
    )]
    seed: u64,
    /// Largest |du/dt| of the applied control (m/s³); absent for no limit. The applied
    /// control starts from 0.
    #[param(required = false, minimum = 0.001, maximum = 1e9)]
    #[schema(required = false, minimum = 0.001, maximum = 1e9)]
    rate_limit: f64,
    /// Simulated time (s); absent for min(2·t_final + 2, 60) with t_final the ideal one.
    #[param(required = false, minimum = 0.001, maximum = 60)]
    #[schema(required = false, minimum = 0.001, maximum = 60)]
    duration: f64,
    /// Radius of the goal region √(x² + v²) ≤ tolerance, for settle_time.
    #[param(required = false, minimum = 0.000001, maximum = 1000, default = 0.01)]
    #[schema(required = false, minimum = 0.000001, maximum = 1000, default = 0.01)]
    tolerance: f64,
    /// Output points, evenly spaced over the duration, both ends included.
    #[param(required = false, minimum = 2, maximum = 10000, default = 1000)]
    #[schema(required = false, minimum = 2, maximum = 10000, default = 1000)]
    samples: u32,
    /// Boundary-layer width in σ units (m); used by `boundary_layer` only.
    #[param(required = false, minimum = 0.000001, maximum = 1000, default = 0.05)]
    #[schema(required = false, minimum = 0.000001, maximum = 1000, default = 0.05)]
    width: f64,
    /// Hand-over radius in the (x, v) plane; used by `hybrid` only.
    #[param(required = false, minimum = 0.000001, maximum = 1000, default = 0.1)]
    #[schema(required = false, minimum = 0.000001, maximum = 1000, default = 0.1)]
    handover_radius: f64,
}

/// What the simulation measured, on its full resolution (every step), not on the
/// returned samples.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = SimulationMetrics)]
pub struct MetricsBody {
    /// Sign changes of the applied control between strictly positive and strictly
    /// negative (zero has no sign).
    #[schema(minimum = 0)]
    switches: u64,
    /// First time after which √(x² + v²) ≤ tolerance until the end (s); null if the
    /// final state is outside.
    #[schema(required = true)]
    settle_time: Option<f64>,
    /// Final position (m).
    final_x: f64,
    /// Final velocity (m/s).
    final_v: f64,
    /// Largest excursion past the origin on the side away from the ideal approach (m).
    #[schema(minimum = 0)]
    overshoot: f64,
    /// ∫|u| dt of the applied control (m/s).
    #[schema(minimum = 0)]
    effort: f64,
    /// Minimum time of the ideal problem (s).
    #[schema(minimum = 0)]
    ideal_t_final: f64,
    /// settle_time − ideal_t_final (s); null if never settled. Slightly negative when
    /// the state enters the goal region before t_final.
    #[schema(required = true)]
    time_penalty: Option<f64>,
    /// The simulated time (s).
    duration: f64,
    /// Integration steps (controller updates).
    #[schema(minimum = 1)]
    steps: u64,
    /// The measurement delay in sample periods.
    #[schema(minimum = 0)]
    delay_steps: u64,
}

/// A simulation: columnar samples of equal length and the metrics.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Simulation)]
pub struct SimulationBody<'a> {
    controller: ControllerName,
    /// Times (s), evenly spaced from 0 to the duration, ascending.
    t: &'a [f64],
    /// Position at each time (m): the exact simulated state, not an interpolation.
    x: &'a [f64],
    /// Velocity at each time (m/s).
    v: &'a [f64],
    /// Applied control from each time on (m/s²); at the last time, the one applied
    /// just before.
    u: &'a [f64],
    metrics: MetricsBody,
}

impl<'a> SimulationBody<'a> {
    fn new(controller: Controller, simulation: &'a Simulation) -> SimulationBody<'a> {
        let samples = &simulation.samples;
        let m = &simulation.metrics;
        SimulationBody {
            controller: controller.into(),
            t: &samples.t,
            x: &samples.x,
            v: &samples.v,
            u: &samples.u,
            metrics: MetricsBody {
                switches: m.switches,
                settle_time: m.settle_time,
                final_x: m.final_x,
                final_v: m.final_v,
                overshoot: m.overshoot,
                effort: m.effort,
                ideal_t_final: m.ideal_t_final,
                time_penalty: m.time_penalty,
                duration: m.duration,
                steps: m.steps,
                delay_steps: m.delay_steps,
            },
        }
    }
}

fn range(param: Param) -> Range {
    param
        .range()
        .map_or(Range::new(f64::MIN, f64::MAX), |range| {
            Range::new(range.min, range.max)
        })
}

fn optional(params: &mut Params, param: Param) -> Result<Option<f64>, ApiError> {
    params.optional_number(param.name(), range(param))
}

fn simulation_error(error: SimError) -> ApiError {
    match error {
        SimError::Solve(_) => ApiError::new(ProblemKind::Unrepresentable, error.to_string()),
        _ => ApiError::parameter(
            ProblemKind::OutOfRange,
            error.param().name(),
            error.to_string(),
        ),
    }
}

/// Reads the settings from parsed parameters and checks them into a runnable config.
pub fn config_params(params: &mut Params) -> Result<SimConfig, ApiError> {
    let x0 = params.number("x0", range(Param::X0))?;
    let v0 = params.number("v0", range(Param::V0))?;
    let u_max = params.number("u_max", range(Param::UMax))?;
    let mut settings = Settings::new(x0, v0, u_max);
    if let Some(name) = params.optional_choice("controller", &CONTROLLER_NAMES)? {
        settings.controller = Controller::from_name(name).unwrap_or(settings.controller);
    }
    for (param, field) in settings.numeric_fields_mut() {
        if let Some(value) = optional(params, param)? {
            *field = value;
        }
    }
    settings.rate_limit = optional(params, Param::RateLimit)?;
    settings.duration = optional(params, Param::Duration)?;
    if let Some(seed) = params.optional_count("seed", 0, MAX_SEED)? {
        settings.seed = seed;
    }
    if let Some(samples) = params.optional_count("samples", 2, MAX_SAMPLES as u64)? {
        settings.samples = usize::try_from(samples).unwrap_or(MAX_SAMPLES);
    }
    SimConfig::new(settings).map_err(simulation_error)
}

async fn simulate_answer(mut params: Params) -> Result<Response, ApiError> {
    let config = config_params(&mut params)?;
    let controller = config.settings().controller;
    let simulation = tokio::task::spawn_blocking(move || simulate(&config))
        .await
        .map_err(|err| ApiError::new(ProblemKind::Internal, err.to_string()))?;
    Ok(json_response(&SimulationBody::new(controller, &simulation)))
}

/// Simulate by query string.
///
/// A fixed-step simulation of ẍ = gain·u + disturbance − viscous·v − coulomb·sign(v)
/// under the chosen controller, sampled every sample_period with a zero-order hold,
/// optionally with measurement noise and delay and a rate-limited actuator; the
/// trajectory downsampled to `samples` points and metrics on the full resolution.
#[utoipa::path(
    get,
    path = "/simulate",
    tag = "simulation",
    params(SimulateRequest),
    responses(
        (status = 200, description = "The simulation", body = SimulationBody),
        (status = 400, description = "Malformed query, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter, or too many steps (2000000; 250000 with friction)", body = ProblemBody, content_type = "application/problem+json"),
        (status = 503, description = "The server is at capacity or the simulation took too long; retry later", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn simulate_get(RawQuery(query): RawQuery) -> Result<Response, ApiError> {
    simulate_answer(Params::from_query(query.as_deref(), SIMULATE_PARAMS)?).await
}

/// Simulate by JSON body.
///
/// Same parameters and rules as the GET form, as one JSON object.
#[utoipa::path(
    post,
    path = "/simulate",
    tag = "simulation",
    request_body(content = SimulateRequest, content_type = "application/json"),
    responses(
        (status = 200, description = "The simulation", body = SimulationBody),
        (status = 400, description = "Malformed JSON, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 413, description = "Body larger than 16 KiB", body = ProblemBody, content_type = "application/problem+json"),
        (status = 415, description = "Body not sent as application/json", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter, or too many steps (2000000; 250000 with friction)", body = ProblemBody, content_type = "application/problem+json"),
        (status = 503, description = "The server is at capacity or the simulation took too long; retry later", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn simulate_post(
    RawQuery(query): RawQuery,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    simulate_answer(json_params(
        query.as_deref(),
        &headers,
        body,
        SIMULATE_PARAMS,
    )?)
    .await
}
