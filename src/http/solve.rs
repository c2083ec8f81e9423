//! `/solve` and `/trajectory`: the exact solution, and its samples for charts.

use super::error::{ApiError, ProblemBody, ProblemKind};
use super::params::{Params, Range};
use crate::control::{self, CurvePoints, Problem, Samples, Solution};
use axum::body::Bytes;
use axum::extract::RawQuery;
use axum::extract::rejection::BytesRejection;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use utoipa::{IntoParams, ToSchema};
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// Allowed |x0|: wide enough for any teaching example, small enough that every answer
/// in the allowed domain is a finite `f64` (the core itself takes any finite input).
pub const X0_RANGE: Range = Range::new(-1e12, 1e12);
pub const V0_RANGE: Range = Range::new(-1e12, 1e12);
pub const U_MAX_RANGE: Range = Range::new(1e-12, 1e12);
pub const SAMPLES_DEFAULT: u64 = 200;
pub const SAMPLES_MIN: u64 = 2;
pub const SAMPLES_MAX: u64 = 10_000;
/// Points of the switching curve sent with a trajectory.
pub const CURVE_POINTS: usize = 201;

const SOLVE_PARAMS: &[&str] = &["x0", "v0", "u_max"];
const TRAJECTORY_PARAMS: &[&str] = &["x0", "v0", "u_max", "samples", "format"];

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new()
        .routes(routes!(solve_get, solve_post))
        .routes(routes!(trajectory_get, trajectory_post))
}

/// The start state and the actuator bound.
#[derive(Debug, Clone, Copy, ToSchema, IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct SolveRequest {
    /// Initial position x0 (m).
    #[param(minimum = -1e12, maximum = 1e12, example = 8)]
    #[schema(minimum = -1e12, maximum = 1e12, example = 8)]
    x0: f64,
    /// Initial velocity v0 (m/s).
    #[param(minimum = -1e12, maximum = 1e12, example = 2)]
    #[schema(minimum = -1e12, maximum = 1e12, example = 2)]
    v0: f64,
    /// Actuator bound u_max (m/s²): the control takes values in [−u_max, u_max].
    #[param(minimum = 1e-12, maximum = 1e12, example = 3)]
    #[schema(minimum = 1e-12, maximum = 1e12, example = 3)]
    u_max: f64,
}

/// Output format of a trajectory: `json` (the default) or `csv` (header `t,x,v,u`, one
/// row per sample).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ToSchema, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    Json,
    Csv,
}

/// The start state, the bound, and how to sample the trajectory. An optional
/// parameter is left out to take its default (`null` is not a value).
#[derive(Debug, Clone, Copy, ToSchema, IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct TrajectoryRequest {
    /// Initial position x0 (m).
    #[param(minimum = -1e12, maximum = 1e12, example = 8)]
    #[schema(minimum = -1e12, maximum = 1e12, example = 8)]
    x0: f64,
    /// Initial velocity v0 (m/s).
    #[param(minimum = -1e12, maximum = 1e12, example = 2)]
    #[schema(minimum = -1e12, maximum = 1e12, example = 2)]
    v0: f64,
    /// Actuator bound u_max (m/s²).
    #[param(minimum = 1e-12, maximum = 1e12, example = 3)]
    #[schema(minimum = 1e-12, maximum = 1e12, example = 3)]
    u_max: f64,
    /// Number of evenly spaced samples over [0, t_final]; the switch instant is added
    /// when it is not one of them.
    #[param(minimum = 2, maximum = 10000, default = 200)]
    #[schema(minimum = 2, maximum = 10000, default = 200, nullable = false)]
    samples: Option<u32>,
    /// `json` (default) or `csv` (header `t,x,v,u`, one row per sample).
    #[param(inline)]
    #[schema(nullable = false)]
    format: Option<Format>,
}

/// One constant-control piece of the optimal trajectory.
#[derive(Debug, Serialize, ToSchema)]
pub struct ArcBody {
    /// The control on this arc (m/s²): +u_max or −u_max.
    u: f64,
    t_start: f64,
    t_end: f64,
    x_start: f64,
    v_start: f64,
    x_end: f64,
    v_end: f64,
}

/// Where the start state lies: `origin`, `on_curve`, `above_curve` (brake first) or
/// `below_curve` (push first).
#[derive(Debug, Clone, Copy, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum CaseBody {
    Origin,
    OnCurve,
    AboveCurve,
    BelowCurve,
}

/// The time-optimal solution.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Solution)]
pub struct SolutionBody {
    x0: f64,
    v0: f64,
    u_max: f64,
    case: CaseBody,
    /// Minimum time to reach the origin (s).
    t_final: f64,
    /// When the control flips (s); null when there is no switch.
    t_switch: Option<f64>,
    /// Number of switches: 0 or 1.
    #[schema(minimum = 0, maximum = 1)]
    switches: u8,
    /// The control from t = 0 (m/s²); null at the origin.
    first_control: Option<f64>,
    /// The control after the switch (m/s²); null when there is no switch.
    second_control: Option<f64>,
    /// Position at the switch (m); null when there is no switch.
    x_switch: Option<f64>,
    /// Velocity at the switch (m/s); null when there is no switch.
    v_switch: Option<f64>,
    /// Constant-control pieces, contiguous from 0 to t_final; empty at the origin.
    arcs: Vec<ArcBody>,
}

impl From<&Solution> for SolutionBody {
    fn from(solution: &Solution) -> SolutionBody {
        let problem = solution.problem();
        let switch = solution.switch();
        SolutionBody {
            x0: problem.x0(),
            v0: problem.v0(),
            u_max: problem.u_max(),
            case: match solution.case() {
                control::Case::Origin => CaseBody::Origin,
                control::Case::OnCurve => CaseBody::OnCurve,
                control::Case::AboveCurve => CaseBody::AboveCurve,
                control::Case::BelowCurve => CaseBody::BelowCurve,
            },
            t_final: solution.t_final(),
            t_switch: switch.map(|s| s.t),
            switches: solution.switches(),
            first_control: solution.first_control(),
            second_control: solution.second_control(),
            x_switch: switch.map(|s| s.x),
            v_switch: switch.map(|s| s.v),
            arcs: solution
                .arcs()
                .iter()
                .map(|arc| ArcBody {
                    u: arc.u,
                    t_start: arc.t_start,
                    t_end: arc.t_end,
                    x_start: arc.x_start,
                    v_start: arc.v_start,
                    x_end: arc.x_end,
                    v_end: arc.v_end,
                })
                .collect(),
        }
    }
}

/// Points of the switching curve x = −v|v|/(2·u_max), by v ascending.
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
    /// Times (s), from 0 to t_final, ascending, the switch instant included.
    t: &'a [f64],
    /// Position at each time (m).
    x: &'a [f64],
    /// Velocity at each time (m/s).
    v: &'a [f64],
    /// Control applied from each time on (m/s²); 0 at t_final.
    u: &'a [f64],
    switching_curve: CurveBody<'a>,
}

/// Reads the problem from parsed parameters and solves it.
pub fn solve_params(params: &mut Params) -> Result<Solution, ApiError> {
    let x0 = params.number("x0", X0_RANGE)?;
    let v0 = params.number("v0", V0_RANGE)?;
    let u_max = params.number("u_max", U_MAX_RANGE)?;
    let problem = Problem::new(x0, v0, u_max).map_err(|err| {
        ApiError::parameter(ProblemKind::OutOfRange, err.field().name(), err.to_string())
    })?;
    control::solve(&problem)
        .map_err(|err| ApiError::new(ProblemKind::Unrepresentable, err.to_string()))
}

/// Reads a POST body (mapping the framework's body errors to problem+json).
pub fn json_params(
    query: Option<&str>,
    headers: &HeaderMap,
    body: Result<Bytes, BytesRejection>,
    allowed: &[&str],
) -> Result<Params, ApiError> {
    if let Some(name) = query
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
    let body = body.map_err(|rejection| {
        if rejection.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
            ApiError::new(
                ProblemKind::PayloadTooLarge,
                format!(
                    "the request body is larger than {} bytes",
                    super::BODY_LIMIT_BYTES
                ),
            )
        } else {
            ApiError::new(
                ProblemKind::MalformedRequest,
                format!("the request body could not be read: {rejection}"),
            )
        }
    })?;
    Params::from_json_body(headers, &body, allowed)
}

fn solve_answer(mut params: Params) -> Result<Response, ApiError> {
    let solution = solve_params(&mut params)?;
    Ok(json_response(&SolutionBody::from(&solution)))
}

fn trajectory_answer(mut params: Params) -> Result<Response, ApiError> {
    let solution = solve_params(&mut params)?;
    let samples = params
        .optional_count("samples", SAMPLES_MIN, SAMPLES_MAX)?
        .unwrap_or(SAMPLES_DEFAULT);
    let format = params.optional_choice("format", &["json", "csv"])?;
    let samples = solution.sample(usize::try_from(samples).unwrap_or(usize::MAX));
    if format == Some("csv") {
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

fn json_bytes_response(bytes: serde_json::Result<Vec<u8>>) -> Response {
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
/// The time-optimal bang-bang solution from (x0, v0) to the origin under |u| ≤ u_max:
/// switch time and state, final time, the two controls and the arcs.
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
pub async fn solve_get(RawQuery(query): RawQuery) -> Result<Response, ApiError> {
    solve_answer(Params::from_query(query.as_deref(), SOLVE_PARAMS)?)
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
pub async fn solve_post(
    RawQuery(query): RawQuery,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    solve_answer(json_params(query.as_deref(), &headers, body, SOLVE_PARAMS)?)
}

/// Trajectory by query string.
///
/// Samples of x, v and u over [0, t_final] (the switch instant included), the
/// solution, and points of the switching curve; or CSV with `format=csv`.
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
pub async fn trajectory_get(RawQuery(query): RawQuery) -> Result<Response, ApiError> {
    trajectory_answer(Params::from_query(query.as_deref(), TRAJECTORY_PARAMS)?)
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
    RawQuery(query): RawQuery,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    trajectory_answer(json_params(
        query.as_deref(),
        &headers,
        body,
        TRAJECTORY_PARAMS,
    )?)
}
