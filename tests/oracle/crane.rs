//! bangbang's crane answers against `tests/oracle/crane.py`: the four end conditions of
//! the + − + − schedule solved at 50 digits (mpmath, each arc by the matrix exponential),
//! t_final and the switches within 1e-12 relative; and a linear-programming bound on a
//! discretized problem (scipy), which no control, backing up first included, may beat.
//! The distances span short moves (the series), several periods, and the one-switch
//! distances where the plain move leaves no sway.
//!
//! Needs python3 with `mpmath`, `numpy` and `scipy`. Without them the test prints a
//! notice and passes, unless `CI` is set: then it fails.

use crate::driver::{ask, python_has};
use bangbang::control::Arcs;
use bangbang::control::crane::{Problem, solve};

#[test]
fn crane_answers_agree_with_50_digits_and_no_discretized_control_beats_them() {
    if !python_has("mpmath, numpy, scipy", "pip install mpmath scipy") {
        return;
    }
    let mut problems = Vec::new();
    // Normalized distances D = d·ω²/a from 0.01 to 2000, forwards and backwards.
    for (i, log_d) in [
        -2.0, -1.0, -0.3, 0.0, 0.5, 1.0, 1.3, 1.6, 2.0, 2.5, 3.0, 3.3,
    ]
    .iter()
    .enumerate()
    {
        let (a, omega) = (0.5 + i as f64 * 0.3, 0.4 + i as f64 * 0.2);
        let d = 10f64.powf(*log_d) * a / (omega * omega);
        let d = if i % 3 == 0 { -d } else { d };
        problems.push(Problem::with_omega(d, a, omega).expect("valid"));
    }
    // One switch: half-move time a whole number of periods.
    for m in 1..3 {
        let d = (2.0 * std::f64::consts::PI * m as f64).powi(2);
        problems.push(Problem::with_omega(d, 1.0, 1.0).expect("valid"));
    }
    let mut cases = Vec::with_capacity(problems.len());
    for problem in &problems {
        let solution = solve(problem).expect("solvable");
        let case = serde_json::json!({
            "x_target": problem.x_target(), "a_max": problem.a_max(), "omega": problem.omega(),
            "t_final": solution.t_final(),
            "switch_times": solution.switch_times().collect::<Vec<_>>(),
        });
        cases.push(case);
    }
    ask("crane.py", &cases).assert_agreed(problems.len(), "failures");
}
