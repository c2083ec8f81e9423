//! bangbang's general answers against `tests/oracle/general.py`: an enumeration of every
//! admissible schedule shape solved at 60 digits with mpmath (t_final within 1e-12
//! relative), and Ruckig (second order, max_jerk = inf), whose agreement is counted and
//! printed.
//!
//! Needs python3 with `mpmath` and `ruckig` (`pip install mpmath ruckig`). Without them
//! the test prints a notice and passes, unless `CI` is set: then it fails.

use bangbang::control::{ControlBounds, PhaseState, Problem, VelocityLimits, solve};
use bangbang::http::endpoints::solve::SolveRequest;
use std::io::Write;
use std::process::{Command, Stdio};

const CASES: usize = 3000;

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

    /// A magnitude spread over decades, with either sign.
    fn wide(&mut self, decades: f64) -> f64 {
        let sign = if self.next() & 1 == 0 { 1.0 } else { -1.0 };
        sign * 10f64.powf(decades * (2.0 * self.unit() - 1.0))
    }

    fn coin(&mut self) -> bool {
        self.next() & 1 == 0
    }
}

/// Random problems of four kinds (at rest or moving, with or without limits), and
/// three degenerate ones made from them: a start on the curve through the target
/// (rounded to f64, so within a rounding unit of it), a start at the velocity limit, and
/// a target at it.
fn random_problem(draw: &mut Draw) -> Problem {
    let problem = plain_problem(draw);
    let (start, target, bounds, limits) = (
        problem.start(),
        problem.target(),
        problem.bounds(),
        problem.limits(),
    );
    let build = |start: (f64, f64), target: (f64, f64)| {
        Problem::general(
            PhaseState::start(start.0, start.1).expect("finite"),
            PhaseState::target(target.0, target.1).expect("finite"),
            bounds,
            limits,
        )
        .expect("valid")
    };
    match draw.next() % 8 {
        0 => {
            // On the braking half (v ≥ v_target) or the pushing half of the curve.
            let (xt, vt) = (target.x(), target.v());
            let v = if draw.coin() {
                vt + start.v().abs()
            } else {
                vt - start.v().abs()
            };
            let v = limits.map_or(v, |l| v.clamp(l.v_min(), l.v_max()));
            let u = if v >= vt {
                -bounds.u_min()
            } else {
                -bounds.u_max()
            };
            build((xt - (v * v - vt * vt) / (2.0 * u), v), (xt, vt))
        }
        1 => match limits {
            Some(l) => build((start.x(), l.v_max()), (target.x(), target.v())),
            None => problem,
        },
        2 => match limits {
            Some(l) => build((start.x(), start.v()), (target.x(), l.v_min())),
            None => problem,
        },
        _ => problem,
    }
}

fn plain_problem(draw: &mut Draw) -> Problem {
    let kind = draw.next() % 4;
    let x0 = draw.wide(3.0);
    let v0 = if kind == 0 { 0.0 } else { draw.wide(2.0) };
    let u_max = draw.wide(2.0).abs();
    let u_min = if draw.coin() {
        -u_max
    } else {
        -draw.wide(2.0).abs()
    };
    let x_target = if draw.coin() { 0.0 } else { draw.wide(3.0) };
    let limits = (kind >= 2).then(|| {
        let v_max = draw.wide(1.5).abs();
        let v_min = if draw.coin() {
            -v_max
        } else {
            -draw.wide(1.5).abs()
        };
        (v_min, v_max)
    });
    let mut v_target = if draw.coin() { 0.0 } else { draw.wide(1.0) };
    if let Some((v_min, v_max)) = limits {
        v_target = v_target.clamp(v_min, v_max);
    }
    Problem::general(
        PhaseState::start(x0, v0).expect("finite"),
        PhaseState::target(x_target, v_target).expect("finite"),
        ControlBounds::new(u_min, u_max).expect("valid"),
        limits.map(|(low, high)| VelocityLimits::new(low, high).expect("valid")),
    )
    .expect("valid")
}

#[test]
fn general_answers_agree_with_a_60_digit_enumeration_and_with_ruckig() {
    if !python_has("mpmath, ruckig") {
        assert!(
            std::env::var_os("CI").is_none(),
            "python3 with mpmath and ruckig is needed in CI: pip install mpmath ruckig"
        );
        eprintln!("notice: python3 mpmath/ruckig missing; skipping the oracle comparison");
        return;
    }
    let mut draw = Draw(0x005E_ED0F_BA4C_BA4C);
    let mut input = String::new();
    for _ in 0..CASES {
        let problem = random_problem(&mut draw);
        let solution = solve(&problem).expect("solvable in this domain");
        // The answer exactly as /solve sends it.
        let body = bangbang::http::endpoints::solve::solve_body(&SolveRequest {
            problem,
            curve: false,
        })
        .expect("an answer");
        let body = serde_json::to_value(&body).expect("JSON");
        assert_eq!(body["t_final"].as_f64(), Some(solution.t_final()));
        let case = serde_json::json!({"problem": body, "t_final": solution.t_final()});
        input.push_str(&case.to_string());
        input.push('\n');
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/oracle/general.py");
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
    assert_eq!(summary["failures"], 0, "{report}");
    assert_eq!(summary["ruckig"]["missing"], 0, "{report}");
}
