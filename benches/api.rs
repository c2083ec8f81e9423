//! The HTTP layer: serializing a 1000-point trajectory, and whole requests through
//! the application (`Router::oneshot`: routing, parsing, middleware, body; no sockets).
//!
//! `cargo bench --bench api`; the figures are in `bench/README.md`.

use axum::body::Body;
use axum::http::Request;
use bangbang::control::Arcs;
use bangbang::control::{Problem, solve};
use bangbang::http::contract::certificate::CostateColumns;
use bangbang::http::endpoints::solve::{CURVE_POINTS, trajectory_json};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tower::ServiceExt;

fn serialization(c: &mut Criterion) {
    let solution = solve(&Problem::new(8.0, 2.0, 3.0).expect("valid")).expect("solvable");
    let samples = solution.sample(1000);
    let curve = solution.switching_curve(CURVE_POINTS);
    let none = CostateColumns::default();
    let bytes = trajectory_json(&solution, false, &samples, &curve, &none).expect("serializable");
    eprintln!("trajectory JSON, 1000 samples: {} bytes", bytes.len());
    c.bench_function("trajectory JSON 1000 samples", |b| {
        b.iter(|| {
            trajectory_json(
                black_box(&solution),
                false,
                black_box(&samples),
                black_box(&curve),
                &none,
            )
        })
    });
}

fn requests(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let app = bangbang::http::app(bangbang::http::Config::default());
    let trajectory = "/trajectory?x0=8&v0=2&u_max=3&samples=1000";
    for (name, uri, encoding) in [
        ("GET /healthz (in process)", "/healthz", "identity"),
        (
            "GET /solve (in process)",
            "/solve?x0=8&v0=2&u_max=3",
            "identity",
        ),
        // What every browser sends: at least 0.9x the above is asked.
        (
            "GET /solve, br (in process)",
            "/solve?x0=8&v0=2&u_max=3",
            "br",
        ),
        (
            "GET /solve general (in process)",
            "/solve?x0=8&v0=2&u_max=3&u_min=-1&x_target=-1&v_target=0.5&v_max=4",
            "identity",
        ),
        (
            "GET /trajectory 1000 samples (in process)",
            trajectory,
            "identity",
        ),
        (
            "GET /trajectory 1000 samples, gzip (in process)",
            trajectory,
            "gzip",
        ),
        (
            "GET /trajectory 1000 samples, br (in process)",
            trajectory,
            "br",
        ),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                runtime.block_on(async {
                    let request = Request::get(uri)
                        .header("accept-encoding", encoding)
                        .body(Body::empty())
                        .expect("a request");
                    let response = app.clone().oneshot(request).await.expect("infallible");
                    assert!(response.status().is_success());
                    axum::body::to_bytes(response.into_body(), usize::MAX)
                        .await
                        .expect("a body")
                })
            })
        });
    }
}

/// `/solve` asking a new question every time, so the answer cache never holds it: the
/// parse, the solve, the serialization, the tag and the cache's bookkeeping
/// (to compare with `GET /healthz (in process)` above).
fn new_questions(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let app = bangbang::http::app(bangbang::http::Config::default());
    for (name, query) in [
        (
            "GET /solve, a new question each time (in process)",
            "v0=2&u_max=3",
        ),
        (
            "GET /solve?curve=true, a new question each time, br (in process)",
            "v0=2&u_max=3&curve=true",
        ),
    ] {
        let mut k = 0_u64;
        c.bench_function(name, |b| {
            b.iter(|| {
                k += 1;
                let uri = format!("/solve?{query}&x0={}", 8.0 + k as f64 * 1e-9);
                let encoding = if query.contains("curve") {
                    "gzip, deflate, br"
                } else {
                    "identity"
                };
                runtime.block_on(async {
                    let request = Request::get(uri)
                        .header("accept-encoding", encoding)
                        .body(Body::empty())
                        .expect("a request");
                    let response = app.clone().oneshot(request).await.expect("infallible");
                    assert!(response.status().is_success());
                    axum::body::to_bytes(response.into_body(), usize::MAX)
                        .await
                        .expect("a body")
                })
            })
        });
    }
}

/// 10,000 random valid `/solve` items in one `POST /solve/batch`, through the whole
/// application and answered in JSON (the route answers on every core); and the same body
/// answered without HTTP on one thread.
fn batch(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let app = bangbang::http::app(bangbang::http::Config::default());
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = |low: f64, high: f64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        low + (high - low) * (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let items: Vec<String> = (0..10_000)
        .map(|_| {
            format!(
                "{{\"x0\":{},\"v0\":{},\"u_max\":{}}}",
                uniform(-50.0, 50.0),
                uniform(-20.0, 20.0),
                uniform(0.1, 10.0)
            )
        })
        .collect();
    let body = bytes::Bytes::from(format!("{{\"items\":[{}]}}", items.join(",")));
    eprintln!("batch of 10,000 items: {} bytes", body.len());
    let mut group = c.benchmark_group("batch");
    group.sample_size(20);
    group.bench_function("POST /solve/batch 10,000 items (in process)", |b| {
        b.iter(|| {
            runtime.block_on(async {
                let request = Request::post("/solve/batch")
                    .header("content-type", "application/json")
                    .header("accept-encoding", "identity")
                    .body(Body::from(body.clone()))
                    .expect("a request");
                let response = app.clone().oneshot(request).await.expect("infallible");
                assert!(response.status().is_success());
                axum::body::to_bytes(response.into_body(), usize::MAX)
                    .await
                    .expect("a body")
            })
        })
    });
    group.bench_function("10,000 items answered without HTTP, on one thread", |b| {
        b.iter(|| {
            bangbang::http::endpoints::batch::answer_json_body(black_box(&body)).expect("a batch")
        })
    });
    group.finish();
}

/// `/field`: the page's default grid (101 x 101) and levels with a start,
/// computed every time (the answer cache off: a repeated question would be a hit).
fn field(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let app = bangbang::http::app(bangbang::http::Config {
        answer_cache_entries: 0,
        ..bangbang::http::Config::default()
    });
    for (name, encoding) in [
        (
            "GET /field 101x101, no answer cache (in process)",
            "identity",
        ),
        ("GET /field 101x101, br, no answer cache (in process)", "br"),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                runtime.block_on(async {
                    let request = Request::get("/field?x0=8&v0=2&u_max=3")
                        .header("accept-encoding", encoding)
                        .body(Body::empty())
                        .expect("a request");
                    let response = app.clone().oneshot(request).await.expect("infallible");
                    assert!(response.status().is_success());
                    axum::body::to_bytes(response.into_body(), usize::MAX)
                        .await
                        .expect("a body")
                })
            })
        });
    }
}

/// The hand-written middleware against the work it does: the same `/solve` questions
/// through the application as configured by default, with the answer cache off, and
/// with the rate limit on (a limit no client reaches, every request from one address, so
/// each takes a token), beside `/healthz`. Each row's ratio to `/healthz` in one run is
/// what `bench/README.md` reports.
fn middleware(c: &mut Criterion) {
    use bangbang::http::middleware::ratelimit::RateLimit;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let peer = std::net::SocketAddr::from(([192, 0, 2, 7], 40_000));
    let limited = RateLimit {
        per_second: 1e12,
        burst: u32::MAX,
    };
    let variants = [
        ("default", bangbang::http::Config::default()),
        (
            "answer cache off",
            bangbang::http::Config {
                answer_cache_entries: 0,
                ..bangbang::http::Config::default()
            },
        ),
        (
            "rate limit on",
            bangbang::http::Config {
                rate_limit: Some(limited),
                ..bangbang::http::Config::default()
            },
        ),
    ];
    let mut group = c.benchmark_group("middleware");
    for (variant, config) in variants {
        let app = bangbang::http::app(config);
        let mut k = 0_u64;
        for question in ["/healthz", "repeated /solve", "new /solve"] {
            group.bench_function(format!("{variant}: {question}"), |b| {
                b.iter(|| {
                    k += 1;
                    let uri = match question {
                        "/healthz" => "/healthz".to_owned(),
                        "repeated /solve" => "/solve?x0=8&v0=2&u_max=3".to_owned(),
                        _ => format!("/solve?v0=2&u_max=3&x0={}", 8.0 + k as f64 * 1e-9),
                    };
                    runtime.block_on(async {
                        let mut request = Request::get(uri)
                            .header("accept-encoding", "identity")
                            .body(Body::empty())
                            .expect("a request");
                        request
                            .extensions_mut()
                            .insert(axum::extract::ConnectInfo(peer));
                        let response = app.clone().oneshot(request).await.expect("infallible");
                        assert!(response.status().is_success());
                        axum::body::to_bytes(response.into_body(), usize::MAX)
                            .await
                            .expect("a body")
                    })
                })
            });
        }
    }
    // The caching-headers layer's worth: a revalidated answer (304) against the whole one.
    let app = bangbang::http::app(bangbang::http::Config::default());
    let trajectory = "/trajectory?x0=8&v0=2&u_max=3&samples=1000";
    let get = |tag: Option<&str>| {
        let mut request = Request::get(trajectory).header("accept-encoding", "identity");
        if let Some(tag) = tag {
            request = request.header("if-none-match", tag);
        }
        request.body(Body::empty()).expect("a request")
    };
    let tag = runtime.block_on(async {
        let response = app.clone().oneshot(get(None)).await.expect("infallible");
        response.headers()["etag"]
            .to_str()
            .expect("an ASCII tag")
            .to_owned()
    });
    for (name, tag) in [
        ("GET /trajectory 1000 samples", None),
        (
            "GET /trajectory 1000 samples, If-None-Match (304)",
            Some(tag.as_str()),
        ),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                runtime.block_on(async {
                    let response = app.clone().oneshot(get(tag)).await.expect("infallible");
                    axum::body::to_bytes(response.into_body(), usize::MAX)
                        .await
                        .expect("a body")
                })
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    serialization,
    requests,
    new_questions,
    batch,
    field,
    middleware
);
criterion_main!(benches);
