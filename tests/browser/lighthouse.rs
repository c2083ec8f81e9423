//! Lighthouse on every page a person opens, in its default phone emulation (a mid-range phone
//! on a slow 4G link, the CPU slowed four times), one page after the other in one Chromium.
//!
//! Accessibility, best practices and SEO are audits of what the page is, so they are asserted:
//! each must score 100 (`/embed` is no search result and says so to crawlers, so its SEO is not
//! asked). So is the layout shift: it is what the page does while its late content lands, and
//! must stay under 0.1. Performance is a measurement of this machine at this moment (other work
//! on the CPUs moves it), so it is printed, with the metrics behind it, and not asserted.
//!
//! The shift is only measured if the late content lands while Lighthouse watches: each page
//! names the requests of its idle-time work, which must be among the finished ones of the run.
//!
//! Lighthouse comes from npm (`.ci/run` installs it into `.ci/node_modules`; the
//! `LIGHTHOUSE_CLI` environment variable may point at another `cli/index.js`) and drives a
//! Chromium (`/usr/bin/chromium`, headless, a fresh profile) that the test starts once.

use crate::harness::{CHROMIUM, HEADLESS};
use crate::support::spawn_app;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A page to audit.
struct Audited {
    path: &'static str,
    /// The categories that must score 100.
    categories: &'static [&'static str],
    /// Parts of the addresses the page's idle-time work asks, each of which must have been
    /// answered within the audit (so the shift it may cause is measured).
    late: &'static [&'static str],
}

const ALL: &[&str] = &["accessibility", "best-practices", "seo"];

/// Every page, one line each. On `/` the idle-time work is the welcome's batch and the
/// worked examples' answers (example b is the start x0 = −5, v0 = −1, u_max = 10); on another
/// model's page it is that model's worked examples (the last one's request is named).
const PAGES: &[Audited] = &[
    Audited {
        path: "/?x0=8&v0=2&u_max=3",
        categories: ALL,
        late: &["/solve/batch", "x0=-5&v0=-1&u_max=10"],
    },
    Audited {
        path: "/?model=jerk",
        categories: ALL,
        late: &["/jerk/solve?x0=0&v0=2&j_max=3"],
    },
    Audited {
        path: "/?model=oscillator",
        categories: ALL,
        late: &["/oscillator/solve?x0=0&v0=3&omega=1&u_max=1"],
    },
    Audited {
        path: "/?model=crane",
        categories: ALL,
        late: &["/crane/solve?x_target=-4&a_max=0.5&length=2"],
    },
    Audited {
        path: "/?model=axes",
        categories: ALL,
        late: &["/axes/solve?x0=0%2C0&x_target=2%2C2&v_max=2%2C2&a_max=1%2C3"],
    },
    Audited {
        path: "/embed?x0=8&v0=2&u_max=3",
        categories: &["accessibility", "best-practices"],
        late: &[],
    },
    Audited {
        path: "/docs/",
        categories: ALL,
        late: &[],
    },
    // The exercises: the student's problem ({exercise}: the code of [`EXERCISE`]) and the
    // teacher's builder, each of which asks for its problem once loaded.
    Audited {
        path: "/exercise/play?e={exercise}&seed=7",
        categories: ALL,
        late: &["/exercise/problem"],
    },
    Audited {
        path: "/exercise/new",
        categories: ALL,
        late: &["/exercise/problem"],
    },
];

/// The exercise the play page is audited with.
const EXERCISE: &str = r#"{"model": "double", "ask": ["first_control", "t_switch", "switch_point"],
    "ranges": {"x0": [-8, 8], "v0": [-4, 4]}, "fixed": {"u_max": 2}, "step": 0.5, "title": "Stop the cart"}"#;

/// The largest cumulative layout shift allowed (Lighthouse's and Web Vitals' "good").
const MAX_CLS: f64 = 0.1;

/// Lighthouse's command-line entry, or `None` (with a notice) where it or Chromium is not
/// installed, which under `CI` is a failure.
fn lighthouse_cli() -> Option<PathBuf> {
    let path = std::env::var_os("LIGHTHOUSE_CLI")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join(".ci/node_modules/lighthouse/cli/index.js")
        });
    let node = Command::new("node").arg("--version").output().is_ok();
    let missing = if !path.is_file() {
        Some(format!(
            "Lighthouse is not at {} (npm install --prefix .ci lighthouse)",
            path.display()
        ))
    } else if !node {
        Some("Lighthouse needs node on the PATH".to_owned())
    } else if !Path::new(CHROMIUM).exists() {
        Some(format!("Lighthouse needs {CHROMIUM}"))
    } else {
        None
    };
    match missing {
        None => Some(path),
        Some(message) => {
            crate::support::missing_tool(&message);
            None
        }
    }
}

/// The one Chromium of the run, listening for DevTools on a loopback port; killed and its
/// profile removed when dropped, also when the test panics.
struct Browser {
    child: Child,
    scratch: PathBuf,
    port: u16,
}

impl Browser {
    fn start(scratch: PathBuf) -> Browser {
        let profile = scratch.join("profile");
        std::fs::create_dir_all(&profile).expect("a profile directory");
        let child = Command::new(CHROMIUM)
            .args(HEADLESS)
            .args([
                "--remote-debugging-address=127.0.0.1",
                "--remote-debugging-port=0",
            ])
            .arg(format!("--user-data-dir={}", profile.display()))
            .arg("about:blank")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("Chromium starts");
        let mut browser = Browser {
            child,
            scratch,
            port: 0,
        };
        // Chromium writes the port it chose, then the browser's target, to this file.
        let active = profile.join("DevToolsActivePort");
        let deadline = Instant::now() + Duration::from_secs(30);
        while browser.port == 0 {
            assert!(
                Instant::now() < deadline,
                "Chromium opened no DevTools port in 30 s"
            );
            browser.port = std::fs::read_to_string(&active)
                .ok()
                .and_then(|text| text.lines().next()?.trim().parse().ok())
                .unwrap_or(0);
            std::thread::sleep(Duration::from_millis(100));
        }
        browser
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.scratch);
    }
}

/// Runs Lighthouse (phone preset) on `url` in `browser`, and returns its report.
fn audit(cli: &Path, browser: &Browser, url: &str) -> Value {
    let report = browser.scratch.join("report.json");
    let _ = std::fs::remove_file(&report);
    let output = Command::new("node")
        .arg(cli)
        .arg(url)
        .args(["--quiet", "--output=json", "--max-wait-for-load=60000"])
        .arg(format!("--port={}", browser.port))
        .arg(format!("--output-path={}", report.display()))
        .output()
        .expect("node starts");
    assert!(
        output.status.success(),
        "Lighthouse failed on {url}: {}\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
    let text = std::fs::read_to_string(&report).expect("Lighthouse wrote its report");
    serde_json::from_str(&text).expect("a JSON report")
}

/// The audits of `category` that cost points, to say what to fix.
fn failing(report: &Value, category: &str) -> Vec<String> {
    report["categories"][category]["auditRefs"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|audit| audit["weight"].as_f64() > Some(0.0))
        .filter_map(|audit| audit["id"].as_str())
        .filter(|id| {
            report["audits"][id]["score"]
                .as_f64()
                .is_some_and(|s| s < 1.0)
        })
        .map(|id| format!("{id}: {}", report["audits"][id]["title"]))
        .collect()
}

/// What is wrong with one page's report, as sentences; empty when nothing is.
fn check(page: &Audited, report: &Value) -> Vec<String> {
    let score = |category: &str| report["categories"][category]["score"].as_f64();
    let metric = |audit: &str| {
        report["audits"][audit]["displayValue"]
            .as_str()
            .unwrap_or("?")
            .to_owned()
    };
    let cls = report["audits"]["cumulative-layout-shift"]["numericValue"].as_f64();
    println!(
        "Lighthouse {} (phone) on {}: performance {:?}, accessibility {:?}, best practices {:?}, \
         SEO {:?}; FCP {}, LCP {}, TBT {}, CLS {}, speed index {}",
        report["lighthouseVersion"].as_str().unwrap_or("?"),
        page.path,
        score("performance").map(|s| s * 100.0),
        score("accessibility").map(|s| s * 100.0),
        score("best-practices").map(|s| s * 100.0),
        score("seo").map(|s| s * 100.0),
        metric("first-contentful-paint"),
        metric("largest-contentful-paint"),
        metric("total-blocking-time"),
        metric("cumulative-layout-shift"),
        metric("speed-index"),
    );
    let mut problems = Vec::new();
    for category in page.categories {
        if score(category) != Some(1.0) {
            problems.push(format!(
                "{}: {category} {:?}, {:?}",
                page.path,
                score(category),
                failing(report, category)
            ));
        }
    }
    if !cls.is_some_and(|cls| cls < MAX_CLS) {
        problems.push(format!(
            "{}: cumulative layout shift {cls:?}, not under {MAX_CLS}",
            page.path
        ));
    }
    let answered: Vec<&str> = report["audits"]["network-requests"]["details"]["items"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|request| request["finished"] == Value::Bool(true))
        .filter(|request| request["statusCode"].as_u64() == Some(200))
        .filter_map(|request| request["url"].as_str())
        .collect();
    for late in page.late {
        if !answered.iter().any(|url| url.contains(late)) {
            problems.push(format!(
                "{}: the idle-time request {late:?} was not answered while Lighthouse watched",
                page.path
            ));
        }
    }
    problems
}

#[test]
fn every_page_scores_100_for_accessibility_best_practices_and_seo_on_a_phone_without_layout_shift()
{
    let Some(cli) = lighthouse_cli() else {
        return;
    };
    crate::harness::runtime().block_on(audit_every_page(cli));
}

async fn audit_every_page(cli: PathBuf) {
    let app = spawn_app().await;
    let base = format!("http://{}", app.address);
    let created: Value = app
        .post_json("/exercise", EXERCISE)
        .await
        .json()
        .await
        .expect("the exercise");
    let exercise = created["code"].as_str().expect("its code").to_owned();
    let scratch = std::env::temp_dir().join(format!("bangbang-lighthouse-{}", std::process::id()));
    // Lighthouse runs in a blocking task while the server answers on this runtime.
    let run = tokio::task::spawn_blocking(move || {
        let browser = Browser::start(scratch);
        PAGES
            .iter()
            .flat_map(|page| {
                check(
                    page,
                    &audit(
                        &cli,
                        &browser,
                        &format!("{base}{}", page.path.replace("{exercise}", &exercise)),
                    ),
                )
            })
            .collect::<Vec<String>>()
    });
    let problems = tokio::time::timeout(Duration::from_secs(480), run).await;
    app.stop().await;
    let problems = problems
        .expect("Lighthouse finishes every page within 8 minutes")
        .expect("the Lighthouse task");
    assert_eq!(problems, Vec::<String>::new(), "{problems:#?}");
}
