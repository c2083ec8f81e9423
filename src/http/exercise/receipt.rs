//! Receipts: a compact JWS (RFC 7515) signed with HMAC-SHA-256 (`HS256`) under the
//! server's secret, over what was checked and the score. Anyone holding a receipt can
//! read it; only a server with the secret can make or verify one.

use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use hmac::{Hmac, KeyInit, Mac};
use serde_json::Value;
use sha2::Sha256;
use std::fmt;
use std::sync::Arc;

/// The receipts' issuer claim.
pub const ISSUER: &str = "bangbang";
/// The JOSE header every receipt carries.
const HEADER: &str = r#"{"alg":"HS256","typ":"JWT"}"#;

/// The signing secret. Its `Debug` shows no byte of it.
#[derive(Clone)]
pub struct ReceiptKey(Arc<[u8]>);

impl fmt::Debug for ReceiptKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("ReceiptKey(…)")
    }
}

impl ReceiptKey {
    /// The key of `--secret`: its UTF-8 bytes.
    pub fn from_secret(secret: &str) -> ReceiptKey {
        ReceiptKey(secret.as_bytes().into())
    }

    /// A key of 32 random bytes, for a server started without a secret. Receipts it signs
    /// verify only on this process.
    pub fn random() -> ReceiptKey {
        let mut bytes = [0u8; 32];
        if getrandom::fill(&mut bytes).is_err() {
            // No system randomness: a key from the clock and the process, still unguessable
            // from outside in practice but weaker; a server that needs more sets --secret.
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |elapsed| elapsed.as_nanos());
            let seed = format!("{now}:{}", std::process::id());
            bytes.copy_from_slice(&<Sha256 as sha2::Digest>::digest(seed.as_bytes()));
        }
        ReceiptKey(bytes.as_slice().into())
    }

    fn mac(&self, signing_input: &str) -> Hmac<Sha256> {
        // HMAC takes a key of any length, so this never fails.
        let mut mac = <Hmac<Sha256> as KeyInit>::new_from_slice(&self.0)
            .unwrap_or_else(|_| unreachable!("HMAC accepts keys of every length"));
        mac.update(signing_input.as_bytes());
        mac
    }

    /// `claims` signed: `header.payload.signature`, each part base64url without padding.
    pub fn sign(&self, claims: &Value) -> String {
        let input = format!(
            "{}.{}",
            URL_SAFE_NO_PAD.encode(HEADER),
            URL_SAFE_NO_PAD.encode(claims.to_string())
        );
        let signature = self.mac(&input).finalize().into_bytes();
        format!("{input}.{}", URL_SAFE_NO_PAD.encode(signature))
    }

    /// The claims of a receipt this key signed, or `None` for anything else: another
    /// key, an altered part, another algorithm, or not a compact JWS at all.
    pub fn verify(&self, token: &str) -> Option<Value> {
        let mut parts = token.split('.');
        let (header, payload, signature) = (parts.next()?, parts.next()?, parts.next()?);
        if parts.next().is_some() {
            return None;
        }
        let header: Value = serde_json::from_slice(&URL_SAFE_NO_PAD.decode(header).ok()?).ok()?;
        if header.get("alg")?.as_str()? != "HS256" {
            return None;
        }
        let signature = URL_SAFE_NO_PAD.decode(signature).ok()?;
        let input = &token[..token.len() - signature_len(token)?];
        self.mac(input).verify_slice(&signature).ok()?;
        let claims: Value = serde_json::from_slice(&URL_SAFE_NO_PAD.decode(payload).ok()?).ok()?;
        (claims.get("iss")?.as_str()? == ISSUER && claims.is_object()).then_some(claims)
    }
}

/// The length of the token's last part with its dot.
fn signature_len(token: &str) -> Option<usize> {
    token.rfind('.').map(|dot| token.len() - dot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_receipt_verifies_under_its_key_only_and_not_once_altered() {
        let key = ReceiptKey::from_secret("course secret");
        let claims = json!({"iss": ISSUER, "score": 2, "max": 3});
        let receipt = key.sign(&claims);
        assert_eq!(key.verify(&receipt), Some(claims));
        assert_eq!(ReceiptKey::from_secret("other").verify(&receipt), None);
        assert_eq!(ReceiptKey::random().verify(&receipt), None);
        let [header, _, signature]: [&str; 3] =
            receipt.split('.').collect::<Vec<_>>().try_into().unwrap();
        let forged =
            URL_SAFE_NO_PAD.encode(json!({"iss": ISSUER, "score": 3, "max": 3}).to_string());
        assert_eq!(key.verify(&format!("{header}.{forged}.{signature}")), None);
        assert_eq!(key.verify(&receipt[..receipt.len() - 1]), None);
        assert_eq!(key.verify("not a receipt"), None);
    }

    /// The signature is HMAC-SHA-256 as RFC 7515's appendix A.1 computes it: checked
    /// against the RFC's own example key, input and signature.
    #[test]
    fn the_signature_is_rfc_7515s_hs256() {
        let key = URL_SAFE_NO_PAD
            .decode("AyM1SysPpbyDfgZld3umj1qzKObwVMkoqQ-EstJQLr_T-1qS0gZH75aKtMN3Yj0iPS4hcgUuTwjAzZr1Z9CAow")
            .unwrap();
        let input = "eyJ0eXAiOiJKV1QiLA0KICJhbGciOiJIUzI1NiJ9.eyJpc3MiOiJqb2UiLA0KICJleHAiOjEzMDA4MTkzODAsDQogImh0dHA6Ly9leGFtcGxlLmNvbS9pc19yb290Ijp0cnVlfQ";
        let signature = ReceiptKey(key.as_slice().into())
            .mac(input)
            .finalize()
            .into_bytes();
        assert_eq!(
            URL_SAFE_NO_PAD.encode(signature),
            "dBjftJeZ4CVP-mB92K27uhbUJU1p1r_wW1gFWFOEjXk"
        );
    }
}
