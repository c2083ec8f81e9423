//! `/crane/solve` and `/crane/trajectory`: the time-optimal swing-free move of a crane's
//! trolley with a pendulum load, beside the plain bang-bang move and the ZV-shaped one.

pub mod chart;
pub mod exercise;
pub mod parameters;

use crate::control::Arcs;
use crate::control::crane;
use crate::control::crane::{Arc, Problem, Samples, Solution};
use crate::figure::Chart;
use crate::http::contract::certificate::{CertificateFields, CostateColumns};
use crate::http::contract::columns::{csv_bytes, csv_response};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::problem::{refused, unrepresentable};
use crate::http::contract::response::{bodies, json_response};
use crate::http::contract::spec;
use crate::http::endpoints::figure::models::figure_endpoint;
use crate::http::endpoints::model::model_endpoints;
use axum::response::Response;
use chart::CraneChart;
use serde::Serialize;
use utoipa::ToSchema;

/// Reads the crane's parameters: exactly one of `length` and `omega`.
pub fn crane_problem(params: &mut Params) -> Result<Problem, ApiError> {
    let [x_target, a_max] =
        params.numbers_of([&parameters::CRANE_X_TARGET, &parameters::CRANE_A_MAX])?;
    let [length, omega] =
        params.optional_numbers_of([&parameters::LENGTH, &parameters::CRANE_OMEGA])?;
    let problem = match (length, omega) {
        (Some(length), None) => Problem::with_length(x_target, a_max, length),
        (None, Some(omega)) => Problem::with_omega(x_target, a_max, omega),
        (Some(_), Some(_)) => {
            return Err(ApiError::parameter(
                ProblemKind::OutOfRange,
                parameters::LENGTH.name,
                "give one of length and omega, not both: omega = sqrt(9.80665/length)",
            ));
        }
        (None, None) => {
            return Err(ApiError::parameter(
                ProblemKind::MissingParameter,
                parameters::LENGTH.name,
                "one of length (the rope length, m) and omega (the pendulum frequency, rad/s) is required",
            ));
        }
    };
    problem.map_err(refused)
}

/// The crane solved; an answer outside the range of an `f64` is a 422.
pub fn crane_solved(problem: &Problem) -> Result<Solution, ApiError> {
    crane::solve(problem).map_err(|err| unrepresentable(&err))
}

model_endpoints! {
    tag: "crane",
    problem: Problem = crane_problem,
    solved: crane_solved,
    figure: crane_figure,
    rejects: ["Missing, mistyped or out-of-range parameter (x_target 0; both or neither of length and omega)"],
    solve: {
        /// Swing-free crane move by query string.
        ///
        /// The least-time move of a trolley (p'' = u, |u| ≤ a_max) carrying a pendulum load
        /// (q'' + ω²·q = −u) from rest to rest at x_target with no sway left: three switches
        /// (one where the plain move leaves no sway), with the plain bang-bang move and the
        /// ZV-shaped move beside it.
        request: CraneSolveRequest = parameters::CRANE_SOLVE,
        handlers: crane_solve_get, crane_solve_post = "Swing-free crane move by JSON body.",
        body: CraneSolutionBody,
    },
    trajectory: {
        /// Swing-free crane trajectory by query string.
        ///
        /// Samples of p, v, q, w and u (and theta = q/L when length is given) over
        /// [0, t_final], every switch instant included, and the solution; in JSON also the
        /// plain bang-bang move's samples and the swing it leaves (`bang_bang`); or CSV with
        /// `format=csv`.
        request: CraneTrajectoryRequest = parameters::CRANE_TRAJECTORY,
        sampling: spec::SWITCH_SAMPLES, parameters::CRANE_FORMAT,
        handlers: crane_trajectory_get, crane_trajectory_post = "Swing-free crane trajectory by JSON body.",
        body: CraneTrajectoryBody,
        description: "The sampled move",
        csv: "t,p,v,q,w,u\n0,0,0,0,0,1\n",
    },
}

/// One piece under constant trolley acceleration u: with τ = t − t_start,
/// p = p_start + v_start·τ + u·τ²/2, and the load's offset q (w = q′) turns about
/// −u/ω²: q = −u/ω² + (q_start + u/ω²)·cos ωτ + (w_start/ω)·sin ωτ.
#[derive(Debug, Serialize, ToSchema)]
pub struct CraneArcBody {
    /// The trolley's acceleration on this arc: ±a_max.
    u: f64,
    t_start: f64,
    t_end: f64,
    p_start: f64,
    v_start: f64,
    q_start: f64,
    w_start: f64,
    p_end: f64,
    v_end: f64,
    q_end: f64,
    w_end: f64,
}

impl From<&Arc> for CraneArcBody {
    fn from(arc: &Arc) -> CraneArcBody {
        CraneArcBody {
            u: arc.u,
            t_start: arc.t_start,
            t_end: arc.t_end,
            p_start: arc.start.p,
            v_start: arc.start.v,
            q_start: arc.start.q,
            w_start: arc.start.w,
            p_end: arc.end.p,
            v_end: arc.end.v,
            q_end: arc.end.q,
            w_end: arc.end.w,
        }
    }
}

/// The plain bang-bang move, which ignores the load.
#[derive(Debug, Serialize, ToSchema)]
pub struct BangBangBody {
    /// 2·√(|x_target|/a_max) (s).
    t_final: f64,
    /// The amplitude of the sway q left after it (m): 4·(a_max/ω²)·sin²(ω·t_final/4).
    residual_sway: f64,
}

/// The plain move passed through a zero-vibration input shaper.
#[derive(Debug, Serialize, ToSchema)]
pub struct ZvShapedBody {
    /// The plain move's time plus half a sway period, π/ω (s).
    t_final: f64,
}

/// The time-optimal swing-free move: the inputs echoed, the arcs, what is read off
/// them, and the two moves it lies between.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = CraneSolution)]
pub struct CraneSolutionBody {
    x_target: f64,
    a_max: f64,
    /// The pendulum's frequency (rad/s), given or √(g/length).
    omega: f64,
    /// The rope length (m); null when omega was given.
    #[schema(required = true)]
    length: Option<f64>,
    /// Least time to rest at x_target with no sway (s).
    t_final: f64,
    /// 3, or 1 where the plain bang-bang move leaves no sway.
    #[schema(minimum = 1, maximum = 3)]
    switches: usize,
    /// Every switch instant (s), ascending, symmetric about t_final/2.
    switch_times: Vec<f64>,
    /// Arcs of the trolley's acceleration ±a_max, contiguous from 0 to t_final.
    arcs: Vec<CraneArcBody>,
    bang_bang: BangBangBody,
    zv_shaped: ZvShapedBody,
    /// Where t_final lies between the plain and the shaped move, with the numbers.
    summary: String,
    #[serde(flatten)]
    certified: CertificateFields,
}

impl From<&Solution> for CraneSolutionBody {
    fn from(solution: &Solution) -> CraneSolutionBody {
        let problem = solution.problem();
        let plain = solution.bang_bang();
        let shaped = solution.zv_shaped_time();
        let t_final = solution.t_final();
        let summary = format!(
            "The swing-free move takes {t_final:.3} s: {:.1}% longer than the plain bang-bang move \
             ({:.3} s, which leaves {:.3} m of sway) and {:.1}% shorter than the ZV-shaped move ({shaped:.3} s).",
            100.0 * (t_final / plain.t_final - 1.0),
            plain.t_final,
            plain.residual_sway,
            100.0 * (1.0 - t_final / shaped),
        );
        CraneSolutionBody {
            x_target: problem.x_target(),
            a_max: problem.a_max(),
            omega: problem.omega(),
            length: problem.length(),
            t_final,
            switches: solution.switches(),
            switch_times: solution.switch_times().collect(),
            arcs: bodies(solution.arcs()),
            bang_bang: BangBangBody {
                t_final: plain.t_final,
                residual_sway: plain.residual_sway,
            },
            zv_shaped: ZvShapedBody { t_final: shaped },
            summary,
            certified: CertificateFields::default(),
        }
    }
}

/// A sampled crane move: columnar arrays of equal length and the solution.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = CraneTrajectory)]
pub struct CraneTrajectoryBody<'a> {
    solution: CraneSolutionBody,
    /// Times (s), from 0 to t_final, ascending, every switch instant included.
    t: &'a [f64],
    /// The trolley's position (m).
    p: &'a [f64],
    /// The trolley's velocity (m/s).
    v: &'a [f64],
    /// The load's horizontal offset from below the trolley, q = L·θ (m).
    q: &'a [f64],
    /// Its rate q′ (m/s).
    w: &'a [f64],
    /// The trolley's acceleration applied from each time on (m/s²); 0 at t_final.
    u: &'a [f64],
    /// The rope's angle θ = q/L (rad), only when length is given.
    #[serde(skip_serializing_if = "<[f64]>::is_empty")]
    theta: &'a [f64],
    bang_bang: BangBangSamplesBody<'a>,
    #[serde(flatten)]
    costate: CostateColumns,
}

/// The plain bang-bang move and the free swing it leaves, sampled over
/// [0, max(t_final, bang_bang.t_final) + 3π/ω] (a sway period and a half past the later
/// move): `samples` evenly spaced instants plus its switch and its end, exactly. From its
/// end the trolley rests at x_target and the load swings freely, ±bang_bang.residual_sway.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = CraneBangBangSamples)]
pub struct BangBangSamplesBody<'a> {
    /// Times (s), from 0, ascending.
    t: &'a [f64],
    /// The trolley's position (m).
    p: &'a [f64],
    /// The trolley's velocity (m/s).
    v: &'a [f64],
    /// The load's offset from below the trolley (m).
    q: &'a [f64],
    /// Its rate q′ (m/s).
    w: &'a [f64],
    /// The trolley's acceleration from each time on (m/s²): ±a_max, then 0.
    u: &'a [f64],
    /// θ = q/L (rad), only when length is given.
    #[serde(skip_serializing_if = "<[f64]>::is_empty")]
    theta: &'a [f64],
}

impl<'a> From<&'a Samples> for BangBangSamplesBody<'a> {
    fn from(s: &'a Samples) -> BangBangSamplesBody<'a> {
        BangBangSamplesBody {
            t: &s.t,
            p: &s.state.p,
            v: &s.state.v,
            q: &s.state.q,
            w: &s.state.w,
            u: &s.u,
            theta: &s.state.theta,
        }
    }
}

impl CraneSolutionBody {
    fn certified(solution: &Solution, asked: bool) -> CraneSolutionBody {
        CraneSolutionBody {
            certified: CertificateFields::of(asked, || solution.certificate()),
            ..CraneSolutionBody::from(solution)
        }
    }
}

fn solution_response(request: &CraneSolveRequest, solution: &Solution) -> Response {
    json_response(&CraneSolutionBody::certified(solution, request.certificate))
}

fn trajectory_response(
    request: &CraneTrajectoryRequest,
    solution: &Solution,
    s: &Samples,
    costate: CostateColumns,
) -> Response {
    let plain = solution.sample_bang_bang(request.samples);
    json_response(&CraneTrajectoryBody {
        bang_bang: BangBangSamplesBody::from(&plain),
        solution: CraneSolutionBody::certified(solution, request.certificate),
        t: &s.t,
        p: &s.state.p,
        v: &s.state.v,
        q: &s.state.q,
        w: &s.state.w,
        u: &s.u,
        theta: &s.state.theta,
        costate,
    })
}

/// The columns, and theta after them when the rope length is given.
fn trajectory_csv(s: &Samples, costate: &CostateColumns) -> Response {
    let bytes = if s.state.theta.is_empty() {
        let columns: [&[f64]; 6] = [&s.t, &s.state.p, &s.state.v, &s.state.q, &s.state.w, &s.u];
        csv_bytes(
            &costate.csv_header("t,p,v,q,w,u"),
            &costate.csv_columns(&columns),
        )
    } else {
        let columns: [&[f64]; 7] = [
            &s.t,
            &s.state.p,
            &s.state.v,
            &s.state.q,
            &s.state.w,
            &s.u,
            &s.state.theta,
        ];
        csv_bytes(
            &costate.csv_header("t,p,v,q,w,u,theta"),
            &costate.csv_columns(&columns),
        )
    };
    csv_response(bytes, "bangbang-crane-trajectory.csv")
}

figure_endpoint! {
    /// A chart of the swing-free crane's move, as SVG or PNG.
    ///
    /// `position` (the trolley's p(t): a parabola is one SVG `Q`), `sway` (the load's
    /// q(t), beside the plain bang-bang move's, which leaves it swinging) or `control`
    /// (the trolley's acceleration u(t)), each run on for a sway period and a half after
    /// the move. The parameters are `/crane/solve`'s, with the image's `width`, `height`
    /// and `theme`.
    handler: crane_figure,
    path: "/crane/figure/{file}",
    files: "The chart and the format: position, sway, control or switching, .svg or .png",
    request: CraneFigureRequest(Problem) = parameters::CRANE_FIGURE, crane_problem,
    file: CraneFigureFile,
    saved_as: "bangbang-crane",
    chart: CraneChart,
    solve: crane_solved,
    at_target: parameters::CRANE_X_TARGET,
    limits: [],
}

/// The chart of this model's link preview, for the figure parameters in `params`.
pub fn preview_chart(params: &mut Params) -> Option<Chart> {
    let request = CraneFigureRequest::from_params(params).ok()?;
    Some(CraneChart::Sway.chart(&crane_solved(&request.problem).ok()?))
}
