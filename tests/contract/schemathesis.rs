//! The committed `openapi.yaml` against the real server: schemathesis derives requests
//! from the spec (its examples, boundary and invalid values, then random ones), sends
//! them, and checks every answer with all its checks (no 5xx, documented status codes,
//! content types and schemas, schema-valid requests accepted, invalid ones refused).
//!
//! Needs `schemathesis` on the PATH (`pip install schemathesis==4.32.5`). Without it
//! the test prints a notice and passes, unless `CI` is set: then it fails.

use crate::support::spawn_app;
use std::process::Stdio;
use std::time::Duration;

const MAX_EXAMPLES_PER_OPERATION: &str = "100";
const TIME_LIMIT: Duration = Duration::from_secs(300);

fn schemathesis_is_installed() -> bool {
    std::process::Command::new("schemathesis")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|status| status.success())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_operation_conforms_to_the_committed_openapi_spec() {
    if !schemathesis_is_installed() {
        crate::support::missing_tool(
            "schemathesis is not installed (pip install schemathesis==4.32.5; .ci/run does)",
        );
        return;
    }
    let app = spawn_app().await;
    let address = app.address;

    let spec = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml");
    // Its working files (example database, reports) go to a scratch directory, not
    // the checkout.
    let scratch = std::env::temp_dir().join(format!("bangbang-schemathesis-{}", address.port()));
    std::fs::create_dir_all(&scratch).expect("a scratch directory");
    let config = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/contract/schemathesis.toml"
    );
    let run = tokio::process::Command::new("schemathesis")
        .args(["--config-file", config])
        .args(["run", spec, "--url", &format!("http://{address}")])
        .args([
            "--checks",
            "all",
            "--max-examples",
            MAX_EXAMPLES_PER_OPERATION,
        ])
        .args(["--generation-database", "none", "--no-color"])
        // NDJSON bodies of /solve/batch are written by tests/contract/schemathesis_hooks.py.
        .env("SCHEMATHESIS_HOOKS", "schemathesis_hooks")
        .env(
            "PYTHONPATH",
            concat!(env!("CARGO_MANIFEST_DIR"), "/tests/contract"),
        )
        .current_dir(&scratch)
        .kill_on_drop(true)
        .output();
    let output = tokio::time::timeout(TIME_LIMIT, run)
        .await
        .expect("schemathesis finishes within the time limit")
        .expect("schemathesis runs");
    let _ = std::fs::remove_dir_all(&scratch);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "schemathesis found problems ({}):\n{stdout}\n{stderr}",
        output.status
    );
    let summary: Vec<&str> = stdout
        .lines()
        .skip_while(|line| !line.contains("SUMMARY"))
        .collect();
    eprintln!("{}", summary.join("\n"));
}
