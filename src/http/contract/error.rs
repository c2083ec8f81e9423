//! The API's one error type, rendered as RFC 9457 `application/problem+json`.
//!
//! Every error a client can cause becomes an [`ApiError`] with a stable `type`, a short
//! `title`, the HTTP `status`, and a `detail` that names the parameter and what is
//! allowed. Internal failures are logged and answered with a generic 500 that reveals
//! nothing.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use utoipa::ToSchema;

/// The media type of every error body.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// What went wrong, as a class: each has its own `type` URI and status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProblemKind {
    /// The query string or JSON body could not be read (malformed JSON, not an object).
    MalformedRequest,
    /// A parameter appears twice.
    DuplicateParameter,
    /// A parameter the operation does not know.
    UnknownParameter,
    /// A required parameter is absent.
    MissingParameter,
    /// A parameter of the wrong type (a string where a number is needed, say).
    InvalidType,
    /// A parameter outside its allowed range, or not finite.
    OutOfRange,
    /// The answer cannot be represented (it would overflow).
    Unrepresentable,
    /// The request body is not `application/json`.
    UnsupportedMediaType,
    /// The request body is larger than the limit.
    PayloadTooLarge,
    /// No such resource.
    NotFound,
    /// The resource exists but not with this method.
    MethodNotAllowed,
    /// This client address sent more requests than the configured rate allows.
    TooManyRequests,
    /// The server is at capacity or the request took too long.
    Unavailable,
    /// A valid request for something this server does not do (an oEmbed format).
    NotImplemented,
    /// A failure of ours.
    Internal,
}

impl ProblemKind {
    pub fn status(self) -> StatusCode {
        match self {
            ProblemKind::MalformedRequest
            | ProblemKind::DuplicateParameter
            | ProblemKind::UnknownParameter => StatusCode::BAD_REQUEST,
            ProblemKind::MissingParameter
            | ProblemKind::InvalidType
            | ProblemKind::OutOfRange
            | ProblemKind::Unrepresentable => StatusCode::UNPROCESSABLE_ENTITY,
            ProblemKind::UnsupportedMediaType => StatusCode::UNSUPPORTED_MEDIA_TYPE,
            ProblemKind::PayloadTooLarge => StatusCode::PAYLOAD_TOO_LARGE,
            ProblemKind::NotFound => StatusCode::NOT_FOUND,
            ProblemKind::MethodNotAllowed => StatusCode::METHOD_NOT_ALLOWED,
            ProblemKind::TooManyRequests => StatusCode::TOO_MANY_REQUESTS,
            ProblemKind::Unavailable => StatusCode::SERVICE_UNAVAILABLE,
            ProblemKind::NotImplemented => StatusCode::NOT_IMPLEMENTED,
            ProblemKind::Internal => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }

    /// The `type` URI: a path on this server, documented in the README.
    pub fn type_uri(self) -> &'static str {
        match self {
            ProblemKind::MalformedRequest => "/problems/malformed-request",
            ProblemKind::DuplicateParameter => "/problems/duplicate-parameter",
            ProblemKind::UnknownParameter => "/problems/unknown-parameter",
            ProblemKind::MissingParameter => "/problems/missing-parameter",
            ProblemKind::InvalidType => "/problems/invalid-type",
            ProblemKind::OutOfRange => "/problems/out-of-range",
            ProblemKind::Unrepresentable => "/problems/unrepresentable",
            ProblemKind::UnsupportedMediaType => "/problems/unsupported-media-type",
            ProblemKind::PayloadTooLarge => "/problems/payload-too-large",
            ProblemKind::NotFound => "/problems/not-found",
            ProblemKind::MethodNotAllowed => "/problems/method-not-allowed",
            ProblemKind::TooManyRequests => "/problems/too-many-requests",
            ProblemKind::Unavailable => "/problems/unavailable",
            ProblemKind::NotImplemented => "/problems/not-implemented",
            ProblemKind::Internal => "/problems/internal",
        }
    }

    pub fn title(self) -> &'static str {
        match self {
            ProblemKind::MalformedRequest => "Malformed request",
            ProblemKind::DuplicateParameter => "Duplicate parameter",
            ProblemKind::UnknownParameter => "Unknown parameter",
            ProblemKind::MissingParameter => "Missing parameter",
            ProblemKind::InvalidType => "Invalid parameter type",
            ProblemKind::OutOfRange => "Parameter out of range",
            ProblemKind::Unrepresentable => "Answer not representable",
            ProblemKind::UnsupportedMediaType => "Unsupported media type",
            ProblemKind::PayloadTooLarge => "Payload too large",
            ProblemKind::NotFound => "Not found",
            ProblemKind::MethodNotAllowed => "Method not allowed",
            ProblemKind::TooManyRequests => "Too many requests",
            ProblemKind::Unavailable => "Service unavailable",
            ProblemKind::NotImplemented => "Not implemented",
            ProblemKind::Internal => "Internal error",
        }
    }
}

/// An error answered to the client.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiError {
    pub kind: ProblemKind,
    pub detail: String,
    /// The parameter the error is about, when there is one.
    pub parameter: Option<String>,
}

impl ApiError {
    pub fn new(kind: ProblemKind, detail: impl Into<String>) -> ApiError {
        ApiError {
            kind,
            detail: detail.into(),
            parameter: None,
        }
    }

    /// An error about one named parameter.
    pub fn parameter(kind: ProblemKind, name: &str, detail: impl Into<String>) -> ApiError {
        ApiError {
            kind,
            detail: detail.into(),
            parameter: Some(name.to_owned()),
        }
    }

    pub fn status(&self) -> StatusCode {
        self.kind.status()
    }

    /// The same error about a parameter of item `index` of the list `list`: named
    /// `list[index].name`, its detail said of that item.
    pub fn inside(mut self, list: &str, index: usize) -> ApiError {
        let name = self.parameter.take().unwrap_or_default();
        let parameter = format!("{list}[{index}].{name}");
        self.detail = format!("{parameter}: {}", self.detail);
        self.parameter = Some(parameter);
        self
    }

    /// The RFC 9457 body.
    pub fn body(&self) -> ProblemBody<'_> {
        ProblemBody {
            r#type: self.kind.type_uri(),
            title: self.kind.title(),
            status: self.status().as_u16(),
            detail: &self.detail,
            parameter: self.parameter.as_deref(),
        }
    }
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.kind.title(), self.detail)
    }
}

impl std::error::Error for ApiError {}

/// An RFC 9457 problem details object.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Problem)]
pub struct ProblemBody<'a> {
    /// A URI reference that identifies the problem class, e.g. `/problems/out-of-range`.
    #[schema(example = "/problems/out-of-range")]
    pub r#type: &'a str,
    /// A short summary of the problem class.
    #[schema(example = "Parameter out of range")]
    pub title: &'a str,
    /// The HTTP status code.
    #[schema(example = 422)]
    pub status: u16,
    /// What is wrong in this request: the parameter and what is allowed.
    #[schema(example = "u_max must be a number from 1e-12 to 1e12 (got 0)")]
    pub detail: &'a str,
    /// The name of the offending parameter, when the problem is about one.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(example = "u_max")]
    pub parameter: Option<&'a str>,
}

/// Renders a problem body; also used by middleware that turns framework responses
/// (405, timeouts, load shedding) into problem+json.
pub fn problem_response(error: &ApiError) -> Response {
    let body = match serde_json::to_vec(&error.body()) {
        Ok(body) => body,
        Err(err) => {
            tracing::error!(%err, "could not serialize a problem body");
            br#"{"type":"/problems/internal","title":"Internal error","status":500,"detail":"internal error"}"#.to_vec()
        }
    };
    let mut response = (error.status(), body).into_response();
    response
        .headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
    response
}

/// A refusal to retry later (429, 503): the problem body and `Retry-After: seconds`.
pub fn retry_later(error: &ApiError, seconds: u64) -> Response {
    let mut response = problem_response(error);
    response
        .headers_mut()
        .insert(header::RETRY_AFTER, HeaderValue::from(seconds));
    response
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if self.kind == ProblemKind::Internal {
            tracing::error!(detail = %self.detail, "internal error");
            return problem_response(&ApiError::new(
                ProblemKind::Internal,
                "the server failed to answer this request; it has been logged",
            ));
        }
        problem_response(&self)
    }
}
