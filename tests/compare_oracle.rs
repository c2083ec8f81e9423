//! bangbang's least fuel and least energy at a fixed duration against
//! `tests/oracle/compare.py`: each is bracketed between a discretized optimum (an LP for
//! fuel, a QP for energy, both with scipy: an upper bound, since every piecewise-constant
//! control is admissible) and a continuous-time dual bound (a lower bound by weak
//! duality). The tolerances and why are in the script's docstring.
//!
//! Needs python3 with `numpy` and `scipy` (`pip install scipy`). Without them the test
//! prints a notice and passes, unless `CI` is set: then it fails.

use bangbang::control::double::compare::compare;
use bangbang::control::{ControlBounds, PhaseState, Problem};
use std::io::Write;
use std::process::{Command, Stdio};

const CASES: usize = 120;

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

    fn within(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }
}

#[test]
fn least_fuel_and_least_energy_lie_between_a_discretized_optimum_and_a_dual_bound() {
    if !python_has("numpy, scipy") {
        assert!(
            std::env::var_os("CI").is_none(),
            "python3 with scipy is needed in CI: pip install scipy"
        );
        eprintln!("notice: python3 numpy/scipy missing; skipping the LP/QP comparison");
        return;
    }
    let mut draw = Draw(0x00C0_FFEE_F0E1_0000);
    let mut input = String::new();
    for index in 0..CASES {
        let x0 = draw.within(-20.0, 20.0);
        // Some starts at rest, some moving either way.
        let v0 = if index % 4 == 0 {
            0.0
        } else {
            draw.within(-6.0, 6.0)
        };
        let u_max = draw.within(0.2, 5.0);
        let u_min = if index % 3 == 0 {
            -u_max
        } else {
            -draw.within(0.2, 5.0)
        };
        let x_target = if index % 2 == 0 {
            0.0
        } else {
            draw.within(-20.0, 20.0)
        };
        // Every fifth start on the curve through the target (one arc: a brake for
        // v0 > 0, a push for v0 < 0), where the schedules are one-sided.
        let x0 = if index % 5 == 1 && v0 != 0.0 {
            let u = if v0 > 0.0 { -u_min } else { -u_max };
            x_target - v0 * v0.abs() / (2.0 * u)
        } else {
            x0
        };
        let problem = Problem::general(
            PhaseState::start(x0, v0).expect("finite"),
            PhaseState::target(x_target, 0.0).expect("finite"),
            ControlBounds::new(u_min, u_max).expect("valid"),
            None,
        )
        .expect("valid");
        let t_min = bangbang::control::solve(&problem)
            .expect("solvable")
            .t_final();
        // From just above the minimum time (the discretized problem needs a little room
        // for its grid) to where nothing saturates, and some long ones.
        let duration = t_min
            * if index % 7 == 0 {
                draw.within(3.0, 10.0)
            } else {
                draw.within(1.1, 3.0)
            };
        let comparison = compare(&problem, duration).expect("long enough");
        let case = serde_json::json!({
            "problem": {"x0": x0, "v0": v0, "u_max": u_max, "u_min": u_min, "x_target": x_target},
            "duration": duration,
            "fuel": comparison.min_fuel.fuel(),
            "energy": comparison.min_energy.energy(),
        });
        input.push_str(&case.to_string());
        input.push('\n');
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/oracle/compare.py");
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
    assert!(output.status.success(), "disagreements: {report}");
    assert_eq!(summary["failure_count"], 0, "{report}");
    // Nearly every case must be a real check (a discrete problem may, rarely, be
    // infeasible on its grid or its QP stop short).
    for checked in ["checked_fuel", "checked_energy"] {
        let count = summary[checked].as_u64().unwrap_or(0) as usize;
        assert!(count * 20 >= CASES * 19, "{checked}: {report}");
    }
}
