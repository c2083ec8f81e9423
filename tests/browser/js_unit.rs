//! The front end's pure modules (the exact arc-to-Bézier conversion, scales and ticks, number
//! formatting, the one client validator) tested with Node's built-in runner, `node --test
//! tests/js/*.test.mjs`. The validator's tests read the parameter table as the page does: the
//! `/js/spec.js` the application serves, fetched here and handed over in `BANGBANG_SPEC_JS`.
//!
//! Without node the test prints a notice and passes, except under `CI`, where it fails.

use crate::support::spawn_app;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Whether `node` runs; a notice (or, under `CI`, a failure) where it does not.
fn node_available() -> bool {
    crate::support::tool_runs(
        "node",
        &["--version"],
        "node is not installed, so the JS unit tests (tests/js) did not run",
    )
}

/// The test files, in a stable order.
fn test_files(root: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("tests/js"))
        .expect("tests/js")
        .filter_map(|entry| entry.ok().map(|entry| entry.path()))
        .filter(|path| path.to_string_lossy().ends_with(".test.mjs"))
        .collect();
    files.sort();
    files
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_front_ends_pure_modules_pass_their_node_unit_tests() {
    if !node_available() {
        return;
    }
    let app = spawn_app().await;
    bangbang::http::lti::outbound::install_tls();
    let answer = reqwest::Client::new()
        .get(app.url("/js/spec.js"))
        .send()
        .await
        .expect("GET /js/spec.js");
    assert!(
        answer.status().is_success(),
        "/js/spec.js: {}",
        answer.status()
    );
    let spec = answer.text().await.expect("the spec module's text");
    app.stop().await;

    let dir = std::env::temp_dir().join(format!("bangbang-js-unit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let spec_path = dir.join("spec.mjs");
    std::fs::write(&spec_path, spec).expect("write the spec module");

    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = test_files(root);
    assert!(!files.is_empty(), "no tests/js/*.test.mjs");
    let output = Command::new("node")
        .arg("--test")
        .args(&files)
        .env("BANGBANG_SPEC_JS", &spec_path)
        .current_dir(root)
        .output()
        .expect("run node --test");
    let _ = std::fs::remove_dir_all(&dir);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "node --test failed:\n{stdout}\n{stderr}"
    );
    // With the table handed over, no test may skip itself.
    assert!(
        stdout.contains("# skipped 0") && stdout.contains("# fail 0"),
        "node --test skipped or failed tests:\n{stdout}\n{stderr}"
    );
}
