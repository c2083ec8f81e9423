//! `/solve` and `/trajectory`: the exact solution, and its samples for charts.

use super::error::{ApiError, ProblemBody, ProblemKind};
use super::params::{FromJson, FromParams, FromQuery, Params};
use super::spec::{self, Operation};
use crate::control::{
    self, Arc, ControlBounds, CurvePoints, PhaseState, Problem, Samples, Solution, VelocityLimits,
};
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use std::borrow::Cow;
use utoipa::openapi::path::{Parameter, ParameterIn};
use utoipa::openapi::{RefOr, schema::Schema};
use utoipa::{IntoParams, PartialSchema, ToSchema};
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// Points of the switching curve sent with a trajectory.
pub const CURVE_POINTS: usize = 201;

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new()
        .routes(routes!(solve_get, solve_post))
        .routes(routes!(trajectory_get, trajectory_post))
}

/// Declares a request type's OpenAPI parameters and body schema from its operation's
/// specs (see [`spec`]), so the document states what the parser enforces.
macro_rules! documented_by_spec {
    ($request:ty, $schema_name:literal) => {
        impl IntoParams for $request {
            fn into_params(_: impl Fn() -> Option<ParameterIn>) -> Vec<Parameter> {
                <$request as FromParams>::OPERATION.parameters()
            }
        }
        impl PartialSchema for $request {
            fn schema() -> RefOr<Schema> {
                <$request as FromParams>::OPERATION.schema()
            }
        }
        impl ToSchema for $request {
            fn name() -> Cow<'static, str> {
                Cow::Borrowed($schema_name)
            }
        }
    };
}
pub(crate) use documented_by_spec;

/// Reads the problem's parameters (those of [`spec::SOLVE`] before `curve`) into a
/// [`Problem`]: u_min defaults to −u_max, the target to rest at the origin, v_min to
/// −v_max, and v_min is refused without v_max.
pub fn problem_params(params: &mut Params) -> Result<Problem, ApiError> {
    let x0 = params.number(&spec::X0)?;
    let v0 = params.number(&spec::V0)?;
    let start = PhaseState::start(x0, v0).map_err(invalid)?;
    problem_from(params, start)
}

/// The problem's parameters after the start (u_max to v_min), read into a [`Problem`]
/// from `start`, with the defaults and rules of [`problem_params`].
pub fn problem_from(params: &mut Params, start: PhaseState) -> Result<Problem, ApiError> {
    let u_max = params.number(&spec::U_MAX)?;
    let u_min = params.optional_number(&spec::U_MIN)?;
    let x_target = params.optional_number(&spec::X_TARGET)?;
    let v_target = params.optional_number(&spec::V_TARGET)?;
    let v_max = params.optional_number(&spec::V_MAX)?;
    let v_min = params.optional_number(&spec::V_MIN)?;
    if v_min.is_some() && v_max.is_none() {
        return Err(ApiError::parameter(
            ProblemKind::OutOfRange,
            spec::V_MIN.name,
            "v_min is allowed only together with v_max (give v_max, or leave v_min out)",
        ));
    }
    let target = PhaseState::target(
        x_target.unwrap_or_else(|| spec::number_default(&spec::X_TARGET)),
        v_target.unwrap_or_else(|| spec::number_default(&spec::V_TARGET)),
    )
    .map_err(invalid)?;
    let bounds = ControlBounds::new(u_min.unwrap_or(-u_max), u_max).map_err(invalid)?;
    let limits = v_max
        .map(|v_max| VelocityLimits::new(v_min.unwrap_or(-v_max), v_max))
        .transpose()
        .map_err(invalid)?;
    Problem::general(start, target, bounds, limits).map_err(invalid)
}

/// A part of the problem that could not be built: 422 naming its field.
fn invalid(err: control::ProblemError) -> ApiError {
    ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
}

fn solved(problem: &Problem) -> Result<Solution, ApiError> {
    control::solve(problem)
        .map_err(|err| ApiError::new(ProblemKind::Unrepresentable, err.to_string()))
}

/// The parameters of `/solve`: the problem, and whether to add the switching curve.
#[derive(Debug, Clone, Copy)]
pub struct SolveRequest {
    pub problem: Problem,
    pub curve: bool,
}

impl FromParams for SolveRequest {
    const OPERATION: &'static Operation = &spec::SOLVE;
    fn from_params(params: &mut Params) -> Result<SolveRequest, ApiError> {
        Ok(SolveRequest {
            problem: problem_params(params)?,
            curve: params
                .optional_flag(&spec::CURVE)?
                .unwrap_or_else(|| spec::flag_default(&spec::CURVE)),
        })
    }
}
documented_by_spec!(SolveRequest, "SolveRequest");

/// Output format of a trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Json,
    Csv,
}

/// The parameters of `/trajectory`: the problem and how to sample it.
#[derive(Debug, Clone, Copy)]
pub struct TrajectoryRequest {
    pub problem: Problem,
    pub samples: usize,
    pub format: Format,
}

impl FromParams for TrajectoryRequest {
    const OPERATION: &'static Operation = &spec::TRAJECTORY;
    fn from_params(params: &mut Params) -> Result<TrajectoryRequest, ApiError> {
        let problem = problem_params(params)?;
        let samples = params
            .optional_count(&spec::SAMPLES)?
            .unwrap_or_else(|| spec::count_default(&spec::SAMPLES));
        let format = params
            .optional_choice(&spec::FORMAT)?
            .unwrap_or_else(|| spec::choice_default(&spec::FORMAT));
        Ok(TrajectoryRequest {
            problem,
            samples: usize::try_from(samples).unwrap_or(usize::MAX),
            format: if format == "csv" {
                Format::Csv
            } else {
                Format::Json
            },
        })
    }
}
documented_by_spec!(TrajectoryRequest, "TrajectoryRequest");

/// One constant-control piece: x(t) = x_start + v_start·τ + u·τ²/2,
/// v(t) = v_start + u·τ, τ = t − t_start.
#[derive(Debug, Serialize, ToSchema)]
pub struct ArcBody {
    /// The control on this arc (m/s²): u_max, u_min, or 0 while coasting at a limit.
    u: f64,
    t_start: f64,
    t_end: f64,
    x_start: f64,
    v_start: f64,
    x_end: f64,
    v_end: f64,
}

impl From<&Arc> for ArcBody {
    fn from(arc: &Arc) -> ArcBody {
        ArcBody {
            u: arc.u,
            t_start: arc.t_start,
            t_end: arc.t_end,
            x_start: arc.x_start,
            v_start: arc.v_start,
            x_end: arc.x_end,
            v_end: arc.v_end,
        }
    }
}

/// Where the start lies relative to the switching curve through the target (after
/// braking into the limits): `origin` (already at the target), `on_curve`,
/// `above_curve` (brake first) or `below_curve` (push first).
#[derive(Debug, Clone, Copy, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum CaseBody {
    Origin,
    OnCurve,
    AboveCurve,
    BelowCurve,
}

/// The time-optimal solution: the inputs echoed, the arcs, and what is read off them.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Solution)]
pub struct SolutionBody {
    x0: f64,
    v0: f64,
    u_max: f64,
    u_min: f64,
    x_target: f64,
    v_target: f64,
    /// Null when there is no velocity limit.
    #[schema(required = true)]
    v_max: Option<f64>,
    /// Null when there is no velocity limit.
    #[schema(required = true)]
    v_min: Option<f64>,
    case: CaseBody,
    /// The pieces' names: rest, bang, bang_bang, bang_coast, coast_bang,
    /// bang_coast_bang, or brake_then_ and one of those (the start was outside the
    /// velocity limits), or brake_then_rest.
    profile: &'static str,
    /// Minimum time to reach the target (s).
    t_final: f64,
    /// When the control first changes (s); null when it never does.
    #[schema(required = true)]
    t_switch: Option<f64>,
    /// Number of control changes: 0, 1 or 2.
    #[schema(minimum = 0, maximum = 2)]
    switches: u8,
    /// Every instant the control changes (s), ascending.
    switch_times: Vec<f64>,
    /// The control from t = 0 (m/s²); null at the target.
    #[schema(required = true)]
    first_control: Option<f64>,
    /// The control after the first switch (m/s²); null when there is no switch.
    #[schema(required = true)]
    second_control: Option<f64>,
    /// Position at the first switch (m); null when there is no switch.
    #[schema(required = true)]
    x_switch: Option<f64>,
    /// Velocity at the first switch (m/s); null when there is no switch.
    #[schema(required = true)]
    v_switch: Option<f64>,
    /// Constant-control pieces (at most 4), contiguous from 0 to t_final; empty at the target.
    arcs: Vec<ArcBody>,
    /// With curve=true only: the switching curve through the target as arcs, each
    /// running into the target side from t = 0: the half-parabolas under u_max and
    /// u_min that end at the target, and coast lines (u = 0) at the velocity limits.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    switching_curve: Option<Vec<ArcBody>>,
}

impl SolutionBody {
    fn new(solution: &Solution, curve: bool) -> SolutionBody {
        let problem = solution.problem();
        let target = problem.target();
        let limits = problem.limits();
        let switch = solution.switch();
        SolutionBody {
            x0: problem.x0(),
            v0: problem.v0(),
            u_max: problem.u_max(),
            u_min: problem.u_min(),
            x_target: target.x(),
            v_target: target.v(),
            v_max: limits.map(|l| l.v_max()),
            v_min: limits.map(|l| l.v_min()),
            case: match solution.case() {
                control::Case::Origin => CaseBody::Origin,
                control::Case::OnCurve => CaseBody::OnCurve,
                control::Case::AboveCurve => CaseBody::AboveCurve,
                control::Case::BelowCurve => CaseBody::BelowCurve,
            },
            profile: solution.profile(),
            t_final: solution.t_final(),
            t_switch: switch.map(|s| s.t),
            switches: solution.switches(),
            switch_times: solution.switches_iter().map(|s| s.t).collect(),
            first_control: solution.first_control(),
            second_control: solution.second_control(),
            x_switch: switch.map(|s| s.x),
            v_switch: switch.map(|s| s.v),
            arcs: solution.arcs().iter().map(ArcBody::from).collect(),
            switching_curve: curve.then(|| {
                solution
                    .switching_curve_arcs()
                    .iter()
                    .map(ArcBody::from)
                    .collect()
            }),
        }
    }
}

impl From<&Solution> for SolutionBody {
    fn from(solution: &Solution) -> SolutionBody {
        SolutionBody::new(solution, false)
    }
}

/// Points of the switching curve through the target, by v ascending (with velocity
/// limits, the coast lines' far ends first and last).
#[derive(Debug, Serialize, ToSchema)]
pub struct CurveBody<'a> {
    x: &'a [f64],
    v: &'a [f64],
}

/// A sampled trajectory: columnar arrays of equal length, the solution, and the
/// switching curve over the trajectory's extent.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Trajectory)]
pub struct TrajectoryBody<'a> {
    solution: SolutionBody,
    /// Times (s), from 0 to t_final, ascending, every arc boundary included.
    t: &'a [f64],
    /// Position at each time (m).
    x: &'a [f64],
    /// Velocity at each time (m/s).
    v: &'a [f64],
    /// Control applied from each time on (m/s²); 0 at t_final.
    u: &'a [f64],
    switching_curve: CurveBody<'a>,
}

/// The `/solve` answer for one request (also what `/solve/batch` answers per item).
pub fn solve_body(request: &SolveRequest) -> Result<SolutionBody, ApiError> {
    Ok(SolutionBody::new(&solved(&request.problem)?, request.curve))
}

fn solve_answer(request: &SolveRequest) -> Result<Response, ApiError> {
    Ok(json_response(&solve_body(request)?))
}

fn trajectory_answer(request: &TrajectoryRequest) -> Result<Response, ApiError> {
    let solution = solved(&request.problem)?;
    let samples = solution.sample(request.samples);
    if request.format == Format::Csv {
        return Ok(csv_response(&samples));
    }
    let curve = solution.switching_curve(CURVE_POINTS);
    Ok(json_bytes_response(trajectory_json(
        &solution, &samples, &curve,
    )))
}

/// The JSON body `/trajectory` sends: the solution, the samples, the switching curve.
pub fn trajectory_json(
    solution: &Solution,
    samples: &Samples,
    curve: &CurvePoints,
) -> serde_json::Result<Vec<u8>> {
    // A number takes at most 24 bytes with its comma: size the buffer once instead of
    // growing (and copying) it a dozen times.
    let numbers = 4 * samples.len() + 2 * curve.x.len();
    let mut out = Vec::with_capacity(1024 + 24 * numbers);
    serde_json::to_writer(
        &mut out,
        &TrajectoryBody {
            solution: SolutionBody::from(solution),
            t: &samples.t,
            x: &samples.x,
            v: &samples.v,
            u: &samples.u,
            switching_curve: CurveBody {
                x: &curve.x,
                v: &curve.v,
            },
        },
    )?;
    Ok(out)
}

/// Serializes a body as JSON (into one buffer big enough for a solution).
pub fn json_response<T: Serialize>(body: &T) -> Response {
    let mut bytes = Vec::with_capacity(1024);
    json_bytes_response(serde_json::to_writer(&mut bytes, body).map(|()| bytes))
}

pub fn json_bytes_response(bytes: serde_json::Result<Vec<u8>>) -> Response {
    match bytes {
        Ok(bytes) => (
            [(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            )],
            bytes,
        )
            .into_response(),
        Err(err) => ApiError::new(ProblemKind::Internal, err.to_string()).into_response(),
    }
}

/// `t,x,v,u` rows, floats in their shortest round-trip form.
pub fn csv_bytes(samples: &Samples) -> Vec<u8> {
    let mut out = Vec::with_capacity(12 + samples.len() * 64);
    out.extend_from_slice(b"t,x,v,u\n");
    let mut buffer = ryu::Buffer::new();
    for i in 0..samples.len() {
        for (column, value) in [samples.t[i], samples.x[i], samples.v[i], samples.u[i]]
            .into_iter()
            .enumerate()
        {
            if column > 0 {
                out.push(b',');
            }
            out.extend_from_slice(buffer.format(value).as_bytes());
        }
        out.push(b'\n');
    }
    out
}

fn csv_response(samples: &Samples) -> Response {
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/csv; charset=utf-8; header=present"),
            ),
            (
                header::CONTENT_DISPOSITION,
                HeaderValue::from_static("inline; filename=\"trajectory.csv\""),
            ),
        ],
        csv_bytes(samples),
    )
        .into_response()
}

/// Solve by query string.
///
/// The time-optimal solution from (x0, v0) to (x_target, v_target) under
/// u_min ≤ u ≤ u_max, optionally v_min ≤ v ≤ v_max: the arcs (bang-bang, or
/// bang-coast-bang at a velocity limit, after braking into the limits when the start
/// is outside them), the switch instants, the final time.
#[utoipa::path(
    get,
    path = "/solve",
    tag = "solver",
    params(SolveRequest),
    responses(
        (status = 200, description = "The solution", body = SolutionBody),
        (status = 400, description = "Malformed query, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn solve_get(FromQuery(request): FromQuery<SolveRequest>) -> Result<Response, ApiError> {
    solve_answer(&request)
}

/// Solve by JSON body.
///
/// Same parameters and rules as the GET form, as one JSON object.
#[utoipa::path(
    post,
    path = "/solve",
    tag = "solver",
    request_body(content = SolveRequest, content_type = "application/json"),
    responses(
        (status = 200, description = "The solution", body = SolutionBody),
        (status = 400, description = "Malformed JSON, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 413, description = "Body larger than 16 KiB", body = ProblemBody, content_type = "application/problem+json"),
        (status = 415, description = "Body not sent as application/json", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn solve_post(FromJson(request): FromJson<SolveRequest>) -> Result<Response, ApiError> {
    solve_answer(&request)
}

/// Trajectory by query string.
///
/// Samples of x, v and u over [0, t_final] (every switch instant included), the
/// solution, and points of the switching curve through the target; or CSV with
/// `format=csv`.
#[utoipa::path(
    get,
    path = "/trajectory",
    tag = "solver",
    params(TrajectoryRequest),
    responses(
        (status = 200, description = "The sampled trajectory", content(
            (TrajectoryBody = "application/json"),
            (String = "text/csv", example = "t,x,v,u\n0,8,2,-3\n")
        )),
        (status = 400, description = "Malformed query, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn trajectory_get(
    FromQuery(request): FromQuery<TrajectoryRequest>,
) -> Result<Response, ApiError> {
    trajectory_answer(&request)
}

/// Trajectory by JSON body.
///
/// Same parameters and rules as the GET form, as one JSON object.
#[utoipa::path(
    post,
    path = "/trajectory",
    tag = "solver",
    request_body(content = TrajectoryRequest, content_type = "application/json"),
    responses(
        (status = 200, description = "The sampled trajectory", content(
            (TrajectoryBody = "application/json"),
            (String = "text/csv", example = "t,x,v,u\n0,8,2,-3\n")
        )),
        (status = 400, description = "Malformed JSON, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 413, description = "Body larger than 16 KiB", body = ProblemBody, content_type = "application/problem+json"),
        (status = 415, description = "Body not sent as application/json", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn trajectory_post(
    FromJson(request): FromJson<TrajectoryRequest>,
) -> Result<Response, ApiError> {
    trajectory_answer(&request)
}
