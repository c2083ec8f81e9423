//! Problem shaping: the answers the framework makes itself get the problem+json shape.

use crate::http::contract::error::{self, ApiError, ProblemKind};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::Response;

/// For `axum::middleware::map_response`: every answer of the inner service gets
/// [`framework_errors_as_problems`]'s shape.
///
/// axum's own `map_response` as it is: on `bench/load.sh` its cost is within the noise
/// (bench/README.md, "2026-12-18: the standard layers").
pub(crate) async fn shaped(response: Response) -> Response {
    framework_errors_as_problems(response)
}

/// Responses the framework makes itself (405 with its `Allow` header, for one) carry
/// no body of ours: give them the problem+json shape, keeping their headers. Ours are
/// problem+json already, or an HTML page a browser shows (a refused LTI launch).
fn framework_errors_as_problems(response: Response) -> Response {
    let status = response.status();
    let ours = response
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|value| value.to_str().ok())
        .is_some_and(|value| value == error::PROBLEM_JSON || value.starts_with("text/html"));
    if !(status.is_client_error() || status.is_server_error()) || ours {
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
