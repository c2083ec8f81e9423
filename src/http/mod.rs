//! The HTTP application: routes, middleware, the OpenAPI document.
//!
//! [`app`] builds the whole `Router` (tests call it too); each endpoint module exports
//! its own `router()`, collected here with its OpenAPI paths by `utoipa-axum`.

pub mod assets;
pub mod error;
pub mod params;
pub mod solve;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::response::Response;
use axum::routing::get;
use error::{ApiError, ProblemKind};
use std::time::Duration;
use tower_http::compression::CompressionLayer;
use tower_http::cors::{Any, CorsLayer};
use tower_http::trace::TraceLayer;
use utoipa::OpenApi;
use utoipa_axum::router::OpenApiRouter;
use utoipa_swagger_ui::SwaggerUi;

/// Largest accepted request body.
pub const BODY_LIMIT_BYTES: usize = 16 * 1024;

/// Settings of the application (not of the socket).
#[derive(Debug, Clone)]
pub struct Config {
    /// How long browsers may cache a CORS preflight answer.
    pub cors_max_age: Duration,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            cors_max_age: Duration::from_secs(86_400),
        }
    }
}

#[derive(OpenApi)]
#[openapi(
    info(
        title = "bangbang",
        description = "Exact time-optimal (bang-bang) control of the double integrator ẍ = u, |u| ≤ u_max, from (x0, v0) to the origin.\n\nEvery operation takes its parameters either as a query string (GET) or as one JSON object (POST, application/json), with the same names and rules. Errors are RFC 9457 application/problem+json objects whose `detail` names the parameter and what is allowed.",
        license(name = "MIT OR Apache-2.0")
    ),
    tags((name = "solver", description = "The exact time-optimal solution"))
)]
struct ApiDoc;

/// The API routes and their OpenAPI document, before middleware.
fn api() -> (Router, utoipa::openapi::OpenApi) {
    OpenApiRouter::with_openapi(ApiDoc::openapi())
        .merge(solve::router())
        .routes(utoipa_axum::routes!(healthz))
        .split_for_parts()
}

/// The OpenAPI document served at `/openapi.json`.
pub fn openapi() -> utoipa::openapi::OpenApi {
    api().1
}

/// The OpenAPI document as YAML, as `bangbang openapi` prints it.
pub fn openapi_yaml() -> Result<String, String> {
    openapi().to_yaml().map_err(|err| err.to_string())
}

/// Liveness.
#[utoipa::path(
    get,
    path = "/healthz",
    tag = "service",
    responses((status = 200, description = "The service is up", body = String, content_type = "text/plain", example = "ok"))
)]
async fn healthz() -> &'static str {
    "ok"
}

/// The whole application.
pub fn app(config: Config) -> Router {
    let (api, openapi) = api();
    let cors = CorsLayer::new()
        .allow_origin(Any)
        .allow_methods([Method::GET, Method::POST, Method::HEAD, Method::OPTIONS])
        .allow_headers([header::CONTENT_TYPE, header::ACCEPT])
        .max_age(config.cors_max_age);
    Router::new()
        .merge(api)
        .merge(SwaggerUi::new("/docs").url("/openapi.json", openapi))
        .route("/", get(assets::static_file))
        .fallback(assets::static_file)
        .layer(DefaultBodyLimit::max(BODY_LIMIT_BYTES))
        .layer(axum::middleware::map_response(framework_errors_as_problems))
        .layer(CompressionLayer::new())
        .layer(cors)
        .layer(TraceLayer::new_for_http())
}

/// Responses the framework makes itself (405 with its `Allow` header, for one) carry
/// no body of ours: give them the problem+json shape, keeping their headers.
async fn framework_errors_as_problems(response: Response) -> Response {
    let status = response.status();
    if !(status.is_client_error() || status.is_server_error())
        || response.headers().contains_key(header::CONTENT_TYPE)
            && response.headers()[header::CONTENT_TYPE] == error::PROBLEM_JSON
    {
        return response;
    }
    let kind = match status {
        StatusCode::METHOD_NOT_ALLOWED => ProblemKind::MethodNotAllowed,
        StatusCode::NOT_FOUND => ProblemKind::NotFound,
        StatusCode::PAYLOAD_TOO_LARGE => ProblemKind::PayloadTooLarge,
        StatusCode::UNSUPPORTED_MEDIA_TYPE => ProblemKind::UnsupportedMediaType,
        StatusCode::SERVICE_UNAVAILABLE | StatusCode::REQUEST_TIMEOUT => ProblemKind::Unavailable,
        status if status.is_server_error() => ProblemKind::Internal,
        _ => ProblemKind::MalformedRequest,
    };
    let detail = match kind {
        ProblemKind::MethodNotAllowed => {
            "this resource does not accept that method; the Allow header lists those it does"
                .to_owned()
        }
        _ => status
            .canonical_reason()
            .unwrap_or("request failed")
            .to_owned(),
    };
    let (mut parts, _) = response.into_parts();
    let problem = error::problem_response(&ApiError::new(kind, detail));
    parts.status = problem.status();
    parts.headers.remove(header::CONTENT_LENGTH);
    parts.headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(error::PROBLEM_JSON),
    );
    Response::from_parts(parts, problem.into_body())
}
