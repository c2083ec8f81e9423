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
use serde_json::ser::{CompactFormatter, Formatter};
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

impl SolutionBody {
    /// Appends the body's JSON to `out`: the very bytes `serde_json::to_writer` writes
    /// for the derived `Serialize` (the test `the_direct_json_is_the_serialized_json`
    /// checks it across every profile), written straight, without the serializer's
    /// per-key escaping and with each repeated number formatted once (an arc's end is
    /// the next one's start; the switch and the final time appear three times).
    /// Numbers are formatted by serde_json's own formatter, so the digits are its
    /// digits.
    pub fn write_json(&self, out: &mut Vec<u8>) {
        let mut numbers = Numbers::default();
        out.extend_from_slice(b"{\"x0\":");
        numbers.write(out, self.x0);
        for (key, value) in [
            (&b",\"v0\":"[..], self.v0),
            (b",\"u_max\":", self.u_max),
            (b",\"u_min\":", self.u_min),
            (b",\"x_target\":", self.x_target),
            (b",\"v_target\":", self.v_target),
        ] {
            out.extend_from_slice(key);
            numbers.write(out, value);
        }
        out.extend_from_slice(b",\"v_max\":");
        numbers.write_option(out, self.v_max);
        out.extend_from_slice(b",\"v_min\":");
        numbers.write_option(out, self.v_min);
        out.extend_from_slice(match self.case {
            CaseBody::Origin => b",\"case\":\"origin\"",
            CaseBody::OnCurve => b",\"case\":\"on_curve\"",
            CaseBody::AboveCurve => b",\"case\":\"above_curve\"",
            CaseBody::BelowCurve => b",\"case\":\"below_curve\"",
        });
        out.extend_from_slice(b",\"profile\":");
        write_str(out, self.profile);
        out.extend_from_slice(b",\"t_final\":");
        numbers.write(out, self.t_final);
        out.extend_from_slice(b",\"t_switch\":");
        numbers.write_option(out, self.t_switch);
        out.extend_from_slice(b",\"switches\":");
        let _ = CompactFormatter.write_u8(out, self.switches);
        out.extend_from_slice(b",\"switch_times\":[");
        for (index, t) in self.switch_times.iter().enumerate() {
            if index > 0 {
                out.push(b',');
            }
            numbers.write(out, *t);
        }
        out.extend_from_slice(b"],\"first_control\":");
        numbers.write_option(out, self.first_control);
        out.extend_from_slice(b",\"second_control\":");
        numbers.write_option(out, self.second_control);
        out.extend_from_slice(b",\"x_switch\":");
        numbers.write_option(out, self.x_switch);
        out.extend_from_slice(b",\"v_switch\":");
        numbers.write_option(out, self.v_switch);
        out.extend_from_slice(b",\"arcs\":");
        write_arcs(out, &mut numbers, &self.arcs);
        if let Some(curve) = &self.switching_curve {
            out.extend_from_slice(b",\"switching_curve\":");
            write_arcs(out, &mut numbers, curve);
        }
        out.push(b'}');
    }
}

fn write_arcs(out: &mut Vec<u8>, numbers: &mut Numbers, arcs: &[ArcBody]) {
    out.push(b'[');
    for (index, arc) in arcs.iter().enumerate() {
        out.extend_from_slice(if index > 0 { b",{\"u\":" } else { b"{\"u\":" });
        numbers.write(out, arc.u);
        for (key, value) in [
            (&b",\"t_start\":"[..], arc.t_start),
            (b",\"t_end\":", arc.t_end),
            (b",\"x_start\":", arc.x_start),
            (b",\"v_start\":", arc.v_start),
            (b",\"x_end\":", arc.x_end),
            (b",\"v_end\":", arc.v_end),
        ] {
            out.extend_from_slice(key);
            numbers.write(out, value);
        }
        out.push(b'}');
    }
    out.push(b']');
}

/// A JSON string as serde_json writes it: the profile names need no escapes, so they
/// are copied; anything else goes through serde_json.
fn write_str(out: &mut Vec<u8>, text: &str) {
    if text.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_') {
        out.push(b'"');
        out.extend_from_slice(text.as_bytes());
        out.push(b'"');
    } else if serde_json::to_writer(&mut *out, text).is_err() {
        out.extend_from_slice(b"null");
    }
}

/// The numbers of one body written so far, by bit pattern, with where their text lies
/// in the output, so that a repeated one is copied rather than formatted again.
#[derive(Default)]
struct Numbers {
    seen: [(u64, usize, usize); 16],
    count: usize,
}

impl Numbers {
    /// `value` as serde_json writes an `f64`: its shortest round-trip form, or `null`
    /// when it is not finite.
    fn write(&mut self, out: &mut Vec<u8>, value: f64) {
        let bits = value.to_bits();
        if let Some(&(_, start, end)) = self.seen[..self.count]
            .iter()
            .find(|(seen, _, _)| *seen == bits)
        {
            out.extend_from_within(start..end);
            return;
        }
        let start = out.len();
        if value.is_finite() {
            let _ = CompactFormatter.write_f64(out, value);
        } else {
            out.extend_from_slice(b"null");
        }
        if self.count < self.seen.len() {
            self.seen[self.count] = (bits, start, out.len());
            self.count += 1;
        }
    }

    fn write_option(&mut self, out: &mut Vec<u8>, value: Option<f64>) {
        match value {
            Some(value) => self.write(out, value),
            None => out.extend_from_slice(b"null"),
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
    body.write_json(&mut bytes);
    Ok(json_bytes_response(Ok(bytes)))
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

#[cfg(test)]
mod tests {
    use super::*;

    fn body(query: &str) -> SolutionBody {
        let mut params = Params::from_query(Some(query), &spec::SOLVE).expect("known names");
        solve_body(&SolveRequest::from_params(&mut params).expect("valid")).expect("solvable")
    }

    /// The derived `Serialize` is the oracle: the direct writer must give its bytes.
    #[test]
    fn the_direct_json_is_the_serialized_json() {
        let mut queries = vec![
            "x0=0&v0=0&u_max=1".to_owned(),
            "x0=0&v0=0&u_max=1&curve=true".to_owned(),
            "x0=8&v0=2&u_max=3".to_owned(),
            "x0=-0.5&v0=1&u_max=2&curve=true".to_owned(),
            "x0=8&v0=2&u_max=3&u_min=-1&x_target=-1&v_target=0.5&v_max=4&curve=true".to_owned(),
            "x0=-20&v0=9&u_max=1&v_max=2&v_min=-3&curve=true".to_owned(),
            "x0=1e-300&v0=-1e12&u_max=1e-3&curve=true".to_owned(),
        ];
        // Starts on the switching curve x = -v|v|/2, and a spread of ordinary ones.
        queries.push("x0=-2&v0=2&u_max=1".to_owned());
        for index in 0..200_u32 {
            let k = f64::from(index);
            queries.push(format!(
                "x0={}&v0={}&u_max={}&u_min={}&v_max={}&curve={}",
                (k * 0.37).sin() * 40.0,
                (k * 1.3).cos() * 9.0,
                0.2 + k * 0.05,
                -0.1 - k * 0.03,
                1.0 + k * 0.1,
                index.is_multiple_of(2),
            ));
        }
        for query in &queries {
            let body = body(query);
            let mut direct = Vec::new();
            body.write_json(&mut direct);
            let serialized = serde_json::to_vec(&body).expect("serializable");
            assert_eq!(
                String::from_utf8_lossy(&direct),
                String::from_utf8_lossy(&serialized),
                "{query}"
            );
        }
    }
}
