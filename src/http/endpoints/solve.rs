//! `/solve` and `/trajectory`: the exact solution, and its samples for charts.

use crate::control::double::{self, Arc, Case, CurvePoints, Problem, Samples, Solution};
use crate::http::contract::error::{ApiError, ProblemBody, ProblemKind};
use crate::http::contract::params::{FromJson, FromParams, FromQuery, Params};
use crate::http::contract::problem::problem_params;
use crate::http::contract::response::{documented_by_spec, json_bytes_response};
use crate::http::contract::spec::{self, Operation};
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use utoipa::ToSchema;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// Points of the switching curve sent with a trajectory.
pub const CURVE_POINTS: usize = 201;

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new()
        .routes(routes!(solve_get, solve_post))
        .routes(routes!(trajectory_get, trajectory_post))
}

fn solved(problem: &Problem) -> Result<Solution, ApiError> {
    double::solve(problem)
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
                Case::Origin => CaseBody::Origin,
                Case::OnCurve => CaseBody::OnCurve,
                Case::AboveCurve => CaseBody::AboveCurve,
                Case::BelowCurve => CaseBody::BelowCurve,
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
    let body = solve_body(request)?;
    // A number takes at most 24 bytes with its key; a solution has at most 16 arcs'
    // worth of them with the switching curve.
    let mut bytes = Vec::with_capacity(if body.switching_curve.is_some() {
        2048
    } else {
        1024
    });
    // serde's derive, not a writer of our own: on `bench/load.sh` a hand-written one
    // saved nothing measurable (bench/README.md, "2026-12-18: the standard layers").
    Ok(json_bytes_response(
        serde_json::to_writer(&mut bytes, &body).map(|()| bytes),
    ))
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
