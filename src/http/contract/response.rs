//! Writing answers: the JSON response, and the macro that declares a request type's
//! OpenAPI parameters and body schema from its operation's specs.

use super::error::{ApiError, ProblemKind};
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

/// Declares a request type's OpenAPI parameters and body schema from its operation's
/// specs (see [`super::spec`]), so the document states what the parser enforces.
macro_rules! documented_by_spec {
    ($request:ty, $schema_name:expr) => {
        impl utoipa::IntoParams for $request {
            fn into_params(
                _: impl Fn() -> Option<utoipa::openapi::path::ParameterIn>,
            ) -> Vec<utoipa::openapi::path::Parameter> {
                <$request as $crate::http::contract::params::FromParams>::OPERATION.parameters()
            }
        }
        impl utoipa::PartialSchema for $request {
            fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
                <$request as $crate::http::contract::params::FromParams>::OPERATION.schema()
            }
        }
        impl utoipa::ToSchema for $request {
            fn name() -> std::borrow::Cow<'static, str> {
                std::borrow::Cow::Borrowed($schema_name)
            }
        }
    };
}
pub(crate) use documented_by_spec;

/// The wire bodies of `items`, in order (a solution's arcs, a switching curve's pieces).
pub fn bodies<'a, T: 'a, B: From<&'a T>>(items: &'a [T]) -> Vec<B> {
    items.iter().map(B::from).collect()
}

/// Serializes a body as JSON (into one buffer big enough for a solution).
pub fn json_response<T: Serialize>(body: &T) -> Response {
    let mut bytes = Vec::with_capacity(1024);
    json_bytes_response(serde_json::to_writer(&mut bytes, body).map(|()| bytes))
}

pub fn json_bytes_response(bytes: serde_json::Result<Vec<u8>>) -> Response {
    match bytes {
        Ok(bytes) => (
            [(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            )],
            bytes,
        )
            .into_response(),
        Err(err) => ApiError::new(ProblemKind::Internal, err.to_string()).into_response(),
    }
}
