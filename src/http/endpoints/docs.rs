//! The API documentation: the OpenAPI document at `/openapi.json`, the reference
//! rendered from it at `/docs/` ([`super::reference`]), and the interactive explorer,
//! Swagger UI, at `/docs/explorer/`, which reads the document written as OpenAPI 3.0
//! (`/docs/explorer/openapi.json`, [`super::explorer`]).
//!
//! Swagger UI's own files (scripts, stylesheet) are the ones `utoipa-swagger-ui`
//! vendors; the page that wraps them is ours (`static/docs/explorer/`): a viewport for phones,
//! the layout without the "explore" bar (its URL box is unlabelled and the spec is
//! fixed anyway), no deep links inside the operation buttons (a link in a button is a
//! control nested in a control), a stylesheet that gives the badges enough contrast,
//! and a name for the theme button. `tests/browser/axe.rs` holds the page to that.

use super::assets;
use crate::http::contract::error::{ApiError, ProblemKind};
use axum::Router;
use axum::extract::Path;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::get;
use bytes::Bytes;
use std::sync::Arc;

/// Where the reference, the explorer and Swagger UI's files are served.
pub const DOCS_PREFIX: &str = "/docs";
/// The OpenAPI document, as JSON.
pub const OPENAPI_JSON: &str = "/openapi.json";
/// The same document as OpenAPI 3.0, which the explorer reads ([`super::explorer`]).
pub const EXPLORER_OPENAPI_JSON: &str = "/docs/explorer/openapi.json";

/// `/openapi.json`, `/docs` (a redirect to `/docs/`) and everything under `/docs/`.
pub fn router(openapi: &utoipa::openapi::OpenApi) -> Router {
    // Serialized and rendered once: the document does not change while the server runs.
    let document = serde_json::to_value(openapi).map_err(|err| err.to_string());
    let json = |convert: fn(&serde_json::Value) -> serde_json::Value| {
        document
            .as_ref()
            .map_err(Clone::clone)
            .and_then(|document| serde_json::to_vec(&convert(document)).map_err(|e| e.to_string()))
            .map(Bytes::from)
    };
    let canonical = json(Clone::clone);
    let for_explorer = json(super::explorer::openapi_3_0);
    let reference = document
        .as_ref()
        .map(|document| Bytes::from(super::reference::render(document)))
        .map_err(Clone::clone);
    let config = Arc::new(utoipa_swagger_ui::Config::new([EXPLORER_OPENAPI_JSON]));
    Router::new()
        .route(OPENAPI_JSON, get(move || json_document(canonical.clone())))
        .route(
            EXPLORER_OPENAPI_JSON,
            get(move || json_document(for_explorer.clone())),
        )
        .route(
            DOCS_PREFIX,
            get(|| async { Redirect::permanent(&format!("{DOCS_PREFIX}/")) }),
        )
        .route(
            &format!("{DOCS_PREFIX}/"),
            get(move || {
                let reference = reference.clone();
                async move {
                    prepared(
                        reference,
                        "text/html; charset=utf-8",
                        "render the API reference",
                    )
                }
            }),
        )
        .route(
            &format!("{DOCS_PREFIX}/{{*file}}"),
            get(move |Path(file): Path<String>| docs_file(file, config.clone())),
        )
}

/// An OpenAPI document serialized at startup, or the error that prevented it.
async fn json_document(json: Result<Bytes, String>) -> Response {
    prepared(json, "application/json", "serialize the OpenAPI document")
}

/// A document made at startup, sent as `content_type`; or a 500 saying what could not
/// be made (`what`) and why.
fn prepared<T: IntoResponse, E: std::fmt::Display>(
    document: Result<T, E>,
    content_type: &'static str,
    what: &str,
) -> Response {
    match document {
        Ok(body) => (
            [(header::CONTENT_TYPE, HeaderValue::from_static(content_type))],
            body,
        )
            .into_response(),
        Err(err) => {
            ApiError::new(ProblemKind::Internal, format!("cannot {what}: {err}")).into_response()
        }
    }
}

/// A file of the docs: ours from `static/docs/` if there is one by that name (a folder's
/// `index.html` for a name ending in `/`, a redirect there for the folder's bare name),
/// else one of Swagger UI's.
async fn docs_file(file: String, config: Arc<utoipa_swagger_ui::Config<'static>>) -> Response {
    let file = file.as_str();
    let ours = if file.is_empty() || file.ends_with('/') {
        format!("docs/{file}index.html")
    } else {
        format!("docs/{file}")
    };
    if let Some(ours) = assets::embedded(&ours) {
        return ours;
    }
    if assets::embedded_file(&format!("docs/{file}/index.html")).is_some() {
        return Redirect::permanent(&format!("{DOCS_PREFIX}/{file}/")).into_response();
    }
    match utoipa_swagger_ui::serve(file, config) {
        Ok(Some(vendored)) => {
            let content_type = HeaderValue::from_str(&vendored.content_type)
                .unwrap_or(HeaderValue::from_static("application/octet-stream"));
            let mut response =
                ([(header::CONTENT_TYPE, content_type)], vendored.bytes).into_response();
            if vendored.gzpipped {
                response
                    .headers_mut()
                    .insert(header::CONTENT_ENCODING, HeaderValue::from_static("gzip"));
            }
            response
        }
        Ok(None) => ApiError::new(
            ProblemKind::NotFound,
            format!("no resource at {DOCS_PREFIX}/{file}"),
        )
        .into_response(),
        Err(err) => ApiError::new(
            ProblemKind::Internal,
            format!("cannot serve {DOCS_PREFIX}/{file}: {err}"),
        )
        .into_response(),
    }
}
