//! bangbang's oscillator answers against `tests/oracle/oscillator.py`: at 40 digits,
//! every schedule of the costate's form (a first arc, arcs of π/ω, a last arc) is
//! integrated by the textbook solution and its free first duration found by a scan and
//! findroot; the shortest that reaches the origin must agree with t_final to 1e-12
//! relative and with every switch time to 1e-12·t_final.
//!
//! Needs python3 with `mpmath`. Without it the test prints a notice and passes, unless
//! `CI` is set: then it fails.

use crate::driver::{Draw, ask, python_has};
use bangbang::control::Arcs;
use bangbang::control::oscillator::{Problem, solve};

const CASES: usize = 100;

#[test]
fn oscillator_answers_agree_with_a_40_digit_computation() {
    if !python_has("mpmath", "pip install mpmath") {
        return;
    }
    let mut draw = Draw(0x05C1_11A7_0000_0001);
    let mut cases = Vec::with_capacity(CASES);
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
        cases.push(case);
    }
    ask("oscillator.py", &cases).assert_agreed(CASES, "failures");
}
