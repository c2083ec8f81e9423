//! The platform's postMessage storage (LTI Client Side postMessage Storage), for browsers
//! that block the tool's cookie in the platform's frame.

use super::Tool;
use super::config::origin_of;
use super::launch::{COOKIE, cookie_nonces, field};
use crate::http::endpoints::embed::escape_attribute;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};

/// The platform's postMessage storage (LTI Client Side postMessage Storage): a page whose
/// script (`/lti/storage.js`) puts the nonce there at login, or gets it back at a launch
/// that came without the cookie, then goes on.
pub(super) struct Storage<'a> {
    /// The frame that holds the storage: `_parent`, or a frame's name.
    pub(super) target: &'a str,
    /// The platform's origin, the only one the messages go to and come from.
    pub(super) origin: &'a str,
    pub(super) key: &'a str,
}

impl Storage<'_> {
    fn page(&self, data: &str, form: &str) -> Response {
        let body = format!(
            "<!doctype html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>Opening the activity · bangbang</title></head>\n\
             <body data-target=\"{}\" data-origin=\"{}\" data-key=\"{}\" {data}><p>Opening the activity…</p>{form}\
             <script src=\"/lti/storage.js\"></script></body>\n</html>\n",
            escape_attribute(self.target),
            escape_attribute(self.origin),
            escape_attribute(self.key),
        );
        (
            [
                (
                    header::CONTENT_TYPE,
                    HeaderValue::from_static("text/html; charset=utf-8"),
                ),
                (header::CACHE_CONTROL, HeaderValue::from_static("no-store")),
            ],
            body,
        )
            .into_response()
    }

    /// Stores the nonce, then goes to the platform's authorization endpoint.
    pub(super) fn put(&self, nonce: &str, next: &str) -> Response {
        let data = format!(
            "data-storage=\"put\" data-value=\"{}\" data-next=\"{}\"",
            escape_attribute(nonce),
            escape_attribute(next)
        );
        self.page(&data, "")
    }

    /// Gets the nonce back, then posts the launch again with it.
    fn get(&self, form: &[(String, String)]) -> Response {
        let fields: String = form
            .iter()
            .filter(|(name, _)| name == "id_token" || name == "state")
            .map(|(name, value)| {
                format!(
                    "<input type=\"hidden\" name=\"{}\" value=\"{}\">",
                    escape_attribute(name),
                    escape_attribute(value)
                )
            })
            .collect();
        let form = format!(
            "<form method=\"post\" action=\"/lti/launch\" hidden>{fields}\
             <input type=\"hidden\" name=\"lti_storage_nonce\"><input type=\"hidden\" name=\"lti_storage_tried\" value=\"1\"></form>"
        );
        self.page("data-storage=\"get\"", &form)
    }
}

/// A launch without the login's cookie whose state names the platform's storage: the
/// page that fetches the nonce from there first (once).
pub(super) fn storage_step(
    tool: &Tool,
    headers: &HeaderMap,
    form: &[(String, String)],
) -> Option<Response> {
    let state = tool
        .settings
        .receipt_key
        .verify("lti-state", field(form, "state")?)?;
    let target = state["storage"].as_str()?;
    if !cookie_nonces(headers).is_empty() || field(form, "lti_storage_tried").is_some() {
        return None;
    }
    let issuer = state["platform"].as_str().unwrap_or_default();
    let platform = tool
        .lti
        .config
        .platform(issuer, state["client_id"].as_str())?;
    let nonce = state["nonce"].as_str().unwrap_or_default();
    let storage = Storage {
        target,
        origin: &origin_of(&platform.auth_login_url).unwrap_or_default(),
        key: &format!("{COOKIE}{}", nonce.get(..16).unwrap_or_default()),
    };
    Some(storage.get(form))
}
