//! The HTTP application: [`app`] composes the endpoints, the middleware and the
//! OpenAPI document into one `Router` (tests call it too).
//!
//! * [`endpoints`] — one module per operation family, each exporting its own
//!   `router()`, collected here with its OpenAPI paths by `utoipa-axum`;
//! * [`middleware`] — the layers every response passes through, stacked here;
//! * [`contract`] — what the API promises: the parameter table, strict parsing behind
//!   typed extractors, the one error type, the JSON writer and the OpenAPI document.

pub mod contract;
pub mod endpoints;
pub mod exercise;
pub mod lti;
pub mod middleware;
pub mod models;

use axum::Router;
use axum::error_handling::HandleErrorLayer;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, Method, header};
use axum::routing::get;
use contract::params::BODY_LIMIT_BYTES;
use contract::{openapi as document, yaml};
use endpoints::{assets, batch, compare, docs, embed, field, figure, service, simulate};
use middleware::{answers, cache, compression, panic, problems, ratelimit, security};
use std::sync::Arc;
use std::time::Duration;
use tower::ServiceBuilder;
use tower::limit::GlobalConcurrencyLimitLayer;
use tower::load_shed::LoadShedLayer;
use tower::timeout::TimeoutLayer;
use tower_http::cors::{Any, CorsLayer};
use tower_http::set_header::SetResponseHeaderLayer;
use tower_http::trace::{DefaultOnFailure, TraceLayer};
use utoipa_axum::router::OpenApiRouter;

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
    /// How many PNG figures are rasterized at once; a PNG asked for past it is refused
    /// with 503 and `Retry-After`. See [`endpoints::figure`].
    pub png_renderers: usize,
    /// The exercises' receipt key and public address. See [`exercise`].
    pub exercise: exercise::Settings,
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
            png_renderers: endpoints::figure::default_renderers(),
            exercise: exercise::Settings {
                receipt_key: exercise::receipt::ReceiptKey::random(),
                public_url: None,
                lti: None,
            },
        }
    }
}

/// The API routes and their OpenAPI document, before middleware.
fn api() -> (Router, utoipa::openapi::OpenApi) {
    let models = models::MODELS
        .iter()
        .fold(OpenApiRouter::new(), |router, model| {
            router.merge((model.router)())
        });
    let (router, mut doc) = OpenApiRouter::with_openapi(document::base())
        .merge(models)
        .merge(batch::router())
        .merge(embed::router())
        .merge(simulate::router())
        .merge(field::router())
        .merge(compare::router())
        .merge(exercise::router())
        .merge(service::router())
        .split_for_parts();
    document::tag_models(&mut doc);
    document::document_service_responses(&mut doc);
    document::document_parameter_errors(&mut doc);
    exercise::document_examples(&mut doc);
    cache::document(&mut doc);
    (router, doc)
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

/// The whole application.
pub fn app(config: Config) -> Router {
    let (api, openapi) = api();
    let cache = Arc::new(cache::CachePolicy::new(&openapi, config.cache_max_age));
    let docs = docs::router(&openapi).layer(SetResponseHeaderLayer::overriding(
        header::CONTENT_SECURITY_POLICY,
        security::csp_header(security::docs_csp, &config.frame_ancestors),
    ));
    let routes = Router::new()
        .merge(
            api.layer(axum::Extension(figure::RenderPool::new(
                config.png_renderers,
            )))
            .layer(axum::Extension(config.exercise.clone())),
        )
        .merge(docs)
        .route("/", get(embed::page))
        .route("/index.html", get(embed::page))
        .route("/embed", get(embed::page))
        .route("/exercise/play", get(exercise::page_file))
        .route("/exercise/new", get(exercise::page_file))
        .merge(config.exercise.lti.clone().map_or_else(Router::new, |lti| {
            lti::router(lti::Tool {
                lti,
                settings: config.exercise.clone(),
                frame_ancestors: config.frame_ancestors.clone(),
            })
        }))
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
        .layer(axum::middleware::map_response(problems::shaped))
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
        .map_response(panic::into_axum_body)
        .layer(panic::layer())
        .service(routes);
    Router::new().fallback_service(stack)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::http::contract::error;
    use axum::body::{Body, to_bytes};
    use axum::http::{Request, StatusCode};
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
