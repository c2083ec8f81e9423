//! The HTTP application: routes, middleware, the OpenAPI document.
//!
//! [`app`] builds the whole `Router` (tests call it too); each endpoint module exports
//! its own `router()`, collected here with its OpenAPI paths by `utoipa-axum`.

pub mod answers;
pub mod assets;
pub mod batch;
pub mod cache;
// The other criteria at a chosen duration (issue 9).
pub mod compare;
pub mod compression;
pub mod docs;
pub mod embed;
pub mod error;
// /field (issue 9)
pub mod field;
pub mod jerk;
mod panic;
pub mod params;
pub mod ratelimit;
pub mod reference;
pub mod security;
pub mod simulate;
pub mod solve;
pub mod spec;
pub mod yaml;

use axum::Router;
use axum::error_handling::HandleErrorLayer;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::response::Response;
use axum::routing::get;
use error::{ApiError, ProblemKind};
use std::sync::Arc;
use std::time::Duration;
use tower::ServiceBuilder;
use tower::limit::GlobalConcurrencyLimitLayer;
use tower::load_shed::LoadShedLayer;
use tower::timeout::TimeoutLayer;
use tower_http::cors::{Any, CorsLayer};
use tower_http::set_header::SetResponseHeaderLayer;
use tower_http::trace::{DefaultOnFailure, TraceLayer};
use utoipa::OpenApi;
use utoipa_axum::router::OpenApiRouter;

/// Largest accepted request body.
pub const BODY_LIMIT_BYTES: usize = 16 * 1024;

/// Settings of the application (not of the socket; see [`crate::server::ServerConfig`]).
#[derive(Debug, Clone)]
pub struct Config {
    /// How long browsers may cache a CORS preflight answer.
    pub cors_max_age: Duration,
    /// The longest a request may take, reading its body included; past it, 503.
    pub request_timeout: Duration,
    /// Requests handled at once, over all clients; beyond it a request is refused at
    /// once with 503 and `Retry-After` instead of waiting in a queue.
    pub max_concurrent_requests: usize,
    /// The CSP `frame-ancestors` sources: who may embed the page in a frame (`*`, any
    /// site; `'none'`; or a list such as `'self' https://school.example`).
    pub frame_ancestors: String,
    /// Per-client-address rate limit (429 with `Retry-After` beyond it); `None`, the
    /// default, for none. See [`ratelimit`].
    pub rate_limit: Option<ratelimit::RateLimit>,
    /// How long browsers and shared caches may keep a GET API answer without asking
    /// again (`Cache-Control: public, max-age`); zero for `no-cache`. See [`cache`].
    pub cache_max_age: Duration,
    /// How many finished GET API answers are kept for repeated questions (0 for none).
    /// See [`answers`].
    pub answer_cache_entries: usize,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            cors_max_age: Duration::from_secs(86_400),
            request_timeout: Duration::from_secs(10),
            max_concurrent_requests: 512,
            frame_ancestors: "*".to_owned(),
            rate_limit: None,
            cache_max_age: Duration::from_secs(86_400),
            answer_cache_entries: 4096,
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
    tags(
        (name = "solver", description = "The exact time-optimal solution"),
        (name = "jerk", description = "Jerk-limited time-optimal motion (the triple integrator)")
    )
)]
struct ApiDoc;

/// The API routes and their OpenAPI document, before middleware.
fn api() -> (Router, utoipa::openapi::OpenApi) {
    let (router, mut doc) = OpenApiRouter::with_openapi(ApiDoc::openapi())
        .merge(solve::router())
        .merge(batch::router())
        .merge(embed::router())
        .merge(simulate::router())
        .merge(jerk::router())
        // /field (issue 9)
        .merge(field::router())
        // /compare (issue 9)
        .merge(compare::router())
        .routes(utoipa_axum::routes!(healthz))
        .split_for_parts();
    document_service_responses(&mut doc);
    cache::document(&mut doc);
    (router, doc)
}

/// The answers the middleware may give on any operation: 503 when the server is at
/// capacity or a request runs out of time, and 429 when a rate limit is configured.
/// An operation that documents its own 503 keeps it.
fn document_service_responses(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::{ContentBuilder, Ref, ResponseBuilder};
    let problem = |description: &str| {
        ResponseBuilder::new()
            .description(description)
            .content(
                error::PROBLEM_JSON,
                ContentBuilder::new()
                    .schema(Some(Ref::from_schema_name("Problem")))
                    .build(),
            )
            .header(
                "Retry-After",
                utoipa::openapi::HeaderBuilder::new()
                    .schema(Some(
                        utoipa::openapi::ObjectBuilder::new()
                            .schema_type(utoipa::openapi::schema::Type::Integer)
                            .minimum(Some(1)),
                    ))
                    .description(Some("Seconds to wait before retrying"))
                    .build(),
            )
            .build()
    };
    for item in doc.paths.paths.values_mut() {
        for operation in [&mut item.get, &mut item.post].into_iter().flatten() {
            let responses = &mut operation.responses.responses;
            responses.entry("429".to_owned()).or_insert_with(|| {
                problem(
                    "Too many requests from this client address; only when the server runs \
                     with --rate-limit",
                )
                .into()
            });
            responses.entry("503".to_owned()).or_insert_with(|| {
                problem("The server is at capacity or the request took too long; retry later")
                    .into()
            });
        }
    }
}

/// The OpenAPI document served at `/openapi.json`.
pub fn openapi() -> utoipa::openapi::OpenApi {
    api().1
}

/// The OpenAPI document as YAML, as `bangbang openapi` prints it, with its numbers
/// written so that YAML 1.1 readers read them as numbers too (see [`yaml`]).
pub fn openapi_yaml() -> Result<String, String> {
    openapi()
        .to_yaml()
        .map(|yaml| yaml::yaml_1_1_numbers(&yaml))
        .map_err(|err| err.to_string())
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
    let cache = Arc::new(cache::CachePolicy::new(&openapi, config.cache_max_age));
    let docs = docs::router(&openapi).layer(SetResponseHeaderLayer::overriding(
        header::CONTENT_SECURITY_POLICY,
        security::csp_header(security::docs_csp, &config.frame_ancestors),
    ));
    let routes = Router::new()
        .merge(api)
        .merge(docs)
        .route("/", get(embed::page))
        .route("/embed", get(embed::page))
        .route("/js/spec.js", get(assets::spec_module))
        .fallback(assets::static_file);
    with_middleware(&config, cache, routes)
}

/// The middleware stack around `routes`: what every response passes through.
fn with_middleware(config: &Config, cache: Arc<cache::CachePolicy>, routes: Router) -> Router {
    let cors = CorsLayer::new()
        .allow_origin(Any)
        .allow_methods([Method::GET, Method::POST, Method::HEAD, Method::OPTIONS])
        .allow_headers([header::CONTENT_TYPE, header::ACCEPT])
        .max_age(config.cors_max_age);
    let csp = security::csp_header(security::page_csp, &config.frame_ancestors);
    let request_timeout = config.request_timeout;
    // One stack around the whole router, outermost first. (`Router::layer` would wrap
    // every route in each layer separately, boxing and cloning each layer per request.)
    let stack = ServiceBuilder::new()
        // Per-request spans and events are debug-level; 5xx the service means are
        // logged where they arise, so shed or timed-out requests do not flood the log.
        .layer(
            TraceLayer::new_for_http()
                .on_failure(DefaultOnFailure::new().level(tracing::Level::DEBUG)),
        )
        .layer(cors)
        // Caching headers and 304s outside the compression, the identity body's tag
        // inside it: see `cache`.
        .layer(cache::ConditionalLayer(cache.clone()))
        .layer(SetResponseHeaderLayer::overriding(
            header::REFERRER_POLICY,
            HeaderValue::from_static("strict-origin-when-cross-origin"),
        ))
        .layer(SetResponseHeaderLayer::overriding(
            header::X_CONTENT_TYPE_OPTIONS,
            HeaderValue::from_static("nosniff"),
        ))
        .layer(SetResponseHeaderLayer::if_not_present(
            header::CONTENT_SECURITY_POLICY,
            csp,
        ))
        .layer(ProblemShapeLayer)
        // Off unless configured; counted before the concurrency limit, so a client
        // over its rate takes no permit, and before the answer cache, so a repeated
        // question counts too.
        .option_layer(config.rate_limit.map(ratelimit::RateLimitLayer::new))
        // Repeated questions answered from their finished, encoded bytes (outside the
        // compression, so the encoded bytes are what is kept).
        .layer(answers::AnswerCacheLayer::new(Arc::new(
            answers::AnswerCache::new(config.answer_cache_entries, cache.clone()),
        )))
        .layer(compression::layer())
        .layer(cache::IdentityEtagLayer(cache))
        // Load: with no permit free a request is shed at once (503, Retry-After), never
        // queued; the deadline runs while a request holds its permit.
        .layer(HandleErrorLayer::new(move |err| {
            security::refused(err, request_timeout)
        }))
        .layer(LoadShedLayer::new())
        .layer(GlobalConcurrencyLimitLayer::new(
            config.max_concurrent_requests.max(1),
        ))
        .layer(TimeoutLayer::new(request_timeout))
        .layer(DefaultBodyLimit::max(BODY_LIMIT_BYTES))
        // A panic in a handler is a bug of ours: log it and answer a problem+json 500
        // through the rest of the stack, instead of dropping the connection.
        .layer(panic::PanicGuardLayer)
        .service(routes);
    Router::new().fallback_service(stack)
}

/// Gives every answer of the inner service [`framework_errors_as_problems`]'s shape (a
/// plain map of the answer, without the boxing of `axum::middleware::map_response`).
#[derive(Debug, Clone, Copy)]
struct ProblemShapeLayer;

#[derive(Debug, Clone)]
struct ProblemShape<S>(S);

impl<S> tower::Layer<S> for ProblemShapeLayer {
    type Service = ProblemShape<S>;

    fn layer(&self, inner: S) -> ProblemShape<S> {
        ProblemShape(inner)
    }
}

type Answer = Result<Response, std::convert::Infallible>;

impl<S> tower::Service<axum::extract::Request> for ProblemShape<S>
where
    S: tower::Service<
            axum::extract::Request,
            Response = Response,
            Error = std::convert::Infallible,
        >,
{
    type Response = Response;
    type Error = std::convert::Infallible;
    type Future = futures_util::future::Map<S::Future, fn(Answer) -> Answer>;

    fn poll_ready(
        &mut self,
        cx: &mut std::task::Context<'_>,
    ) -> std::task::Poll<Result<(), Self::Error>> {
        self.0.poll_ready(cx)
    }

    fn call(&mut self, request: axum::extract::Request) -> Self::Future {
        use futures_util::FutureExt;
        let shape: fn(Answer) -> Answer = |answer| answer.map(framework_errors_as_problems);
        self.0.call(request).map(shape)
    }
}

/// Responses the framework makes itself (405 with its `Allow` header, for one) carry
/// no body of ours: give them the problem+json shape, keeping their headers.
fn framework_errors_as_problems(response: Response) -> Response {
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

#[cfg(test)]
mod tests {
    use super::*;
    use axum::body::{Body, to_bytes};
    use axum::http::Request;
    use tower::ServiceExt;

    /// No route of ours is known to panic, so one is made to, inside the real stack.
    #[tokio::test]
    async fn a_panicking_handler_answers_a_problem_500_through_the_whole_stack() {
        let routes = Router::new().route(
            "/boom",
            get(|| async {
                let empty: Vec<u8> = Vec::new();
                // An out-of-bounds index: the kind of bug the layer is for.
                std::hint::black_box(&empty)[7].to_string()
            }),
        );
        let config = Config::default();
        let cache = cache::CachePolicy::new(&openapi(), config.cache_max_age);
        let app = with_middleware(&config, Arc::new(cache), routes);
        let request = Request::get("/boom")
            .header(header::ORIGIN, "https://teaching.example")
            .body(Body::empty())
            .expect("a request");
        let response = app.oneshot(request).await.expect("an answer, not an error");
        assert_eq!(response.status(), StatusCode::INTERNAL_SERVER_ERROR);
        let headers = response.headers();
        assert_eq!(headers[header::CONTENT_TYPE], error::PROBLEM_JSON);
        assert_eq!(headers[header::ACCESS_CONTROL_ALLOW_ORIGIN], "*");
        assert_eq!(headers[header::X_CONTENT_TYPE_OPTIONS], "nosniff");
        let body = to_bytes(response.into_body(), 4096).await.expect("a body");
        let problem: serde_json::Value = serde_json::from_slice(&body).expect("JSON");
        assert_eq!(problem["status"], 500);
        assert_eq!(problem["type"], "/problems/internal");
        // The panic message is logged, not sent.
        assert!(
            !problem["detail"]
                .as_str()
                .unwrap_or("")
                .contains("index out of bounds")
        );
    }
}
