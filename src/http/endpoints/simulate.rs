//! `/simulate`: the closed-loop simulation of a real plant under a sampled controller.
//!
//! The handlers read the parameters with the shared strict parser, build a
//! [`SimConfig`] (which checks every range and the step count), run the simulation on
//! the blocking pool so a long run never stalls other requests, and answer the
//! downsampled trajectory with its metrics. The ranges are those of
//! [`Param::range`](crate::control::simulate::Param::range); a test checks that the
//! OpenAPI document states the same numbers.

use crate::control::simulate::{Controller, SimConfig, SimError, Simulation, simulate};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::response::{documented_by_spec, json_response};
use crate::http::contract::spec::{self, Operation, Spec};
use crate::http::endpoints::operation::get_and_post;
use axum::response::Response;
use serde::Serialize;
use utoipa::ToSchema;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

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

/// The parameters of `/simulate`, checked into a runnable configuration. Every
/// parameter but x0, v0 and u_max is optional; the defaults reproduce the ideal plant.
/// The number of steps, duration / sample_period, may not exceed 2000000 (250000 with
/// viscous or Coulomb friction).
#[derive(Debug, Clone)]
pub struct SimulateRequest {
    pub config: SimConfig,
}

impl FromParams for SimulateRequest {
    const OPERATION: &'static Operation = &spec::SIMULATE;
    fn from_params(params: &mut Params) -> Result<SimulateRequest, ApiError> {
        config_params(params).map(|config| SimulateRequest { config })
    }
}
documented_by_spec!(SimulateRequest, "SimulateRequest");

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
            x: &samples.state.x,
            v: &samples.state.v,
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

/// The spec of a simulation parameter, by the core's name for it.
fn simulation_spec(name: &str) -> Option<&'static Spec> {
    spec::SIMULATE.spec(name)
}

/// Reads the settings from parsed parameters and checks them into a runnable config.
pub fn config_params(params: &mut Params) -> Result<SimConfig, ApiError> {
    let [x0, v0, u_max] = params.numbers_of([&spec::SIM_X0, &spec::SIM_V0, &spec::SIM_U_MAX])?;
    let mut settings = crate::control::simulate::Settings::new(x0, v0, u_max);
    if let Some(x_target) = params.optional_number(&spec::SIM_X_TARGET)? {
        settings.x_target = x_target;
    }
    if let Some(name) = params.optional_choice(&spec::CONTROLLER)? {
        settings.controller = Controller::from_name(name).unwrap_or(settings.controller);
    }
    for (param, field) in settings.numeric_fields_mut() {
        if let Some(spec) = simulation_spec(param.name())
            && let Some(value) = params.optional_number(spec)?
        {
            *field = value;
        }
    }
    settings.rate_limit = params.optional_number(&spec::RATE_LIMIT)?;
    settings.duration = params.optional_number(&spec::DURATION)?;
    if let Some(seed) = params.optional_count(&spec::SEED)? {
        settings.seed = seed;
    }
    if let Some(samples) = params.optional_count(&spec::SIM_SAMPLES)? {
        settings.samples = usize::try_from(samples).unwrap_or(settings.samples);
    }
    SimConfig::new(settings).map_err(simulation_error)
}

async fn simulate_answer(request: SimulateRequest) -> Result<Response, ApiError> {
    let config = request.config;
    let controller = config.settings().controller;
    let simulation = tokio::task::spawn_blocking(move || simulate(&config))
        .await
        .map_err(|err| ApiError::new(ProblemKind::Internal, err.to_string()))?;
    Ok(json_response(&SimulationBody::new(controller, &simulation)))
}

get_and_post! {
    /// Simulate by query string.
    ///
    /// A fixed-step simulation of ẍ = gain·u + disturbance − viscous·v − coulomb·sign(v)
    /// under the chosen controller, sampled every sample_period with a zero-order hold,
    /// optionally with measurement noise and delay and a rate-limited actuator; the
    /// trajectory downsampled to `samples` points and metrics on the full resolution.
    handlers: simulate_get, simulate_post = "Simulate by JSON body.",
    path: "/simulate",
    tag: "simulation",
    request: SimulateRequest,
    ok: (status = 200, description = "The simulation", body = SimulationBody),
    rejects: "Missing, mistyped or out-of-range parameter, or too many steps (2000000; 250000 with friction)",
    busy: "The server is at capacity or the simulation took too long; retry later",
    answer: |request| simulate_answer(request).await,
}
