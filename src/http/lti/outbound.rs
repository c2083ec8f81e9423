//! The calls the tool makes to a platform: its key set (cached, fetched again for an
//! unknown `kid`), an access token for grades (cached until it expires), and a score.
//! Every call has a timeout and goes only to a URL of a registered platform.

use super::config::{Platform, ToolKey};
use jsonwebtoken::{Algorithm, DecodingKey, Header};
use serde_json::{Value, json};
use std::collections::HashMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The longest an outbound call may take.
const TIMEOUT: Duration = Duration::from_secs(5);
/// How long a key set is kept before it is fetched again.
const KEYS_FOR: Duration = Duration::from_secs(3600);
/// The least time between two fetches of one key set (an unknown `kid` asks again).
const REFETCH_AFTER: Duration = Duration::from_secs(10);
/// The AGS scope for posting scores.
pub const SCORE_SCOPE: &str = "https://purl.imsglobal.org/spec/lti-ags/scope/score";

struct KeySet {
    keys: Vec<(Option<String>, DecodingKey)>,
    fetched: Instant,
}

/// The HTTP client and its caches.
pub struct Outbound {
    client: reqwest::Client,
    key_sets: Mutex<HashMap<String, KeySet>>,
    tokens: Mutex<HashMap<String, (String, Instant)>>,
}

/// Installs the process's TLS provider (ring) for HTTP clients, once; later calls do
/// nothing. Every `reqwest` client of this crate's build needs it first, the tests' too.
pub fn install_tls() {
    #[allow(
        deprecated,
        reason = "ring has no post-quantum key exchange, which the platforms called here do not need; aws-lc-rs, which has it, is a large C build"
    )]
    let _ = rustls::crypto::ring::default_provider().install_default();
}

impl Outbound {
    pub fn new() -> Result<Outbound, String> {
        install_tls();
        let client = reqwest::Client::builder()
            .timeout(TIMEOUT)
            .connect_timeout(TIMEOUT)
            .redirect(reqwest::redirect::Policy::none())
            .build()
            .map_err(|err| format!("the HTTP client: {err}"))?;
        Ok(Outbound {
            client,
            key_sets: Mutex::new(HashMap::new()),
            tokens: Mutex::new(HashMap::new()),
        })
    }

    fn cached_key(&self, url: &str, kid: Option<&str>) -> (Option<DecodingKey>, bool) {
        let sets = self
            .key_sets
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        match sets.get(url) {
            None => (None, true),
            Some(set) => {
                let key = set
                    .keys
                    .iter()
                    .find(|(id, _)| kid.is_none() || id.as_deref() == kid)
                    .map(|(_, key)| key.clone());
                let stale = set.fetched.elapsed() > KEYS_FOR;
                let may_refetch = set.fetched.elapsed() > REFETCH_AFTER;
                match key {
                    Some(key) if !stale => (Some(key), false),
                    _ => (None, stale || may_refetch),
                }
            }
        }
    }

    /// The platform's key of `kid` (or its first key when the token names none).
    pub async fn platform_key(
        &self,
        platform: &Platform,
        kid: Option<&str>,
    ) -> Result<DecodingKey, String> {
        let url = &platform.key_set_url;
        let (key, fetch) = self.cached_key(url, kid);
        if let Some(key) = key {
            return Ok(key);
        }
        if fetch {
            let keys = self.fetch_keys(url).await?;
            let mut sets = self
                .key_sets
                .lock()
                .unwrap_or_else(|poisoned| poisoned.into_inner());
            sets.insert(
                url.clone(),
                KeySet {
                    keys,
                    fetched: Instant::now(),
                },
            );
        }
        self.cached_key(url, kid).0.ok_or_else(|| {
            format!(
                "the platform's key set has no key {}",
                kid.unwrap_or("(none named)")
            )
        })
    }

    async fn fetch_keys(&self, url: &str) -> Result<Vec<(Option<String>, DecodingKey)>, String> {
        let response = self
            .client
            .get(url)
            .send()
            .await
            .map_err(|err| format!("the platform's key set could not be fetched: {err}"))?;
        if !response.status().is_success() {
            return Err(format!(
                "the platform's key set answered {}",
                response.status()
            ));
        }
        let body: Value = response
            .json()
            .await
            .map_err(|err| format!("the platform's key set is not JSON: {err}"))?;
        let keys = body["keys"].as_array().cloned().unwrap_or_default();
        Ok(keys
            .iter()
            .filter(|key| key["kty"] == "RSA")
            .filter_map(|key| {
                let decoding =
                    DecodingKey::from_rsa_components(key["n"].as_str()?, key["e"].as_str()?)
                        .ok()?;
                Some((key["kid"].as_str().map(str::to_owned), decoding))
            })
            .collect())
    }

    /// An access token for the score scope, cached until a minute before it expires.
    async fn token(&self, platform: &Platform, tool: &ToolKey) -> Result<String, String> {
        let cache_key = format!("{}\0{}", platform.auth_token_url, platform.client_id);
        {
            let tokens = self
                .tokens
                .lock()
                .unwrap_or_else(|poisoned| poisoned.into_inner());
            if let Some((token, until)) = tokens.get(&cache_key)
                && Instant::now() < *until
            {
                return Ok(token.clone());
            }
        }
        let now = jsonwebtoken::get_current_timestamp();
        let mut header = Header::new(Algorithm::RS256);
        header.kid = Some(tool.key_id.clone());
        let assertion = jsonwebtoken::encode(
            &header,
            &json!({
                "iss": platform.client_id,
                "sub": platform.client_id,
                "aud": platform.auth_token_url,
                "iat": now,
                "exp": now + 300,
                "jti": super::random_id(),
            }),
            &tool.encoding,
        )
        .map_err(|err| format!("the client assertion could not be signed: {err}"))?;
        let form = [
            ("grant_type", "client_credentials"),
            (
                "client_assertion_type",
                "urn:ietf:params:oauth:client-assertion-type:jwt-bearer",
            ),
            ("client_assertion", assertion.as_str()),
            ("scope", SCORE_SCOPE),
        ];
        let response = self
            .client
            .post(&platform.auth_token_url)
            .form(&form)
            .send()
            .await
            .map_err(|err| format!("the token endpoint could not be reached: {err}"))?;
        if !response.status().is_success() {
            return Err(format!("the token endpoint answered {}", response.status()));
        }
        let body: Value = response
            .json()
            .await
            .map_err(|err| format!("the token endpoint's answer is not JSON: {err}"))?;
        let token = body["access_token"]
            .as_str()
            .ok_or("the token endpoint's answer has no access_token")?
            .to_owned();
        let lifetime = body["expires_in"]
            .as_u64()
            .unwrap_or(3600)
            .saturating_sub(60);
        let mut tokens = self
            .tokens
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        tokens.insert(
            cache_key,
            (
                token.clone(),
                Instant::now() + Duration::from_secs(lifetime),
            ),
        );
        Ok(token)
    }

    /// Posts a score to the line item; the platform's status when it refuses.
    pub async fn post_score(
        &self,
        platform: &Platform,
        tool: &ToolKey,
        lineitem: &str,
        user_id: &str,
        score: usize,
        max: usize,
    ) -> Result<(), String> {
        let url = scores_url(lineitem);
        if !platform.owns(&url) {
            return Err("the line item is not on the platform's registered origins".to_owned());
        }
        let token = self.token(platform, tool).await?;
        let body = json!({
            "userId": user_id,
            "scoreGiven": score,
            "scoreMaximum": max,
            "activityProgress": "Completed",
            "gradingProgress": "FullyGraded",
            "timestamp": rfc3339(jsonwebtoken::get_current_timestamp()),
        });
        let response = self
            .client
            .post(&url)
            .bearer_auth(token)
            .header("content-type", "application/vnd.ims.lis.v1.score+json")
            .body(body.to_string())
            .send()
            .await
            .map_err(|err| format!("the score could not be posted: {err}"))?;
        if response.status().is_success() {
            Ok(())
        } else {
            Err(format!("the platform answered {}", response.status()))
        }
    }
}

/// `{lineitem}/scores`, the path extended before any query.
pub fn scores_url(lineitem: &str) -> String {
    match lineitem.split_once('?') {
        Some((path, query)) => format!("{}/scores?{query}", path.trim_end_matches('/')),
        None => format!("{}/scores", lineitem.trim_end_matches('/')),
    }
}

/// Seconds since the epoch as an RFC 3339 UTC time, `2026-12-22T11:05:00Z`.
pub fn rfc3339(seconds: u64) -> String {
    let days = (seconds / 86_400) as i64;
    let rest = seconds % 86_400;
    // The civil date of a day count (H. Hinnant's days_from_civil, inverted).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rest / 3600,
        rest % 3600 / 60,
        rest % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scores_url_extends_the_line_items_path() {
        assert_eq!(
            scores_url("https://lms.example/items/7"),
            "https://lms.example/items/7/scores"
        );
        assert_eq!(
            scores_url("https://lms.example/items/7/?type=x"),
            "https://lms.example/items/7/scores?type=x"
        );
    }

    #[test]
    fn a_time_is_written_as_rfc_3339() {
        assert_eq!(rfc3339(0), "1970-01-01T00:00:00Z");
        assert_eq!(rfc3339(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(rfc3339(1_798_024_500), "2026-12-23T11:15:00Z");
    }
}
