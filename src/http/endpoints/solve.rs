//! `/solve` and `/trajectory`: the exact solution, and its samples for charts.

use crate::control::Arcs;
use crate::control::double::{CurvePoints, Problem, Samples, Solution};
use crate::figure::Chart;
use crate::figure::double::DoubleChart;
use crate::http::contract::certificate::CostateColumns;
use crate::http::contract::columns;
use crate::http::contract::error::ApiError;
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::problem::{problem_params, solved};
use crate::http::contract::response::json_bytes_response;
use crate::http::contract::solution::SolutionBody;
use crate::http::contract::spec;
use crate::http::endpoints::figure::models::figure_endpoint;
use crate::http::endpoints::model::model_endpoints;
use axum::response::Response;
use serde::Serialize;
use utoipa::ToSchema;

/// Points of the switching curve sent with a trajectory.
pub const CURVE_POINTS: usize = 201;

model_endpoints! {
    tag: "solver",
    problem: Problem = problem_params,
    solved: solved,
    figure: figure,
    rejects: [],
    solve: {
        /// Solve by query string.
        ///
        /// The time-optimal solution from (x0, v0) to (x_target, v_target) under
        /// u_min ≤ u ≤ u_max, optionally v_min ≤ v ≤ v_max: the arcs (bang-bang, or
        /// bang-coast-bang at a velocity limit, after braking into the limits when the start
        /// is outside them), the switch instants, the final time.
        request: SolveRequest = spec::SOLVE, curve: spec::CURVE,
        handlers: solve_get, solve_post = "Solve by JSON body.",
        body: SolutionBody,
    },
    trajectory: {
        /// Trajectory by query string.
        ///
        /// Samples of x, v and u over [0, t_final] (every switch instant included), the
        /// solution, and points of the switching curve through the target; or CSV with
        /// `format=csv`.
        request: TrajectoryRequest = spec::TRAJECTORY,
        sampling: spec::SAMPLES, spec::FORMAT,
        handlers: trajectory_get, trajectory_post = "Trajectory by JSON body.",
        body: TrajectoryBody,
        description: "The sampled trajectory",
        csv: "t,x,v,u\n0,8,2,-3\n",
    },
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
    #[serde(flatten)]
    costate: &'a CostateColumns,
}

/// The `/solve` answer for one request (also what `/solve/batch` answers per item).
pub fn solve_body(request: &SolveRequest) -> Result<SolutionBody, ApiError> {
    Ok(solution_body(request, &solved(&request.problem)?))
}

fn solution_body(request: &SolveRequest, solution: &Solution) -> SolutionBody {
    SolutionBody::new(solution, request.curve).certified(solution, request.certificate)
}

fn solution_response(request: &SolveRequest, solution: &Solution) -> Response {
    json_bytes_response(solution_body(request, solution).json())
}

fn trajectory_response(
    request: &TrajectoryRequest,
    solution: &Solution,
    samples: &Samples,
    costate: CostateColumns,
) -> Response {
    let curve = solution.switching_curve(CURVE_POINTS);
    json_bytes_response(trajectory_json(
        solution,
        request.certificate,
        samples,
        &curve,
        &costate,
    ))
}

/// The JSON body `/trajectory` sends: the solution, the samples, the switching curve.
pub fn trajectory_json(
    solution: &Solution,
    certificate: bool,
    samples: &Samples,
    curve: &CurvePoints,
    costate: &CostateColumns,
) -> serde_json::Result<Vec<u8>> {
    // A number takes at most 24 bytes with its comma: size the buffer once instead of
    // growing (and copying) it a dozen times.
    let numbers = (4 + costate.len()) * samples.len() + 2 * curve.x.len();
    let mut out = Vec::with_capacity(1024 + 24 * numbers);
    serde_json::to_writer(
        &mut out,
        &TrajectoryBody {
            solution: SolutionBody::from(solution).certified(solution, certificate),
            t: &samples.t,
            x: &samples.state.x,
            v: &samples.state.v,
            u: &samples.u,
            switching_curve: CurveBody {
                x: &curve.x,
                v: &curve.v,
            },
            costate,
        },
    )?;
    Ok(out)
}

fn trajectory_csv(samples: &Samples, costate: &CostateColumns) -> Response {
    let bytes = columns::csv_bytes(
        &costate.csv_header("t,x,v,u"),
        &costate.csv_columns(&[&samples.t, &samples.state.x, &samples.state.v, &samples.u]),
    );
    columns::csv_response(bytes, "bangbang-double-integrator-trajectory.csv")
}

figure_endpoint! {
    /// A chart of the double integrator's solution, as SVG or PNG.
    ///
    /// `phase` (the phase plane with the switching curve, the path, the start, the switch
    /// and the target), `motion` (x(t) and v(t)) or `control` (u(t)), drawn exactly from
    /// the solution's arcs (a parabola is one SVG `Q`), with the headline numbers in its
    /// title. The parameters are `/solve`'s, with the image's `width`, `height` and `theme`.
    handler: figure,
    path: "/figure/{file}",
    files: "The chart and the format: phase, motion, control or switching, .svg or .png",
    request: FigureRequest(Problem) = spec::FIGURE, problem_params,
    file: FigureFile,
    saved_as: "bangbang-double-integrator",
    chart: DoubleChart,
    solve: solved,
    at_target: spec::X0,
    limits: ["velocity" => spec::V_MAX],
}

/// The chart of this model's link preview, for the figure parameters in `params`.
pub fn preview_chart(params: &mut Params) -> Option<Chart> {
    let request = FigureRequest::from_params(params).ok()?;
    Some(DoubleChart::Phase.chart(&solved(&request.problem).ok()?))
}
