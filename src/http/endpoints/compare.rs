//! `/compare`: the time-optimal, minimum-fuel, minimum-energy and minimum-jerk schedules
//! at a chosen duration, side by side (see [`crate::control::double::compare`]).

use crate::control::ProblemParameter;
use crate::control::double::compare::{
    self, CompareError, Comparison, LinearArc, MinJerk, Schedule,
};
use crate::control::double::{Parameter, Problem};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::problem::problem_params;
use crate::http::contract::response::{bodies, documented_by_spec, json_response};
use crate::http::contract::spec::{self, Operation};
use crate::http::endpoints::operation::get_and_post;
use axum::response::Response;
use serde::Serialize;
use utoipa::ToSchema;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new().routes(routes!(compare_get, compare_post))
}

/// The parameters of `/compare`: the problem, the duration and how to sample.
#[derive(Debug, Clone, Copy)]
pub struct CompareRequest {
    pub problem: Problem,
    pub duration: f64,
    pub samples: usize,
}

impl FromParams for CompareRequest {
    const OPERATION: &'static Operation = &spec::COMPARE;
    fn from_params(params: &mut Params) -> Result<CompareRequest, ApiError> {
        // The problem's names and ranges are those of /solve; what /compare refuses of
        // them (a moving target, velocity limits) the core names.
        let problem = problem_params(params)?;
        let duration = params.number(&spec::COMPARE_DURATION)?;
        let samples = params.count_or_default(&spec::COMPARE_SAMPLES)?;
        Ok(CompareRequest {
            problem,
            duration,
            samples: usize::try_from(samples).unwrap_or(usize::MAX),
        })
    }
}
documented_by_spec!(CompareRequest, "CompareRequest");

/// A piece of a schedule on which u is linear in t: with τ = t − t_start and
/// k = (u_end − u_start)/(t_end − t_start), u = u_start + k·τ,
/// v = v_start + u_start·τ + k·τ²/2, x = x_start + v_start·τ + u_start·τ²/2 + k·τ³/6.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = LinearArc)]
pub struct LinearArcBody {
    /// The control at t_start (m/s²).
    u_start: f64,
    /// The control at t_end (m/s²): equal to u_start on a bang, a coast or a rest.
    u_end: f64,
    t_start: f64,
    t_end: f64,
    x_start: f64,
    v_start: f64,
    x_end: f64,
    v_end: f64,
}

impl From<&LinearArc> for LinearArcBody {
    fn from(arc: &LinearArc) -> LinearArcBody {
        LinearArcBody {
            u_start: arc.u_start,
            u_end: arc.u_end,
            t_start: arc.t_start,
            t_end: arc.t_end,
            x_start: arc.x_start,
            v_start: arc.v_start,
            x_end: arc.x_end,
            v_end: arc.v_end,
        }
    }
}

/// One schedule over [0, duration]: columns of equal length, its arcs and its costs.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Schedule)]
pub struct ScheduleBody {
    /// Times (s), from 0 to duration, ascending, every arc boundary included.
    t: Vec<f64>,
    /// Position at each time (m); the last is the target.
    x: Vec<f64>,
    /// Velocity at each time (m/s); the last is 0.
    v: Vec<f64>,
    /// Control at each time (m/s²): at an arc boundary the next arc's, at duration the
    /// last arc's final value.
    u: Vec<f64>,
    /// When the target is reached (s); a schedule that arrives early rests there.
    t_final: f64,
    /// ∫|u| dt over [0, duration] (m/s).
    fuel: f64,
    /// ∫u² dt over [0, duration] (m²/s³).
    energy: f64,
    /// The largest |u| (m/s²).
    peak_u: f64,
    /// Contiguous arcs from 0 to duration, u linear in t on each.
    arcs: Vec<LinearArcBody>,
    /// How the schedule was computed, in a few words.
    method: &'static str,
}

impl ScheduleBody {
    fn new(schedule: &Schedule, samples: usize) -> ScheduleBody {
        let columns = schedule.sample(samples);
        ScheduleBody {
            t: columns.t,
            x: columns.state.x,
            v: columns.state.v,
            u: columns.u,
            t_final: schedule.t_final(),
            fuel: schedule.fuel(),
            energy: schedule.energy(),
            peak_u: schedule.peak_u(),
            arcs: bodies(schedule.arcs()),
            method: schedule.method(),
        }
    }
}

/// The minimum-jerk schedule. Its u is cubic in t, so it is one quintic, not arcs of
/// linear u: with τ = t/duration and w = v0·duration,
/// x = x0 + w·τ + a3·τ³ + a4·τ⁴ + a5·τ⁵. Where the quintic leaves the bounds there
/// are no columns and no costs: only `method` (the reason) and `least_duration`.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = MinJerkSchedule)]
pub struct MinJerkBody {
    /// Times (s), from 0 to duration, ascending (absent where it does not fit).
    #[serde(skip_serializing_if = "Option::is_none")]
    t: Option<Vec<f64>>,
    /// Position at each time (m), samples of the quintic; the last is the target.
    #[serde(skip_serializing_if = "Option::is_none")]
    x: Option<Vec<f64>>,
    /// Velocity at each time (m/s); the last is 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    v: Option<Vec<f64>>,
    /// Control at each time (m/s²), cubic in t; 0 at both ends.
    #[serde(skip_serializing_if = "Option::is_none")]
    u: Option<Vec<f64>>,
    /// When the target is reached (s): the duration.
    #[serde(skip_serializing_if = "Option::is_none")]
    t_final: Option<f64>,
    /// ∫|u| dt over [0, duration] (m/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    fuel: Option<f64>,
    /// ∫u² dt over [0, duration] (m²/s³).
    #[serde(skip_serializing_if = "Option::is_none")]
    energy: Option<f64>,
    /// The largest |u| (m/s²).
    #[serde(skip_serializing_if = "Option::is_none")]
    peak_u: Option<f64>,
    /// ∫u'² dt over [0, duration] (m²/s⁵), the least of any move with u = 0 at both ends.
    #[serde(skip_serializing_if = "Option::is_none")]
    jerk_cost: Option<f64>,
    /// [a3, a4, a5], the quintic's coefficients of τ³, τ⁴, τ⁵ (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    quintic: Option<[f64; 3]>,
    /// Where it does not fit: the least duration (s) at which its peak |u| is within
    /// the bounds, to rounding. With v0 ≠ 0 the durations at which it fits can have a gap,
    /// so this can be below the requested duration (found from every duration at which an
    /// extreme of u touches a bound, not by a scan).
    #[serde(skip_serializing_if = "Option::is_none")]
    least_duration: Option<f64>,
    /// How the schedule was computed, or why there is none.
    method: &'static str,
}

impl MinJerkBody {
    fn new(min_jerk: &MinJerk, samples: usize) -> MinJerkBody {
        let quintic = &min_jerk.quintic;
        let fits = min_jerk.fits;
        let columns = fits.then(|| quintic.sample(samples));
        let (t, x, v, u) = match columns {
            Some(c) => (Some(c.t), Some(c.state.x), Some(c.state.v), Some(c.u)),
            None => (None, None, None, None),
        };
        let when = |value: f64| fits.then_some(value);
        MinJerkBody {
            t,
            x,
            v,
            u,
            t_final: when(quintic.duration),
            fuel: when(quintic.fuel()),
            energy: when(quintic.energy()),
            peak_u: when(quintic.peak_u()),
            jerk_cost: when(quintic.jerk_cost()),
            quintic: fits.then_some(quintic.a),
            least_duration: min_jerk.least_duration,
            method: min_jerk.method,
        }
    }
}

/// The four schedules, each the least of the four on its own criterion.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Schedules)]
pub struct SchedulesBody {
    /// Bang-bang, arriving at t_min, then resting at the target.
    time_optimal: ScheduleBody,
    /// Bang-off-bang: full push, coast, full brake; the least ∫|u| dt.
    min_fuel: ScheduleBody,
    /// u linear in t where no bound is active, saturated where one is; the least ∫u² dt.
    min_energy: ScheduleBody,
    /// The quintic of least ∫u'² dt, where it fits the bounds.
    min_jerk: MinJerkBody,
}

/// The inputs echoed, the minimum time, and the four schedules.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Comparison)]
pub struct ComparisonBody {
    x0: f64,
    v0: f64,
    u_max: f64,
    u_min: f64,
    x_target: f64,
    v_target: f64,
    duration: f64,
    samples: usize,
    /// The minimum time (s): no schedule reaches the target sooner.
    t_min: f64,
    schedules: SchedulesBody,
}

impl ComparisonBody {
    fn new(request: &CompareRequest, comparison: &Comparison) -> ComparisonBody {
        let problem = &request.problem;
        let schedule = |schedule| ScheduleBody::new(schedule, request.samples);
        ComparisonBody {
            x0: problem.x0(),
            v0: problem.v0(),
            u_max: problem.u_max(),
            u_min: problem.u_min(),
            x_target: problem.target().x(),
            v_target: problem.target().v(),
            duration: comparison.duration,
            samples: request.samples,
            t_min: comparison.t_min,
            schedules: SchedulesBody {
                time_optimal: schedule(&comparison.time_optimal),
                min_fuel: schedule(&comparison.min_fuel),
                min_energy: schedule(&comparison.min_energy),
                min_jerk: MinJerkBody::new(&comparison.min_jerk, request.samples),
            },
        }
    }
}

fn compare_answer(request: &CompareRequest) -> Result<Response, ApiError> {
    let comparison =
        compare::compare(&request.problem, request.duration).map_err(|err| match err {
            CompareError::Unsupported { field } if field != Parameter::VTarget => {
                ApiError::parameter(
                    ProblemKind::OutOfRange,
                    field.name(),
                    format!(
                        "{} is not supported by /compare: the criteria are compared without \
                     velocity limits (leave v_max and v_min out)",
                        field.name()
                    ),
                )
            }
            _ => match err.field() {
                Some(field) => ApiError::parameter(ProblemKind::OutOfRange, field, err.to_string()),
                None => ApiError::new(ProblemKind::Unrepresentable, err.to_string()),
            },
        })?;
    Ok(json_response(&ComparisonBody::new(request, &comparison)))
}

get_and_post! {
    /// Compare criteria by query string.
    ///
    /// At a chosen duration T ≥ t_min, four schedules from (x0, v0) to rest at x_target
    /// under u_min ≤ u ≤ u_max: the time-optimal one (bang-bang, then rest), the least fuel
    /// ∫|u| dt (bang-off-bang) and the least energy ∫u² dt (u linear in t, clipped by the
    /// bounds: not bang-bang), and the least jerk ∫u'² dt (the quintic, where it fits the
    /// bounds; otherwise the least duration at which it does). Each is sampled over [0, T]
    /// with its costs; the first three with their arcs, the quintic with its coefficients.
    handlers: compare_get, compare_post = "Compare criteria by JSON body.",
    path: "/compare",
    tag: "solver",
    request: CompareRequest,
    ok: (status = 200, description = "The four schedules", body = ComparisonBody),
    rejects: "Missing, mistyped or out-of-range parameter; a duration below the minimum time (naming duration, with t_min in the detail); v_target other than 0, or a velocity limit (naming it)",
    answer: |request| compare_answer(&request),
}
