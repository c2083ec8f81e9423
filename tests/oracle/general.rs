//! bangbang's general answers against `tests/oracle/general.py`: an enumeration of every
//! admissible schedule shape solved at 60 digits with mpmath (t_final within 1e-12
//! relative), and Ruckig (second order, max_jerk = inf), whose agreement is counted and
//! printed.

use crate::driver::{Draw, ask, python_has};
use bangbang::control::Arcs;
use bangbang::control::{ControlBounds, PhaseState, Problem, VelocityLimits, solve};
use bangbang::http::endpoints::solve::SolveRequest;

const INSTALL: &str = "pip install mpmath ruckig";

const CASES: usize = 3000;

/// Random problems of four kinds (at rest or moving, with or without limits), and
/// three degenerate ones made from them: a start on the curve through the target
/// (rounded to f64, so within a rounding unit of it), a start at the velocity limit, and
/// a target at it.
pub(crate) fn random_problem(draw: &mut Draw) -> Problem {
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
    if !python_has("mpmath, ruckig", INSTALL) {
        return;
    }
    let mut draw = Draw(0x005E_ED0F_BA4C_BA4C);
    let mut cases = Vec::new();
    for _ in 0..CASES {
        let problem = random_problem(&mut draw);
        let solution = solve(&problem).expect("solvable in this domain");
        // The answer exactly as /solve sends it.
        let body = bangbang::http::endpoints::solve::solve_body(&SolveRequest {
            problem,
            curve: false,
            certificate: false,
        })
        .expect("an answer");
        let body = serde_json::to_value(&body).expect("JSON");
        assert_eq!(body["t_final"].as_f64(), Some(solution.t_final()));
        let case = serde_json::json!({"problem": body, "t_final": solution.t_final()});
        cases.push(case);
    }
    let answer = ask("general.py", &cases);
    answer.assert_agreed(CASES, "failures");
    let (summary, report) = (&answer.summary, &answer.text);
    assert_eq!(summary["ruckig"]["missing"], 0, "{report}");
}
