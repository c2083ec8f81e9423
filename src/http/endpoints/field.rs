//! `/field`: the time-to-go over a grid of starts, and its isochrones.
//!
//! The handler reads the request, calls [`crate::control::double::field`] and writes the
//! answer; the math, and what an isochrone is toward a moving target, are documented
//! there and, for clients, in the operation's description below.

use crate::control::double::field::{self, FieldError, Grid, TimeToGo};
use crate::control::double::{CurvePoints, PhaseState, Problem, time_to_go};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::problem::{problem_from, refused};
use crate::http::contract::response::{documented_by_spec, json_bytes_response};
use crate::http::contract::spec::{self, Operation};
use crate::http::endpoints::operation::get_and_post;
use axum::response::Response;
use serde::ser::{Serialize, SerializeSeq, Serializer};
use utoipa::ToSchema;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new().routes(routes!(field_get, field_post))
}

/// The parameters of `/field`: the problem (its start optional), the grid and the
/// levels.
#[derive(Debug, Clone)]
pub struct FieldRequest {
    /// The problem toward its target; its start is the marked start, or the origin.
    pub problem: Problem,
    pub start: Option<PhaseState>,
    pub grid: Grid,
    /// `None`: the default levels.
    pub levels: Option<Vec<f64>>,
}

impl FromParams for FieldRequest {
    const OPERATION: &'static Operation = &spec::FIELD;
    fn from_params(params: &mut Params) -> Result<FieldRequest, ApiError> {
        let x0 = params.optional_number(&spec::FIELD_X0)?;
        let v0 = params.optional_number(&spec::FIELD_V0)?;
        let start = match (x0, v0) {
            (Some(x0), Some(v0)) => Some(PhaseState::start(x0, v0).map_err(refused)?),
            (None, None) => None,
            (Some(_), None) => return Err(together(&spec::FIELD_V0, &spec::FIELD_X0)),
            (None, Some(_)) => return Err(together(&spec::FIELD_X0, &spec::FIELD_V0)),
        };
        let problem = problem_from(params, start.unwrap_or(PhaseState::ORIGIN))?;
        let [x_from, x_to, v_from, v_to] =
            params.numbers_of([&spec::X_FROM, &spec::X_TO, &spec::V_FROM, &spec::V_TO])?;
        let nx = params.count_or_default(&spec::NX)?;
        let nv = params.count_or_default(&spec::NV)?;
        let levels = params.optional_numbers(&spec::ISOCHRONES)?;
        ascending(&spec::X_FROM, x_from, &spec::X_TO, x_to)?;
        ascending(&spec::V_FROM, v_from, &spec::V_TO, v_to)?;
        if nx * nv > spec::FIELD_MAX_CELLS {
            let larger = if nv > nx { &spec::NV } else { &spec::NX };
            return Err(ApiError::parameter(
                ProblemKind::OutOfRange,
                larger.name,
                format!(
                    "the grid may have at most {} nodes (nx·nv); nx = {nx} and nv = {nv} make {}",
                    spec::FIELD_MAX_CELLS,
                    nx * nv
                ),
            ));
        }
        let grid = Grid::new(
            (x_from, x_to),
            usize::try_from(nx).unwrap_or(usize::MAX),
            (v_from, v_to),
            usize::try_from(nv).unwrap_or(usize::MAX),
        )
        .map_err(field_error)?;
        Ok(FieldRequest {
            problem,
            start,
            grid,
            levels,
        })
    }
}
documented_by_spec!(FieldRequest, "FieldRequest");

/// One of x0 and v0 without the other: 422 naming the missing one.
fn together(missing: &spec::Spec, given: &spec::Spec) -> ApiError {
    ApiError::parameter(
        ProblemKind::MissingParameter,
        missing.name,
        format!(
            "{} and {} go together: give both to mark a start, or neither",
            given.name, missing.name
        ),
    )
}

/// The far end of an axis must be above its near end: 422 naming the far end.
fn ascending(from: &spec::Spec, low: f64, to: &spec::Spec, high: f64) -> Result<(), ApiError> {
    if low < high {
        return Ok(());
    }
    Err(ApiError::parameter(
        ProblemKind::OutOfRange,
        to.name,
        format!(
            "{} must be greater than {} (got {} = {high}, {} = {low})",
            to.name, from.name, to.name, from.name
        ),
    ))
}

fn field_error(err: FieldError) -> ApiError {
    match err {
        FieldError::Axis { axis, .. } => {
            let name = match axis {
                field::Axis::X => spec::X_TO.name,
                field::Axis::V => spec::V_TO.name,
            };
            ApiError::parameter(ProblemKind::OutOfRange, name, err.to_string())
        }
        FieldError::Level { .. } => ApiError::parameter(
            ProblemKind::OutOfRange,
            spec::ISOCHRONES.name,
            err.to_string(),
        ),
        FieldError::Overflow(_) => ApiError::new(ProblemKind::Unrepresentable, err.to_string()),
    }
}

/// The levels to draw: those asked, or the default round ones and the start's level,
/// ascending, each once.
fn levels(request: &FieldRequest, start_time: Option<f64>) -> Result<Vec<f64>, ApiError> {
    if let Some(levels) = &request.levels {
        return Ok(levels.clone());
    }
    let mut levels = field::default_levels(&request.problem, &request.grid).map_err(field_error)?;
    levels.extend(start_time.filter(|&t| t > 0.0));
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    Ok(levels)
}

/// The marked start and its minimum time.
#[derive(Debug, serde::Serialize, ToSchema)]
pub struct StartBody {
    x0: f64,
    v0: f64,
    /// Minimum time from the start (s).
    t_final: f64,
}

/// One isochrone: a closed curve ordered along it, its first point repeated at the end.
#[derive(Debug, serde::Serialize, ToSchema)]
pub struct IsochroneBody {
    /// The level (s).
    t: f64,
    /// Positions of the curve's points (m).
    x: Vec<f64>,
    /// Velocities of the curve's points (m/s).
    v: Vec<f64>,
}

impl IsochroneBody {
    fn new(t: f64, curve: CurvePoints) -> IsochroneBody {
        IsochroneBody {
            t,
            x: curve.x,
            v: curve.v,
        }
    }
}

/// The field's values as nv rows of nx, without copying them.
#[derive(Debug)]
struct Rows<'a>(&'a TimeToGo);

impl Serialize for Rows<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut rows = serializer.serialize_seq(Some(self.0.grid().v().len()))?;
        for row in self.0.rows() {
            rows.serialize_element(row)?;
        }
        rows.end()
    }
}

/// The time-to-go over the grid: the problem echoed, the grid, the values, the
/// isochrones, and the marked start.
#[derive(Debug, serde::Serialize, ToSchema)]
#[schema(as = Field)]
pub struct FieldBody<'a> {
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
    /// The grid's positions (m), nx of them, ascending from x_from to x_to.
    x: &'a [f64],
    /// The grid's velocities (m/s), nv of them, ascending from v_from to v_to.
    v: &'a [f64],
    /// nv rows of nx values: t_final[i][j] is the minimum time (s) from (x[j], v[i]).
    #[schema(value_type = Vec<Vec<f64>>)]
    t_final: Rows<'a>,
    /// The least value of t_final (s).
    t_min: f64,
    /// The largest value of t_final (s).
    t_max: f64,
    /// One curve per level, by level as asked (the default levels ascending).
    isochrones: Vec<IsochroneBody>,
    /// Only with x0 and v0.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    start: Option<StartBody>,
}

fn field_answer(request: &FieldRequest) -> Result<Response, ApiError> {
    let unrepresentable = |err: crate::control::double::SolveError| {
        ApiError::new(ProblemKind::Unrepresentable, err.to_string())
    };
    let start = request
        .start
        .map(|start| {
            time_to_go(&request.problem.with_start(start)).map(|t_final| StartBody {
                x0: start.x(),
                v0: start.v(),
                t_final,
            })
        })
        .transpose()
        .map_err(unrepresentable)?;
    let levels = levels(request, start.as_ref().map(|start| start.t_final))?;
    let isochrones = levels
        .iter()
        .map(|&t| field::isochrone(&request.problem, t).map(|curve| IsochroneBody::new(t, curve)))
        .collect::<Result<Vec<_>, _>>()
        .map_err(field_error)?;
    let values =
        field::time_to_go_field(&request.problem, request.grid.clone()).map_err(field_error)?;
    let problem = &request.problem;
    let target = problem.target();
    let limits = problem.limits();
    let grid = values.grid();
    let body = FieldBody {
        u_max: problem.u_max(),
        u_min: problem.u_min(),
        x_target: target.x(),
        v_target: target.v(),
        v_max: limits.map(|l| l.v_max()),
        v_min: limits.map(|l| l.v_min()),
        x: grid.x(),
        v: grid.v(),
        t_final: Rows(&values),
        t_min: values.t_min(),
        t_max: values.t_max(),
        start,
        isochrones,
    };
    // A number takes at most 24 bytes with its comma: one buffer, sized once.
    let numbers = values.t_final().len()
        + body
            .isochrones
            .iter()
            .map(|curve| 2 * curve.x.len())
            .sum::<usize>();
    let mut out = Vec::with_capacity(1024 + 24 * numbers);
    Ok(json_bytes_response(
        serde_json::to_writer(&mut out, &body).map(|()| out),
    ))
}

get_and_post! {
    /// Time-to-go field by query string.
    ///
    /// The minimum time to the target from every node of a grid of starts (x from x_from
    /// to x_to in nx points, v from v_from to v_to in nv points; at most 250000 nodes),
    /// with the problem parameters of /solve (x0 and v0 optional: given together, they
    /// mark a start). Each value is the t_final of /solve from that node, exactly.
    ///
    /// The isochrones are computed exactly, not contoured: the level set {T = t} is the
    /// set of starts whose optimal path reaches the target in time t, built by running the
    /// optimal paths (push then brake, possibly coasting at a velocity limit, braking first
    /// from beyond a limit, and the mirror images) backward from the target for a total
    /// time t. Each is a chain of parabolic arcs, sent as points ordered along the closed
    /// curve, every corner among them, the first point repeated at the end; none is
    /// clipped to the grid. Toward a moving target (v_target ≠ 0) the time-to-go jumps
    /// across the part of the switching curve where starts just beside it must loop round,
    /// so {T = t} is not closed: the curve sent is then the boundary of the starts that
    /// arrive within t, the level set closed by that stretch of the switching curve
    /// (through the target itself when it reaches it), where the time-to-go is less than
    /// t on the curve and jumps past t just beside it.
    handlers: field_get, field_post = "Time-to-go field by JSON body.", "Same parameters and rules as the GET form, as one JSON object (isochrones as an\narray of numbers).",
    path: "/field",
    tag: "solver",
    request: FieldRequest,
    ok: (status = 200, description = "The time-to-go over the grid and its isochrones", body = FieldBody),
    rejects: "Missing, mistyped or out-of-range parameter, or a grid of more than 250000 nodes",
    answer: |request| field_answer(&request),
}
