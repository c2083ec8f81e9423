//! The crane core, checked against computations of this file's own: each arc integrated
//! by the textbook solutions of p'' = u and q'' + ω²q = −u reaches the next arc's start
//! and finally rest at the target with no sway; and an optimality certificate that
//! shares no formula with the solver: the switching function φ = a + b·t + c·sin ωt +
//! d·cos ωt fitted (a null vector of a 3×4 system, by cross products) to vanish at the
//! returned switches must change sign nowhere else and have the sign of u on every arc.
//! For a linear system an extremal that reaches the target is the optimum, so that
//! proves t_final least. The plain and the ZV-shaped moves bracket it.
//!
//! The linear-programming bound and the 50-digit comparison are in
//! `tests/crane_oracle.rs`.

use bangbang::control::Arcs;
use bangbang::control::crane::{CraneState, G, Problem, Solution, solve};
use proptest::prelude::*;
use std::f64::consts::PI;

fn textbook(s: CraneState, u: f64, omega: f64, tau: f64) -> CraneState {
    let rest = -u / (omega * omega);
    let (sin, cos) = ((omega * tau).sin(), (omega * tau).cos());
    CraneState {
        p: s.p + s.v * tau + u * tau * tau / 2.0,
        v: s.v + u * tau,
        q: rest + (s.q - rest) * cos + s.w / omega * sin,
        w: -(s.q - rest) * omega * sin + s.w * cos,
    }
}

fn check_arcs(solution: &Solution) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let (a, omega) = (problem.a_max(), problem.omega());
    let t_final = solution.t_final();
    let (p_scale, v_scale) = (
        problem.x_target().abs() + a / (omega * omega),
        a * t_final + a / omega,
    );
    let mut state = CraneState::default();
    let mut t = 0.0;
    for arc in solution.arcs() {
        prop_assert_eq!(arc.t_start, t);
        prop_assert!(arc.t_end > arc.t_start);
        prop_assert_eq!(arc.u.abs(), a);
        prop_assert_eq!(arc.start, state);
        let end = textbook(state, arc.u, omega, arc.t_end - arc.t_start);
        for (got, want, scale) in [
            (end.p, arc.end.p, p_scale),
            (end.v, arc.end.v, v_scale),
            (end.q, arc.end.q, p_scale),
            (end.w, arc.end.w, v_scale),
        ] {
            prop_assert!((got - want).abs() <= 1e-11 * scale, "{end:?} vs {arc:?}");
        }
        state = arc.end;
        t = arc.t_end;
    }
    prop_assert_eq!(
        state,
        CraneState {
            p: problem.x_target(),
            ..CraneState::default()
        }
    );
    Ok(())
}

fn cross3(a: [f64; 4], b: [f64; 4], c: [f64; 4]) -> [f64; 4] {
    // The generalised cross product: a vector orthogonal to the three rows.
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let minor = |skip: usize| {
        let pick = |r: [f64; 4]| {
            let mut out = [0.0; 3];
            let mut k = 0;
            for (i, value) in r.iter().enumerate() {
                if i != skip {
                    out[k] = *value;
                    k += 1;
                }
            }
            out
        };
        det3([pick(a), pick(b), pick(c)])
    };
    [minor(0), -minor(1), minor(2), -minor(3)]
}

/// The certificate: φ vanishing at the switches, with the sign of u on every arc.
fn check_certificate(solution: &Solution) -> Result<(), TestCaseError> {
    let omega = solution.problem().omega();
    let switches: Vec<f64> = solution.switch_times().map(|t| t * omega).collect();
    let t_final = solution.t_final() * omega;
    let row = |t: f64| [1.0, t, t.sin(), t.cos()];
    let coefficients = match switches.as_slice() {
        [s1, s2, s3] => cross3(row(*s1), row(*s2), row(*s3)),
        // One switch: φ = h − t, the double integrator's, vanishes only there.
        [s] => [*s, -1.0, 0.0, 0.0],
        other => return Err(TestCaseError::fail(format!("switches {other:?}"))),
    };
    let phi = |t: f64| {
        coefficients[0]
            + coefficients[1] * t
            + coefficients[2] * t.sin()
            + coefficients[3] * t.cos()
    };
    let size = coefficients.iter().map(|c| c.abs()).fold(0.0, f64::max) * (1.0 + t_final);
    let sign = solution.arcs()[0].u.signum() * phi(0.5 * switches[0]).signum();
    for arc in solution.arcs() {
        let (lo, hi) = (arc.t_start * omega, arc.t_end * omega);
        let steps = 400;
        for i in 1..steps {
            let t = lo + (hi - lo) * i as f64 / steps as f64;
            // Within a milliradian of a switch φ is within rounding of its zero there (near
            // the one-switch distances the three switches almost coincide, and the fitted φ
            // is tiny on the short arcs between them): its sign says nothing, and those
            // arcs are checked by integrating them instead (check_arcs).
            if switches.iter().any(|switch| (t - switch).abs() < 1e-3) {
                continue;
            }
            let value = sign * phi(t) * arc.u.signum();
            // Away from the switches φ keeps the sign of u.
            let margin = 1e-9 * size;
            prop_assert!(value > -margin, "φ({t}) has the wrong sign on {arc:?}");
        }
    }
    Ok(())
}

fn crane() -> impl Strategy<Value = Problem> {
    (-3.0..3.0f64, -2.0..2.0f64, -2.0..2.0f64, any::<bool>()).prop_map(
        |(log_d, log_a, log_w, forward)| {
            let (a, omega) = (10f64.powf(log_a), 10f64.powf(log_w));
            let x = 10f64.powf(log_d) * a / (omega * omega) * if forward { 1.0 } else { -1.0 };
            Problem::with_omega(x, a, omega).expect("valid")
        },
    )
}

proptest! {
    #![proptest_config(crate::persisted(1000))]

    #[test]
    fn the_arcs_integrate_to_rest_at_the_target_with_no_sway(problem in crane()) {
        check_arcs(&solve(&problem).expect("solvable"))?;
    }

    #[test]
    fn a_switching_function_vanishing_at_the_switches_certifies_the_move_optimal(problem in crane()) {
        check_certificate(&solve(&problem).expect("solvable"))?;
    }

    #[test]
    fn the_optimal_move_lies_between_the_plain_and_the_shaped_ones(problem in crane()) {
        let solution = solve(&problem).expect("solvable");
        let plain = solution.bang_bang();
        prop_assert!(plain.t_final <= solution.t_final() * (1.0 + 1e-15));
        prop_assert!(solution.t_final() <= solution.zv_shaped_time());
        // The plain move's sway, by integrating it with the textbook solution.
        let (a, omega) = (problem.a_max(), problem.omega());
        let u = a * problem.x_target().signum();
        let half = plain.t_final / 2.0;
        let end = textbook(textbook(CraneState::default(), u, omega, half), -u, omega, half);
        let amplitude = end.q.hypot(end.w / omega);
        prop_assert!((amplitude - plain.residual_sway).abs() <= 1e-10 * (a / (omega * omega)),
            "{amplitude} vs {}", plain.residual_sway);
    }

    #[test]
    fn the_samples_include_every_switch(problem in crane(), n in 2usize..200) {
        let solution = solve(&problem).expect("solvable");
        let samples = solution.sample(n);
        prop_assert!(samples.t.windows(2).all(|w| w[0] < w[1]));
        for t in solution.switch_times() {
            prop_assert!(samples.t.contains(&t));
        }
        prop_assert!(samples.state.theta.is_empty());
    }
}

#[test]
fn where_the_plain_move_leaves_no_sway_one_switch_suffices() {
    // Half-move time √(d/a) a whole number of periods 2π/ω: d = a·(2πm/ω)².
    for m in 1..5 {
        for (a, omega) in [(1.0, 1.0), (0.5, 2.0), (3.0, 0.7)] {
            let d = a * (2.0 * PI * m as f64 / omega).powi(2);
            let solution = solve(&Problem::with_omega(d, a, omega).unwrap()).unwrap();
            assert_eq!(solution.switches(), 1, "m {m} a {a} ω {omega}");
            assert!(solution.bang_bang().residual_sway <= 1e-12 * d);
            check_arcs(&solution).unwrap();
        }
    }
    // The same by rope length: L = g/ω².
    let length = G / (4.0 * PI * PI);
    let solution = solve(&Problem::with_length(1.0, 1.0, length).unwrap()).unwrap();
    assert_eq!(solution.switches(), 1);
}

#[test]
fn a_short_move_takes_the_fourth_root_of_twenty_four_distances() {
    // For D = d·ω²/a → 0, D ≈ h⁴/24 (h = ω·T/2), from the series of the sway condition.
    let (a, omega) = (2.0, 3.0);
    let d = 1e-9 * a / (omega * omega);
    let solution = solve(&Problem::with_omega(d, a, omega).unwrap()).unwrap();
    let h = omega * solution.t_final() / 2.0;
    assert!((h.powi(4) / 24.0 / 1e-9 - 1.0).abs() < 1e-3, "{h}");
    check_arcs(&solution).unwrap();
    check_certificate(&solution).unwrap();
}

#[test]
fn theta_is_the_sway_over_the_rope_length() {
    let solution = solve(&Problem::with_length(-3.0, 0.8, 2.5).unwrap()).unwrap();
    let samples = solution.sample(50);
    assert_eq!(samples.state.theta.len(), samples.len());
    for (theta, q) in samples.state.theta.iter().zip(&samples.state.q) {
        assert_eq!(*theta, q / 2.5);
    }
}
