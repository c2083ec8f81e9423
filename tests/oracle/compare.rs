//! bangbang's least fuel and least energy at a fixed duration against
//! `tests/oracle/compare.py`: each is bracketed between a discretized optimum (an LP for
//! fuel, a QP for energy, both with scipy: an upper bound, since every piecewise-constant
//! control is admissible) and a continuous-time dual bound (a lower bound by weak
//! duality). The tolerances and why are in the script's docstring.
//!
//! And /compare's minimum-jerk schedule against `tests/oracle/compare_min_jerk.py`: where it
//! fits, a discretized QP (piecewise-linear u, its KKT system solved with scipy) at two grids,
//! extrapolated; where it does not, the least fitting duration found in mpmath from every
//! duration at which the quintic's extreme touches a bound.

use crate::driver::{Draw, ask, python_has};
use bangbang::control::Arcs;
use bangbang::control::double::compare::compare;
use bangbang::control::{ControlBounds, PhaseState, Problem};
use serde_json::{Value, json};

const INSTALL: &str = "pip install scipy";

const CASES: usize = 120;

/// The `index`th case's start velocity, bounds and target, drawn from `draw`: some starts at
/// rest, some moving either way; some bounds symmetric; half the targets at the origin.
fn draw_case(draw: &mut Draw, index: usize) -> (f64, f64, f64, f64) {
    let v0 = if index.is_multiple_of(4) {
        0.0
    } else {
        draw.within(-6.0, 6.0)
    };
    let u_max = draw.within(0.2, 5.0);
    let u_min = if index.is_multiple_of(3) {
        -u_max
    } else {
        -draw.within(0.2, 5.0)
    };
    let x_target = if index.is_multiple_of(2) {
        0.0
    } else {
        draw.within(-20.0, 20.0)
    };
    (v0, u_max, u_min, x_target)
}

#[test]
fn least_fuel_and_least_energy_lie_between_a_discretized_optimum_and_a_dual_bound() {
    if !python_has("numpy, scipy", INSTALL) {
        return;
    }
    let mut draw = Draw(0x00C0_FFEE_F0E1_0000);
    let mut cases = Vec::new();
    for index in 0..CASES {
        let x0 = draw.within(-20.0, 20.0);
        let (v0, u_max, u_min, x_target) = draw_case(&mut draw, index);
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
        cases.push(case);
    }
    let answer = ask("compare.py", &cases);
    answer.assert_agreed(CASES, "failure_count");
    let (summary, report) = (&answer.summary, &answer.text);
    // Nearly every case must be a real check (a discrete problem may, rarely, be
    // infeasible on its grid or its QP stop short).
    for checked in ["checked_fuel", "checked_energy"] {
        let count = summary[checked].as_u64().unwrap_or(0) as usize;
        assert!(count * 20 >= CASES * 19, "{checked}: {report}");
    }
}

/// The minimum-jerk cases: random starts, durations from just above the minimum time to
/// eight times it (so both sides of the fit), and starts moving either way, where the set
/// of fitting durations need not be one interval.
const JERK_CASES: usize = 160;

/// Starts whose fitting durations are two intervals with a gap (found by a scan in python:
/// fits on [2.938, 10.030] and from 12.892 on, for the first), asked in the gap and in the
/// first interval.
const GAPPED: [(f64, f64, f64, f64, f64); 4] = [
    (
        -8.267612530060838,
        4.12551146693589,
        0.346565479699567,
        -4.517087895933316,
        11.0,
    ),
    (
        -8.267612530060838,
        4.12551146693589,
        0.346565479699567,
        -4.517087895933316,
        2.9,
    ),
    (
        -13.040996523420546,
        5.3613848317791515,
        0.2901779579316832,
        -2.1034279040409816,
        20.0,
    ),
    (
        -3.993593046074494,
        3.6622896502468443,
        0.5633371839201553,
        -2.2135296180952797,
        6.0,
    ),
];

/// How long a case is asked for.
enum Duration {
    TimesTMin(f64),
    Seconds(f64),
}

#[tokio::test]
async fn the_least_jerk_matches_a_discretized_qp_and_its_least_duration_an_exact_search() {
    if !python_has("numpy, scipy, mpmath", INSTALL) {
        return;
    }
    let app = crate::support::spawn_app().await;
    let mut draw = Draw(0x00C0_FFEE_0000_1E4C);
    let mut problems = Vec::new();
    for index in 0..JERK_CASES {
        let (v0, u_max, u_min, x_target) = draw_case(&mut draw, index);
        let x0 = draw.within(-20.0, 20.0);
        // Two in five near the minimum time, where the quintic rarely fits.
        let factor = if index % 5 < 2 {
            draw.within(1.02, 2.0)
        } else {
            draw.within(1.02, 8.0)
        };
        problems.push((x0, v0, u_max, u_min, x_target, Duration::TimesTMin(factor)));
    }
    for (x0, v0, u_max, u_min, duration) in GAPPED {
        problems.push((x0, v0, u_max, u_min, 0.0, Duration::Seconds(duration)));
    }
    let mut cases = Vec::new();
    for (x0, v0, u_max, u_min, x_target, how_long) in problems {
        let base = format!("x0={x0}&v0={v0}&u_max={u_max}&u_min={u_min}&x_target={x_target}");
        let duration = match how_long {
            Duration::Seconds(duration) => duration,
            Duration::TimesTMin(factor) => {
                let solution = app.get_json(&format!("/solve?{base}")).await;
                crate::support::number(&solution["t_final"]) * factor
            }
        };
        // 101 samples: every 20th node of the oracle's 2000 steps.
        let answer: Value = app
            .get_json(&format!("/compare?{base}&duration={duration}&samples=101"))
            .await;
        cases.push(json!({
            "problem": {"x0": x0, "v0": v0, "u_max": u_max, "u_min": u_min, "x_target": x_target},
            "duration": answer["duration"],
            "min_jerk": answer["schedules"]["min_jerk"],
        }));
    }
    app.stop().await;
    let answer = ask("compare_min_jerk.py", &cases);
    answer.assert_agreed(cases.len(), "failure_count");
    let (summary, report) = (&answer.summary, &answer.text);
    // Both sides of the fit, and least durations of moving starts, are really checked.
    for (checked, least) in [
        ("checked_fitting", 40),
        ("checked_not_fitting", 25),
        ("checked_least_moving", 20),
    ] {
        let count = summary[checked].as_u64().unwrap_or(0);
        assert!(count >= least, "{checked}: {report}");
    }
}
