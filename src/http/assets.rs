//! The static page, embedded in the binary at build time (so it runs from any directory).

use super::error::{ApiError, ProblemKind};
use axum::http::{HeaderMap, HeaderValue, StatusCode, Uri, header};
use axum::response::{IntoResponse, Response};
use rust_embed::Embed;

#[derive(Embed)]
#[folder = "static/"]
struct Assets;

/// Serves `static/` at `/`, with `index.html` for directories, a strong ETag from the
/// file's SHA-256, and `Cache-Control: no-cache` so browsers revalidate (a 304 is cheap).
pub async fn static_file(uri: Uri, headers: HeaderMap) -> Response {
    let path = uri.path().trim_start_matches('/');
    let path = if path.is_empty() || path.ends_with('/') {
        format!("{path}index.html")
    } else {
        path.to_owned()
    };
    let Some(file) = Assets::get(&path) else {
        return ApiError::new(
            ProblemKind::NotFound,
            format!("no resource at {}", uri.path()),
        )
        .into_response();
    };
    let etag = format!(
        "\"{}\"",
        file.metadata
            .sha256_hash()
            .iter()
            .map(|byte| format!("{byte:02x}"))
            .collect::<String>()
    );
    let etag = HeaderValue::from_str(&etag).unwrap_or(HeaderValue::from_static("\"0\""));
    let cache = HeaderValue::from_static("no-cache");
    let matches = headers
        .get(header::IF_NONE_MATCH)
        .and_then(|value| value.to_str().ok())
        .is_some_and(|value| {
            value
                .split(',')
                .any(|tag| tag.trim() == etag.to_str().unwrap_or("") || tag.trim() == "*")
        });
    if matches {
        return (
            StatusCode::NOT_MODIFIED,
            [(header::ETAG, etag), (header::CACHE_CONTROL, cache)],
        )
            .into_response();
    }
    let mime = HeaderValue::from_str(file.metadata.mimetype())
        .unwrap_or(HeaderValue::from_static("application/octet-stream"));
    (
        [
            (header::CONTENT_TYPE, mime),
            (header::ETAG, etag),
            (header::CACHE_CONTROL, cache),
        ],
        file.data,
    )
        .into_response()
}

/// `/js/spec.js`: the parameter table as an ES module ([`super::spec::page_module`]),
/// built once, with an ETag of its content and the same revalidation as the files.
pub async fn spec_module(headers: HeaderMap) -> Response {
    use std::hash::{Hash, Hasher};
    use std::sync::LazyLock;
    static MODULE: LazyLock<(String, String)> = LazyLock::new(|| {
        let text = super::spec::page_module();
        let mut hasher = std::collections::hash_map::DefaultHasher::new();
        text.hash(&mut hasher);
        let etag = format!(
            "\"spec-{:016x}-{}\"",
            hasher.finish(),
            env!("CARGO_PKG_VERSION")
        );
        (text, etag)
    });
    let (text, etag) = &*MODULE;
    let etag = HeaderValue::from_str(etag).unwrap_or(HeaderValue::from_static("\"0\""));
    let cache = HeaderValue::from_static("no-cache");
    let matches = headers
        .get(header::IF_NONE_MATCH)
        .and_then(|value| value.to_str().ok())
        .is_some_and(|value| value.split(',').any(|tag| tag.trim() == etag));
    if matches {
        return (
            StatusCode::NOT_MODIFIED,
            [(header::ETAG, etag), (header::CACHE_CONTROL, cache)],
        )
            .into_response();
    }
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/javascript; charset=utf-8"),
            ),
            (header::ETAG, etag),
            (header::CACHE_CONTROL, cache),
        ],
        text.clone(),
    )
        .into_response()
}

/// Names of all embedded files (for tests and the page-weight check).
pub fn file_names() -> impl Iterator<Item = String> {
    Assets::iter().map(|name| name.into_owned())
}
