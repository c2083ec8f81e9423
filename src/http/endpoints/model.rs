//! The one pattern of a model's `solve` and `trajectory` endpoints, written once by
//! [`model_endpoints!`]: the two request types and their parsing (the problem, the
//! `certificate` flag, `samples` and `format`, and `curve` where the model has one), the
//! four handlers (GET by query string, POST by JSON body, each documented in OpenAPI,
//! from [`get_and_post!`](crate::http::endpoints::operation::get_and_post))
//! and the router, which also routes the model's figure (its own
//! [`figure_endpoint!`](crate::http::endpoints::figure::models::figure_endpoint)). The
//! answers solve the problem (`solved`), sample the solution and add the costate columns
//! when asked; a model writes what is its own: `solution_response(request, &solution)`,
//! `trajectory_response(request, &solution, &samples, costate)` (the JSON) and
//! `trajectory_csv(&samples, &costate)`.
//!
//! The errors every parameter parser shares (400 malformed, 413 too large, 415 not
//! JSON, 422 out of range) are documented once for every operation
//! ([`crate::http::contract::openapi::document_parameter_errors`]); a model lists only a
//! 422 of its own, `rejects`, when it refuses a value for another reason.
//!
//! A model's HTTP side, in its own folder `http/models/<model>/`: its parameter table
//! (`parameters.rs`: its specs, `<MODEL>_PROBLEM`, and the three operations from
//! [`model_operations!`](crate::http::contract::spec::model_operations)), its problem
//! reader (with [`Params::numbers_of`]) and its `solved`, one `model_endpoints!` and one
//! `figure_endpoint!`, its wire bodies and the three answer functions above, its charts
//! ([`model_charts!`](crate::figure::parts::model_charts)) and its exercise
//! ([`answered`](crate::http::exercise::parts::answered)); then one entry in
//! [`MODELS`](crate::http::models::MODELS).

use crate::http::contract::error::ApiError;
use crate::http::contract::params::Params;
use crate::http::contract::spec::{Operation, Spec};

/// The route of an operation, `/` and its name (`/jerk/solve`).
pub fn route(operation: &Operation) -> String {
    format!("/{}", operation.name)
}

/// The `curve` flag, for a model that has one (false otherwise).
pub fn curve_flag(params: &mut Params, curve: Option<&Spec>) -> Result<bool, ApiError> {
    let Some(curve) = curve else {
        return Ok(false);
    };
    params.flag_or_default(curve)
}

/// `samples` and whether `format` asks for CSV.
pub fn sampling(
    params: &mut Params,
    samples: &Spec,
    format: &Spec,
) -> Result<(usize, bool), ApiError> {
    let count = params.count_or_default(samples)?;
    let format = params.choice_or_default(format)?;
    Ok((
        usize::try_from(count).unwrap_or(usize::MAX),
        format == "csv",
    ))
}

/// `Some(&spec)` for a model's optional parameter, `None` without it.
macro_rules! optional_spec {
    () => {
        None
    };
    ($spec:path) => {
        Some(&$spec)
    };
}
pub(crate) use optional_spec;

/// One model's solve and trajectory endpoints (module documentation).
macro_rules! model_endpoints {
    (
        tag: $tag:literal,
        problem: $problem:ty = $read:path,
        solved: $solved:path,
        figure: $figure:ident,
        rejects: [$($rejects:literal)?],
        solve: {
            $(#[$solve_doc:meta])*
            request: $solve_request:ident = $solve_operation:path $(, curve: $curve:path)?,
            handlers: $solve_get:ident, $solve_post:ident = $solve_post_summary:literal,
            body: $solve_body:ident,
        },
        trajectory: {
            $(#[$trajectory_doc:meta])*
            request: $trajectory_request:ident = $trajectory_operation:path,
            sampling: $samples:path, $format:path,
            handlers: $trajectory_get:ident, $trajectory_post:ident = $trajectory_post_summary:literal,
            body: $trajectory_body:ident,
            description: $trajectory_description:literal,
            csv: $csv_example:literal,
        },
    ) => {
        fn solve_answer(
            request: &$solve_request,
        ) -> Result<axum::response::Response, $crate::http::contract::error::ApiError> {
            let solution = $solved(&request.problem)?;
            Ok(solution_response(request, &solution))
        }

        fn trajectory_answer(
            request: &$trajectory_request,
        ) -> Result<axum::response::Response, $crate::http::contract::error::ApiError> {
            let solution = $solved(&request.problem)?;
            let samples = solution.sample(request.samples);
            let costate = $crate::http::contract::certificate::CostateColumns::of(
                request.certificate,
                || solution.certificate(),
                &samples.t,
                $crate::control::Arcs::arcs(&solution)
                    .iter()
                    .map(|a| (a.t_start, a.t_end)),
            );
            if request.csv {
                return Ok(trajectory_csv(&samples, &costate));
            }
            Ok(trajectory_response(request, &solution, &samples, costate))
        }

        pub fn router() -> utoipa_axum::router::OpenApiRouter {
            utoipa_axum::router::OpenApiRouter::new()
                .routes(utoipa_axum::routes!($solve_get, $solve_post))
                .routes(utoipa_axum::routes!($trajectory_get, $trajectory_post))
                .routes(utoipa_axum::routes!($figure))
        }

        /// The parameters of the model's solve.
        #[derive(Debug, Clone, Copy)]
        pub struct $solve_request {
            pub problem: $problem,
            /// Whether to add the switching curve (false where the model has none).
            pub curve: bool,
            pub certificate: bool,
        }

        impl $crate::http::contract::params::FromParams for $solve_request {
            const OPERATION: &'static $crate::http::contract::spec::Operation =
                &$solve_operation;
            fn from_params(
                params: &mut $crate::http::contract::params::Params,
            ) -> Result<$solve_request, $crate::http::contract::error::ApiError> {
                Ok($solve_request {
                    problem: $read(params)?,
                    curve: $crate::http::endpoints::model::curve_flag(
                        params,
                        $crate::http::endpoints::model::optional_spec!($($curve)?),
                    )?,
                    certificate: $crate::http::contract::certificate::asked(params)?,
                })
            }
        }
        $crate::http::contract::response::documented_by_spec!(
            $solve_request,
            stringify!($solve_request)
        );

        /// The parameters of the model's trajectory: the problem and how to sample it.
        #[derive(Debug, Clone, Copy)]
        pub struct $trajectory_request {
            pub problem: $problem,
            pub samples: usize,
            pub csv: bool,
            pub certificate: bool,
        }

        impl $crate::http::contract::params::FromParams for $trajectory_request {
            const OPERATION: &'static $crate::http::contract::spec::Operation =
                &$trajectory_operation;
            fn from_params(
                params: &mut $crate::http::contract::params::Params,
            ) -> Result<$trajectory_request, $crate::http::contract::error::ApiError> {
                let problem = $read(params)?;
                let (samples, csv) =
                    $crate::http::endpoints::model::sampling(params, &$samples, &$format)?;
                Ok($trajectory_request {
                    problem,
                    samples,
                    csv,
                    certificate: $crate::http::contract::certificate::asked(params)?,
                })
            }
        }
        $crate::http::contract::response::documented_by_spec!(
            $trajectory_request,
            stringify!($trajectory_request)
        );

        $crate::http::endpoints::operation::get_and_post! {
            $(#[$solve_doc])*
            handlers: $solve_get, $solve_post = $solve_post_summary,
            path: $crate::http::endpoints::model::route(&$solve_operation),
            tag: $tag,
            request: $solve_request,
            ok: (status = 200, description = "The solution", body = $solve_body),
            $(rejects: $rejects,)?
            answer: |request| solve_answer(&request),
        }

        $crate::http::endpoints::operation::get_and_post! {
            $(#[$trajectory_doc])*
            handlers: $trajectory_get, $trajectory_post = $trajectory_post_summary,
            path: $crate::http::endpoints::model::route(&$trajectory_operation),
            tag: $tag,
            request: $trajectory_request,
            ok: (status = 200, description = $trajectory_description, content(
                ($trajectory_body = "application/json"),
                (String = "text/csv", example = $csv_example)
            )),
            $(rejects: $rejects,)?
            answer: |request| trajectory_answer(&request),
        }
    };
}
pub(crate) use model_endpoints;
