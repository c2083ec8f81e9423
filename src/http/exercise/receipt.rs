//! The server's signed tokens: exercise receipts, and the LTI state and session tokens.
//! Each is a compact JWS (a JWT) signed with HMAC-SHA-256 (`HS256`) under the server's
//! secret, with a `kind` claim so that one kind is never taken for another. Anyone holding
//! a token can read it; only a server with the secret can make or verify one.

use jsonwebtoken::{Algorithm, DecodingKey, EncodingKey, Header, Validation};
use serde_json::Value;
use std::fmt;
use std::sync::Arc;

/// The tokens' issuer claim.
pub const ISSUER: &str = "bangbang";

/// The signing secret. Its `Debug` shows no byte of it.
#[derive(Clone)]
pub struct ReceiptKey(Arc<[u8]>);

impl fmt::Debug for ReceiptKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("ReceiptKey(…)")
    }
}

/// `n` random bytes from the system.
pub fn random_bytes<const N: usize>() -> [u8; N] {
    let mut bytes = [0u8; N];
    if getrandom::fill(&mut bytes).is_err() {
        // No system randomness: bytes from the clock and the process, still unguessable
        // from outside in practice but weaker; a server that needs more sets --secret.
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |elapsed| elapsed.as_nanos());
        let digest =
            <sha2::Sha256 as sha2::Digest>::digest(format!("{now}:{}", std::process::id()));
        for (byte, source) in bytes.iter_mut().zip(digest.iter().cycle()) {
            *byte = *source;
        }
    }
    bytes
}

impl ReceiptKey {
    /// The key of `--secret`: its UTF-8 bytes.
    pub fn from_secret(secret: &str) -> ReceiptKey {
        ReceiptKey(secret.as_bytes().into())
    }

    /// A key of 32 random bytes, for a server started without a secret. Tokens it signs
    /// verify only on this process.
    pub fn random() -> ReceiptKey {
        ReceiptKey(random_bytes::<32>().as_slice().into())
    }

    /// `claims` (an object) with `iss` and `kind` added, signed.
    pub fn sign(&self, kind: &str, claims: &Value) -> String {
        let mut claims = claims.clone();
        if let Some(object) = claims.as_object_mut() {
            object.insert("iss".to_owned(), ISSUER.into());
            object.insert("kind".to_owned(), kind.into());
        }
        let key = EncodingKey::from_secret(&self.0);
        // Serializing a JSON value under HS256 cannot fail.
        jsonwebtoken::encode(&Header::new(Algorithm::HS256), &claims, &key).unwrap_or_default()
    }

    /// The claims of a token of `kind` this key signed, unaltered and (when it has an
    /// `exp`) unexpired; `None` for anything else.
    pub fn verify(&self, kind: &str, token: &str) -> Option<Value> {
        let mut validation = Validation::new(Algorithm::HS256);
        validation.set_required_spec_claims::<&str>(&[]);
        validation.set_issuer(&[ISSUER]);
        validation.validate_aud = false;
        validation.leeway = 0;
        let key = DecodingKey::from_secret(&self.0);
        let claims = jsonwebtoken::decode::<Value>(token, &key, &validation)
            .ok()?
            .claims;
        (claims.get("kind")?.as_str()? == kind).then_some(claims)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use base64::Engine;
    use base64::engine::general_purpose::URL_SAFE_NO_PAD;
    use serde_json::json;

    #[test]
    fn a_token_verifies_under_its_key_and_kind_only_and_not_once_altered() {
        let key = ReceiptKey::from_secret("course secret");
        let receipt = key.sign("receipt", &json!({"score": 2, "max": 3}));
        let claims = key.verify("receipt", &receipt).expect("genuine");
        assert_eq!(
            (claims["score"].clone(), claims["iss"].clone()),
            (json!(2), json!(ISSUER))
        );
        assert_eq!(key.verify("session", &receipt), None);
        assert_eq!(
            ReceiptKey::from_secret("other").verify("receipt", &receipt),
            None
        );
        assert_eq!(ReceiptKey::random().verify("receipt", &receipt), None);
        let [header, _, signature]: [&str; 3] =
            receipt.split('.').collect::<Vec<_>>().try_into().unwrap();
        let forged = URL_SAFE_NO_PAD
            .encode(json!({"iss": ISSUER, "kind": "receipt", "score": 3, "max": 3}).to_string());
        assert_eq!(
            key.verify("receipt", &format!("{header}.{forged}.{signature}")),
            None
        );
        assert_eq!(key.verify("receipt", &receipt[..receipt.len() - 1]), None);
        assert_eq!(key.verify("receipt", "not a receipt"), None);
    }

    #[test]
    fn an_expired_token_does_not_verify() {
        let key = ReceiptKey::random();
        let now = jsonwebtoken::get_current_timestamp();
        let fresh = key.sign("state", &json!({"exp": now + 600}));
        let stale = key.sign("state", &json!({"exp": now - 1}));
        assert!(key.verify("state", &fresh).is_some());
        assert_eq!(key.verify("state", &stale), None);
    }

    /// An `alg: none` token with the same claims is refused.
    #[test]
    fn an_unsigned_token_is_refused() {
        let key = ReceiptKey::random();
        let header = URL_SAFE_NO_PAD.encode(r#"{"alg":"none","typ":"JWT"}"#);
        let payload = URL_SAFE_NO_PAD.encode(json!({"iss": ISSUER, "kind": "receipt"}).to_string());
        assert_eq!(key.verify("receipt", &format!("{header}.{payload}.")), None);
    }
}
