//! The oscillator core, checked against computations of this file's own that do not
//! share the solver's formulas: each arc integrated by the textbook solution of
//! x'' + ω²x = u (x = u/ω² + (x_s − u/ω²)·cos ωτ + (v_s/ω)·sin ωτ) reaches the next arc's
//! start and finally the origin; the arcs between the first and the last last exactly
//! π/ω and the first and last at most that (the costate is a sinusoid); the controls
//! alternate at ±u_max; the time to go falls at rate one along the path; and known
//! cases worked by hand.
//!
//! The high-precision comparison is in `tests/oscillator_oracle.rs`.

use bangbang::control::Arcs;
use bangbang::control::oscillator::{MAX_SWITCHES, Problem, Solution, SolveError, solve};
use proptest::prelude::*;
use std::f64::consts::PI;

/// The textbook solution of x'' + ω²x = u over τ.
fn textbook((x, v): (f64, f64), u: f64, omega: f64, tau: f64) -> (f64, f64) {
    let c = u / (omega * omega);
    let (s, k) = ((omega * tau).sin(), (omega * tau).cos());
    (
        c + (x - c) * k + v / omega * s,
        -(x - c) * omega * s + v * k,
    )
}

/// The path's radius in the (x, v/ω) plane: the scale of its positions.
fn radius(solution: &Solution) -> f64 {
    let p = solution.problem();
    let r = p.u_max() / (p.omega() * p.omega());
    p.x0().hypot(p.v0() / p.omega()) + 2.0 * r
}

fn check(solution: &Solution) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let (omega, u_max) = (problem.omega(), problem.u_max());
    let arcs = solution.arcs();
    let scale = radius(solution);
    let tolerance = 1e-12 * scale * (1.0 + arcs.len() as f64).sqrt();
    let period = PI / omega;
    let t_final = solution.t_final();
    let mut state = (problem.x0(), problem.v0());
    let mut t = 0.0;
    for (index, arc) in arcs.iter().enumerate() {
        prop_assert_eq!(arc.t_start, t);
        prop_assert!(arc.t_end > arc.t_start);
        prop_assert_eq!(arc.u.abs(), u_max);
        if index > 0 {
            prop_assert_eq!(arc.u, -arcs[index - 1].u, "controls alternate");
        }
        let duration = arc.t_end - arc.t_start;
        let slack = 1e-12 * t_final.max(period);
        prop_assert!(duration <= period + slack, "arc {index} lasts {duration}");
        if index > 0 && index + 1 < arcs.len() {
            prop_assert!(
                (duration - period).abs() <= slack,
                "inner arc {index}: {duration}"
            );
        }
        prop_assert_eq!((arc.start.x, arc.start.v), state);
        let end = textbook(state, arc.u, omega, duration);
        prop_assert!((end.0 - arc.end.x).abs() <= tolerance, "{end:?} vs {arc:?}");
        prop_assert!(
            (end.1 - arc.end.v).abs() / omega <= tolerance,
            "{end:?} vs {arc:?}"
        );
        state = (arc.end.x, arc.end.v);
        t = arc.t_end;
    }
    prop_assert_eq!(state, (0.0, 0.0));
    Ok(())
}

fn start() -> impl Strategy<Value = Problem> {
    (-50.0..50.0f64, -50.0..50.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(
        |(x, v, log_omega, log_u)| {
            let (omega, u_max) = (10f64.powf(log_omega), 10f64.powf(log_u));
            let r = u_max / (omega * omega);
            Problem::new(x * r, v * r * omega, omega, u_max).expect("valid")
        },
    )
}

proptest! {
    #![proptest_config(crate::persisted(2000))]

    #[test]
    fn the_arcs_integrate_to_the_origin_with_switches_pi_over_omega_apart(problem in start()) {
        let solution = solve(&problem).expect("solvable");
        check(&solution)?;
    }

    #[test]
    fn the_time_to_go_falls_at_rate_one_along_the_path(problem in start(), f in 0.0..1.0f64) {
        let solution = solve(&problem).expect("solvable");
        let t = f * solution.t_final();
        let state = solution.state_at(t).state;
        let rest = solve(&Problem::new(state.x, state.v, problem.omega(), problem.u_max())
            .expect("valid")).expect("solvable");
        let want = solution.t_final() - t;
        // Rounding of the state moves the time to go by its sensitivity, which is
        // unbounded only on a set of measure zero.
        prop_assert!((rest.t_final() - want).abs() <= 1e-8 * solution.t_final().max(1.0 / problem.omega()),
            "{} vs {want}", rest.t_final());
    }

    #[test]
    fn the_number_of_switches_grows_with_the_distance_from_the_origin(problem in start()) {
        // The first arc's centre is at ±u_max/ω²; every later arc adds 2u_max/ω² to the
        // radius, so N switches need a start within (2N + 2)·u_max/ω² of the origin
        // and more than (2N − 2)·u_max/ω² from it.
        let solution = solve(&problem).expect("solvable");
        let r = problem.u_max() / (problem.omega() * problem.omega());
        let distance = problem.x0().hypot(problem.v0() / problem.omega()) / r;
        let n = solution.switches() as f64;
        prop_assert!(distance <= 2.0 * n + 2.0 + 1e-9, "{distance} with {n}");
        prop_assert!(distance >= 2.0 * n - 2.0 - 1e-9, "{distance} with {n}");
    }

    #[test]
    fn the_samples_include_every_switch_and_stay_on_the_path(problem in start(), n in 2usize..300) {
        let solution = solve(&problem).expect("solvable");
        let samples = solution.sample(n);
        prop_assert!(samples.len() >= n.min(2));
        prop_assert!(samples.t.windows(2).all(|w| w[0] < w[1]));
        for t in solution.switch_times() {
            prop_assert!(samples.t.contains(&t), "switch {t} missing");
        }
        prop_assert_eq!(*samples.t.last().unwrap(), solution.t_final());
        prop_assert_eq!((*samples.state.x.last().unwrap(), *samples.state.v.last().unwrap()), (0.0, 0.0));
    }
}

#[test]
fn from_the_end_of_the_last_semicircle_it_takes_half_a_period() {
    // (2R, 0) is on the lower semicircle about (R, 0), which ends at the origin. R is
    // exact here: a start a rounding unit off the curve needs a last arc of about the
    // square root of a rounding unit, as the time to go is a square root there.
    for (omega, u_max) in [(1.0, 1.0), (2.0, 0.5), (0.5, 2.0), (0.25, 3.0)] {
        let r = u_max / (omega * omega);
        let solution = solve(&Problem::new(2.0 * r, 0.0, omega, u_max).unwrap()).unwrap();
        assert_eq!(solution.switches(), 0);
        assert!((solution.t_final() - PI / omega).abs() <= 1e-15 * PI / omega);
        assert_eq!(solution.arcs()[0].u, u_max);
    }
}

#[test]
fn from_the_end_of_the_second_semicircle_it_takes_a_full_period_with_one_switch() {
    // Worked by hand: under +u_max half a turn about (R, 0) takes (4R, 0) to (−2R, 0),
    // where the upper semicircle about (−R, 0) begins; half a turn more under −u_max
    // reaches the origin: 2π/ω, one switch.
    let solution = solve(&Problem::new(4.0, 0.0, 1.0, 1.0).unwrap()).unwrap();
    assert_eq!(solution.switches(), 1);
    assert!((solution.t_final() - 2.0 * PI).abs() <= 1e-14);
    let arcs = solution.arcs();
    assert_eq!(arcs[0].u, 1.0);
    assert!((arcs[0].end.x + 2.0).abs() <= 1e-14 && arcs[0].end.v.abs() <= 1e-14);
}

#[test]
fn a_start_at_the_origin_has_no_arcs() {
    let solution = solve(&Problem::new(0.0, 0.0, 2.0, 1.0).unwrap()).unwrap();
    assert!(solution.arcs().is_empty());
    assert_eq!(solution.t_final(), 0.0);
    assert_eq!(solution.sample(10).len(), 1);
}

#[test]
fn a_start_on_the_switching_curve_switches_at_once_or_never() {
    // Points on the semicircles of the curve, built from their own definition.
    for k in 1..6 {
        for angle in [0.3, 1.0, 2.0, 2.9] {
            let (center, r) = ((2 * k - 1) as f64, 1.0);
            let (x, y) = (center + r * f64::cos(angle), -r * f64::sin(angle));
            let solution = solve(&Problem::new(x, y, 1.0, 1.0).unwrap()).unwrap();
            check(&solution).unwrap();
            // The first arc is +u_max (or lasts less than a rounding unit).
            let arcs = solution.arcs();
            assert_eq!(arcs[0].u, 1.0, "k {k} angle {angle}: {arcs:?}");
            assert_eq!(solution.switches(), k - 1, "k {k} angle {angle}");
        }
    }
}

#[test]
fn a_start_that_needs_more_than_the_limit_of_switches_is_refused_with_the_count() {
    // About one switch per 2·u_max/ω² of distance.
    let far = 2.0 * (MAX_SWITCHES as f64 + 10.0);
    match solve(&Problem::new(far, 0.0, 1.0, 1.0).unwrap()) {
        Err(SolveError::TooManySwitches { switches }) => {
            assert!(
                (switches - (MAX_SWITCHES as f64 + 10.0)).abs() <= 1.0,
                "{switches}"
            );
        }
        other => panic!("{other:?}"),
    }
    let near = 2.0 * (MAX_SWITCHES as f64 - 10.0);
    let solution = solve(&Problem::new(near, 0.0, 1.0, 1.0).unwrap()).unwrap();
    assert!(solution.switches() <= MAX_SWITCHES as usize);
    check(&solution).unwrap();
}

#[test]
fn the_switching_curve_covers_the_start_and_alternates_sides() {
    let problem = Problem::new(-13.0, 4.0, 1.0, 1.0).unwrap();
    let solution = solve(&problem).unwrap();
    let curve = solution.switching_curve();
    let reach = curve
        .iter()
        .map(|arc| arc.x_center.abs() + arc.radius)
        .fold(0.0, f64::max);
    assert!(reach >= 13.0);
    for arc in &curve {
        assert_eq!(arc.radius, 1.0);
        assert_eq!(arc.u.signum(), arc.x_center.signum());
        assert_eq!((arc.x_center.abs() + 1.0) % 2.0, 0.0);
    }
}
