//! Every model's certificate against `tests/oracle/certificate.py`: the state carried
//! along the answer's arcs and the costate e^(−Aᵀ·t)·λ(0) by 30-digit matrix
//! exponentials, from the models' equations written there, must give H = 0, σ·u < 0
//! inside every arc and σ = 0 at every switch. Answers with a limit active must carry no
//! certificate, and say which limit.
//!
//! Needs python3 with `mpmath`. Without it the test prints a notice and passes, unless
//! `CI` is set: then it fails.

use crate::driver::{Draw, ask, python_has};
use crate::general::random_problem;
use bangbang::control::Arcs;
use bangbang::control::certificate::{Costate, Uncertified};
use bangbang::control::{crane, jerk, oscillator, solve};
use serde_json::{Value, json};

/// Cases per model.
const CASES: usize = 120;

fn arcs(arcs: impl Iterator<Item = (f64, f64, f64)>) -> Value {
    arcs.map(|(u, t0, t1)| json!([u, t0, t1])).collect()
}

fn costate<const N: usize, C: Costate<N>>(costate: &C) -> Value {
    json!(costate.initial().to_vec())
}

/// Double integrator: random problems of every kind; those with a coast or a braking
/// arc must be refused, naming the velocity limit.
fn double_cases(draw: &mut Draw, cases: &mut Vec<Value>) -> usize {
    let mut refused = 0;
    while cases.len() < CASES {
        let problem = random_problem(draw);
        let solution = solve(&problem).expect("solvable");
        let limited = solution.arcs().iter().any(|arc| arc.u == 0.0)
            || solution
                .arcs()
                .windows(2)
                .any(|pair| pair[0].u == pair[1].u);
        match solution.certificate() {
            Ok(certificate) => {
                assert!(!limited, "{problem:?}: a limit is active, yet certified");
                let (start, target) = (problem.start(), problem.target());
                cases.push(json!({
                    "model": "double",
                    "start": [start.x(), start.v()],
                    "target": [target.x(), target.v()],
                    "arcs": arcs(solution.arcs().iter().map(|a| (a.u, a.t_start, a.t_end))),
                    "costate": costate(&certificate),
                }));
            }
            Err(Uncertified::StateLimit { limit }) => {
                assert!(limited, "{problem:?}: refused with no limit active");
                assert_eq!(limit, "velocity");
                refused += 1;
            }
            Err(Uncertified::AtTarget) => assert!(solution.arcs().is_empty()),
            Err(Uncertified::Unrepresentable) => {
                panic!("{problem:?}: a problem near scale 1, yet beyond floating point")
            }
        }
    }
    refused
}

/// Oscillator: starts up to about twelve switches out, and starts on its last arc (no
/// switch, where the costate is not unique).
fn oscillator_cases(draw: &mut Draw, cases: &mut Vec<Value>) {
    for index in 0..CASES {
        let omega = 10f64.powf(2.0 * draw.unit() - 1.0);
        let u_max = 10f64.powf(2.0 * draw.unit() - 1.0);
        let r = u_max / (omega * omega);
        let (x, v) = if index % 4 == 0 {
            // On the last arc: τ before the origin under u, |u| = u_max.
            let (u, tau) = (if draw.coin() { 1.0 } else { -1.0 }, 3.0 * draw.unit());
            (u * r * (1.0 - tau.cos()), -u * r * omega * tau.sin())
        } else {
            let scale = 24.0 * (2.0 * draw.unit() - 1.0);
            (scale * r, 24.0 * (2.0 * draw.unit() - 1.0) * r * omega)
        };
        let problem = oscillator::Problem::new(x, v, omega, u_max).expect("valid");
        let solution = oscillator::solve(&problem).expect("solvable");
        let certificate = solution.certificate().expect("no limits here");
        cases.push(json!({
            "model": "oscillator",
            "omega": omega,
            "start": [x, v],
            "target": [0.0, 0.0],
            "arcs": arcs(solution.arcs().iter().map(|a| (a.u, a.t_start, a.t_end))),
            "costate": costate(&certificate),
        }));
    }
}

/// Crane: distances over five decades, both ways, and the one-switch distances.
fn crane_cases(draw: &mut Draw, cases: &mut Vec<Value>) {
    for index in 0..CASES {
        let (a_max, omega) = (draw.within(0.2, 5.0), draw.within(0.2, 5.0));
        let unit = a_max / (omega * omega);
        let d = if index % 10 == 0 {
            let m = (index / 10 % 3 + 1) as f64;
            (2.0 * std::f64::consts::PI * m).powi(2) * unit
        } else {
            10f64.powf(draw.within(-2.0, 3.3)) * unit
        };
        let d = if draw.coin() { d } else { -d };
        let problem = crane::Problem::with_omega(d, a_max, omega).expect("valid");
        let solution = crane::solve(&problem).expect("solvable");
        let certificate = solution.certificate().expect("no limits here");
        cases.push(json!({
            "model": "crane",
            "omega": omega,
            "start": [0.0, 0.0, 0.0, 0.0],
            "target": [d, 0.0, 0.0, 0.0],
            "arcs": arcs(solution.arcs().iter().map(|a| (a.u, a.t_start, a.t_end))),
            "costate": costate(&certificate),
        }));
    }
}

/// Jerk: moving starts without limits (two switches), starts on the switching surface
/// (one), rests to rest, and starts with limits: those that coast at a limit must be
/// refused.
fn jerk_cases(draw: &mut Draw, cases: &mut Vec<Value>) -> usize {
    let mut refused = 0;
    let (mut index, mut one_switch) = (0, 0);
    while cases.len() < CASES {
        index += 1;
        let j = draw.wide(1.5).abs();
        let (x0, xt) = (
            draw.wide(2.0),
            if draw.coin() { 0.0 } else { draw.wide(2.0) },
        );
        let (x0, v0, a0) = match index % 4 {
            0 => (x0, 0.0, 0.0),
            // On the switching surface: τ2 under −j1 before a point τ1 from the end of
            // the last arc under j1 (one switch, where the costate is not unique).
            1 => {
                let j1 = if draw.coin() { j } else { -j };
                let (t1, t2) = (draw.within(0.1, 3.0), draw.within(0.1, 3.0));
                let (x, v, a) = (xt - j1 * t1.powi(3) / 6.0, j1 * t1 * t1 / 2.0, -j1 * t1);
                let j0 = -j1;
                (
                    x - v * t2 + a * t2 * t2 / 2.0 - j0 * t2.powi(3) / 6.0,
                    v - a * t2 + j0 * t2 * t2 / 2.0,
                    a - j0 * t2,
                )
            }
            _ => (x0, draw.wide(1.0), draw.wide(1.0)),
        };
        let limits = index % 3 == 0;
        let (a_max, v_max) = if limits {
            (
                Some(a0.abs() + draw.wide(1.0).abs()),
                Some(v0.abs() + draw.wide(1.0).abs()),
            )
        } else {
            (None, None)
        };
        let problem = jerk::Problem::general(x0, v0, a0, j, xt, a_max, v_max).expect("valid");
        let Ok(solution) = jerk::solve(&problem) else {
            continue;
        };
        let coasts = solution.arcs().iter().any(|arc| arc.u == 0.0);
        match solution.certificate() {
            Ok(certificate) => {
                assert!(!coasts, "{problem:?}: a limit is active, yet certified");
                one_switch += usize::from(solution.switches() == 1);
                cases.push(json!({
                    "model": "jerk",
                    "start": [x0, v0, a0],
                    "target": [xt, 0.0, 0.0],
                    "arcs": arcs(solution.arcs().iter().map(|a| (a.u, a.t_start, a.t_end))),
                    "costate": costate(&certificate),
                }));
            }
            Err(Uncertified::StateLimit { .. }) => {
                assert!(limits, "{problem:?}: refused without limits");
                refused += 1;
            }
            Err(Uncertified::AtTarget) => assert!(solution.arcs().is_empty()),
            Err(Uncertified::Unrepresentable) => {
                panic!("{problem:?}: a problem near scale 1, yet beyond floating point")
            }
        }
    }
    assert!(
        one_switch > 0,
        "no start on the switching surface was answered with one switch"
    );
    refused
}

#[test]
fn every_models_certificate_satisfies_the_maximum_principle_by_an_independent_exponential() {
    if !python_has("mpmath", "pip install mpmath") {
        return;
    }
    let mut draw = Draw(0xCE27_1F1C_A7E0_0001);
    let (mut double, mut osc, mut crane, mut jerk) = (vec![], vec![], vec![], vec![]);
    let double_refused = double_cases(&mut draw, &mut double);
    oscillator_cases(&mut draw, &mut osc);
    crane_cases(&mut draw, &mut crane);
    let jerk_refused = jerk_cases(&mut draw, &mut jerk);
    println!("refused for an active limit: double {double_refused}, jerk {jerk_refused}");
    assert!(
        double_refused > 0 && jerk_refused > 0,
        "the refusals were not exercised"
    );
    let cases: Vec<Value> = [double, osc, crane, jerk].concat();
    ask("certificate.py", &cases).assert_agreed(4 * CASES, "failures");
}
