//! LTI 1.3: a learning platform launches an exercise for each student, a teacher adds one
//! to a course by deep linking, and the score goes to the gradebook (Assignment and Grade
//! Services). No state is kept but a cache of used nonces: the registrations come from the
//! configuration file, and the state, the session and the deep-linking context are tokens
//! signed with the server's secret ([`crate::http::exercise::receipt`]).
//!
//! The flow: `/lti/login` (OIDC login initiation) → the platform's authorization endpoint →
//! `/lti/launch` (the `id_token` verified against the platform's key set) → the play page
//! or the builder, with a session token in `<meta name="bangbang-session">`.

pub mod config;
mod deep_link;
mod launch;
pub mod outbound;
mod storage;

use crate::http::exercise::Settings;
use axum::Router;
use axum::http::{HeaderMap, Uri};
use axum::routing::{get, post};
use config::LtiConfig;
use outbound::Outbound;
use std::sync::Arc;
use std::time::Duration;

/// How long a state (login to launch) lives.
pub const STATE_FOR: Duration = Duration::from_secs(600);
/// How long a session (a launch's problem and grade) lives.
pub const SESSION_FOR: Duration = Duration::from_secs(7200);

/// The LTI tool: its configuration, its outbound client, the nonces used.
pub struct Lti {
    pub config: LtiConfig,
    pub outbound: Outbound,
    /// Nonces already launched, kept for the state's lifetime: a replay is refused.
    used_nonces: moka::sync::Cache<String, ()>,
}

impl std::fmt::Debug for Lti {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Lti({} platforms)", self.config.platforms.len())
    }
}

impl Lti {
    pub fn new(config: LtiConfig) -> Result<Lti, String> {
        Ok(Lti {
            config,
            outbound: Outbound::new()?,
            used_nonces: moka::sync::Cache::builder()
                .max_capacity(1_000_000)
                .time_to_live(STATE_FOR)
                .build(),
        })
    }

    /// Marks a nonce used; false when it was already.
    fn first_use(&self, nonce: &str) -> bool {
        self.used_nonces
            .entry(nonce.to_owned())
            .or_insert(())
            .is_fresh()
    }
}

/// Whether a score reached the platform's gradebook.
#[derive(Debug, Clone, serde::Serialize, utoipa::ToSchema)]
pub struct Posted {
    pub posted: bool,
    /// Why not, when it did not (the platform's status, or the call's failure).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub status: Option<String>,
}

impl Lti {
    /// Posts a checked score for a session that has a line item (`None` when it has none).
    /// A platform that fails never fails the check: the answer says so instead.
    pub async fn post_score(
        &self,
        session: &serde_json::Value,
        score: usize,
        max: usize,
    ) -> Option<Posted> {
        let lineitem = session["lineitem"].as_str()?;
        let issuer = session["platform"].as_str().unwrap_or_default();
        let client_id = session["client_id"].as_str();
        let Some(platform) = self.config.platform(issuer, client_id) else {
            return Some(Posted {
                posted: false,
                status: Some("the session's platform is no longer registered".to_owned()),
            });
        };
        let user = session["sub"].as_str().unwrap_or_default();
        let result = self
            .outbound
            .post_score(platform, &self.config.tool, lineitem, user, score, max)
            .await;
        if let Err(err) = &result {
            tracing::warn!(platform = issuer, "a score was not posted: {err}");
        }
        Some(Posted {
            posted: result.is_ok(),
            status: result.err(),
        })
    }
}

/// What the LTI handlers share.
#[derive(Clone)]
pub struct Tool {
    pub lti: Arc<Lti>,
    pub settings: Settings,
    /// The CSP `frame-ancestors` sources, for the pages these handlers write.
    pub frame_ancestors: String,
}

impl Tool {
    fn origin(&self, uri: &Uri, headers: &HeaderMap) -> String {
        self.settings.origin(uri, headers)
    }
}

/// A random identifier: 16 bytes in hex.
pub fn random_id() -> String {
    crate::http::exercise::receipt::random_bytes::<16>()
        .iter()
        .map(|byte| format!("{byte:02x}"))
        .collect()
}

/// The `/lti/*` routes (only when a configuration is given; otherwise they are 404).
pub fn router(tool: Tool) -> Router {
    Router::new()
        .route(
            "/lti/login",
            get(launch::login_get).post(launch::login_post),
        )
        .route("/lti/launch", post(launch::launch))
        .route("/lti/deep-link", post(deep_link::deep_link))
        .route("/lti/jwks.json", get(deep_link::jwks))
        .route("/lti/config", get(deep_link::registration))
        .with_state(tool)
}
