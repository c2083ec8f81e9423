//! Problem shaping: the answers the framework makes itself get the problem+json shape.

use crate::http::contract::error::{self, ApiError, ProblemKind};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::Response;

/// Gives every answer of the inner service [`framework_errors_as_problems`]'s shape (a
/// plain map of the answer, without the boxing of `axum::middleware::map_response`).
#[derive(Debug, Clone, Copy)]
pub struct ProblemShapeLayer;

#[derive(Debug, Clone)]
pub struct ProblemShape<S>(S);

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
