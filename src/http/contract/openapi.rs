//! The OpenAPI document's frame: its title, description and tags, and the answers
//! every operation may give besides its own. The operations themselves are collected
//! from the endpoints by [`crate::http::app`]'s composition.

use super::error;
use super::params::BODY_LIMIT_BYTES;
use utoipa::OpenApi;
use utoipa::openapi::tag::{Tag, TagBuilder};
use utoipa::openapi::{ContentBuilder, Ref, RefOr, Response, ResponseBuilder};

#[derive(OpenApi)]
#[openapi(
    info(
        title = "bangbang",
        description = "Exact time-optimal (bang-bang) control, as numbers and as figures: the double integrator ẍ = u with any target, asymmetric bounds and velocity limits; jerk-limited S-curves; the harmonic oscillator x'' + ω²x = u, which switches more the farther it starts from rest; and the swing-free crane, three switches and no sway left. Every answer is exact to floating-point accuracy.\n\nEvery operation takes its parameters either as a query string (GET) or as one JSON object (POST, application/json), with the same names and rules. Errors are RFC 9457 application/problem+json objects whose `detail` names the parameter and what is allowed.",
        license(name = "MIT OR Apache-2.0")
    ),
    tags(
        (name = "figures", description = "Every model's charts as SVG or PNG, at an address that names the problem"),
        (name = "simulation", description = "The real-world simulator: the ideal control against friction, delay, noise and a sampled controller"),
        (name = "embedding", description = "oEmbed, for sites that embed the page"),
        (name = "service", description = "Whether the server is up")
    )
)]
struct ApiDoc;

/// The models' tags ([`crate::http::models::MODELS`]), first and in the registry's
/// order, before the other tags.
pub fn tag_models(doc: &mut utoipa::openapi::OpenApi) {
    let mut tags: Vec<Tag> = crate::http::models::MODELS
        .iter()
        .map(|model| {
            TagBuilder::new()
                .name(model.tag)
                .description(Some(model.tag_description))
                .build()
        })
        .collect();
    tags.extend(doc.tags.take().unwrap_or_default());
    doc.tags = Some(tags);
}

/// The document before any operation is added.
pub fn base() -> utoipa::openapi::OpenApi {
    ApiDoc::openapi()
}

/// The answers the middleware may give on any operation: 503 when the server is at
/// capacity or a request runs out of time, and 429 when a rate limit is configured.
/// An operation that documents its own 503 keeps it.
pub fn document_service_responses(doc: &mut utoipa::openapi::OpenApi) {
    let problem = |description: &str| {
        problem_builder(description)
            .header(
                "Retry-After",
                utoipa::openapi::HeaderBuilder::new()
                    .schema(Some(
                        utoipa::openapi::ObjectBuilder::new()
                            .schema_type(utoipa::openapi::schema::Type::Integer)
                            .minimum(Some(1)),
                    ))
                    .description(Some("Seconds to wait before retrying"))
                    .build(),
            )
            .build()
    };
    for item in doc.paths.paths.values_mut() {
        for operation in [&mut item.get, &mut item.post].into_iter().flatten() {
            let responses = &mut operation.responses.responses;
            responses.entry("429".to_owned()).or_insert_with(|| {
                problem(
                    "Too many requests from this client address; only when the server runs \
                     with --rate-limit",
                )
                .into()
            });
            responses.entry("503".to_owned()).or_insert_with(|| {
                problem("The server is at capacity or the request took too long; retry later")
                    .into()
            });
        }
    }
}

/// The answers the strict parser gives on any operation that takes parameters, for
/// those that do not document their own: 400 for a malformed query or JSON body (or a
/// duplicate or unknown name), 413 and 415 for a body too large or of another type, and
/// 422 for a missing, mistyped or out-of-range value. An operation that can refuse a
/// value for another reason documents its own 422.
pub fn document_parameter_errors(doc: &mut utoipa::openapi::OpenApi) {
    let out_of_range = "Missing, mistyped or out-of-range parameter";
    let too_large = format!("Body larger than {} KiB", BODY_LIMIT_BYTES / 1024);
    for item in doc.paths.paths.values_mut() {
        if let Some(operation) = &mut item.get
            && operation.parameters.as_ref().is_some_and(|p| !p.is_empty())
        {
            undocumented(
                &mut operation.responses.responses,
                [
                    ("400", "Malformed query, duplicate or unknown parameter"),
                    ("422", out_of_range),
                ],
            );
        }
        if let Some(operation) = &mut item.post
            && operation.request_body.is_some()
        {
            undocumented(
                &mut operation.responses.responses,
                [
                    ("400", "Malformed JSON, duplicate or unknown parameter"),
                    ("413", &too_large),
                    ("415", "Body not sent as application/json"),
                    ("422", out_of_range),
                ],
            );
        }
    }
}

/// Adds each `(status, description)` problem+json response an operation does not
/// document itself.
fn undocumented<const N: usize>(
    responses: &mut std::collections::BTreeMap<String, RefOr<Response>>,
    problems: [(&str, &str); N],
) {
    for (status, description) in problems {
        responses
            .entry(status.to_owned())
            .or_insert_with(|| problem_builder(description).build().into());
    }
}

/// A response of `description` whose body is a problem+json object.
fn problem_builder(description: &str) -> ResponseBuilder {
    ResponseBuilder::new().description(description).content(
        error::PROBLEM_JSON,
        ContentBuilder::new()
            .schema(Some(Ref::from_schema_name("Problem")))
            .build(),
    )
}
