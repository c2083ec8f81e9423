//! "Add to course" (the deep-linking response), the tool's key set and the values a
//! platform admin enters.

use super::config::origin_of;
use super::launch::{LTI, field, form_of, refused};
use super::{Tool, random_id};
use crate::http::endpoints::embed::escape_attribute;
use crate::http::exercise::definition::Definition;
use axum::body::Bytes;
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, Uri, header};
use axum::response::{IntoResponse, Response};
use jsonwebtoken::{Algorithm, Header};
use serde_json::json;

/// "Add to course": an auto-submitting form that posts the signed deep-linking response
/// to the platform.
pub async fn deep_link(
    State(tool): State<Tool>,
    uri: Uri,
    headers: HeaderMap,
    body: Bytes,
) -> Response {
    let form = match form_of(&body) {
        Ok(form) => form,
        Err(refusal) => return refusal,
    };
    let Some(session) = field(&form, "session")
        .and_then(|token| tool.settings.receipt_key.verify("lti-deep-link", token))
    else {
        return refused("the deep-linking session is not this tool's, or it has expired");
    };
    let Some(code) = field(&form, "code") else {
        return refused("no exercise was chosen (code)");
    };
    let definition = match Definition::decode(code, "code") {
        Ok(definition) => definition,
        Err(err) => return refused(&err.detail),
    };
    let (issuer, client_id) = (
        session["platform"].as_str().unwrap_or_default(),
        session["client_id"].as_str().unwrap_or_default(),
    );
    let Some(platform) = tool.lti.config.platform(issuer, Some(client_id)) else {
        return refused("the platform of the session is no longer registered");
    };
    let return_url = session["return_url"].as_str().unwrap_or_default();
    if !platform.owns(return_url) {
        return refused("the deep-linking return URL is not on the platform's registered origins");
    }
    let now = jsonwebtoken::get_current_timestamp();
    let mut claims = json!({
        "iss": platform.client_id,
        "aud": platform.issuer,
        "iat": now,
        "exp": now + 600,
        "nonce": random_id(),
        format!("{LTI}message_type"): "LtiDeepLinkingResponse",
        format!("{LTI}version"): "1.3.0",
        format!("{LTI}deployment_id"): session["deployment"],
        "https://purl.imsglobal.org/spec/lti-dl/claim/content_items": [{
            "type": "ltiResourceLink",
            "title": definition.title,
            "url": format!("{}/lti/launch", tool.origin(&uri, &headers)),
            "custom": {"exercise": code},
            "lineItem": {"scoreMaximum": definition.ask.len(), "label": definition.title},
        }],
    });
    if let Some(data) = session.get("data").filter(|data| !data.is_null()) {
        claims["https://purl.imsglobal.org/spec/lti-dl/claim/data"] = data.clone();
    }
    let mut header = Header::new(Algorithm::RS256);
    header.kid = Some(tool.lti.config.tool.key_id.clone());
    let Ok(jwt) = jsonwebtoken::encode(&header, &claims, &tool.lti.config.tool.encoding) else {
        return refused("the deep-linking response could not be signed");
    };
    let action = escape_attribute(return_url);
    let body = format!(
        "<!doctype html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>Adding to the course · bangbang</title></head>\n\
         <body><form id=\"deep-link\" method=\"post\" action=\"{action}\"><input type=\"hidden\" name=\"JWT\" value=\"{}\">\
         <p>Adding “{}” to the course…</p><button type=\"submit\">Continue</button></form>\
         <script src=\"/lti/submit.js\"></script></body>\n</html>\n",
        escape_attribute(&jwt),
        escape_attribute(&definition.title)
    );
    let csp = format!(
        "default-src 'self'; script-src 'self'; style-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self' {}; frame-ancestors {}",
        origin_of(return_url).unwrap_or_default(),
        tool.frame_ancestors
    );
    let mut response = (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/html; charset=utf-8"),
            ),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-store")),
        ],
        body,
    )
        .into_response();
    if let Ok(csp) = HeaderValue::from_str(&csp) {
        response
            .headers_mut()
            .insert(header::CONTENT_SECURITY_POLICY, csp);
    }
    response
}

/// The tool's public key set.
pub async fn jwks(State(tool): State<Tool>) -> Response {
    axum::Json(json!({"keys": [tool.lti.config.tool.jwk]})).into_response()
}

/// What a platform admin enters to register the tool.
pub async fn registration(State(tool): State<Tool>, uri: Uri, headers: HeaderMap) -> Response {
    let origin = tool.origin(&uri, &headers);
    axum::Json(json!({
        "title": "bangbang: time-optimal control exercises",
        "description": "Each student gets their own time-optimal control problem, checked exactly; the score goes to the gradebook.",
        "oidc_initiation_url": format!("{origin}/lti/login"),
        "target_link_uri": format!("{origin}/lti/launch"),
        "redirect_uris": [format!("{origin}/lti/launch")],
        "deep_linking_url": format!("{origin}/lti/launch"),
        "jwks_url": format!("{origin}/lti/jwks.json"),
        "public_jwk": tool.lti.config.tool.jwk,
        "scopes": [super::outbound::SCORE_SCOPE],
        "messages": ["LtiResourceLinkRequest", "LtiDeepLinkingRequest"],
        "custom_parameters": {"exercise": "the exercise code (POST /exercise), or leave it to deep linking"},
    }))
    .into_response()
}
