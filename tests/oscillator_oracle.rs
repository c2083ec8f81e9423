//! bangbang's oscillator answers against `tests/oracle/oscillator.py`: at 40 digits,
//! every schedule of the costate's form (a first arc, arcs of π/ω, a last arc) is
//! integrated by the textbook solution and its free first duration found by a scan and
//! findroot; the shortest that reaches the origin must agree with t_final to 1e-12
//! relative and with every switch time to 1e-12·t_final.
//!
//! Needs python3 with `mpmath`. Without it the test prints a notice and passes, unless
//! `CI` is set: then it fails.

use bangbang::control::oscillator::{Problem, solve};
use std::io::Write;
use std::process::{Command, Stdio};

const CASES: usize = 100;

fn python_has(modules: &str) -> bool {
    Command::new("python3")
        .args(["-c", &format!("import {modules}")])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|status| status.success())
}

/// A small deterministic generator (SplitMix64), so a failure can be replayed.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn oscillator_answers_agree_with_a_40_digit_computation() {
    if !python_has("mpmath") {
        assert!(
            std::env::var_os("CI").is_none(),
            "python3 with mpmath is needed in CI: pip install mpmath"
        );
        eprintln!("notice: python3 mpmath missing; skipping the oscillator oracle comparison");
        return;
    }
    let mut draw = Draw(0x05C1_11A7_0000_0001);
    let mut input = String::new();
    for _ in 0..CASES {
        let omega = 10f64.powf(2.0 * draw.unit() - 1.0);
        let u_max = 10f64.powf(2.0 * draw.unit() - 1.0);
        let r = u_max / (omega * omega);
        // Up to about 12 switches.
        let (x, y) = (
            24.0 * (2.0 * draw.unit() - 1.0),
            24.0 * (2.0 * draw.unit() - 1.0),
        );
        let problem = Problem::new(x * r, y * r * omega, omega, u_max).expect("valid");
        let solution = solve(&problem).expect("solvable");
        let case = serde_json::json!({
            "x0": problem.x0(), "v0": problem.v0(), "omega": omega, "u_max": u_max,
            "t_final": solution.t_final(),
            "switch_times": solution.switch_times().collect::<Vec<_>>(),
        });
        input.push_str(&case.to_string());
        input.push('\n');
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/oracle/oscillator.py");
    let mut child = Command::new("python3")
        .arg(script)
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
    let report = String::from_utf8_lossy(&output.stdout);
    println!("{report}");
    let summary: serde_json::Value = serde_json::from_str(&report).expect("a JSON report");
    assert_eq!(summary["cases"], CASES, "{report}");
    assert_eq!(summary["failures"], 0, "{report}");
    assert!(output.status.success(), "{report}");
}
