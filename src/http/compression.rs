//! When an answer is worth compressing: only when it is large enough and of a type
//! that compresses (issue 12: compressing a small `/solve` answer cost more than
//! sending it).
//!
//! Below [`MIN_COMPRESSED_BYTES`] an answer fits in a few TCP segments either way, so
//! compressing it saves no round trip and only spends CPU; see `bench/README.md` for
//! the measurements behind the figure. Images other than SVG, fonts and other binary
//! types are compressed already.

use axum::http::{HeaderMap, header};
use tower_http::CompressionLevel;
use tower_http::compression::CompressionLayer;
use tower_http::compression::predicate::{Predicate, SizeAbove};

/// Smallest body that is compressed, in bytes.
pub const MIN_COMPRESSED_BYTES: u64 = 2048;

/// Compress an answer of at least [`MIN_COMPRESSED_BYTES`] whose type compresses.
#[derive(Debug, Clone, Copy)]
pub struct PaysOff {
    size: SizeAbove,
}

impl Default for PaysOff {
    fn default() -> PaysOff {
        PaysOff {
            // `SizeAbove(n)` compresses bodies of n bytes or more.
            size: SizeAbove::new(MIN_COMPRESSED_BYTES),
        }
    }
}

impl Predicate for PaysOff {
    fn should_compress<B>(&self, response: &axum::http::Response<B>) -> bool
    where
        B: axum::body::HttpBody,
    {
        compressible_type(response.headers()) && self.size.should_compress(response)
    }
}

/// JSON (and `+json` types such as problem+json), NDJSON, text (HTML, CSS, CSV,
/// JavaScript, plain), JavaScript, YAML and SVG.
pub fn compressible_type(headers: &HeaderMap) -> bool {
    let Some(content_type) = headers
        .get(header::CONTENT_TYPE)
        .and_then(|value| value.to_str().ok())
    else {
        return false;
    };
    let essence = content_type.split(';').next().unwrap_or_default().trim();
    // Compared without case and without allocating a lowercase copy.
    let starts = |prefix: &str| {
        essence
            .get(..prefix.len())
            .is_some_and(|head| head.eq_ignore_ascii_case(prefix))
    };
    let ends = |suffix: &str| {
        essence
            .len()
            .checked_sub(suffix.len())
            .and_then(|start| essence.get(start..))
            .is_some_and(|tail| tail.eq_ignore_ascii_case(suffix))
    };
    starts("text/")
        || ends("+json")
        || [
            "application/json",
            "application/x-ndjson",
            "application/javascript",
            "application/yaml",
            "image/svg+xml",
        ]
        .iter()
        .any(|known| essence.eq_ignore_ascii_case(known))
}

/// The compression layer: the fastest levels (at the default ones, compressing a
/// 1000-sample trajectory took thirty times the work of computing it, for answers only
/// about 10% smaller), and only where it pays off.
pub fn layer() -> CompressionLayer<PaysOff> {
    CompressionLayer::new()
        .quality(CompressionLevel::Fastest)
        .compress_when(PaysOff::default())
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

    fn typed(content_type: &str) -> HeaderMap {
        let mut headers = HeaderMap::new();
        headers.insert(
            header::CONTENT_TYPE,
            HeaderValue::from_str(content_type).expect("a header value"),
        );
        headers
    }

    #[test]
    fn text_json_and_svg_compress_and_binary_types_do_not() {
        for yes in [
            "application/json",
            "application/problem+json",
            "text/csv; charset=utf-8",
            "text/html; charset=utf-8",
            "text/css",
            "text/javascript",
            "application/javascript",
            "image/svg+xml",
            "Application/JSON; charset=utf-8",
            "TEXT/Plain",
        ] {
            assert!(compressible_type(&typed(yes)), "{yes}");
        }
        for no in ["image/png", "font/woff2", "application/octet-stream"] {
            assert!(!compressible_type(&typed(no)), "{no}");
        }
        assert!(!compressible_type(&HeaderMap::new()), "no type, no guess");
    }
}
