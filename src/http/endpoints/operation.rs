//! The one pattern of an operation that takes its parameters both ways, written once by
//! [`get_and_post!`]: the GET handler reads them from the query string, the POST handler
//! from one JSON object, both answer alike, and both are documented in OpenAPI with the
//! same responses. The errors every parameter parser shares (400, 413, 415 and the 422
//! of a bad value) are documented once for every operation
//! ([`crate::http::contract::openapi::document_parameter_errors`]); an operation lists
//! only its own.

/// What a POST form says by default after its summary.
macro_rules! post_description {
    () => {
        "Same parameters and rules as the GET form, as one JSON object."
    };
    ($description:literal) => {
        $description
    };
}
pub(crate) use post_description;

/// One operation's GET and POST handlers (module documentation). The doc comment is the
/// GET form's summary and description; the POST form has its own summary and, where it
/// says more than [`post_description!`]'s default, its own description. `ok` is the 200
/// response; `rejects` the 422 an operation documents for its own reasons and `busy`
/// its 503, each a problem+json body. `answer` maps the request, by the name given, to
/// the response.
macro_rules! get_and_post {
    (
        $(#[$doc:meta])*
        handlers: $get:ident, $post:ident = $post_summary:literal $(, $post_description:literal)?,
        path: $path:expr,
        tag: $tag:literal,
        request: $request:ty,
        ok: $ok:tt,
        $(rejects: $rejects:expr,)?
        $(busy: $busy:expr,)?
        answer: |$req:ident| $answer:expr $(,)?
    ) => {
        $crate::http::endpoints::operation::get_and_post! {
            $(#[$doc])*
            handlers: $get, $post = $post_summary $(, $post_description)?,
            path: $path,
            tag: $tag,
            request: $request,
            post_request: $request,
            ok: $ok,
            $(rejects: $rejects,)?
            $(busy: $busy,)?
            answer: |$req| $answer,
        }
    };
    // A POST form whose body is shaped unlike the query string (the many axes' array of
    // objects) has a request type of its own.
    (
        $(#[$doc:meta])*
        handlers: $get:ident, $post:ident = $post_summary:literal $(, $post_description:literal)?,
        path: $path:expr,
        tag: $tag:literal,
        request: $request:ty,
        post_request: $post_request:ty,
        ok: $ok:tt,
        $(rejects: $rejects:expr,)?
        $(busy: $busy:expr,)?
        answer: |$req:ident| $answer:expr $(,)?
    ) => {
        $crate::http::endpoints::operation::get_and_post! {
            @responses [
                $ok
                $(, (status = 422, description = $rejects, body = $crate::http::contract::error::ProblemBody, content_type = "application/problem+json"))?
                $(, (status = 503, description = $busy, body = $crate::http::contract::error::ProblemBody, content_type = "application/problem+json"))?
            ]
            $(#[$doc])*
            handlers: $get, $post = $post_summary $(, $post_description)?,
            path: $path,
            tag: $tag,
            request: $request,
            post_request: $post_request,
            answer: |$req| $answer,
        }
    };
    (
        @responses [$($response:tt),+]
        $(#[$doc:meta])*
        handlers: $get:ident, $post:ident = $post_summary:literal $(, $post_description:literal)?,
        path: $path:expr,
        tag: $tag:literal,
        request: $request:ty,
        post_request: $post_request:ty,
        answer: |$req:ident| $answer:expr,
    ) => {
        $(#[$doc])*
        #[utoipa::path(get, path = $path, tag = $tag, params($request), responses($($response),+))]
        pub async fn $get(
            $crate::http::contract::params::FromQuery($req): $crate::http::contract::params::FromQuery<$request>,
        ) -> Result<axum::response::Response, $crate::http::contract::error::ApiError> {
            $answer
        }

        #[doc = $post_summary]
        #[utoipa::path(
            post,
            path = $path,
            tag = $tag,
            summary = $post_summary,
            description = $crate::http::endpoints::operation::post_description!($($post_description)?),
            request_body(content = $post_request, content_type = "application/json"),
            responses($($response),+)
        )]
        pub async fn $post(
            $crate::http::contract::params::FromJson($req): $crate::http::contract::params::FromJson<$post_request>,
        ) -> Result<axum::response::Response, $crate::http::contract::error::ApiError> {
            $answer
        }
    };
}
pub(crate) use get_and_post;
