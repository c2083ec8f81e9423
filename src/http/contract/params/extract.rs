//! The typed extractors: a request type read from a `GET` query string
//! ([`FromQuery`]) or a `POST` JSON body ([`FromJson`]), rejected with the API's
//! problem+json error; and the body limit they read with.

use super::parse::Params;
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::spec::Operation;
use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::StatusCode;
use axum::http::request::Parts;

/// Largest accepted request body (the batch route has its own).
pub const BODY_LIMIT_BYTES: usize = 16 * 1024;

/// A request type read from the parameters of one operation, with the strict rules
/// above. [`FromQuery`] and [`FromJson`] extract it from a `GET` query string or a
/// `POST` JSON body, rejecting with the API's problem+json error.
pub trait FromParams: Sized {
    /// The operation whose parameters these are.
    const OPERATION: &'static Operation;
    /// Reads every parameter (each at most once) and builds the request.
    fn from_params(params: &mut Params) -> Result<Self, ApiError>;
}

/// A request read from a `GET` query string.
#[derive(Debug)]
pub struct FromQuery<T>(pub T);

impl<S: Send + Sync, T: FromParams> FromRequestParts<S> for FromQuery<T> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        let mut params = Params::from_query(parts.uri.query(), T::OPERATION)?;
        T::from_params(&mut params).map(FromQuery)
    }
}

/// A request read from a `POST` JSON body (a query string is refused: a POST takes its
/// parameters in the body).
#[derive(Debug)]
pub struct FromJson<T>(pub T);

impl<S: Send + Sync, T: FromParams> FromRequest<S> for FromJson<T> {
    type Rejection = ApiError;

    async fn from_request(request: Request, state: &S) -> Result<Self, ApiError> {
        let params = json_body_params(request, state, T::OPERATION).await?;
        let mut params = params;
        T::from_params(&mut params).map(FromJson)
    }
}

/// The parameters of a `POST` body, for `operation`; the body limit's 413 and the
/// framework's body errors become problem+json.
pub async fn json_body_params<S: Send + Sync>(
    request: Request,
    state: &S,
    operation: &Operation,
) -> Result<Params, ApiError> {
    refuse_query(&request)?;
    let headers = request.headers().clone();
    let body = body_bytes(request, state, BODY_LIMIT_BYTES).await?;
    Params::from_json_body(&headers, &body, operation)
}

/// A POST takes its parameters in the body: a query string is an unknown parameter.
pub fn refuse_query(request: &Request) -> Result<(), ApiError> {
    if let Some(name) = request
        .uri()
        .query()
        .and_then(|query| form_urlencoded::parse(query.as_bytes()).next())
        .map(|(name, _)| name.into_owned())
    {
        return Err(ApiError::parameter(
            ProblemKind::UnknownParameter,
            &name,
            format!(
                "a POST takes its parameters in the JSON body, not the query string (got {name} in the query)"
            ),
        ));
    }
    Ok(())
}

/// A request's body, whose route allows at most `limit` bytes; the body limit's 413 and
/// the framework's body errors become problem+json.
pub async fn body_bytes<S: Send + Sync>(
    request: Request,
    state: &S,
    limit: usize,
) -> Result<Bytes, ApiError> {
    Bytes::from_request(request, state)
        .await
        .map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::new(
                    ProblemKind::PayloadTooLarge,
                    format!("the request body is larger than {limit} bytes"),
                )
            } else {
                ApiError::new(
                    ProblemKind::MalformedRequest,
                    format!("the request body could not be read: {rejection}"),
                )
            }
        })
}
