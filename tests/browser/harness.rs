//! The test bench: one chromedriver and one headless Chromium session for the whole binary,
//! and for each test a fresh application on a free loopback port and a fresh window.
//!
//! A fantoccini client belongs to the tokio runtime that created it, so the session and
//! every test body live on one process-wide runtime ([`runtime`]); the tests are plain
//! `#[test]` functions that block on it, and take turns at the browser.
//!
//! A test gets a new window at 1280×900 (its own DevTools target, so no emulated media or
//! viewport is left from the test before), every other window closed, cookies and the HTTP
//! cache cleared, the console log drained, and a server of its own (a new port is a new
//! origin, so storage starts empty). Chromium and chromedriver run under a small shell that
//! holds a pipe from this process: when the process ends, however it ends, the pipe closes
//! and the shell stops their whole process group and removes the profile.

use crate::support::{TestApp, spawn_app};
use fantoccini::{Client, ClientBuilder};
use hyper_util::client::legacy::connect::HttpConnector;
use serde_json::{Value, json};
use std::future::Future;
use std::net::TcpListener as StdTcpListener;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
pub const CHROMIUM: &str = "/usr/bin/chromium";
/// The flags every headless Chromium of these tests starts with: no window, no sandbox (a
/// container), and nothing that reaches the network or the disk on its own.
pub const HEADLESS: [&str; 7] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
];
const STARTUP_TIMEOUT: Duration = Duration::from_secs(30);
const WINDOW: (u32, u32) = (1280, 900);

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

    /// One Chrome DevTools Protocol command, through chromedriver, to the current window.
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

/// The runtime every browser test runs on, and the only one the session's client knows.
pub fn runtime() -> &'static tokio::runtime::Runtime {
    static RUNTIME: OnceLock<tokio::runtime::Runtime> = OnceLock::new();
    RUNTIME.get_or_init(|| {
        tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .enable_all()
            .build()
            .expect("a tokio runtime for the browser tests")
    })
}

/// Whether Chromium and chromedriver are installed. If not, a test under `CI` fails, and
/// elsewhere it prints a notice and passes.
pub fn browser_installed() -> bool {
    let installed = Path::new(CHROMEDRIVER).is_file() && Path::new(CHROMIUM).is_file();
    if !installed {
        crate::support::missing_tool(&format!(
            "browser tests need {CHROMIUM} and {CHROMEDRIVER} (Debian packages chromium and chromium-driver)"
        ));
    }
    installed
}

fn free_port() -> u16 {
    StdTcpListener::bind("127.0.0.1:0")
        .and_then(|listener| listener.local_addr())
        .map(|addr| addr.port())
        .expect("a free loopback port")
}

/// Where screenshots and other artifacts of the run go: `browser-artifacts/` in cargo's
/// target directory (`target/`, or `CARGO_TARGET_DIR` where that is set, as `.ci/run` does).
pub fn artifacts_dir() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let dir = target.join("browser-artifacts");
    std::fs::create_dir_all(&dir)
        .unwrap_or_else(|err| panic!("cannot create {}: {err}", dir.display()));
    dir
}

/// Runs chromedriver (and so Chromium) in a process group of its own, under a shell that
/// waits for its stdin to close: at the end of this process it stops the group (TERM,
/// then KILL for anything left) and removes the profile. Nothing else ever closes the
/// pipe: the child handle lives as long as the process.
const WATCHDOG: &str = r#"
trap : TERM
"$1" --port="$2" </dev/null >/dev/null 2>&1 &
read -r _ || true
kill -TERM 0
wait
sleep 1
rm -rf "$3"
kill -KILL 0
"#;

/// The session of this binary: one, unless a test leaves it unusable.
struct Browser {
    client: Client,
    driver: String,
    session: String,
    http: reqwest::Client,
    _watchdog: Child,
}

async fn start_browser() -> Browser {
    static STARTS: AtomicUsize = AtomicUsize::new(0);
    let port = free_port();
    // Its own profile: a browser replaced after a failure has its profile removed late.
    let profile = std::env::temp_dir().join(format!(
        "bangbang-browser-{}-{}",
        std::process::id(),
        STARTS.fetch_add(1, Ordering::Relaxed)
    ));
    let watchdog = Command::new("sh")
        .args(["-c", WATCHDOG, "watchdog", CHROMEDRIVER])
        .arg(port.to_string())
        .arg(&profile)
        .process_group(0)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start chromedriver");
    bangbang::http::lti::outbound::install_tls();
    let http = reqwest::Client::builder()
        .no_proxy()
        .timeout(Duration::from_secs(30))
        .build()
        .expect("an HTTP client");
    let driver = format!("http://127.0.0.1:{port}");
    let started = Instant::now();
    loop {
        let ready = http.get(format!("{driver}/status")).send().await;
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
    let client = ClientBuilder::new(HttpConnector::new())
        .capabilities(capabilities(&profile))
        .connect(&driver)
        .await
        .expect("a Chromium session");
    let session = client
        .session_id()
        .await
        .expect("session id")
        .expect("the session has an id");
    Browser {
        client,
        driver,
        session,
        http,
        _watchdog: watchdog,
    }
}

fn capabilities(profile: &Path) -> serde_json::Map<String, Value> {
    let args = HEADLESS
        .iter()
        .chain(&[
            "--disable-quic",
            "--disable-extensions",
            "--window-size=1280,900",
        ])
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

impl Browser {
    /// A new window as the current one, every other window closed, and nothing left of the
    /// tests before it. An error means the browser no longer answers as it should.
    async fn fresh_page(&self, app: &TestApp) -> Result<Page, String> {
        let client = &self.client;
        let failed = |what: &'static str| move |error| format!("{what}: {error}");
        let old = client
            .windows()
            .await
            .map_err(failed("the window handles"))?;
        let new = client
            .new_window(false)
            .await
            .map_err(failed("a new window"))?
            .handle;
        for handle in old {
            client
                .switch_to_window(handle)
                .await
                .map_err(failed("switch to an old window"))?;
            client
                .close_window()
                .await
                .map_err(failed("close an old window"))?;
        }
        client
            .switch_to_window(new)
            .await
            .map_err(failed("switch to the new window"))?;
        client
            .set_window_size(WINDOW.0, WINDOW.1)
            .await
            .map_err(failed("the window size"))?;
        let page = Page {
            client: client.clone(),
            base: format!("http://{}", app.address),
            driver: self.driver.clone(),
            session: self.session.clone(),
            http: self.http.clone(),
        };
        for cmd in ["Network.clearBrowserCookies", "Network.clearBrowserCache"] {
            page.http
                .post(format!(
                    "{}/session/{}/goog/cdp/execute",
                    page.driver, page.session
                ))
                .json(&json!({ "cmd": cmd, "params": {} }))
                .send()
                .await
                .and_then(|response| response.error_for_status())
                .map_err(|error| format!("{cmd}: {error}"))?;
        }
        page.browser_log().await;
        Ok(page)
    }
}

/// Runs `body` against a fresh application and a fresh window of the binary's browser,
/// one test at a time. Skips (returns) when Chromium or chromedriver is missing, unless
/// `CI` is set, where that is a failure. A panic in `body` fails the test and leaves the
/// browser to the next one.
pub fn with_page<F, Fut>(body: F)
where
    F: FnOnce(Page) -> Fut,
    Fut: Future<Output = ()> + Send + 'static,
{
    if !browser_installed() {
        return;
    }
    // Holding the browser is holding the turn at it.
    static BROWSER: tokio::sync::Mutex<Option<Browser>> = tokio::sync::Mutex::const_new(None);
    runtime().block_on(async move {
        let mut browser = BROWSER.lock().await;
        let app = spawn_app().await;
        let mut page = match browser.as_ref() {
            Some(running) => running.fresh_page(&app).await,
            None => Err("not started yet".to_owned()),
        };
        if let Err(why) = &page {
            // A browser left unusable by the test before (a renderer that no longer
            // answers) is replaced, so that one failure does not fail the tests after it.
            if browser.take().is_some() {
                eprintln!("the browser is restarted ({why})");
            }
            let started = browser.insert(start_browser().await);
            page = started.fresh_page(&app).await;
        }
        let page = page.unwrap_or_else(|why| panic!("a fresh page in a new browser: {why}"));
        // The body runs as its own task so that a failing assertion is caught here, after
        // which the server is stopped and the turn passed on.
        let outcome = tokio::spawn(body(page)).await;
        app.stop().await;
        if let Err(error) = outcome {
            // Panicked again here, on the test's thread, so that the test's captured
            // output has the message: the runtime's threads print into the output of the
            // test that happened to start them.
            match error.try_into_panic() {
                Ok(panic) => {
                    let message = panic
                        .downcast_ref::<String>()
                        .map(String::as_str)
                        .or_else(|| panic.downcast_ref::<&str>().copied())
                        .unwrap_or("(a panic without a message)");
                    panic!("{message}");
                }
                Err(error) => panic!("the test body did not finish: {error}"),
            }
        }
    });
}
