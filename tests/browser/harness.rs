//! The test bench: the real application on a free loopback port, a chromedriver child process on
//! another, and one headless Chromium session driven through fantoccini.
//!
//! Everything a test starts is stopped by [`with_page`], also when the test panics: the session
//! is closed (which quits Chromium), then chromedriver is killed and its profile directory removed.

use fantoccini::{Client, ClientBuilder};
use hyper_util::client::legacy::connect::HttpConnector;
use serde_json::{Value, json};
use std::future::Future;
use std::net::TcpListener as StdTcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
const CHROMIUM: &str = "/usr/bin/chromium";
const STARTUP_TIMEOUT: Duration = Duration::from_secs(30);

/// What a test body gets: the browser, the page's base URL and a way to reach chromedriver
/// directly (for the browser log and DevTools commands that WebDriver has no verb for).
#[derive(Clone)]
pub struct Page {
    pub client: Client,
    pub base: String,
    driver: String,
    session: String,
    http: reqwest::Client,
}

impl Page {
    pub fn url(&self, path: &str) -> String {
        format!("{}{}", self.base, path)
    }

    /// The browser's console messages since the last call (chromedriver's log endpoint).
    pub async fn browser_log(&self) -> Vec<Value> {
        let answer: Value = self
            .http
            .post(format!("{}/session/{}/se/log", self.driver, self.session))
            .json(&json!({ "type": "browser" }))
            .send()
            .await
            .expect("chromedriver answers the log request")
            .json()
            .await
            .expect("the log is JSON");
        answer["value"].as_array().cloned().unwrap_or_default()
    }

    /// One Chrome DevTools Protocol command, through chromedriver.
    pub async fn cdp(&self, cmd: &str, params: Value) -> Value {
        let answer: Value = self
            .http
            .post(format!(
                "{}/session/{}/goog/cdp/execute",
                self.driver, self.session
            ))
            .json(&json!({ "cmd": cmd, "params": params }))
            .send()
            .await
            .expect("chromedriver answers the CDP request")
            .json()
            .await
            .expect("the CDP answer is JSON");
        assert!(
            answer["value"].get("error").is_none(),
            "CDP {cmd} failed: {answer}"
        );
        answer["value"].clone()
    }

    /// GET a JSON document from the application, outside the browser.
    pub async fn api_json(&self, path_and_query: &str) -> Value {
        self.http
            .get(self.url(path_and_query))
            .send()
            .await
            .expect("the API answers")
            .json()
            .await
            .expect("the API answers JSON")
    }
}

fn installed(path: &str) -> bool {
    Path::new(path).is_file()
}

fn free_port() -> u16 {
    StdTcpListener::bind("127.0.0.1:0")
        .and_then(|listener| listener.local_addr())
        .map(|addr| addr.port())
        .expect("a free loopback port")
}

/// Where screenshots and other artifacts of the run go: `target/browser-artifacts/`.
pub fn artifacts_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target")
        .join("browser-artifacts");
    std::fs::create_dir_all(&dir).expect("create target/browser-artifacts");
    dir
}

struct Driver {
    child: Child,
    profile: PathBuf,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.profile);
    }
}

async fn start_driver(http: &reqwest::Client) -> (Driver, String) {
    static PROFILES: AtomicUsize = AtomicUsize::new(0);
    let port = free_port();
    let profile = std::env::temp_dir().join(format!(
        "bangbang-browser-{}-{}",
        std::process::id(),
        PROFILES.fetch_add(1, Ordering::Relaxed)
    ));
    let child = Command::new(CHROMEDRIVER)
        .arg(format!("--port={port}"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start chromedriver");
    let driver = Driver { child, profile };
    let url = format!("http://127.0.0.1:{port}");
    let started = Instant::now();
    loop {
        let ready = http.get(format!("{url}/status")).send().await;
        if let Ok(response) = ready
            && let Ok(status) = response.json::<Value>().await
            && status["value"]["ready"] == json!(true)
        {
            break;
        }
        assert!(
            started.elapsed() < STARTUP_TIMEOUT,
            "chromedriver did not become ready on port {port}"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    (driver, url)
}

fn capabilities(profile: &Path) -> serde_json::Map<String, Value> {
    let args = [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--disable-quic",
        "--disable-extensions",
        "--window-size=1280,900",
    ]
    .iter()
    .map(|arg| (*arg).to_owned())
    .chain([format!("--user-data-dir={}", profile.display())])
    .collect::<Vec<_>>();
    let value = json!({
        "browserName": "chrome",
        "goog:chromeOptions": { "binary": CHROMIUM, "args": args },
        "goog:loggingPrefs": { "browser": "ALL" },
        "pageLoadStrategy": "normal",
        // Generous: axe over the whole API reference takes tens of seconds on a busy
        // two-core machine, and a slow machine is not what these tests are about.
        "timeouts": { "script": 120_000, "pageLoad": 120_000 },
    });
    value.as_object().cloned().unwrap_or_default()
}

/// Runs `body` against a fresh application and browser. Skips (returns) when Chromium or
/// chromedriver is missing, unless `CI` is set, where that is a failure.
pub async fn with_page<F, Fut>(body: F)
where
    F: FnOnce(Page) -> Fut,
    Fut: Future<Output = ()> + Send + 'static,
{
    if !(installed(CHROMEDRIVER) && installed(CHROMIUM)) {
        let message = format!(
            "browser tests need {CHROMIUM} and {CHROMEDRIVER} (Debian packages chromium and chromium-driver)"
        );
        if std::env::var_os("CI").is_some() {
            panic!("{message}, and CI is set");
        }
        eprintln!("SKIPPED: {message}");
        return;
    }

    let app = App::start().await;
    let addr = app.addr;

    let http = reqwest::Client::builder()
        .timeout(Duration::from_secs(30))
        .build()
        .expect("an HTTP client");
    let (driver, driver_url) = start_driver(&http).await;
    let client = ClientBuilder::new(HttpConnector::new())
        .capabilities(capabilities(&driver.profile))
        .connect(&driver_url)
        .await
        .expect("a Chromium session");
    let session = client
        .session_id()
        .await
        .expect("session id")
        .expect("the session has an id");
    let page = Page {
        client: client.clone(),
        base: format!("http://{addr}"),
        driver: driver_url,
        session,
        http,
    };

    // The body runs as its own task so that a failing assertion still lets us close the browser.
    let outcome = tokio::spawn(body(page)).await;
    let _ = client.close().await;
    drop(driver);
    app.stop().await;
    if let Err(error) = outcome {
        match error.try_into_panic() {
            Ok(panic) => std::panic::resume_unwind(panic),
            Err(error) => panic!("the test body did not finish: {error}"),
        }
    }
}

/// The application with its default configuration, served on a free loopback port until
/// [`App::stop`].
pub struct App {
    pub addr: std::net::SocketAddr,
    stop: tokio::sync::oneshot::Sender<()>,
    server: tokio::task::JoinHandle<std::io::Result<()>>,
}

impl App {
    pub async fn start() -> App {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
            .await
            .expect("bind the application to a free port");
        let addr = listener.local_addr().expect("local address");
        let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
        let server = tokio::spawn(bangbang::server::serve(
            listener,
            bangbang::http::app(bangbang::http::Config::default()),
            async {
                let _ = stopped.await;
            },
        ));
        App { addr, stop, server }
    }

    /// Stops serving and waits for the server to finish.
    pub async fn stop(self) {
        let _ = self.stop.send(());
        let _ = self.server.await;
    }
}
