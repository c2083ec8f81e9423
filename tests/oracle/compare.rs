//! bangbang's least fuel and least energy at a fixed duration against
//! `tests/oracle/compare.py`: each is bracketed between a discretized optimum (an LP for
//! fuel, a QP for energy, both with scipy: an upper bound, since every piecewise-constant
//! control is admissible) and a continuous-time dual bound (a lower bound by weak
//! duality). The tolerances and why are in the script's docstring.

use crate::driver::{Draw, Report, ask, python_has};
use bangbang::control::double::compare::compare;
use bangbang::control::{ControlBounds, PhaseState, Problem};

const INSTALL: &str = "pip install scipy";

const CASES: usize = 120;

#[test]
fn least_fuel_and_least_energy_lie_between_a_discretized_optimum_and_a_dual_bound() {
    if !python_has("numpy, scipy", INSTALL) {
        return;
    }
    let mut draw = Draw(0x00C0_FFEE_F0E1_0000);
    let mut cases = Vec::new();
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
        cases.push(case);
    }
    let Report {
        text: report,
        summary,
        agreed,
    } = ask("compare.py", &cases);
    assert_eq!(summary["cases"], CASES, "{report}");
    assert!(agreed, "disagreements: {report}");
    assert_eq!(summary["failure_count"], 0, "{report}");
    // Nearly every case must be a real check (a discrete problem may, rarely, be
    // infeasible on its grid or its QP stop short).
    for checked in ["checked_fuel", "checked_energy"] {
        let count = summary[checked].as_u64().unwrap_or(0) as usize;
        assert!(count * 20 >= CASES * 19, "{checked}: {report}");
    }
}
