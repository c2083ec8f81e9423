//! `/jerk/solve` and `/jerk/trajectory`: jerk-limited motion (the triple integrator),
//! its exact solution and its samples for charts.

pub mod chart;
pub mod exercise;
pub mod parameters;

use crate::control::Arcs;
use crate::control::jerk;
use crate::control::jerk::{Arc, Problem, Samples, Solution};
use crate::figure::Chart;
use crate::http::contract::certificate::{CertificateFields, CostateColumns};
use crate::http::contract::columns;
use crate::http::contract::error::ApiError;
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::problem::{refused, unrepresentable};
use crate::http::contract::response::{bodies, json_response};
use crate::http::contract::spec;
use crate::http::endpoints::figure::models::figure_endpoint;
use crate::http::endpoints::model::model_endpoints;
use axum::response::Response;
use chart::JerkChart;
use serde::Serialize;
use utoipa::ToSchema;

/// Reads the jerk problem's parameters (those of [`parameters::JERK_SOLVE`]).
pub fn jerk_problem(params: &mut Params) -> Result<Problem, ApiError> {
    let [x0, v0, a0, j_max, x_target] = params.numbers_of([
        &spec::X0,
        &parameters::JERK_V0,
        &parameters::A0,
        &parameters::J_MAX,
        &parameters::JERK_X_TARGET,
    ])?;
    let [a_max, v_max] =
        params.optional_numbers_of([&parameters::A_MAX, &parameters::JERK_V_MAX])?;
    Problem::general(x0, v0, a0, j_max, x_target, a_max, v_max).map_err(refused)
}

/// The jerk problem solved; a failure of the solver is a 422 that says why.
pub fn jerk_solved(problem: &Problem) -> Result<Solution, ApiError> {
    jerk::solve(problem).map_err(|err| unrepresentable(&err))
}

model_endpoints! {
    tag: "jerk",
    problem: Problem = jerk_problem,
    solved: jerk_solved,
    figure: jerk_figure,
    rejects: ["Missing, mistyped or out-of-range parameter, or an answer too large to represent"],
    solve: {
        /// Jerk-limited solve by query string.
        ///
        /// The time-optimal motion of x''' = j, |j| ≤ j_max, optionally |a| ≤ a_max and
        /// |v| ≤ v_max, from (x0, v0, a0) to rest at x_target: the constant-jerk arcs (at most
        /// two switches without limits; the 7-segment S-curve from rest with limits), the
        /// switch instants, the final time.
        request: JerkSolveRequest = parameters::JERK_SOLVE,
        handlers: jerk_solve_get, jerk_solve_post = "Jerk-limited solve by JSON body.",
        body: JerkSolutionBody,
    },
    trajectory: {
        /// Jerk-limited trajectory by query string.
        ///
        /// Samples of x, v, a and j over [0, t_final] (every switch instant included) and the
        /// solution; or CSV with `format=csv`.
        request: JerkTrajectoryRequest = parameters::JERK_TRAJECTORY,
        sampling: spec::SWITCH_SAMPLES, parameters::JERK_FORMAT,
        handlers: jerk_trajectory_get, jerk_trajectory_post = "Jerk-limited trajectory by JSON body.",
        body: JerkTrajectoryBody,
        description: "The sampled trajectory",
        csv: "t,x,v,a,j\n0,-1,0,0,2\n",
    },
}

/// One constant-jerk piece: with τ = t − t_start,
/// a = a_start + j·τ, v = v_start + a_start·τ + j·τ²/2,
/// x = x_start + v_start·τ + a_start·τ²/2 + j·τ³/6.
#[derive(Debug, Serialize, ToSchema)]
pub struct JerkArcBody {
    /// The jerk on this arc (m/s³): ±j_max, or 0 while |a| = a_max or |v| = v_max.
    j: f64,
    t_start: f64,
    t_end: f64,
    x_start: f64,
    v_start: f64,
    a_start: f64,
    x_end: f64,
    v_end: f64,
    a_end: f64,
}

impl From<&Arc> for JerkArcBody {
    fn from(arc: &Arc) -> JerkArcBody {
        JerkArcBody {
            j: arc.u,
            t_start: arc.t_start,
            t_end: arc.t_end,
            x_start: arc.start.x,
            v_start: arc.start.v,
            a_start: arc.start.a,
            x_end: arc.end.x,
            v_end: arc.end.v,
            a_end: arc.end.a,
        }
    }
}

/// The time-optimal jerk-limited solution: the inputs echoed, the arcs, and what is
/// read off them.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = JerkSolution)]
pub struct JerkSolutionBody {
    x0: f64,
    v0: f64,
    a0: f64,
    j_max: f64,
    x_target: f64,
    /// Null when there is no acceleration limit.
    #[schema(required = true)]
    a_max: Option<f64>,
    /// Null when there is no velocity limit.
    #[schema(required = true)]
    v_max: Option<f64>,
    /// One sign per arc for its jerk: `+`, `-` or `0` (`+-+` for jerk only,
    /// `+0-0-0+` for an S-curve reaching both limits), or `rest` when there are no arcs.
    profile: String,
    /// Minimum time to reach rest at the target (s).
    t_final: f64,
    /// Number of jerk changes: at most 2 without limits, at most 6 with them from inside
    /// them, and at most 8 for a start braked back inside them first (two arcs of braking,
    /// then at most seven).
    #[schema(minimum = 0, maximum = 8)]
    switches: usize,
    /// Every instant the jerk changes (s), ascending.
    switch_times: Vec<f64>,
    /// Constant-jerk pieces (at most 7), contiguous from 0 to t_final; empty at the target.
    arcs: Vec<JerkArcBody>,
    #[serde(flatten)]
    certified: CertificateFields,
}

impl From<&Solution> for JerkSolutionBody {
    fn from(solution: &Solution) -> JerkSolutionBody {
        let problem = solution.problem();
        JerkSolutionBody {
            x0: problem.x0(),
            v0: problem.v0(),
            a0: problem.a0(),
            j_max: problem.j_max(),
            x_target: problem.x_target(),
            a_max: problem.a_max(),
            v_max: problem.v_max(),
            profile: solution.profile(),
            t_final: solution.t_final(),
            switches: solution.switches(),
            switch_times: solution.switch_times().collect(),
            arcs: bodies(solution.arcs()),
            certified: CertificateFields::default(),
        }
    }
}

/// A sampled jerk-limited trajectory: columnar arrays of equal length and the solution.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = JerkTrajectory)]
pub struct JerkTrajectoryBody<'a> {
    solution: JerkSolutionBody,
    /// Times (s), from 0 to t_final, ascending, every switch instant included.
    t: &'a [f64],
    /// Position at each time (m).
    x: &'a [f64],
    /// Velocity at each time (m/s).
    v: &'a [f64],
    /// Acceleration at each time (m/s²).
    a: &'a [f64],
    /// Jerk applied from each time on (m/s³); 0 at t_final.
    j: &'a [f64],
    #[serde(flatten)]
    costate: CostateColumns,
}

impl JerkSolutionBody {
    fn certified(solution: &Solution, asked: bool) -> JerkSolutionBody {
        JerkSolutionBody {
            certified: CertificateFields::of(asked, || solution.certificate()),
            ..JerkSolutionBody::from(solution)
        }
    }
}

fn solution_response(request: &JerkSolveRequest, solution: &Solution) -> Response {
    json_response(&JerkSolutionBody::certified(solution, request.certificate))
}

fn trajectory_response(
    request: &JerkTrajectoryRequest,
    solution: &Solution,
    samples: &Samples,
    costate: CostateColumns,
) -> Response {
    json_response(&JerkTrajectoryBody {
        solution: JerkSolutionBody::certified(solution, request.certificate),
        t: &samples.t,
        x: &samples.state.x,
        v: &samples.state.v,
        a: &samples.state.a,
        j: &samples.u,
        costate,
    })
}

fn trajectory_csv(samples: &Samples, costate: &CostateColumns) -> Response {
    let bytes = columns::csv_bytes(
        &costate.csv_header("t,x,v,a,j"),
        &costate.csv_columns(&[
            &samples.t,
            &samples.state.x,
            &samples.state.v,
            &samples.state.a,
            &samples.u,
        ]),
    );
    columns::csv_response(bytes, "bangbang-jerk-trajectory.csv")
}

figure_endpoint! {
    /// A chart of the jerk-limited solution, as SVG or PNG.
    ///
    /// `phase` (the (v, a) plane), `motion` (x(t) and v(t): a cubic is one SVG `C`),
    /// `acceleration` (a(t)), `control` (the jerk j(t)) or `compare` (a(t) beside the
    /// double integrator's bang-bang u(t) for the same move, with u_max the acceleration
    /// limit or the S-curve's peak). The parameters are `/jerk/solve`'s, with the image's
    /// `width`, `height` and `theme`.
    handler: jerk_figure,
    path: "/jerk/figure/{file}",
    files: "The chart and the format: phase, motion, acceleration, control, compare or switching, .svg or .png",
    request: JerkFigureRequest(Problem) = parameters::JERK_FIGURE, jerk_problem,
    file: JerkFigureFile,
    saved_as: "bangbang-jerk",
    chart: JerkChart,
    solve: jerk_solved,
    at_target: spec::X0,
    limits: ["velocity" => parameters::JERK_V_MAX, "acceleration" => parameters::A_MAX],
}

/// The chart of this model's link preview, for the figure parameters in `params`.
pub fn preview_chart(params: &mut Params) -> Option<Chart> {
    let request = JerkFigureRequest::from_params(params).ok()?;
    Some(JerkChart::Phase.chart(&jerk_solved(&request.problem).ok()?))
}
