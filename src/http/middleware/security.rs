//! What keeps one client from spoiling the service for the others, and the page from
//! being turned against its visitors.
//!
//! * Load: a global cap on requests handled at once; beyond it a request is refused at
//!   once with 503 and `Retry-After` (load shedding) rather than queued without bound.
//!   Every request, body upload included, has a deadline; past it, 503.
//! * Response headers: a Content-Security-Policy that allows only this origin's own
//!   scripts, styles and connections (no inline code, no `eval`), `nosniff`, and a
//!   referrer policy. Who may frame the page is configurable (`frame-ancestors`); the
//!   default `*` lets any teaching site embed it, which is safe because the page
//!   carries no credentials and performs no action on anyone's behalf.

use crate::http::contract::error::{self, ApiError, ProblemKind};
use axum::BoxError;
use axum::http::HeaderValue;
use axum::response::{IntoResponse, Response};
use std::time::Duration;

/// Seconds a refused client is asked to wait before trying again.
pub const RETRY_AFTER_SECONDS: u64 = 1;

/// The page's policy: nothing but this origin's own files (and `data:` images, which
/// the stylesheet may use for small icons).
pub fn page_csp(frame_ancestors: &str) -> String {
    format!(
        "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; \
         connect-src 'self'; font-src 'self'; object-src 'none'; base-uri 'none'; \
         form-action 'self'; frame-ancestors {frame_ancestors}"
    )
}

/// The SHA-256 of the one inline style the vendored Swagger UI (5.32.6, pinned by
/// `utoipa-swagger-ui` in `Cargo.lock`) applies at start-up. A newer Swagger UI may
/// apply another: the browser then blocks it and logs the new hash to the console.
const SWAGGER_UI_INLINE_STYLE: &str = "'sha256-RL3ie0nH+Lzz2YNqQN83mnU0J1ot4QL7b99vMdIX99w='";

/// The Swagger UI at `/docs`: the page's policy, plus its one inline style allowed
/// by hash (still no `unsafe-inline`, and scripts only from this origin).
pub fn docs_csp(frame_ancestors: &str) -> String {
    page_csp(frame_ancestors).replace(
        "style-src 'self';",
        &format!("style-src 'self' {SWAGGER_UI_INLINE_STYLE};"),
    )
}

/// Checks a `frame-ancestors` source list: `'none'`, `*`, or space-separated sources
/// such as `'self' https://school.example`. Only the characters a CSP source may hold
/// are allowed, so the value cannot end the directive and inject another.
pub fn check_frame_ancestors(sources: &str) -> Result<(), String> {
    let sources = sources.trim();
    if sources.is_empty() {
        return Err("frame-ancestors needs at least one source, or 'none'".to_owned());
    }
    let allowed = |c: char| c.is_ascii_alphanumeric() || " '*:/.-_+%[]".contains(c);
    match sources.chars().find(|c| !allowed(*c)) {
        Some(c) => Err(format!(
            "frame-ancestors may hold only CSP sources such as 'self', * or https://host (got {c:?} in {sources:?})"
        )),
        None => Ok(()),
    }
}

/// A header value for a policy, or the most restrictive framing policy if the
/// configured sources cannot be a header (they are checked at startup, so this is a
/// last line of defence).
pub fn csp_header(policy: impl Fn(&str) -> String, frame_ancestors: &str) -> HeaderValue {
    match check_frame_ancestors(frame_ancestors)
        .map_err(|err| err.to_string())
        .and_then(|()| {
            HeaderValue::from_str(&policy(frame_ancestors.trim())).map_err(|err| err.to_string())
        }) {
        Ok(value) => value,
        Err(err) => {
            tracing::error!(%err, "invalid frame-ancestors; the page may not be framed");
            HeaderValue::from_str(&policy("'none'"))
                .unwrap_or(HeaderValue::from_static("frame-ancestors 'none'"))
        }
    }
}

/// Answers a request the load layers refused: over capacity (shed) or over time.
pub async fn refused(err: BoxError, request_timeout: Duration) -> Response {
    let detail = if err.is::<tower::load_shed::error::Overloaded>() {
        tracing::debug!("over capacity, request shed");
        "the server is at capacity; retry after the time in the Retry-After header".to_owned()
    } else if err.is::<tower::timeout::error::Elapsed>() {
        tracing::debug!("request timed out");
        format!(
            "the request was not completed within {} s",
            request_timeout.as_secs_f64()
        )
    } else {
        return ApiError::new(ProblemKind::Internal, err.to_string()).into_response();
    };
    error::retry_later(
        &ApiError::new(ProblemKind::Unavailable, detail),
        RETRY_AFTER_SECONDS,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_page_policy_allows_no_inline_code() {
        let policy = page_csp("*");
        assert!(!policy.contains("unsafe-inline") && !policy.contains("unsafe-eval"));
        assert!(policy.contains("script-src 'self'"));
        assert!(policy.ends_with("frame-ancestors *"));
    }

    #[test]
    fn frame_ancestors_cannot_inject_a_directive() {
        assert!(check_frame_ancestors("'self' https://school.example:8443").is_ok());
        assert!(check_frame_ancestors("'none'").is_ok());
        assert!(check_frame_ancestors("*; script-src *").is_err());
        assert!(check_frame_ancestors("https://a.example,https://b.example").is_err());
        assert!(check_frame_ancestors("  ").is_err());
        let value = csp_header(page_csp, "*; script-src *");
        assert!(
            value
                .to_str()
                .unwrap_or("")
                .ends_with("frame-ancestors 'none'")
        );
    }
}
