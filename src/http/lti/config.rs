//! The LTI configuration file (`--lti-config`): the tool's key and the registered
//! platforms, read and checked once at start. A bad file names the key and the reason.

use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use jsonwebtoken::EncodingKey;
use rsa::pkcs8::DecodePrivateKey;
use rsa::traits::PublicKeyParts;
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::Path;

/// The tool's signing key: the private key, and its public half as a JWK.
#[derive(Clone)]
pub struct ToolKey {
    pub encoding: EncodingKey,
    pub key_id: String,
    /// The public key as a JWK (`kty`, `kid`, `alg`, `use`, `n`, `e`).
    pub jwk: Value,
}

impl std::fmt::Debug for ToolKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ToolKey({})", self.key_id)
    }
}

/// One registered platform.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Platform {
    pub issuer: String,
    pub client_id: String,
    pub deployment_ids: Vec<String>,
    /// The OIDC authorization endpoint.
    pub auth_login_url: String,
    /// The OAuth 2 token endpoint.
    pub auth_token_url: String,
    /// The platform's JWKS.
    pub key_set_url: String,
}

impl Platform {
    /// Whether `url` is on one of the origins this platform registered (its issuer, its
    /// login, token and key-set URLs): the only places outbound calls go.
    pub fn owns(&self, url: &str) -> bool {
        let Some(target) = origin_of(url) else {
            return false;
        };
        [
            &self.issuer,
            &self.auth_login_url,
            &self.auth_token_url,
            &self.key_set_url,
        ]
        .into_iter()
        .any(|registered| origin_of(registered).as_deref() == Some(target.as_str()))
    }
}

/// `scheme://host[:port]` of an http(s) URL.
pub fn origin_of(url: &str) -> Option<String> {
    let (scheme, rest) = url.split_once("://")?;
    if scheme != "http" && scheme != "https" {
        return None;
    }
    let authority = rest.split(['/', '?', '#']).next()?;
    (!authority.is_empty() && !authority.contains('@'))
        .then(|| format!("{scheme}://{}", authority.to_ascii_lowercase()))
}

/// The whole configuration.
#[derive(Debug, Clone)]
pub struct LtiConfig {
    pub tool: ToolKey,
    pub platforms: Vec<Platform>,
}

impl LtiConfig {
    /// The platform registered for `issuer` (and `client_id`, when given).
    pub fn platform(&self, issuer: &str, client_id: Option<&str>) -> Option<&Platform> {
        self.platforms.iter().find(|platform| {
            platform.issuer == issuer && client_id.is_none_or(|id| id == platform.client_id)
        })
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    tool: ToolSection,
    #[serde(default)]
    platform: Vec<Platform>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ToolSection {
    private_key: String,
    key_id: Option<String>,
}

/// Reads and checks the file at `path`. Relative key paths are relative to the file.
pub fn load(path: &Path) -> Result<LtiConfig, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|err| format!("{}: cannot read: {err}", path.display()))?;
    let file: File = toml::from_str(&text).map_err(|err| format!("{}: {err}", path.display()))?;
    let key_path = path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&file.tool.private_key);
    let pem = std::fs::read_to_string(&key_path).map_err(|err| {
        format!(
            "tool.private_key: cannot read {}: {err}",
            key_path.display()
        )
    })?;
    let key_id = file.tool.key_id.unwrap_or_else(|| "bangbang-1".to_owned());
    let tool = tool_key(&pem, key_id).map_err(|err| format!("tool.private_key: {err}"))?;
    for (index, platform) in file.platform.iter().enumerate() {
        check_platform(platform).map_err(|err| format!("platform[{index}].{err}"))?;
        if file.platform[..index]
            .iter()
            .any(|other| other.issuer == platform.issuer && other.client_id == platform.client_id)
        {
            return Err(format!(
                "platform[{index}]: issuer {} with client_id {} is registered twice",
                platform.issuer, platform.client_id
            ));
        }
    }
    Ok(LtiConfig {
        tool,
        platforms: file.platform,
    })
}

/// The tool key from a PKCS#8 PEM RSA private key.
pub fn tool_key(pem: &str, key_id: String) -> Result<ToolKey, String> {
    let private = rsa::RsaPrivateKey::from_pkcs8_pem(pem)
        .map_err(|err| format!("not an RSA private key in PKCS#8 PEM ({err})"))?;
    if private.size() < 256 {
        return Err("the RSA key is shorter than 2048 bits".to_owned());
    }
    let encoding = EncodingKey::from_rsa_pem(pem.as_bytes())
        .map_err(|err| format!("not an RSA private key ({err})"))?;
    let jwk = json!({
        "kty": "RSA",
        "kid": key_id,
        "alg": "RS256",
        "use": "sig",
        "n": URL_SAFE_NO_PAD.encode(private.n().to_bytes_be()),
        "e": URL_SAFE_NO_PAD.encode(private.e().to_bytes_be()),
    });
    Ok(ToolKey {
        encoding,
        key_id,
        jwk,
    })
}

fn check_platform(platform: &Platform) -> Result<(), String> {
    for (name, value) in [
        ("issuer", &platform.issuer),
        ("auth_login_url", &platform.auth_login_url),
        ("auth_token_url", &platform.auth_token_url),
        ("key_set_url", &platform.key_set_url),
    ] {
        if origin_of(value).is_none() {
            return Err(format!("{name}: not an http(s) URL: {value:?}"));
        }
    }
    if platform.client_id.is_empty() {
        return Err("client_id: empty".to_owned());
    }
    if platform.deployment_ids.is_empty() || platform.deployment_ids.iter().any(String::is_empty) {
        return Err("deployment_ids: give at least one non-empty deployment id".to_owned());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_origin_is_the_scheme_and_authority_only() {
        assert_eq!(
            origin_of("https://LMS.example.edu/mod/lti?x=1").as_deref(),
            Some("https://lms.example.edu")
        );
        assert_eq!(
            origin_of("http://127.0.0.1:8080").as_deref(),
            Some("http://127.0.0.1:8080")
        );
        assert_eq!(origin_of("ftp://lms.example.edu"), None);
        assert_eq!(origin_of("https://user@evil.example"), None);
    }

    #[test]
    fn a_bad_file_names_the_key_and_the_reason() {
        let dir = std::env::temp_dir().join(format!("bangbang-lti-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("lti.toml");
        std::fs::write(&path, "[tool]\nprivate_key = \"missing.pem\"\n").unwrap();
        let err = load(&path).unwrap_err();
        assert!(err.starts_with("tool.private_key: cannot read"), "{err}");
        std::fs::write(&path, "[tool]\nprivate_key = \"k.pem\"\ncolour = 1\n").unwrap();
        assert!(load(&path).unwrap_err().contains("colour"));
        std::fs::write(dir.join("k.pem"), "not a key").unwrap();
        std::fs::write(&path, "[tool]\nprivate_key = \"k.pem\"\n").unwrap();
        assert!(load(&path).unwrap_err().contains("PKCS#8"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
