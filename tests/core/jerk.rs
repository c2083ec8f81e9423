//! The jerk-limited core, checked against computations of this file's own that do not
//! share the solver's formulas: each arc integrated as a Taylor polynomial over its whole
//! duration reaches the next arc's start and finally rest at the target; the jerk is
//! ±j_max or 0 only while a limit holds; the limits hold along every arc; the time to go
//! falls at rate one along the path; and known closed-form cases (rest to rest,
//! T = ∛(32·d/j_max), and hand-computed S-curves).
//!
//! The high-precision and Ruckig comparisons are in `tests/jerk_oracle.rs`.

use bangbang::control::Arcs;
use bangbang::control::jerk::{Problem, Solution, SolveError, solve};
use proptest::prelude::*;

/// The size of the problem's numbers: a time scale and the matching position scale.
fn scale(solution: &Solution) -> (f64, f64, f64, f64) {
    let problem = solution.problem();
    let j = problem.j_max();
    let t = solution.t_final().max(f64::MIN_POSITIVE);
    let mut a = problem.a0().abs().max(j * t);
    let mut v = problem.v0().abs().max(a * t);
    let mut x = problem.x0().abs().max(problem.x_target().abs()).max(v * t);
    for arc in solution.arcs() {
        a = a.max(arc.start.a.abs());
        v = v.max(arc.start.v.abs());
        x = x.max(arc.start.x.abs());
    }
    (x, v, a, t)
}

/// The state after `tau` under jerk `j`, as the Taylor polynomial written out.
fn taylor((x, v, a): (f64, f64, f64), j: f64, tau: f64) -> (f64, f64, f64) {
    (
        x + v * tau + a * tau * tau / 2.0 + j * tau * tau * tau / 6.0,
        v + a * tau + j * tau * tau / 2.0,
        a + j * tau,
    )
}

fn close(got: f64, want: f64, scale: f64, what: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        (got - want).abs() <= 1e-9 * scale,
        "{what}: {got} vs {want} (scale {scale})"
    );
    Ok(())
}

/// The arcs: contiguous in time and state from the start to rest at the target, each
/// integrating to its end, jerks of ±j_max or 0 only at a limit, and the limits held.
fn check_structure(solution: &Solution) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let (xs, vs, as_, ts) = scale(solution);
    let j_max = problem.j_max();
    let arcs = solution.arcs();
    let mut state = (problem.x0(), problem.v0(), problem.a0());
    let mut t = 0.0;
    let mut band = Band::default();
    for arc in arcs {
        prop_assert_eq!(arc.t_start, t);
        prop_assert!(arc.t_end > arc.t_start);
        prop_assert_eq!((arc.start.x, arc.start.v, arc.start.a), state);
        let end = taylor(state, arc.u, arc.t_end - arc.t_start);
        close(end.0, arc.end.x, xs, "x_end")?;
        close(end.1, arc.end.v, vs, "v_end")?;
        close(end.2, arc.end.a, as_, "a_end")?;
        if arc.u == 0.0 {
            let at_a_limit = problem.a_max().is_some_and(|a| {
                (arc.start.a.abs() - a).abs() <= 1e-12 * a && arc.end.a == arc.start.a
            });
            let at_v_limit = problem.v_max().is_some_and(|v| {
                arc.start.a == 0.0 && arc.end.a == 0.0 && (arc.start.v.abs() - v).abs() <= 1e-12 * v
            });
            prop_assert!(at_a_limit || at_v_limit, "j = 0 away from a limit: {arc:?}");
        } else {
            prop_assert_eq!(arc.u.abs(), j_max);
        }
        if let Some(a_max) = problem.a_max() {
            prop_assert!(arc.end.a.abs() <= a_max * (1.0 + 1e-12), "a_max: {arc:?}");
        }
        if let Some(v_max) = problem.v_max() {
            check_velocity_band(arc, v_max, vs, &mut band)?;
        }
        state = (arc.end.x, arc.end.v, arc.end.a);
        t = arc.t_end;
    }
    prop_assert_eq!(state, (problem.x_target(), 0.0, 0.0));
    prop_assert_eq!(solution.t_final(), t);
    prop_assert!(t <= ts * (1.0 + 1e-15));
    Ok(())
}

/// The speed at the last sample beyond the velocity band ±v_max, while it is.
#[derive(Default)]
struct Band {
    beyond: Option<f64>,
}

/// The velocity limit, sampled densely with the test's own integration: beyond ±v_max
/// (a start beyond it, or one whose acceleration carries it past however hard it
/// brakes) the speed falls, or the jerk is full against the velocity; the path never
/// stays beyond the band nor moves away from it otherwise.
fn check_velocity_band(
    arc: &bangbang::control::jerk::Arc,
    v_max: f64,
    v_scale: f64,
    band: &mut Band,
) -> Result<(), TestCaseError> {
    let slack = v_max * (1.0 + 1e-9) + 1e-12 * v_scale;
    for step in 0..=32 {
        let tau = (arc.t_end - arc.t_start) * f64::from(step) / 32.0;
        let (_, v, _) = taylor((arc.start.x, arc.start.v, arc.start.a), arc.u, tau);
        if v.abs() <= slack {
            band.beyond = None;
            continue;
        }
        let braking = arc.u * v < 0.0;
        if let Some(previous) = band.beyond {
            prop_assert!(
                braking || v.abs() < previous || tau == 0.0,
                "beyond v_max the speed must fall or be braked: {v} after {previous} in {arc:?}"
            );
        }
        band.beyond = Some(v.abs());
    }
    Ok(())
}

/// Jerk only: at most two switches, the signs alternating (s, −s, s).
fn check_bang_bang(solution: &Solution) -> Result<(), TestCaseError> {
    let arcs = solution.arcs();
    prop_assert!(arcs.len() <= 3);
    prop_assert!(solution.switches() <= 2);
    for pair in arcs.windows(2) {
        prop_assert_eq!(pair[0].u, -pair[1].u);
    }
    Ok(())
}

/// From the state the path reaches at a time t (integrated here), the remaining
/// optimal time is t_final − t.
fn check_time_to_go(solution: &Solution, fraction: f64) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let t_final = solution.t_final();
    let t = fraction * t_final;
    let mut state = (problem.x0(), problem.v0(), problem.a0());
    for arc in solution.arcs() {
        if t >= arc.t_end {
            state = (arc.end.x, arc.end.v, arc.end.a);
        } else {
            state = taylor(state, arc.u, t - arc.t_start);
            break;
        }
    }
    let rest = Problem::general(
        state.0,
        state.1,
        state.2,
        problem.j_max(),
        problem.x_target(),
        problem.a_max(),
        problem.v_max(),
    )
    .expect("a valid problem");
    let rest = solve(&rest);
    prop_assert!(rest.is_ok(), "from {state:?} at t = {t}: {rest:?}");
    let rest = rest.expect("checked");
    // The time to go is not Lipschitz at the switching surfaces: a state off the last
    // arc by δ in position needs about ∛(δ/j) more (off the surface by δ in velocity,
    // √(δ/j)). The integrated state carries rounding errors δ of a few units of the
    // path's scale, so that is the tolerance.
    let (xs, vs, _, _) = scale(solution);
    let j = problem.j_max();
    let tolerance =
        1e-9 * t_final + 10.0 * (1e-15 * xs / j).cbrt() + 10.0 * (1e-15 * vs / j).sqrt();
    prop_assert!(
        (rest.t_final() - (t_final - t)).abs() <= tolerance,
        "time to go from t = {t}: {} vs {}",
        rest.t_final(),
        t_final - t
    );
    Ok(())
}

fn magnitude(decades: f64) -> impl Strategy<Value = f64> {
    (-decades..decades).prop_map(|e| 10f64.powf(e))
}

fn signed(decades: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        6 => (magnitude(decades), any::<bool>()).prop_map(|(m, s)| if s { m } else { -m }),
    ]
}

fn any_start() -> impl Strategy<Value = Problem> {
    (
        signed(3.0),
        signed(2.0),
        signed(2.0),
        magnitude(2.0),
        signed(3.0),
    )
        .prop_map(|(x0, v0, a0, j, xt)| {
            Problem::general(x0, v0, a0, j, xt, None, None).expect("valid")
        })
}

/// A moving start with limits (level 3): a0 and v0 up to 1.5 times the limits, so
/// that some starts are beyond them and braked.
fn moving_with_limits() -> impl Strategy<Value = Problem> {
    (
        (signed(3.0), magnitude(2.0), signed(3.0)),
        (magnitude(2.0), magnitude(2.0), -1.5..1.5f64, -1.5..1.5f64),
        0..6u8,
    )
        .prop_map(|((x0, j, xt), (a, v, a0, v0), which)| {
            let (a_max, v_max) = match which {
                0 => (Some(a), None),
                1 => (None, Some(v)),
                _ => (Some(a), Some(v)),
            };
            Problem::general(x0, v0 * v, a0 * a, j, xt, a_max, v_max).expect("valid")
        })
}

/// Whether the start is admissible: within the limits, and able to bring a to zero
/// without passing v_max (no braking).
fn admissible(problem: &Problem) -> bool {
    let (v0, a0, j) = (problem.v0(), problem.a0(), problem.j_max());
    let a_ok = problem.a_max().is_none_or(|a| a0.abs() <= a);
    let v_ok = problem
        .v_max()
        .is_none_or(|v| v0.abs() <= v && (v0 + a0 * a0.abs() / (2.0 * j)).abs() <= v);
    a_ok && v_ok
}

fn rest_with_limits() -> impl Strategy<Value = Problem> {
    (
        signed(3.0),
        magnitude(2.0),
        signed(3.0),
        proptest::option::of(magnitude(2.0)),
        proptest::option::of(magnitude(2.0)),
    )
        .prop_map(|(x0, j, xt, a, v)| Problem::general(x0, 0.0, 0.0, j, xt, a, v).expect("valid"))
}

proptest! {
    #![proptest_config(crate::persisted(3000))]

    #[test]
    fn jerk_only_arcs_integrate_to_rest_at_the_target_with_two_switches_at_most(
        problem in any_start(),
    ) {
        let solution = solve(&problem).expect("solvable");
        check_structure(&solution)?;
        check_bang_bang(&solution)?;
    }

    #[test]
    fn s_curve_arcs_integrate_to_rest_at_the_target_within_the_limits(
        problem in rest_with_limits(),
    ) {
        let solution = solve(&problem).expect("solvable");
        check_structure(&solution)?;
        prop_assert!(solution.arcs().len() <= 7);
    }

    #[test]
    fn moving_starts_with_limits_integrate_to_rest_at_the_target_within_them(
        problem in moving_with_limits(),
    ) {
        let solution = solve(&problem).expect("solvable");
        check_structure(&solution)?;
        // Two arcs of braking, then at most seven.
        prop_assert!(solution.arcs().len() <= 9);
    }

    #[test]
    fn with_limits_from_an_admissible_start_the_time_to_go_falls_at_rate_one(
        problem in moving_with_limits().prop_filter("admissible", admissible),
        fraction in 0.0..1.0f64,
    ) {
        let solution = solve(&problem).expect("solvable");
        check_time_to_go(&solution, fraction)?;
    }

    #[test]
    fn the_time_to_go_falls_at_rate_one(problem in any_start(), fraction in 0.0..1.0f64) {
        let solution = solve(&problem).expect("solvable");
        check_time_to_go(&solution, fraction)?;
    }

    #[test]
    fn rest_to_rest_takes_the_cube_root_of_32_d_over_j(d in magnitude(6.0), j in magnitude(6.0)) {
        let problem = Problem::new(-d, 0.0, 0.0, j).expect("valid");
        let solution = solve(&problem).expect("solvable");
        let expected = (32.0 * d / j).cbrt();
        prop_assert!((solution.t_final() - expected).abs() <= 4e-16 * expected);
        prop_assert_eq!(solution.switches(), 2);
    }
}

#[test]
fn at_rest_at_the_target_there_is_nothing_to_do() {
    let solution = solve(&Problem::general(3.0, 0.0, 0.0, 2.0, 3.0, None, None).unwrap()).unwrap();
    assert!(solution.arcs().is_empty());
    assert_eq!(solution.t_final(), 0.0);
    assert_eq!(solution.profile(), "rest");
}

#[test]
fn a_start_on_the_last_arc_takes_that_arc_alone() {
    // Backward from rest with j = +2 for 1.5 s: a = −3, v = 2.25, x = −1.125.
    let problem = Problem::new(-1.125, 2.25, -3.0, 2.0).unwrap();
    let solution = solve(&problem).unwrap();
    assert_eq!(solution.arcs().len(), 1, "{:?}", solution.arcs());
    assert!((solution.t_final() - 1.5).abs() < 1e-12);
    assert_eq!(solution.arcs()[0].u, 2.0);
}

#[test]
fn a_start_on_the_switching_surface_takes_two_arcs() {
    // Backward from rest: j = +1 for 1 s, then j = −1 for 2 s. The last arc starts at
    // (x, v, a) = (−1/6, 1/2, −1); 2 s before under j = −1: a = 1, v = 1/2 − 0·2 ... as
    // the Taylor polynomial run backward gives.
    let start = taylor((-1.0 / 6.0, 0.5, -1.0), -1.0, -2.0);
    let problem = Problem::new(start.0, start.1, start.2, 1.0).unwrap();
    let solution = solve(&problem).unwrap();
    assert_eq!(solution.profile(), "-+", "{:?}", solution.arcs());
    assert!((solution.t_final() - 3.0).abs() < 1e-12);
}

#[test]
fn an_s_curve_reaching_both_limits_has_seven_segments() {
    // d = 10, j = 1, a_max = 1, v_max = 2 by hand: tj = a/j = 1, tc = v/a − a/j = 1, the
    // ramp covers v·(2tj + tc) = 6, the cruise (10 − 6)/2 = 2: T = 4 + 2 + 2 = 8.
    let problem = Problem::general(0.0, 0.0, 0.0, 1.0, 10.0, Some(1.0), Some(2.0)).unwrap();
    let solution = solve(&problem).unwrap();
    assert_eq!(solution.profile(), "+0-0-0+");
    assert!((solution.t_final() - 8.0).abs() < 1e-12);
    let switches: Vec<f64> = solution.switch_times().collect();
    let expected = [1.0, 2.0, 3.0, 5.0, 6.0, 7.0];
    for (got, want) in switches.iter().zip(expected) {
        assert!((got - want).abs() < 1e-12, "{switches:?}");
    }
}

#[test]
fn an_s_curve_below_the_acceleration_limit_cruises_without_constant_acceleration() {
    // j = 1, a_max = 10, v_max = 1: tj = √(v/j) = 1 (a peaks at 1 < 10), the ramp
    // covers 2·v·tj = 2, the cruise over d = 5 lasts 3: T = 4 + 3 = 7.
    let problem = Problem::general(5.0, 0.0, 0.0, 1.0, 0.0, Some(10.0), Some(1.0)).unwrap();
    let solution = solve(&problem).unwrap();
    assert_eq!(solution.profile(), "-+0+-");
    assert!((solution.t_final() - 7.0).abs() < 1e-12);
}

#[test]
fn a_start_on_the_acceleration_limit_holds_it_reaches_v_max_cruises_and_stops() {
    // (x, v, a) = (0, 0, 1), j = a_max = 1, v_max = 2, to x = 10, by hand: hold a = 1 for
    // 1.5 s (v = 1.5, x = 9/8), ramp down 1 s (v = 2, x += 1.5 + 1/2 − 1/6: 71/24 in
    // all); stopping from v = 2 is the S-curve's half, 3 s over 3; the cruise covers
    // 10 − 71/24 − 3 at 2: 97/48 s. T = 1.5 + 1 + 97/48 + 3 = 361/48.
    let problem = Problem::general(0.0, 0.0, 1.0, 1.0, 10.0, Some(1.0), Some(2.0)).unwrap();
    let solution = solve(&problem).unwrap();
    assert_eq!(solution.profile(), "0-0-0+");
    assert!(
        (solution.t_final() - 361.0 / 48.0).abs() < 1e-12,
        "{}",
        solution.t_final()
    );
}

#[test]
fn a_start_beyond_v_max_is_braked_back_to_it_first() {
    // v0 = 2 over v_max = 1 with j = 1 and no a_max: jerk −1 until v = 1, that is for
    // √2 s (v = 2 − t²/2), reaching a = −√2 (module documentation of the convention).
    let problem = Problem::general(0.0, 2.0, 0.0, 1.0, 50.0, None, Some(1.0)).unwrap();
    let solution = solve(&problem).unwrap();
    let brake = solution.arcs()[0];
    assert_eq!(brake.u, -1.0);
    assert!((brake.t_end - 2f64.sqrt()).abs() < 1e-12, "{brake:?}");
    assert!((brake.end.v - 1.0).abs() < 1e-12 && (brake.end.a + 2f64.sqrt()).abs() < 1e-12);
    check_structure(&solution).unwrap();
}

#[test]
fn huge_and_tiny_magnitudes_are_solved_or_refused_never_infinite() {
    for (x0, v0, a0, j) in [
        (1e300, 1e300, 1e300, 1e-300),
        (1e-300, -1e-300, 1e-300, 1e300),
        (f64::MAX, f64::MAX, f64::MAX, f64::MIN_POSITIVE),
        (-f64::MAX, 0.0, 0.0, 1.0),
        (1e12, -1e12, 1e12, 1e-12),
    ] {
        let problem = Problem::new(x0, v0, a0, j).unwrap();
        match solve(&problem) {
            Ok(solution) => {
                assert!(solution.t_final().is_finite());
                for arc in solution.arcs() {
                    assert!(
                        arc.end.x.is_finite() && arc.end.v.is_finite() && arc.end.a.is_finite()
                    );
                }
            }
            Err(SolveError::Overflow { .. }) => {}
            Err(other) => panic!("{other}"),
        }
    }
}

#[test]
fn ruckig_27_large_limits_take_the_time_of_the_same_move_scaled_down() {
    // pantor/ruckig#27: v_max 2000, a_max 18000, j_max 190000 from 100 to 1000, outside
    // Ruckig's numerically stable range then; its maintainer's workaround scales every
    // length by 0.01, which leaves every time unchanged.
    let large = Problem::general(
        100.0,
        0.0,
        0.0,
        190000.0,
        1000.0,
        Some(18000.0),
        Some(2000.0),
    );
    let small = Problem::general(1.0, 0.0, 0.0, 1900.0, 10.0, Some(180.0), Some(20.0));
    let (large, small) = (
        solve(&large.unwrap()).unwrap(),
        solve(&small.unwrap()).unwrap(),
    );
    check_structure(&large).unwrap();
    assert!((large.t_final() - small.t_final()).abs() <= 1e-14 * small.t_final());
    assert_eq!(large.profile(), small.profile());
}

#[test]
fn ruckigs_reported_failures_get_valid_arcs() {
    // pantor/ruckig#141, #194 (its fourth axis), #201 (past the 7.6e3 s cap of #80, #109).
    for (x0, xt, v, a, j) in [
        (0.0049921875, 0.005, 0.1, 2.5, 2000.0),
        (
            0.0,
            719.0,
            546.454545454545,
            27272.72727272725,
            1363636.363636363,
        ),
        (0.0, 7599.0, 1.0, 1.0, 1.0),
    ] {
        let problem = Problem::general(x0, 0.0, 0.0, j, xt, Some(a), Some(v)).unwrap();
        let solution = solve(&problem).unwrap();
        check_structure(&solution).unwrap();
    }
}

fn any_float() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        Just(f64::MAX),
        Just(-f64::MAX),
        Just(f64::MIN_POSITIVE),
        Just(5e-324),
        Just(0.0),
        (-300.0..300.0f64).prop_map(|e| 10f64.powf(e)),
        (-300.0..300.0f64).prop_map(|e| -(10f64.powf(e))),
    ]
}

proptest! {
    #![proptest_config(crate::persisted(20000))]

    #[test]
    fn any_floats_are_refused_or_answered_with_finite_arcs_and_samples(
        (x0, v0, a0, j, xt) in (any_float(), any_float(), any_float(), any_float(), any_float()),
        a_max in proptest::option::of(any_float()),
        v_max in proptest::option::of(any_float()),
    ) {
        let Ok(problem) = Problem::general(x0, v0, a0, j, xt, a_max, v_max) else {
            return Ok(());
        };
        let Ok(solution) = solve(&problem) else {
            return Ok(());
        };
        prop_assert!(solution.t_final().is_finite());
        for arc in solution.arcs() {
            for value in [arc.t_end, arc.end.x, arc.end.v, arc.end.a] {
                prop_assert!(value.is_finite(), "{:?}", arc);
            }
        }
        let samples = solution.sample(64);
        for column in [&samples.t, &samples.state.x, &samples.state.v, &samples.state.a, &samples.u] {
            prop_assert!(column.iter().all(|value| value.is_finite()), "{:?}", problem);
        }
        prop_assert!(samples.t.windows(2).all(|pair| pair[0] < pair[1]), "{:?}", samples.t);
    }
}
