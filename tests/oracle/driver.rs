//! The one driver of the python oracles: whether python3 has the modules a script needs, a
//! deterministic source of cases, and one exchange with a script (JSON lines of cases on
//! its stdin, one JSON report on its stdout).

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Stdio};

/// Whether `python3` can import `modules` (`"mpmath, ruckig"`). When it cannot, a test
/// under `CI` fails, naming `install`; elsewhere it prints a notice and the caller skips.
pub fn python_has(modules: &str, install: &str) -> bool {
    crate::support::tool_runs(
        "python3",
        &["-c", &format!("import {modules}")],
        &format!("python3 with {modules} is needed for the oracle comparison ({install})"),
    )
}

/// A small deterministic generator (SplitMix64), so a failure can be replayed.
pub struct Draw(pub u64);

impl Draw {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A magnitude spread over decades, with either sign.
    pub fn wide(&mut self, decades: f64) -> f64 {
        let sign = if self.next() & 1 == 0 { 1.0 } else { -1.0 };
        sign * 10f64.powf(decades * (2.0 * self.unit() - 1.0))
    }

    pub fn within(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    pub fn coin(&mut self) -> bool {
        self.next() & 1 == 0
    }
}

/// What a script answered: its report as printed (to show on failure) and as data.
pub struct Report {
    pub text: String,
    pub summary: Value,
    /// Whether the script exited 0 (it exits 1 when an answer disagrees).
    pub agreed: bool,
}

impl Report {
    /// Asserts that the script agreed on every one of its `cases`: it counted them all, its
    /// summary's `failures` field is 0, and it exited 0.
    pub fn assert_agreed(&self, cases: usize, failures: &str) {
        let (summary, text) = (&self.summary, &self.text);
        assert_eq!(summary["cases"], cases, "{text}");
        assert_eq!(summary[failures], 0, "{text}");
        assert!(self.agreed, "disagreements: {text}");
    }
}

/// Runs `tests/oracle/<script>` on `cases`, one JSON line each, and reads its report.
/// The report is printed, so a passing run still shows its counts.
pub fn ask(script: &str, cases: &[Value]) -> Report {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/oracle")
        .join(script);
    let input: String = cases.iter().map(|case| format!("{case}\n")).collect();
    let mut child = Command::new("python3")
        .arg(&path)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("python3 starts");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.as_bytes())
        .expect("the cases are sent");
    let output = child.wait_with_output().expect("the oracle finishes");
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    println!("{text}");
    let summary = serde_json::from_str(&text)
        .unwrap_or_else(|error| panic!("a JSON report from {script} ({error}): {text}"));
    Report {
        text,
        summary,
        agreed: output.status.success(),
    }
}
