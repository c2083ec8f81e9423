//! The LTI handlers: login initiation and the launch.

use super::config::{Platform, origin_of};
use super::storage::{Storage, storage_step};
use super::{SESSION_FOR, STATE_FOR, Tool, random_id};
use crate::http::endpoints::assets;
use crate::http::endpoints::embed::escape_attribute;
use crate::http::exercise::definition::Definition;
use axum::body::Bytes;
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, Uri, header};
use axum::response::{IntoResponse, Response};
use jsonwebtoken::errors::ErrorKind;
use jsonwebtoken::{Algorithm, Validation};
use serde_json::{Value, json};

pub(super) const LTI: &str = "https://purl.imsglobal.org/spec/lti/claim/";
const DEEP_LINKING_SETTINGS: &str =
    "https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings";
const AGS_ENDPOINT: &str = "https://purl.imsglobal.org/spec/lti-ags/claim/endpoint";
const INSTRUCTOR: &str = "http://purl.imsglobal.org/vocab/lis/v2/membership#Instructor";
/// The cookie that binds a state to the browser that logged in: its name ends with the
/// nonce's first 16 characters.
pub(super) const COOKIE: &str = "bangbang_lti_";
/// The longest form body read.
const FORM_LIMIT: usize = 64 * 1024;

/// A refused launch: a 401 page that says what, and nothing else happens.
pub(super) fn refused(reason: &str) -> Response {
    let body = format!(
        "<!doctype html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>Launch refused · bangbang</title>\
         <link rel=\"stylesheet\" href=\"/styles.css\"></head>\n<body><main class=\"refusal\"><h1>This launch was refused</h1>\
         <p>{}</p><p>Open the activity again from your course. If it keeps failing, show this message to your \
         course's administrator.</p></main></body>\n</html>\n",
        escape_attribute(reason)
    );
    (
        StatusCode::UNAUTHORIZED,
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("text/html; charset=utf-8"),
        )],
        body,
    )
        .into_response()
}

/// A form or query's fields.
fn fields(text: &str) -> Vec<(String, String)> {
    form_urlencoded::parse(text.as_bytes())
        .into_owned()
        .collect()
}

/// A posted form's fields, or the refusal of a form too large.
pub(super) fn form_of(body: &Bytes) -> Result<Vec<(String, String)>, Response> {
    if body.len() > FORM_LIMIT {
        return Err(refused("the form is too large"));
    }
    Ok(fields(&String::from_utf8_lossy(body)))
}

pub(super) fn field<'a>(fields: &'a [(String, String)], name: &str) -> Option<&'a str> {
    fields
        .iter()
        .find(|(key, _)| key == name)
        .map(|(_, value)| value.as_str())
        .filter(|value| !value.is_empty())
}

pub async fn login_get(State(tool): State<Tool>, uri: Uri, headers: HeaderMap) -> Response {
    let query = fields(uri.query().unwrap_or(""));
    login(&tool, &uri, &headers, &query)
}

pub async fn login_post(
    State(tool): State<Tool>,
    uri: Uri,
    headers: HeaderMap,
    body: Bytes,
) -> Response {
    match form_of(&body) {
        Ok(form) => login(&tool, &uri, &headers, &form),
        Err(refusal) => refusal,
    }
}

/// OIDC login initiation: a 302 to the platform's authorization endpoint, with a state
/// (signed, 10 minutes, holding the nonce) and a cookie binding it to this browser.
fn login(tool: &Tool, uri: &Uri, headers: &HeaderMap, fields: &[(String, String)]) -> Response {
    let Some(issuer) = field(fields, "iss") else {
        return refused("the login names no issuer (iss)");
    };
    let Some(platform) = tool.lti.config.platform(issuer, field(fields, "client_id")) else {
        return refused(&format!(
            "the platform {issuer} is not registered with this tool"
        ));
    };
    let (Some(login_hint), Some(_target)) = (
        field(fields, "login_hint"),
        field(fields, "target_link_uri"),
    ) else {
        return refused("the login needs login_hint and target_link_uri");
    };
    if let Some(deployment) = field(fields, "lti_deployment_id")
        && !platform.deployment_ids.iter().any(|id| id == deployment)
    {
        return refused(&format!(
            "the deployment {deployment} is not registered for {issuer}"
        ));
    }
    let nonce = random_id();
    let now = jsonwebtoken::get_current_timestamp();
    let state = tool.settings.receipt_key.sign(
        "lti-state",
        &json!({
            "nonce": nonce,
            "platform": platform.issuer,
            "client_id": platform.client_id,
            "storage": field(fields, "lti_storage_target"),
            "exp": now + STATE_FOR.as_secs(),
        }),
    );
    let mut redirect = form_urlencoded::Serializer::new(String::new());
    redirect
        .append_pair("scope", "openid")
        .append_pair("response_type", "id_token")
        .append_pair("response_mode", "form_post")
        .append_pair("prompt", "none")
        .append_pair("client_id", &platform.client_id)
        .append_pair(
            "redirect_uri",
            &format!("{}/lti/launch", tool.origin(uri, headers)),
        )
        .append_pair("login_hint", login_hint)
        .append_pair("state", &state)
        .append_pair("nonce", &nonce);
    if let Some(hint) = field(fields, "lti_message_hint") {
        redirect.append_pair("lti_message_hint", hint);
    }
    let separator = if platform.auth_login_url.contains('?') {
        '&'
    } else {
        '?'
    };
    let location = format!(
        "{}{separator}{}",
        platform.auth_login_url,
        redirect.finish()
    );
    let cookie = format!(
        "{COOKIE}{}={nonce}; Path=/lti; Max-Age={}; HttpOnly; Secure; SameSite=None",
        &nonce[..16],
        STATE_FOR.as_secs()
    );
    let Ok(cookie) = HeaderValue::from_str(&cookie) else {
        return refused("the login's cookie cannot be sent");
    };
    // Where the platform offers its postMessage storage (cookies in frames are often
    // blocked), the nonce is stored there too before going on.
    if let Some(target) = field(fields, "lti_storage_target") {
        let storage = Storage {
            target,
            origin: &origin_of(&platform.auth_login_url).unwrap_or_default(),
            key: &format!("{COOKIE}{}", &nonce[..16]),
        };
        let mut page = storage.put(&nonce, &location);
        page.headers_mut().insert(header::SET_COOKIE, cookie);
        return page;
    }
    let Ok(location) = HeaderValue::from_str(&location) else {
        return refused("the platform's authorization URL cannot be sent");
    };
    (
        StatusCode::FOUND,
        [(header::LOCATION, location), (header::SET_COOKIE, cookie)],
    )
        .into_response()
}

/// The nonces of this tool's cookies in the request.
pub(super) fn cookie_nonces(headers: &HeaderMap) -> Vec<String> {
    headers
        .get_all(header::COOKIE)
        .iter()
        .filter_map(|value| value.to_str().ok())
        .flat_map(|value| value.split(';'))
        .filter_map(|pair| pair.trim().split_once('='))
        .filter(|(name, _)| name.starts_with(COOKIE))
        .map(|(_, value)| value.to_owned())
        .collect()
}

/// Why a verified id_token's error refuses the launch, in words.
fn token_error(kind: &ErrorKind) -> String {
    match kind {
        ErrorKind::ExpiredSignature => "the id_token has expired".to_owned(),
        ErrorKind::InvalidAudience => "the id_token is not for this tool (aud)".to_owned(),
        ErrorKind::InvalidIssuer => "the id_token's issuer is not the platform's".to_owned(),
        ErrorKind::InvalidSignature => {
            "the id_token's signature does not verify against the platform's key".to_owned()
        }
        ErrorKind::ImmatureSignature => "the id_token is not valid yet".to_owned(),
        ErrorKind::MissingRequiredClaim(claim) => format!("the id_token has no {claim}"),
        other => format!("the id_token cannot be read ({other:?})"),
    }
}

/// The launch: the id_token checked (signature, iss, aud/azp, exp, iat, nonce once,
/// deployment, the LTI claims), then the exercise or the builder.
pub async fn launch(State(tool): State<Tool>, headers: HeaderMap, body: Bytes) -> Response {
    let form = match form_of(&body) {
        Ok(form) => form,
        Err(refusal) => return refusal,
    };
    if let Some(page) = storage_step(&tool, &headers, &form) {
        return page;
    }
    match verified_launch(&tool, &headers, &form).await {
        Ok((platform, claims)) => open(&tool, &platform, &claims),
        Err(reason) => refused(&reason),
    }
}

async fn verified_launch(
    tool: &Tool,
    headers: &HeaderMap,
    form: &[(String, String)],
) -> Result<(Platform, Value), String> {
    let state = field(form, "state").ok_or("the launch carries no state")?;
    let state = tool
        .settings
        .receipt_key
        .verify("lti-state", state)
        .ok_or("the state is not this tool's, or it has expired")?;
    let nonce = state["nonce"].as_str().unwrap_or_default().to_owned();
    let cookies = cookie_nonces(headers);
    if !cookies.is_empty() && !cookies.contains(&nonce) {
        return Err("the state belongs to another browser's login".to_owned());
    }
    if cookies.is_empty() && state["storage"].is_string() {
        match field(form, "lti_storage_nonce") {
            Some(stored) if stored == nonce => {}
            Some(_) => return Err("the platform's storage holds another login's state".to_owned()),
            None => {
                return Err(
                    "this browser holds neither the login's cookie nor the platform's stored state"
                        .to_owned(),
                );
            }
        }
    }
    let token = field(form, "id_token").ok_or("the launch carries no id_token")?;
    let header =
        jsonwebtoken::decode_header(token).map_err(|_| "the id_token is not a JWT".to_owned())?;
    if header.alg != Algorithm::RS256 {
        return Err("the id_token is not signed with RS256".to_owned());
    }
    let issuer = state["platform"].as_str().unwrap_or_default();
    let client_id = state["client_id"].as_str().unwrap_or_default();
    let platform = tool
        .lti
        .config
        .platform(issuer, Some(client_id))
        .ok_or("the platform of the state is no longer registered")?
        .clone();
    let key = tool
        .lti
        .outbound
        .platform_key(&platform, header.kid.as_deref())
        .await?;
    let mut validation = Validation::new(Algorithm::RS256);
    validation.set_issuer(&[&platform.issuer]);
    validation.set_audience(&[&platform.client_id]);
    validation.set_required_spec_claims(&["exp", "iat", "iss", "aud"]);
    validation.leeway = 60;
    let claims = jsonwebtoken::decode::<Value>(token, &key, &validation)
        .map_err(|err| token_error(err.kind()))?
        .claims;
    check_claims(tool, &platform, &claims, &nonce)?;
    Ok((platform, claims))
}

fn check_claims(
    tool: &Tool,
    platform: &Platform,
    claims: &Value,
    nonce: &str,
) -> Result<(), String> {
    let many_audiences = claims["aud"].as_array().is_some_and(|aud| aud.len() > 1);
    if (many_audiences || claims.get("azp").is_some())
        && claims["azp"] != platform.client_id.as_str()
    {
        return Err("the id_token's azp is not this tool's client_id".to_owned());
    }
    let now = jsonwebtoken::get_current_timestamp();
    if claims["iat"].as_u64().is_none_or(|iat| iat > now + 60) {
        return Err("the id_token's iat is in the future".to_owned());
    }
    if claims["nonce"] != nonce {
        return Err("the id_token's nonce is not the state's".to_owned());
    }
    if !tool.lti.first_use(nonce) {
        return Err("this launch was already used (a replayed nonce)".to_owned());
    }
    let deployment = claims[format!("{LTI}deployment_id")]
        .as_str()
        .unwrap_or_default();
    if !platform.deployment_ids.iter().any(|id| id == deployment) {
        return Err(format!(
            "the deployment {deployment:?} is not registered for {}",
            platform.issuer
        ));
    }
    if claims[format!("{LTI}version")] != "1.3.0" {
        return Err("the launch is not LTI 1.3.0".to_owned());
    }
    Ok(())
}

/// A page file with meta tags added to its head.
fn page_with(file: &str, metas: &[(&str, &str)]) -> Response {
    let Some(file) = assets::embedded_file(file) else {
        return refused("the page is not built in");
    };
    let text = String::from_utf8_lossy(&file.data);
    let tags: String = metas
        .iter()
        .map(|(name, content)| {
            format!(
                "<meta name=\"{name}\" content=\"{}\">\n",
                escape_attribute(content)
            )
        })
        .collect();
    let body = match text.find("</head>") {
        Some(at) => format!("{}{tags}{}", &text[..at], &text[at..]),
        None => text.into_owned(),
    };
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

/// The launched page: the exercise (a resource link) or the builder (deep linking).
fn open(tool: &Tool, platform: &Platform, claims: &Value) -> Response {
    let now = jsonwebtoken::get_current_timestamp();
    let deployment = claims[format!("{LTI}deployment_id")]
        .as_str()
        .unwrap_or_default();
    match claims[format!("{LTI}message_type")].as_str() {
        Some("LtiResourceLinkRequest") => resource_link(tool, platform, claims, now, deployment),
        Some("LtiDeepLinkingRequest") => {
            let settings = &claims[DEEP_LINKING_SETTINGS];
            let Some(return_url) = settings["deep_link_return_url"].as_str() else {
                return refused("the deep-linking launch has no deep_link_return_url");
            };
            let session = tool.settings.receipt_key.sign(
                "lti-deep-link",
                &json!({
                    "platform": platform.issuer,
                    "client_id": platform.client_id,
                    "deployment": deployment,
                    "return_url": return_url,
                    "data": settings.get("data"),
                    "exp": now + SESSION_FOR.as_secs(),
                }),
            );
            page_with(
                "exercise/new.html",
                &[
                    ("bangbang-session", &session),
                    ("bangbang-deep-link", "true"),
                ],
            )
        }
        _ => refused("the launch is neither a resource link nor a deep-linking request"),
    }
}

fn resource_link(
    tool: &Tool,
    platform: &Platform,
    claims: &Value,
    now: u64,
    deployment: &str,
) -> Response {
    let Some(sub) = claims["sub"].as_str().filter(|sub| !sub.is_empty()) else {
        return refused("the launch names no user (sub)");
    };
    let target = claims[format!("{LTI}target_link_uri")]
        .as_str()
        .unwrap_or_default();
    let from_target = fields(target.split_once('?').map_or("", |(_, query)| query))
        .into_iter()
        .find(|(name, _)| name == "e")
        .map(|(_, code)| code);
    let code = claims[format!("{LTI}custom")]["exercise"]
        .as_str()
        .map(str::to_owned)
        .or(from_target);
    let Some(code) = code else {
        return refused("the launch names no exercise (custom exercise, or e in the target link)");
    };
    if let Err(err) = Definition::decode(&code, "exercise") {
        return refused(&err.detail);
    }
    let endpoint = &claims[AGS_ENDPOINT];
    let may_score = endpoint["scope"].as_array().is_some_and(|scopes| {
        scopes
            .iter()
            .any(|scope| scope == super::outbound::SCORE_SCOPE)
    });
    let lineitem = endpoint["lineitem"].as_str().filter(|_| may_score);
    let roles = claims[format!("{LTI}roles")]
        .as_array()
        .cloned()
        .unwrap_or_default();
    let instructor = roles.iter().any(|role| role == INSTRUCTOR);
    let session = tool.settings.receipt_key.sign(
        "lti-session",
        &json!({
            "platform": platform.issuer,
            "client_id": platform.client_id,
            "deployment": deployment,
            "sub": sub,
            "code": code,
            "lineitem": lineitem,
            "instructor": instructor,
            "exp": now + SESSION_FOR.as_secs(),
        }),
    );
    let role = if instructor { "instructor" } else { "learner" };
    page_with(
        "exercise/play.html",
        &[("bangbang-session", &session), ("bangbang-role", role)],
    )
}
