//! Abuse refused and nothing lost: slow clients are cut off, excess load is shed with
//! 503 and `Retry-After` (never a hang), SIGTERM lets requests in flight finish, and
//! every response carries the security headers.
//!
//! The slow clients here are raw TCP connections, so the test controls exactly which
//! bytes have been sent. A `POST` with `Expect: 100-continue` tells the client when its
//! request is in flight: the server sends `100 Continue` when the handler starts
//! reading the body, and the request holds its place until the body is finished.

use crate::support::{TestApp, spawn_app_on};
use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use tokio::io::{AsyncBufReadExt, AsyncReadExt, AsyncWriteExt, BufReader};
use tokio::net::TcpStream;

const BODY: &str = r#"{"x0": 8, "v0": 2, "u_max": 3}"#;

fn client_builder() -> reqwest::ClientBuilder {
    bangbang::http::lti::outbound::install_tls();
    reqwest::Client::builder()
        .no_proxy()
        .timeout(Duration::from_secs(10))
}

fn client() -> reqwest::Client {
    client_builder().build().expect("an HTTP client")
}

/// A `POST /solve` whose headers are sent and whose body is not, yet.
struct PendingPost {
    reader: BufReader<TcpStream>,
}

impl PendingPost {
    /// Sends the head and waits until the server has started the handler.
    async fn start(address: SocketAddr) -> PendingPost {
        let mut stream = TcpStream::connect(address).await.expect("connect");
        let head = format!(
            "POST /solve HTTP/1.1\r\nHost: {address}\r\nContent-Type: application/json\r\n\
             Content-Length: {}\r\nExpect: 100-continue\r\n\r\n",
            BODY.len()
        );
        stream.write_all(head.as_bytes()).await.expect("send head");
        let mut reader = BufReader::new(stream);
        let status = read_status(&mut reader).await;
        assert_eq!(
            status, 100,
            "the server starts the handler and asks for the body"
        );
        PendingPost { reader }
    }

    /// Sends the body and returns the final status.
    async fn finish(mut self) -> u16 {
        let stream = self.reader.get_mut();
        stream.write_all(BODY.as_bytes()).await.expect("send body");
        read_status(&mut self.reader).await
    }
}

/// Reads one status line and the headers after it; returns the status.
async fn read_status(reader: &mut BufReader<TcpStream>) -> u16 {
    let mut line = String::new();
    tokio::time::timeout(Duration::from_secs(10), async {
        reader.read_line(&mut line).await.expect("read status line");
        let mut header = String::new();
        loop {
            header.clear();
            let n = reader.read_line(&mut header).await.expect("read header");
            if n == 0 || header == "\r\n" {
                break;
            }
        }
    })
    .await
    .expect("an answer within 10 s");
    line.split(' ')
        .nth(1)
        .and_then(|status| status.parse().ok())
        .unwrap_or_else(|| panic!("a status line, got {line:?}"))
}

/// Reads until the server closes the connection; returns how long that took.
async fn time_until_closed(stream: &mut TcpStream, limit: Duration) -> Duration {
    let start = Instant::now();
    let mut buffer = [0u8; 1024];
    loop {
        match tokio::time::timeout(
            limit.saturating_sub(start.elapsed()),
            stream.read(&mut buffer),
        )
        .await
        {
            Ok(Ok(0)) | Ok(Err(_)) => return start.elapsed(),
            Ok(Ok(_)) => continue,
            Err(_) => panic!("the connection is still open after {limit:?}"),
        }
    }
}

fn short_header_timeout() -> bangbang::server::ServerConfig {
    bangbang::server::ServerConfig {
        header_read_timeout: Duration::from_secs(1),
        ..Default::default()
    }
}

#[tokio::test]
async fn a_client_that_trickles_its_headers_is_cut_off_within_the_header_timeout() {
    let server = spawn_app_on(Default::default(), short_header_timeout()).await;
    let stream = TcpStream::connect(server.address).await.expect("connect");
    let (mut read, mut write) = stream.into_split();
    // One byte every 100 ms: the whole head would take over 4 s.
    let head = format!(
        "GET /healthz HTTP/1.1\r\nHost: {}\r\nX-Slow: yes\r\n\r\n",
        server.address
    );
    let trickle = tokio::spawn(async move {
        for byte in head.bytes() {
            if write.write_all(&[byte]).await.is_err() {
                return false;
            }
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        true
    });
    let start = Instant::now();
    let mut buffer = Vec::new();
    let closed = tokio::time::timeout(Duration::from_secs(3), read.read_to_end(&mut buffer)).await;
    assert!(closed.is_ok(), "the connection is closed within 3 s");
    let elapsed = start.elapsed();
    assert!(
        elapsed >= Duration::from_millis(900),
        "not before the timeout: {elapsed:?}"
    );
    let answer = String::from_utf8_lossy(&buffer);
    assert!(
        !answer.contains("200 OK"),
        "the slow request was not served: {answer}"
    );
    trickle.abort();
}

#[tokio::test]
async fn a_connection_that_sends_nothing_or_idles_is_closed_within_the_header_timeout() {
    let server = spawn_app_on(Default::default(), short_header_timeout()).await;
    let mut silent = TcpStream::connect(server.address).await.expect("connect");
    let elapsed = time_until_closed(&mut silent, Duration::from_secs(3)).await;
    assert!(elapsed >= Duration::from_millis(900), "{elapsed:?}");

    let mut idle = TcpStream::connect(server.address).await.expect("connect");
    idle.write_all(b"GET /healthz HTTP/1.1\r\nHost: test\r\n\r\n")
        .await
        .expect("send");
    let mut answer = [0u8; 256];
    let n = idle.read(&mut answer).await.expect("an answer");
    assert!(String::from_utf8_lossy(&answer[..n]).starts_with("HTTP/1.1 200"));
    time_until_closed(&mut idle, Duration::from_secs(3)).await;
}

#[tokio::test]
async fn requests_beyond_the_concurrency_limit_get_503_with_retry_after_not_a_hang() {
    let app = bangbang::http::Config {
        max_concurrent_requests: 2,
        ..Default::default()
    };
    let server = spawn_app_on(app, Default::default()).await;
    let holding = [
        PendingPost::start(server.address).await,
        PendingPost::start(server.address).await,
    ];
    let client = client();
    let url = format!("http://{}/solve?x0=8&v0=2&u_max=3", server.address);
    let start = Instant::now();
    for _ in 0..5 {
        let response = client
            .get(&url)
            .send()
            .await
            .expect("an answer, not a hang");
        assert_eq!(response.status(), 503);
        let retry_after = response
            .headers()
            .get("retry-after")
            .and_then(|value| value.to_str().ok())
            .and_then(|value| value.parse::<u64>().ok());
        assert!(
            retry_after.is_some_and(|seconds| seconds >= 1),
            "{retry_after:?}"
        );
        assert_eq!(
            response.headers()["content-type"],
            "application/problem+json"
        );
        let body: serde_json::Value = response.json().await.expect("a problem body");
        assert_eq!(body["status"], 503);
        assert_eq!(body["type"], "/problems/unavailable");
    }
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "shed at once, not queued"
    );
    for post in holding {
        assert_eq!(post.finish().await, 200, "the requests in flight complete");
    }
    let response = client.get(&url).send().await.expect("an answer");
    assert_eq!(response.status(), 200, "capacity is back");
}

#[tokio::test]
async fn a_request_over_the_time_limit_gets_503() {
    let app = bangbang::http::Config {
        request_timeout: Duration::from_millis(500),
        ..Default::default()
    };
    let server = spawn_app_on(app, Default::default()).await;
    let mut post = PendingPost::start(server.address).await;
    let start = Instant::now();
    let status = read_status(&mut post.reader).await;
    assert_eq!(status, 503);
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "{:?}",
        start.elapsed()
    );
}

fn assert_security_headers(path: &str, headers: &reqwest::header::HeaderMap) {
    let header = |name: &str| {
        headers
            .get(name)
            .and_then(|value| value.to_str().ok())
            .unwrap_or_else(|| panic!("{path} has {name}"))
            .to_owned()
    };
    let csp = header("content-security-policy");
    for directive in [
        "default-src 'self'",
        "script-src 'self'",
        "object-src 'none'",
        "base-uri 'none'",
        "frame-ancestors ",
    ] {
        assert!(csp.contains(directive), "{path}: {directive} in {csp}");
    }
    assert!(
        !csp.contains("unsafe-inline") && !csp.contains("unsafe-eval"),
        "{path}: {csp}"
    );
    assert_eq!(header("x-content-type-options"), "nosniff", "{path}");
    assert_eq!(
        header("referrer-policy"),
        "strict-origin-when-cross-origin",
        "{path}"
    );
}

#[tokio::test]
async fn the_page_its_assets_the_docs_and_the_api_carry_the_security_headers() {
    let server = spawn_app_on(Default::default(), Default::default()).await;
    let client = client();
    for path in [
        "/",
        "/app.js",
        "/styles.css",
        "/docs/",
        "/docs/swagger-ui-bundle.js",
        "/openapi.json",
        "/solve?x0=8&v0=2&u_max=3",
        "/solve?x0=8&v0=2&u_max=0",
        "/no-such-page",
    ] {
        let response = client
            .get(format!("http://{}{path}", server.address))
            .send()
            .await
            .expect("an answer");
        assert_security_headers(path, response.headers());
    }
    let csp = page_csp(&server).await;
    assert!(
        csp.contains("style-src 'self';"),
        "the page allows no inline style: {csp}"
    );
    assert!(
        csp.ends_with("frame-ancestors *"),
        "any site may embed the page: {csp}"
    );
}

/// The Content-Security-Policy header of the page at `/`.
async fn page_csp(server: &TestApp) -> String {
    let response = client()
        .get(format!("http://{}/", server.address))
        .send()
        .await
        .expect("the page");
    response.headers()["content-security-policy"]
        .to_str()
        .unwrap_or("")
        .to_owned()
}

#[tokio::test]
async fn frame_ancestors_is_configurable() {
    let app = bangbang::http::Config {
        frame_ancestors: "'self' https://school.example".to_owned(),
        ..Default::default()
    };
    let server = spawn_app_on(app, Default::default()).await;
    let csp = page_csp(&server).await;
    assert!(
        csp.ends_with("frame-ancestors 'self' https://school.example"),
        "{csp}"
    );
}

/// The binary, stopped (SIGKILL) if a test fails before it exits by itself.
struct Binary(Child);

impl Binary {
    /// Sends the binary SIGTERM, as a service manager stops it; returns when.
    fn terminate(&self) -> Instant {
        let status = Command::new("kill")
            .args(["-TERM", &self.0.id().to_string()])
            .status()
            .expect("run kill");
        assert!(status.success());
        Instant::now()
    }
}

impl Drop for Binary {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn start_binary(args: &[&str]) -> (Binary, SocketAddr) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_bangbang"))
        .args(args)
        .env("RUST_LOG", "warn")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start the binary");
    let stdout = child.stdout.take().expect("its stdout");
    let mut line = String::new();
    std::io::BufRead::read_line(&mut std::io::BufReader::new(stdout), &mut line)
        .expect("read the listening line");
    let address = line
        .trim()
        .strip_prefix("listening on http://")
        .and_then(|address| address.parse().ok())
        .unwrap_or_else(|| panic!("a listening line, got {line:?}"));
    (Binary(child), address)
}

#[tokio::test]
async fn on_sigterm_requests_in_flight_complete_new_connections_are_refused_and_the_process_exits()
{
    let (mut binary, address) =
        start_binary(&["serve", "--addr", "127.0.0.1:0", "--shutdown-grace", "5"]);
    let mut in_flight = Vec::new();
    for _ in 0..3 {
        in_flight.push(PendingPost::start(address).await);
    }
    let signalled = binary.terminate();

    // The listener is dropped at once: a new connection is refused.
    let mut refused = false;
    while signalled.elapsed() < Duration::from_secs(2) {
        if TcpStream::connect(address).await.is_err() {
            refused = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert!(refused, "new connections are refused after SIGTERM");

    tokio::time::sleep(Duration::from_millis(300)).await;
    for post in in_flight {
        assert_eq!(post.finish().await, 200, "a request in flight completes");
    }

    let deadline = Instant::now() + Duration::from_secs(5);
    let exit = loop {
        if let Some(exit) = binary.0.try_wait().expect("poll the process") {
            break exit;
        }
        assert!(
            Instant::now() < deadline,
            "the process exits once the requests are done"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert!(exit.success(), "a clean exit: {exit:?}");
}

#[tokio::test]
async fn after_the_grace_period_a_stuck_request_is_dropped_and_the_process_exits() {
    let (mut binary, address) = start_binary(&[
        "--addr",
        "127.0.0.1:0",
        "--shutdown-grace",
        "1",
        "--request-timeout",
        "60",
    ]);
    let _stuck = PendingPost::start(address).await;
    let signalled = binary.terminate();
    let exit = loop {
        if let Some(exit) = binary.0.try_wait().expect("poll the process") {
            break exit;
        }
        assert!(
            signalled.elapsed() < Duration::from_secs(4),
            "the process exits within the grace period and a margin"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert!(exit.success(), "{exit:?}");
    assert!(
        signalled.elapsed() >= Duration::from_millis(900),
        "it waited for the grace period"
    );
}

#[test]
fn the_healthcheck_subcommand_reports_a_running_server_and_a_missing_one() {
    let (binary, address) = start_binary(&["--addr", "127.0.0.1:0"]);
    let check = |address: &str| {
        Command::new(env!("CARGO_BIN_EXE_bangbang"))
            .args(["healthcheck", "--addr", address])
            .stderr(Stdio::null())
            .status()
            .expect("run healthcheck")
    };
    assert!(check(&address.to_string()).success());
    assert!(check(&format!("0.0.0.0:{}", address.port())).success());
    drop(binary);
    assert!(!check(&address.to_string()).success());
}

/// One token every 5 s and a burst of 3, so no refill can happen during the test.
fn slow_rate() -> bangbang::http::Config {
    bangbang::http::Config {
        rate_limit: Some(bangbang::http::middleware::ratelimit::RateLimit {
            per_second: 0.2,
            burst: 3,
        }),
        ..Default::default()
    }
}

fn client_from(local: std::net::IpAddr) -> reqwest::Client {
    client_builder()
        .local_address(local)
        .build()
        .expect("an HTTP client")
}

#[tokio::test]
async fn with_a_rate_limit_a_client_over_its_burst_gets_429_with_retry_after_and_others_do_not() {
    let server = spawn_app_on(slow_rate(), Default::default()).await;
    let url = format!("http://{}/solve?x0=8&v0=2&u_max=3", server.address);
    let first = client_from("127.0.0.1".parse().expect("an address"));
    for i in 0..3 {
        let response = first.get(&url).send().await.expect("an answer");
        assert_eq!(response.status(), 200, "request {i} is within the burst");
    }
    for _ in 0..3 {
        let response = first
            .get(&url)
            .header("origin", "https://teaching.example")
            .send()
            .await
            .expect("an answer");
        assert_eq!(response.status(), 429);
        let headers = response.headers();
        let retry_after = headers
            .get("retry-after")
            .and_then(|value| value.to_str().ok())
            .and_then(|value| value.parse::<u64>().ok());
        assert!(
            retry_after.is_some_and(|seconds| (1..=5).contains(&seconds)),
            "one token in at most 5 s: {retry_after:?}"
        );
        assert_eq!(headers["content-type"], "application/problem+json");
        assert_eq!(
            headers["access-control-allow-origin"], "*",
            "a page calling the API can read the refusal"
        );
        let body: serde_json::Value = response.json().await.expect("a problem body");
        assert_eq!(body["status"], 429);
        assert_eq!(body["type"], "/problems/too-many-requests");
        let detail = body["detail"].as_str().unwrap_or_default();
        assert!(detail.contains("0.2") && detail.contains('3'), "{detail}");
    }
    // Another client address has its own bucket.
    let second = client_from("127.0.0.2".parse().expect("an address"));
    let response = second.get(&url).send().await.expect("an answer");
    assert_eq!(response.status(), 200, "a second client is not limited");
}

#[tokio::test]
async fn without_a_rate_limit_one_address_may_send_a_classroom_of_requests() {
    let server = spawn_app_on(Default::default(), Default::default()).await;
    let url = format!("http://{}/solve?x0=8&v0=2&u_max=3", server.address);
    let client = client();
    // Thirty students' worth of slider frames from one NAT address.
    for i in 0..300 {
        let response = client.get(&url).send().await.expect("an answer");
        assert_eq!(response.status(), 200, "request {i}");
    }
}
