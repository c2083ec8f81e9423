//! The one way a test starts a server: the real application (the router `main` serves, on
//! the server `main` runs) on a free loopback port, and small request helpers.
//!
//! Every test binary includes this module with `#[path = "../support/mod.rs"] mod support;`.

// Each binary uses a part of this module; the rest would be reported as dead code there.
#![allow(dead_code)]

use std::net::SocketAddr;

/// A server started by [`spawn_app`] and its kin. It stops when dropped; [`TestApp::stop`]
/// also waits until it has.
pub struct TestApp {
    pub address: SocketAddr,
    pub client: reqwest::Client,
    shutdown: tokio::sync::oneshot::Sender<()>,
    server: tokio::task::JoinHandle<std::io::Result<()>>,
}

impl TestApp {
    pub fn url(&self, path_and_query: &str) -> String {
        format!("http://{}{}", self.address, path_and_query)
    }

    pub async fn get(&self, path_and_query: &str) -> reqwest::Response {
        self.client
            .get(self.url(path_and_query))
            .send()
            .await
            .expect("the server answers")
    }

    pub async fn post_json(&self, path: &str, body: &str) -> reqwest::Response {
        self.client
            .post(self.url(path))
            .header("content-type", "application/json")
            .body(body.to_owned())
            .send()
            .await
            .expect("the server answers")
    }

    pub async fn get_json(&self, path_and_query: &str) -> serde_json::Value {
        let response = self.get(path_and_query).await;
        assert_eq!(response.status(), 200, "GET {path_and_query}");
        response.json().await.expect("a JSON body")
    }

    /// GETs `path_and_query` and POSTs the same parameters to its path as a JSON object (see
    /// [`query_as_json`]); asserts that both answer 200 with the same JSON, and returns it.
    pub async fn get_and_post_json(&self, path_and_query: &str) -> serde_json::Value {
        let by_get = self.get_json(path_and_query).await;
        let (path, query) = path_and_query
            .split_once('?')
            .unwrap_or((path_and_query, ""));
        let body = query_as_json(query).to_string();
        let response = self.post_json(path, &body).await;
        assert_eq!(response.status(), 200, "POST {path} {body}");
        let by_post: serde_json::Value = response.json().await.expect("a JSON body");
        assert_eq!(by_get, by_post, "GET {path_and_query} and POST {body}");
        by_get
    }

    /// GETs a CSV answer of numbers: asserts 200, a `text/csv` content type and the `header`
    /// line, and returns the rows and the response's headers.
    pub async fn get_csv(
        &self,
        path_and_query: &str,
        header: &str,
    ) -> (Vec<Vec<f64>>, reqwest::header::HeaderMap) {
        let response = self.get(path_and_query).await;
        assert_eq!(response.status(), 200, "GET {path_and_query}");
        let headers = response.headers().clone();
        let content_type = headers
            .get("content-type")
            .and_then(|value| value.to_str().ok())
            .unwrap_or_default();
        assert!(content_type.starts_with("text/csv"), "{content_type}");
        let text = response.text().await.expect("a CSV body");
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some(header),
            "the CSV header of {path_and_query}"
        );
        let rows = lines
            .map(|line| {
                line.split(',')
                    .map(|cell| cell.parse().unwrap_or_else(|_| panic!("a number: {line}")))
                    .collect()
            })
            .collect();
        (rows, headers)
    }

    /// GETs `path_and_query` and asserts a problem response (see [`expect_problem`]).
    pub async fn get_problem(
        &self,
        path_and_query: &str,
        status: u16,
        parameter: Option<&str>,
    ) -> serde_json::Value {
        expect_problem(self.get(path_and_query).await, status, parameter).await
    }

    /// POSTs `body` as JSON to `path` and asserts a problem response (see [`expect_problem`]).
    pub async fn post_problem(
        &self,
        path: &str,
        body: &str,
        status: u16,
        parameter: Option<&str>,
    ) -> serde_json::Value {
        expect_problem(self.post_json(path, body).await, status, parameter).await
    }

    /// Sends each request of `table`, one a line (blank lines skipped), and asserts its problem
    /// response (see [`expect_problem`]); returns the problems' bodies in order. A line is
    /// `GET status parameter path?query` or `POST status parameter path body` (the body is the
    /// rest of the line, JSON, possibly empty), with `-` where no parameter is named.
    pub async fn refusals(&self, table: &str) -> Vec<serde_json::Value> {
        let mut bodies = Vec::new();
        for line in table.lines().map(str::trim).filter(|line| !line.is_empty()) {
            let mut rest = line;
            let mut word = || {
                let (word, after) = rest.split_once(' ').unwrap_or((rest, ""));
                rest = after.trim_start();
                word
            };
            let (method, status, parameter, target) = (word(), word(), word(), word());
            let status = status
                .parse()
                .unwrap_or_else(|_| panic!("a status: {line}"));
            let parameter = Some(parameter).filter(|&name| name != "-");
            bodies.push(match method {
                "GET" if rest.is_empty() => self.get_problem(target, status, parameter).await,
                "POST" => self.post_problem(target, rest, status, parameter).await,
                _ => panic!("GET status parameter target, or POST … body: {line}"),
            });
        }
        bodies
    }

    /// Stops serving and waits for the server to finish.
    pub async fn stop(self) {
        let _ = self.shutdown.send(());
        let _ = self.server.await;
    }
}

/// Binds port 0, serves the same application `main` serves, and stops it when the
/// returned value is dropped.
pub async fn spawn_app() -> TestApp {
    spawn_app_with(bangbang::http::Config::default()).await
}

/// [`spawn_app`] with application settings of its own.
pub async fn spawn_app_with(config: bangbang::http::Config) -> TestApp {
    spawn_server(bangbang::http::app(config), Default::default()).await
}

/// [`spawn_app`] with application and server (timeouts, limits) settings of its own.
pub async fn spawn_app_on(
    config: bangbang::http::Config,
    server: bangbang::server::ServerConfig,
) -> TestApp {
    spawn_server(bangbang::http::app(config), server).await
}

/// Serves `router` (the application, or a test's own site) on the application's server.
pub async fn spawn_server(
    router: axum::Router,
    settings: bangbang::server::ServerConfig,
) -> TestApp {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind port 0");
    let address = listener.local_addr().expect("bound address");
    let (shutdown, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(bangbang::server::serve_with(
        listener,
        router,
        async move {
            let _ = stopped.await;
        },
        settings,
    ));
    bangbang::http::lti::outbound::install_tls();
    TestApp {
        address,
        client: reqwest::Client::builder()
            .no_proxy()
            .build()
            .expect("an HTTP client"),
        shutdown,
        server,
    }
}

/// Asserts an RFC 9457 problem response and returns its body.
pub async fn expect_problem(
    response: reqwest::Response,
    status: u16,
    parameter: Option<&str>,
) -> serde_json::Value {
    assert_eq!(response.status().as_u16(), status, "status");
    let content_type = response
        .headers()
        .get("content-type")
        .and_then(|value| value.to_str().ok())
        .unwrap_or("")
        .to_owned();
    assert_eq!(content_type, "application/problem+json");
    let body: serde_json::Value = response.json().await.expect("a JSON problem body");
    for field in ["type", "title", "detail"] {
        assert!(body[field].is_string(), "problem has a {field}: {body}");
    }
    assert_eq!(body["status"], status);
    if let Some(parameter) = parameter {
        assert_eq!(body["parameter"], parameter, "{body}");
        let detail = body["detail"].as_str().unwrap_or("");
        assert!(
            detail.contains(parameter),
            "detail names {parameter}: {detail}"
        );
    }
    body
}

/// A query string as the JSON object a POST sends for it: a whole number as an integer, another
/// number as a float, `true` and `false` as booleans, a comma-separated list of numbers as an array, anything else as a string.
pub fn query_as_json(query: &str) -> serde_json::Value {
    let scalar = |text: &str| match text {
        "true" => serde_json::Value::Bool(true),
        "false" => serde_json::Value::Bool(false),
        _ => text.parse::<i64>().map_or_else(
            |_| {
                text.parse::<f64>()
                    .map_or_else(|_| text.into(), serde_json::Value::from)
            },
            serde_json::Value::from,
        ),
    };
    query
        .split('&')
        .filter(|pair| !pair.is_empty())
        .map(|pair| {
            let (name, text) = pair.split_once('=').unwrap_or((pair, ""));
            let value = if text.contains(',') {
                text.split(',').map(scalar).collect()
            } else {
                scalar(text)
            };
            (name.to_owned(), value)
        })
        .collect::<serde_json::Map<_, _>>()
        .into()
}

/// A column of a columnar answer (`/trajectory` and its kin) as numbers.
pub fn column(body: &serde_json::Value, name: &str) -> Vec<f64> {
    body[name]
        .as_array()
        .unwrap_or_else(|| panic!("{name} is an array"))
        .iter()
        .map(number)
        .collect()
}

/// Several columns of a columnar answer at once: `let [t, x] = columns(&body, ["t", "x"]);`.
pub fn columns<const N: usize>(body: &serde_json::Value, names: [&str; N]) -> [Vec<f64>; N] {
    names.map(|name| column(body, name))
}

/// The columns `names` of a trajectory answer, the first its times: asserts that every column
/// has a sample at each time, that the times rise, and that each of the solution's
/// `switch_times` is one of them.
pub fn sampled_columns<const N: usize>(
    body: &serde_json::Value,
    names: [&str; N],
) -> [Vec<f64>; N] {
    let columns = columns(body, names);
    let t = &columns[0];
    for (name, column) in names.iter().zip(&columns) {
        assert_eq!(column.len(), t.len(), "{name}: a sample at each time");
    }
    assert!(t.windows(2).all(|w| w[0] < w[1]), "the times rise");
    for switch in column(&body["solution"], "switch_times") {
        assert!(t.contains(&switch), "switch {switch} sampled");
    }
    columns
}

pub fn number(value: &serde_json::Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("a number, got {value}"))
}

/// Whether CI is set: there a missing tool is a failure, not a skip.
pub fn in_ci() -> bool {
    std::env::var_os("CI").is_some()
}

/// What a test does when a tool it needs is missing: under CI it fails with `message`,
/// elsewhere it prints a notice (and the caller returns).
pub fn missing_tool(message: &str) {
    assert!(!in_ci(), "{message}, and CI is set");
    eprintln!("SKIPPED: {message}");
}

/// Whether `program args` runs and exits 0, its output discarded. Where it does not, the test
/// that needs it fails under CI and elsewhere prints `missing` (see [`missing_tool`]).
pub fn tool_runs(program: &str, args: &[&str], missing: &str) -> bool {
    let runs = std::process::Command::new(program)
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|status| status.success());
    if !runs {
        missing_tool(missing);
    }
    runs
}
