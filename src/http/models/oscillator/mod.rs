//! `/oscillator/solve` and `/oscillator/trajectory`: the harmonic oscillator
//! x'' + ω²·x = u, its exact time-optimal solution and its samples for charts.

pub mod chart;
pub mod exercise;
pub mod parameters;

use crate::control::Arcs;
use crate::control::oscillator;
use crate::control::oscillator::{Arc, Problem, Samples, Solution, SwitchingArc};
use crate::figure::Chart;
use crate::http::contract::certificate::{CertificateFields, CostateColumns};
use crate::http::contract::columns::{csv_bytes, csv_response};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::problem::{refused, unrepresentable};
use crate::http::contract::response::{bodies, json_response};
use crate::http::contract::solution::phase_arc_body;
use crate::http::contract::spec;
use crate::http::endpoints::figure::models::figure_endpoint;
use crate::http::endpoints::model::model_endpoints;
use axum::response::Response;
use chart::{MAX_FIGURE_SWITCHES, OscillatorChart};
use serde::Serialize;
use utoipa::ToSchema;

/// Reads the oscillator's parameters (those of [`parameters::OSC_SOLVE`] before `curve`).
pub fn oscillator_problem(params: &mut Params) -> Result<Problem, ApiError> {
    let [x0, v0, omega, u_max] = params.numbers_of(parameters::OSC_PROBLEM)?;
    Problem::new(x0, v0, omega, u_max).map_err(refused)
}

/// The oscillator solved; a start needing too many switches is a 422 naming `x0`.
pub fn oscillator_solved(problem: &Problem) -> Result<Solution, ApiError> {
    oscillator::solve(problem).map_err(|err| match err {
        oscillator::SolveError::TooManySwitches { .. } => {
            ApiError::parameter(ProblemKind::OutOfRange, "x0", err.to_string())
        }
        oscillator::SolveError::Overflow => unrepresentable(&err),
    })
}

model_endpoints! {
    tag: "oscillator",
    problem: Problem = oscillator_problem,
    solved: oscillator_solved,
    figure: oscillator_figure,
    rejects: ["Missing, mistyped or out-of-range parameter, or a start needing more than 100000 switches (naming x0)"],
    solve: {
        /// Harmonic oscillator solve by query string.
        ///
        /// The time-optimal control of x'' + ω²·x = u, |u| ≤ u_max, from (x0, v0) to rest at
        /// the origin: arcs of ±u_max whose switches are π/ω apart, as many as the start is far
        /// from rest; the switch instants; the final time; with curve=true the switching curve.
        request: OscillatorSolveRequest = parameters::OSC_SOLVE, curve: parameters::OSC_CURVE,
        handlers: oscillator_solve_get, oscillator_solve_post = "Harmonic oscillator solve by JSON body.",
        body: OscillatorSolutionBody,
    },
    trajectory: {
        /// Harmonic oscillator trajectory by query string.
        ///
        /// Samples of x, v and u over [0, t_final] (every switch instant included) and the
        /// solution; or CSV with `format=csv`.
        request: OscillatorTrajectoryRequest = parameters::OSC_TRAJECTORY,
        sampling: spec::SWITCH_SAMPLES, parameters::OSC_FORMAT,
        handlers: oscillator_trajectory_get, oscillator_trajectory_post = "Harmonic oscillator trajectory by JSON body.",
        body: OscillatorTrajectoryBody,
        description: "The sampled trajectory",
        csv: "t,x,v,u\n0,2,0,1\n",
    },
}

phase_arc_body! {
    /// One constant-control piece: with c = u/ω² and τ = t − t_start,
    /// x = c + (x_start − c)·cos ωτ + (v_start/ω)·sin ωτ (a clockwise circle about (c, 0)
    /// in the (x, v/ω) plane).
    OscillatorArcBody from Arc,
    /// The control on this arc: ±u_max.
}

/// One semicircle of the switching curve in the (x, v/ω) plane: centre (x_center, 0),
/// radius u_max/ω², on the side where v has the sign of −u.
#[derive(Debug, Serialize, ToSchema)]
pub struct SwitchingArcBody {
    /// The control a path switches to on this semicircle.
    u: f64,
    x_center: f64,
    /// The radius in the (x, v/ω) plane (m): u_max/ω².
    radius: f64,
}

impl From<&SwitchingArc> for SwitchingArcBody {
    fn from(arc: &SwitchingArc) -> SwitchingArcBody {
        SwitchingArcBody {
            u: arc.u,
            x_center: arc.x_center,
            radius: arc.radius,
        }
    }
}

/// The time-optimal solution: the inputs echoed, the arcs, and what is read off them.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = OscillatorSolution)]
pub struct OscillatorSolutionBody {
    x0: f64,
    v0: f64,
    omega: f64,
    u_max: f64,
    /// Minimum time to reach rest at the origin (s).
    t_final: f64,
    /// Number of switches: it grows with the distance from the origin (about one per
    /// 2·u_max/ω²).
    #[schema(minimum = 0, maximum = 100000)]
    switches: usize,
    /// Every switch instant (s), ascending; consecutive ones are π/ω apart.
    switch_times: Vec<f64>,
    /// Arcs of u = ±u_max, contiguous from 0 to t_final; empty at the origin.
    arcs: Vec<OscillatorArcBody>,
    /// With curve=true: the switching curve's semicircles, nearest the origin first,
    /// alternating sides, out past the start.
    #[serde(skip_serializing_if = "Option::is_none")]
    switching_curve: Option<Vec<SwitchingArcBody>>,
    #[serde(flatten)]
    certified: CertificateFields,
}

impl OscillatorSolutionBody {
    fn new(solution: &Solution, curve: bool, certificate: bool) -> OscillatorSolutionBody {
        let problem = solution.problem();
        OscillatorSolutionBody {
            x0: problem.x0(),
            v0: problem.v0(),
            omega: problem.omega(),
            u_max: problem.u_max(),
            t_final: solution.t_final(),
            switches: solution.switches(),
            switch_times: solution.switch_times().collect(),
            arcs: bodies(solution.arcs()),
            switching_curve: curve.then(|| bodies(&solution.switching_curve())),
            certified: CertificateFields::of(certificate, || solution.certificate()),
        }
    }
}

/// A sampled trajectory: columnar arrays of equal length and the solution.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = OscillatorTrajectory)]
pub struct OscillatorTrajectoryBody<'a> {
    solution: OscillatorSolutionBody,
    /// Times (s), from 0 to t_final, ascending, every switch instant included.
    t: &'a [f64],
    /// Position at each time (m).
    x: &'a [f64],
    /// Velocity at each time (m/s).
    v: &'a [f64],
    /// Control applied from each time on (m/s²); 0 at t_final.
    u: &'a [f64],
    #[serde(flatten)]
    costate: CostateColumns,
}

fn solution_response(request: &OscillatorSolveRequest, solution: &Solution) -> Response {
    let body = OscillatorSolutionBody::new(solution, request.curve, request.certificate);
    json_response(&body)
}

fn trajectory_response(
    request: &OscillatorTrajectoryRequest,
    solution: &Solution,
    samples: &Samples,
    costate: CostateColumns,
) -> Response {
    json_response(&OscillatorTrajectoryBody {
        solution: OscillatorSolutionBody::new(solution, false, request.certificate),
        t: &samples.t,
        x: &samples.state.x,
        v: &samples.state.v,
        u: &samples.u,
        costate,
    })
}

fn trajectory_csv(samples: &Samples, costate: &CostateColumns) -> Response {
    let columns: [&[f64]; 4] = [&samples.t, &samples.state.x, &samples.state.v, &samples.u];
    csv_response(
        csv_bytes(
            &costate.csv_header("t,x,v,u"),
            &costate.csv_columns(&columns),
        ),
        "bangbang-oscillator-trajectory.csv",
    )
}

figure_endpoint! {
    /// A chart of the harmonic oscillator's solution, as SVG or PNG.
    ///
    /// `phase` (the (x, v/ω) plane: the switching curve's semicircles and the path's
    /// circle arcs, each one SVG `A`), `motion` (x(t) and v(t)) or `control` (u(t)). The
    /// parameters are `/oscillator/solve`'s, with the image's `width`, `height` and
    /// `theme`; a start needing more than 1000 switches is refused (422 naming x0).
    handler: oscillator_figure,
    path: "/oscillator/figure/{file}",
    files: "The chart and the format: phase, motion, control or switching, .svg or .png",
    request: OscillatorFigureRequest(Problem) = parameters::OSC_FIGURE, oscillator_problem,
    file: OscillatorFigureFile,
    saved_as: "bangbang-oscillator",
    chart: OscillatorChart,
    solve: oscillator_drawable,
    at_target: parameters::OSC_X0,
    limits: [],
}

/// The oscillator solved, and refused with a 422 naming `x0` when its figure would draw
/// more than [`MAX_FIGURE_SWITCHES`] switches.
pub fn oscillator_drawable(problem: &Problem) -> Result<Solution, ApiError> {
    let solution = oscillator_solved(problem)?;
    if solution.switches() > MAX_FIGURE_SWITCHES {
        return Err(ApiError::parameter(
            ProblemKind::OutOfRange,
            parameters::OSC_X0.name,
            format!(
                "this start (x0, v0) needs {} switches; a figure draws at most \
                 {MAX_FIGURE_SWITCHES}: start closer to the origin, or raise u_max or lower omega",
                solution.switches()
            ),
        ));
    }
    Ok(solution)
}

/// The chart of this model's link preview, for the figure parameters in `params`.
pub fn preview_chart(params: &mut Params) -> Option<Chart> {
    let request = OscillatorFigureRequest::from_params(params).ok()?;
    Some(OscillatorChart::Phase.chart(&oscillator_drawable(&request.problem).ok()?))
}
