//! Caching headers, conditional requests and compression, against the real server.
//!
//! The oracles: the ETag of an identity answer is recomputed here from the bytes
//! received (XXH3-128, a published algorithm); compressed bodies are decoded here with
//! independent decoders (flate2, brotli) and compared with the identity body.

use crate::support::{spawn_app, spawn_app_with};
use std::io::Read;
use std::time::Duration;

const SOLVE: &str = "/solve?x0=8&v0=2&u_max=3";
const TRAJECTORY: &str = "/trajectory?x0=8&v0=2&u_max=3&samples=400";
const SIMULATE: &str = "/simulate?x0=8&v0=2&u_max=3";

struct Answer {
    status: u16,
    headers: reqwest::header::HeaderMap,
    body: Vec<u8>,
}

impl Answer {
    fn header(&self, name: &str) -> Option<&str> {
        self.headers.get(name).and_then(|value| value.to_str().ok())
    }
}

async fn fetch(
    app: &crate::support::TestApp,
    method: reqwest::Method,
    path: &str,
    headers: &[(&str, &str)],
) -> Answer {
    let mut request = app.client.request(method, app.url(path));
    for (name, value) in headers {
        request = request.header(*name, *value);
    }
    let response = request.send().await.expect("the server answers");
    Answer {
        status: response.status().as_u16(),
        headers: response.headers().clone(),
        body: response.bytes().await.expect("a body").to_vec(),
    }
}

async fn get(app: &crate::support::TestApp, path: &str, headers: &[(&str, &str)]) -> Answer {
    fetch(app, reqwest::Method::GET, path, headers).await
}

fn xxh3_tag(body: &[u8]) -> String {
    format!("\"{:032x}\"", xxhash_rust::xxh3::xxh3_128(body))
}

fn decode(encoding: &str, body: &[u8]) -> Vec<u8> {
    let mut decoded = Vec::new();
    match encoding {
        "gzip" => flate2::read::GzDecoder::new(body)
            .read_to_end(&mut decoded)
            .expect("valid gzip"),
        "br" => brotli::Decompressor::new(body, 4096)
            .read_to_end(&mut decoded)
            .expect("valid brotli"),
        other => panic!("unexpected encoding {other}"),
    };
    decoded
}

fn varies_on_accept_encoding(answer: &Answer) -> bool {
    answer
        .headers
        .get_all("vary")
        .iter()
        .filter_map(|value| value.to_str().ok())
        .any(|value| value.to_ascii_lowercase().contains("accept-encoding"))
}

#[tokio::test]
async fn every_get_api_answer_is_public_for_a_day_and_tagged_by_its_body() {
    let app = spawn_app().await;
    for path in [SOLVE, TRAJECTORY, SIMULATE] {
        let answer = get(&app, path, &[]).await;
        assert_eq!(answer.status, 200, "{path}");
        assert_eq!(
            answer.header("cache-control"),
            Some("public, max-age=86400"),
            "{path}"
        );
        assert_eq!(
            answer.header("etag"),
            Some(xxh3_tag(&answer.body).as_str()),
            "{path}"
        );
        assert!(varies_on_accept_encoding(&answer), "{path}");
    }
}

#[tokio::test]
async fn one_question_spelled_two_ways_gets_one_tag_and_another_question_another() {
    let app = spawn_app().await;
    let tag = |answer: Answer| answer.header("etag").map(str::to_owned);
    let plain = tag(get(&app, SOLVE, &[]).await);
    let respelled = tag(get(&app, "/solve?u_max=3.0&v0=2&x0=8.00", &[]).await);
    let other = tag(get(&app, "/solve?x0=8&v0=2&u_max=4", &[]).await);
    assert!(plain.is_some());
    assert_eq!(plain, respelled);
    assert_ne!(plain, other);
}

#[tokio::test]
async fn if_none_match_gets_a_304_with_no_body_in_every_encoding() {
    let app = spawn_app().await;
    for encoding in ["identity", "gzip", "br"] {
        let first = get(&app, TRAJECTORY, &[("accept-encoding", encoding)]).await;
        let tag = first.header("etag").expect("a tag").to_owned();
        for if_none_match in [tag.clone(), format!("\"other\", W/{tag}")] {
            let again = get(
                &app,
                TRAJECTORY,
                &[
                    ("accept-encoding", encoding),
                    ("if-none-match", &if_none_match),
                ],
            )
            .await;
            assert_eq!(
                again.status, 304,
                "{encoding}, If-None-Match: {if_none_match}"
            );
            assert!(again.body.is_empty(), "{encoding}");
            assert_eq!(again.header("etag"), Some(tag.as_str()), "{encoding}");
            assert_eq!(
                again.header("cache-control"),
                first.header("cache-control"),
                "{encoding}"
            );
            assert!(varies_on_accept_encoding(&again), "{encoding}");
            assert_eq!(again.header("content-encoding"), None, "{encoding}");
        }
    }
}

#[tokio::test]
async fn each_encoding_has_its_own_strong_tag_and_decodes_to_the_tagged_identity_body() {
    let app = spawn_app().await;
    let identity = get(&app, TRAJECTORY, &[("accept-encoding", "identity")]).await;
    let identity_tag = identity.header("etag").expect("a tag").to_owned();
    assert_eq!(identity_tag, xxh3_tag(&identity.body));
    for encoding in ["gzip", "br"] {
        let encoded = get(&app, TRAJECTORY, &[("accept-encoding", encoding)]).await;
        assert_eq!(encoded.header("content-encoding"), Some(encoding));
        assert_eq!(decode(encoding, &encoded.body), identity.body, "{encoding}");
        let tag = encoded.header("etag").expect("a tag");
        assert_ne!(tag, identity_tag, "{encoding} is another representation");
        assert_eq!(
            tag,
            format!("{}-{encoding}\"", identity_tag.trim_end_matches('"')),
            "the identity tag with the encoding as a suffix"
        );
        // The identity tag does not validate the encoded representation.
        let stale = get(
            &app,
            TRAJECTORY,
            &[
                ("accept-encoding", encoding),
                ("if-none-match", &identity_tag),
            ],
        )
        .await;
        assert_eq!(stale.status, 200, "{encoding}");
    }
}

#[tokio::test]
async fn a_head_request_carries_the_tag_of_the_get() {
    let app = spawn_app().await;
    let got = get(&app, SOLVE, &[]).await;
    let head = fetch(&app, reqwest::Method::HEAD, SOLVE, &[]).await;
    assert_eq!(head.status, 200);
    assert!(head.body.is_empty());
    assert_eq!(head.header("etag"), got.header("etag"));
    assert_eq!(head.header("cache-control"), got.header("cache-control"));
}

#[tokio::test]
async fn errors_posts_and_health_are_not_cached_publicly() {
    let app = spawn_app().await;
    let error = get(&app, "/solve?x0=8&v0=2&u_max=0", &[]).await;
    assert_eq!(error.status, 422);
    assert_eq!(error.header("cache-control"), Some("no-store"));
    assert_eq!(error.header("etag"), None);

    let post = app
        .post_json("/solve", r#"{"x0": 8, "v0": 2, "u_max": 3}"#)
        .await;
    assert_eq!(post.status(), 200);
    let cache_control = post
        .headers()
        .get("cache-control")
        .and_then(|value| value.to_str().ok())
        .unwrap_or("");
    assert!(!cache_control.contains("public"), "{cache_control}");

    let health = get(&app, "/healthz", &[]).await;
    assert_eq!(health.status, 200);
    assert_eq!(health.header("cache-control"), None);
    assert_eq!(health.header("etag"), None);
}

#[tokio::test]
async fn a_cache_max_age_of_zero_asks_caches_to_revalidate_every_time() {
    let app = spawn_app_with(bangbang::http::Config {
        cache_max_age: Duration::ZERO,
        ..bangbang::http::Config::default()
    })
    .await;
    let answer = get(&app, SOLVE, &[]).await;
    assert_eq!(answer.header("cache-control"), Some("no-cache"));
    let tag = answer.header("etag").expect("still tagged");
    assert_eq!(
        get(&app, SOLVE, &[("if-none-match", tag)]).await.status,
        304
    );

    let app = spawn_app_with(bangbang::http::Config {
        cache_max_age: Duration::from_secs(60),
        ..bangbang::http::Config::default()
    })
    .await;
    assert_eq!(
        get(&app, SOLVE, &[]).await.header("cache-control"),
        Some("public, max-age=60")
    );
}

#[tokio::test]
async fn the_docs_files_and_the_spec_are_tagged_and_revalidated() {
    let app = spawn_app().await;
    // Swagger UI's files, the reference rendered from the spec and the spec are tagged by
    // the XXH3 of their body; the page that wraps Swagger UI, like the other page files,
    // by its SHA-256.
    for (path, tagged_by_xxh3) in [
        ("/docs/", true),
        ("/docs/explorer/", false),
        ("/docs/reference.css", false),
        ("/docs/docs.js", false),
        ("/docs/swagger-ui.css", true),
        ("/docs/swagger-ui-bundle.js", true),
        ("/openapi.json", true),
        ("/docs/explorer/openapi.json", true),
    ] {
        for encoding in ["identity", "br"] {
            let first = get(&app, path, &[("accept-encoding", encoding)]).await;
            assert_eq!(first.status, 200, "{path}");
            let body = match first.header("content-encoding") {
                Some(encoding) => decode(encoding, &first.body),
                None => first.body.clone(),
            };
            let identity_tag = xxh3_tag(&body);
            let tag = first.header("etag").expect("a tag");
            assert!(
                !tagged_by_xxh3 || tag.starts_with(identity_tag.trim_end_matches('"')),
                "{path} {encoding}: {tag} is of the identity body"
            );
            assert_eq!(
                tag.ends_with("-br\""),
                first.header("content-encoding") == Some("br"),
                "{path} {encoding}: {tag}"
            );
            assert_eq!(first.header("cache-control"), Some("no-cache"), "{path}");
            let again = get(
                &app,
                path,
                &[("accept-encoding", encoding), ("if-none-match", tag)],
            )
            .await;
            assert_eq!(again.status, 304, "{path} {encoding}");
            assert!(again.body.is_empty(), "{path}");
        }
    }
}

#[tokio::test]
async fn the_page_files_are_revalidated_with_a_tag_per_encoding() {
    let app = spawn_app().await;
    let identity = get(&app, "/", &[("accept-encoding", "identity")]).await;
    let br = get(&app, "/", &[("accept-encoding", "br")]).await;
    assert_eq!(br.header("content-encoding"), Some("br"));
    assert_eq!(decode("br", &br.body), identity.body);
    let (identity_tag, br_tag) = (identity.header("etag"), br.header("etag"));
    assert!(identity_tag.is_some() && br_tag.is_some());
    assert_ne!(identity_tag, br_tag);
    for (answer, encoding) in [(&identity, "identity"), (&br, "br")] {
        let tag = answer.header("etag").expect("a tag");
        let again = get(
            &app,
            "/",
            &[("accept-encoding", encoding), ("if-none-match", tag)],
        )
        .await;
        assert_eq!(again.status, 304, "{encoding}");
        assert_eq!(again.header("cache-control"), Some("no-cache"));
    }
}

#[tokio::test]
async fn small_answers_are_sent_as_they_are_and_large_ones_compressed() {
    let app = spawn_app().await;
    let threshold = bangbang::http::middleware::compression::MIN_COMPRESSED_BYTES as usize;
    for encoding in ["gzip", "br"] {
        let small = get(&app, SOLVE, &[("accept-encoding", encoding)]).await;
        assert!(small.body.len() < threshold, "{} bytes", small.body.len());
        assert_eq!(small.header("content-encoding"), None, "{encoding}");
        let error = get(
            &app,
            "/solve?x0=8&v0=2&u_max=0",
            &[("accept-encoding", encoding)],
        )
        .await;
        assert_eq!(error.header("content-encoding"), None, "{encoding}");

        let large = get(&app, TRAJECTORY, &[("accept-encoding", encoding)]).await;
        let decoded = decode(encoding, &large.body);
        assert!(decoded.len() >= threshold);
        assert!(large.body.len() < decoded.len(), "{encoding} pays off");
    }
}

#[tokio::test]
async fn the_spec_documents_the_304_and_the_caching_headers_of_exactly_the_cached_answers() {
    let app = spawn_app().await;
    let spec = app.get_json("/openapi.json").await;
    let paths = spec["paths"].as_object().expect("paths");
    for (path, item) in paths {
        for (method, operation) in item.as_object().expect("an item") {
            let responses = &operation["responses"];
            // The server's own behaviour decides what "cached" means here: each GET
            // is asked with its required parameters' documented examples.
            let cached = method == "get" && {
                let parameters: Vec<&serde_json::Value> = operation["parameters"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .collect();
                // A path parameter (a figure's file) is its first documented value.
                let mut path = path.clone();
                for parameter in parameters.iter().filter(|p| p["in"] == "path") {
                    let name = parameter["name"].as_str().unwrap_or("");
                    let schema = &parameter["schema"];
                    let schema = match schema["$ref"].as_str() {
                        Some(reference) => {
                            let name = reference.rsplit('/').next().unwrap_or("");
                            &spec["components"]["schemas"][name]
                        }
                        None => schema,
                    };
                    let value = schema["enum"][0].as_str().unwrap_or("");
                    path = path.replace(&format!("{{{name}}}"), value);
                }
                let mut query: Vec<String> = parameters
                    .iter()
                    .filter(|parameter| parameter["in"] == "query")
                    .filter(|parameter| parameter["required"] == true)
                    .map(|parameter| {
                        let name = parameter["name"].as_str().unwrap_or("");
                        let example = &parameter["example"];
                        let value = match (name, example) {
                            // /oembed's page address has no example: it names this server.
                            ("url", serde_json::Value::Null) => {
                                form_urlencoded::byte_serialize(app.url("/embed").as_bytes())
                                    .collect()
                            }
                            (_, serde_json::Value::String(text)) => text.clone(),
                            (_, other) => other.to_string(),
                        };
                        format!("{name}={value}")
                    })
                    .collect();
                let mut answer = get(&app, &format!("{path}?{}", query.join("&")), &[]).await;
                // Where one of two optional parameters is required (the crane's length
                // or omega; an exercise's e, then its seed), the 422 names one: ask again
                // with its example, for each one named.
                for _ in 0..3 {
                    if answer.status != 422 {
                        break;
                    }
                    let problem: serde_json::Value =
                        serde_json::from_slice(&answer.body).unwrap_or_default();
                    let named = problem["parameter"].as_str().unwrap_or("");
                    if let Some(example) = parameters
                        .iter()
                        .find(|p| p["name"] == named)
                        .map(|p| &p["example"])
                        .filter(|example| !example.is_null())
                    {
                        let example = example
                            .as_str()
                            .map_or_else(|| example.to_string(), str::to_owned);
                        query.push(format!("{named}={example}"));
                        answer = get(&app, &format!("{path}?{}", query.join("&")), &[]).await;
                    }
                }
                assert_eq!(answer.status, 200, "GET {path}?{}", query.join("&"));
                answer.header("etag").is_some()
            };
            assert_eq!(
                responses.get("304").is_some(),
                cached,
                "{method} {path}: a documented 304"
            );
            assert_eq!(
                responses["200"]["headers"].get("ETag").is_some(),
                cached,
                "{method} {path}: a documented ETag"
            );
        }
    }
}
