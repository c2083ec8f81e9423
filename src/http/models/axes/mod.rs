//! `/axes/solve` and `/axes/trajectory`: many axes moved at once, each a double
//! integrator (second order) or a jerk-limited axis (third order), timed together by
//! time or phase synchronization, or each alone. A GET lists each per-axis parameter
//! (`x0=0,1`), a POST gives the axes as objects (`{"axes": [{"x0": 0, …}, …]}`).

pub mod body;
pub mod chart;
pub mod parameters;
pub mod request;

use crate::control::axes::{self, Problem, Solution};
use crate::http::contract::error::ApiError;
use crate::http::contract::params::{FromParams, Params};
use crate::http::contract::response::{documented_by_spec, json_response};
use crate::http::contract::spec::Operation;
use crate::http::endpoints::operation::get_and_post;
use axum::response::Response;
use body::{AxesSolutionBody, AxesTrajectoryBody};
use request::Naming;

pub fn router() -> utoipa_axum::router::OpenApiRouter {
    utoipa_axum::router::OpenApiRouter::new()
        .routes(utoipa_axum::routes!(axes_solve_get, axes_solve_post))
        .routes(utoipa_axum::routes!(
            axes_trajectory_get,
            axes_trajectory_post
        ))
        .routes(utoipa_axum::routes!(chart::axes_figure))
}

/// A many-axes request: the problem, how it named its parameters, and for a trajectory
/// the sampling.
#[derive(Debug, Clone)]
pub struct AxesRequest {
    pub problem: Problem,
    pub naming: Naming,
    pub samples: usize,
    pub csv: bool,
}

impl AxesRequest {
    /// The problem solved; a refusal (a duration no axis can keep) names its parameter.
    pub fn solved(&self) -> Result<Solution, ApiError> {
        axes::solve(&self.problem).map_err(|error| self.naming.refused(&error))
    }
}

macro_rules! request_types {
    ($($request:ident($schema:literal) = $operation:path, $read:path, $naming:expr, $sampled:literal;)+) => {
        $(
            #[doc = concat!("The parameters of `", stringify!($operation), "`.")]
            #[derive(Debug, Clone)]
            pub struct $request(pub AxesRequest);

            impl FromParams for $request {
                const OPERATION: &'static Operation = &$operation;
                fn from_params(params: &mut Params) -> Result<$request, ApiError> {
                    let problem = $read(params)?;
                    let (samples, csv) = if $sampled { request::sampling(params)? } else { (0, false) };
                    Ok($request(AxesRequest { problem, naming: $naming, samples, csv }))
                }
            }
            documented_by_spec!($request, $schema);
        )+
    };
}

request_types! {
    AxesSolveQuery("AxesSolveQuery") = parameters::AXES_SOLVE, request::from_lists, Naming::Lists, false;
    AxesSolveBody("AxesSolveRequest") = parameters::AXES_SOLVE_BODY, request::from_objects, Naming::Objects, false;
    AxesTrajectoryQuery("AxesTrajectoryQuery") = parameters::AXES_TRAJECTORY, request::from_lists, Naming::Lists, true;
    AxesTrajectoryBodyRequest("AxesTrajectoryRequest") = parameters::AXES_TRAJECTORY_BODY, request::from_objects, Naming::Objects, true;
}

fn solve_answer(request: &AxesRequest) -> Result<Response, ApiError> {
    Ok(json_response(&AxesSolutionBody::from(&request.solved()?)))
}

fn trajectory_answer(request: &AxesRequest) -> Result<Response, ApiError> {
    let solution = request.solved()?;
    let trajectory = solution.sample(request.samples);
    if request.csv {
        return Ok(body::csv(&trajectory));
    }
    Ok(json_response(&AxesTrajectoryBody {
        solution: AxesSolutionBody::from(&solution),
        trajectory: &trajectory,
    }))
}

const REFUSED: &str = "Missing, mistyped or out-of-range parameter, lists of different lengths, the two orders mixed (j_max on some axes only), a start or target outside an axis's limits, or a duration shorter than the least one or inside an axis's blocked span";

get_and_post! {
    /// Many axes by query string.
    ///
    /// Each per-axis parameter is a comma-separated list, one value per axis (`x0=0,1`),
    /// or one value for every axis (`v_max=1`). Every axis arrives at the least common
    /// time (`synchronization=time`), on a straight line (`phase`), or each in its own
    /// least time (`none`). Second order (no j_max) takes any start and target velocity;
    /// third order (j_max on every axis) moves from rest to rest.
    handlers: axes_solve_get, axes_solve_post = "Many axes by JSON body.",
        "The axes as objects, `{\"axes\": [{\"x0\": 0, \"x_target\": 3, \"v_max\": 1, \"a_max\": 2, \"j_max\": 5}, …], \"synchronization\": \"time\"}`; the rules are the GET form's, and a fault inside an axis is named `axes[k].name` (k from 0).",
    path: "/axes/solve",
    tag: "axes",
    request: AxesSolveQuery,
    post_request: AxesSolveBody,
    ok: (status = 200, description = "The solution", body = AxesSolutionBody),
    rejects: REFUSED,
    answer: |request| solve_answer(&request.0),
}

get_and_post! {
    /// Many-axes trajectory by query string.
    ///
    /// Samples of every axis on one time grid, every arc boundary of every axis included:
    /// `t`, then `x_k`, `v_k` and `a_k` for each axis k from 1, and the solution; or CSV
    /// with the same header (`format=csv`).
    handlers: axes_trajectory_get, axes_trajectory_post = "Many-axes trajectory by JSON body.",
        "The axes as objects, as `POST /axes/solve` takes them, with `samples` and `format`.",
    path: "/axes/trajectory",
    tag: "axes",
    request: AxesTrajectoryQuery,
    post_request: AxesTrajectoryBodyRequest,
    ok: (status = 200, description = "The sampled move", content(
        (AxesTrajectoryBody = "application/json"),
        (String = "text/csv", example = "t,x_1,v_1,a_1,x_2,v_2,a_2\n0,0,0,0,1,0,0\n")
    )),
    rejects: REFUSED,
    answer: |request| trajectory_answer(&request.0),
}
