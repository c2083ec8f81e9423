//! Lighthouse on `/`, in its mobile configuration (issue 12: it stays at 100 in its four
//! categories).
//!
//! Accessibility, best practices and SEO are audits of what the page is, so they are
//! asserted: each must score 100. Performance is a measurement of this machine at this
//! moment (other work on the CPUs moves it), so it is reported, with the metrics behind it,
//! and not asserted.
//!
//! Lighthouse comes from npm (`.ci/run` installs it into `.ci/node_modules`; the
//! `LIGHTHOUSE_CLI` environment variable may point at another `cli/index.js`) and starts
//! its own Chromium (`/usr/bin/chromium`), headless, with a fresh profile.

use crate::harness::CHROMIUM;
use crate::support::spawn_app;
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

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
    } else if !std::path::Path::new(CHROMIUM).exists() {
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

#[test]
fn lighthouse_scores_100_for_accessibility_best_practices_and_seo_and_reports_performance() {
    let Some(cli) = lighthouse_cli() else {
        return;
    };
    crate::harness::runtime().block_on(audit(cli));
}

async fn audit(cli: PathBuf) {
    let app = spawn_app().await;
    let addr = app.address;

    let scratch = std::env::temp_dir().join(format!("bangbang-lighthouse-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("a scratch directory");
    let report = scratch.join("report.json");
    let flags = format!(
        "--headless --no-sandbox --disable-gpu --disable-background-networking \
         --disable-component-update --disable-sync --no-first-run --user-data-dir={}",
        scratch.join("profile").display()
    );
    let command = Command::new("node")
        .arg(&cli)
        .arg(format!("http://{addr}/"))
        .args(["--quiet", "--output=json", "--max-wait-for-load=60000"])
        .arg(format!("--output-path={}", report.display()))
        .arg(format!("--chrome-flags={flags}"))
        .env("CHROME_PATH", CHROMIUM)
        .output();
    // Lighthouse runs in a blocking child while the server answers on this runtime.
    let output = tokio::time::timeout(
        Duration::from_secs(240),
        tokio::task::spawn_blocking(move || command),
    )
    .await;
    app.stop().await;
    let output = output
        .expect("Lighthouse finishes within 4 minutes")
        .expect("the Lighthouse task")
        .expect("node starts");
    let text = std::fs::read_to_string(&report);
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(
        output.status.success(),
        "Lighthouse failed: {}\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
    let report: Value =
        serde_json::from_str(&text.expect("Lighthouse wrote its report")).expect("JSON report");

    let score = |category: &str| report["categories"][category]["score"].as_f64();
    let metric = |audit: &str| {
        report["audits"][audit]["displayValue"]
            .as_str()
            .unwrap_or("?")
            .to_owned()
    };
    println!(
        "Lighthouse {} (mobile) on /: performance {:?}, accessibility {:?}, best practices {:?}, SEO {:?}; \
         FCP {}, LCP {}, TBT {}, CLS {}, speed index {}",
        report["lighthouseVersion"].as_str().unwrap_or("?"),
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
    for category in ["accessibility", "best-practices", "seo"] {
        // The audits that cost points, to say what to fix.
        let failing: Vec<String> = report["categories"][category]["auditRefs"]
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
            .collect();
        assert_eq!(score(category), Some(1.0), "{category}: {failing:?}");
    }
}
