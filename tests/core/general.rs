//! The general problem (any target, asymmetric bounds, velocity limits), checked against
//! computations of this file's own that do not share the solver's formulas:
//!
//! * the arcs integrated one after another from the start (each arc's control over its
//!   duration, from the previous arc's integrated end) reach the target;
//! * the controls are u_max, u_min, or 0 while coasting at a limit, and the limits hold
//!   along every arc after the braking arc;
//! * the time to go falls at rate one along the path;
//! * a search over shorter durations finds no admissible schedule that arrives sooner:
//!   for a fixed duration T the reachable positions with v(T) = v_target form an interval
//!   whose ends are the greedy extremes of x(T) = x0 + v0·T + ∫(T − s)·u(s) ds under
//!   ∫u = v_target − v0 (the weight T − s falls with s, so the largest x pushes first,
//!   the smallest brakes first) — a linear-programming argument, not the switching curve.
//!
//! The high-precision and Ruckig comparisons are in `tests/oracle.rs`.

use bangbang::control::Arcs;
use bangbang::control::{
    ControlBounds, PhaseState, Piece, Problem, Solution, VelocityLimits, solve,
};
use proptest::prelude::*;

fn problem(
    (x0, v0): (f64, f64),
    (xt, vt): (f64, f64),
    (u_min, u_max): (f64, f64),
    limits: Option<(f64, f64)>,
) -> Problem {
    Problem::general(
        PhaseState::start(x0, v0).expect("finite start"),
        PhaseState::target(xt, vt).expect("finite target"),
        ControlBounds::new(u_min, u_max).expect("valid bounds"),
        limits.map(|(v_min, v_max)| VelocityLimits::new(v_min, v_max).expect("valid limits")),
    )
    .expect("a valid problem")
}

/// The solution of [`problem`]`(start, target, bounds, limits)`, which must have one.
fn solved(
    start: (f64, f64),
    target: (f64, f64),
    bounds: (f64, f64),
    limits: Option<(f64, f64)>,
) -> Solution {
    solve(&problem(start, target, bounds, limits)).expect("solvable")
}

/// The size of the problem's numbers: positions, braking distances, and times.
fn scale(problem: &Problem) -> (f64, f64) {
    let (a, b) = (problem.u_max(), -problem.u_min());
    let u = a.min(b);
    let mut length = problem.x0().abs().max(problem.target().x().abs());
    let mut speed = problem.v0().abs().max(problem.target().v().abs());
    if let Some(limits) = problem.limits() {
        speed = speed.max(limits.v_max()).max(-limits.v_min());
    }
    length = length.max(speed * speed / u).max(f64::MIN_POSITIVE);
    (length, speed.max((length * u).sqrt()))
}

/// Integrates the arcs from the start, each from the previous one's integrated end, and
/// returns the end state.
fn integrate(solution: &Solution) -> (f64, f64) {
    let problem = solution.problem();
    let (mut x, mut v) = (problem.x0(), problem.v0());
    for arc in solution.arcs() {
        let tau = arc.t_end - arc.t_start;
        x += v * tau + 0.5 * arc.u * tau * tau;
        v += arc.u * tau;
    }
    (x, v)
}

fn check_structure(solution: &Solution) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let (length, speed) = scale(problem);
    let target = problem.target();
    let arcs = solution.arcs();
    let (x, v) = integrate(solution);
    prop_assert!(
        (x - target.x()).abs() <= 1e-12 * length,
        "x ends at {x}, target {}",
        target.x()
    );
    prop_assert!(
        (v - target.v()).abs() <= 1e-12 * speed,
        "v ends at {v}, target {}",
        target.v()
    );
    prop_assert!(arcs.len() <= 4);
    prop_assert_eq!(solution.t_final(), arcs.last().map_or(0.0, |arc| arc.t_end));
    if let Some(last) = arcs.last() {
        prop_assert_eq!((last.end.x, last.end.v), (target.x(), target.v()));
    }
    let mut previous: Option<&bangbang::control::Arc> = None;
    for (index, arc) in arcs.iter().enumerate() {
        prop_assert!(arc.t_end >= arc.t_start, "{arc:?}");
        match previous {
            Some(before) => {
                prop_assert_eq!(arc.t_start, before.t_end);
                prop_assert_eq!((arc.start.x, arc.start.v), (before.end.x, before.end.v));
            }
            None => {
                prop_assert_eq!(arc.t_start, 0.0);
                prop_assert_eq!((arc.start.x, arc.start.v), (problem.x0(), problem.v0()));
            }
        }
        prop_assert!(
            arc.u == problem.u_max() || arc.u == problem.u_min() || arc.u == 0.0,
            "{arc:?}"
        );
        // Each arc is a parabola: its stored end is its start integrated.
        let tau = arc.t_end - arc.t_start;
        let v_end = arc.start.v + arc.u * tau;
        prop_assert!((v_end - arc.end.v).abs() <= 1e-12 * speed, "{arc:?}");
        let x_end = arc.start.x + arc.start.v * tau + 0.5 * arc.u * tau * tau;
        prop_assert!((x_end - arc.end.x).abs() <= 1e-12 * length, "{arc:?}");
        let braking = index == 0 && solution.pieces().next() == Some(Piece::Brake);
        if let Some(limits) = problem.limits() {
            if braking {
                // Full effort, toward the limits, ending exactly on one.
                prop_assert!(arc.end.v == limits.v_max() || arc.end.v == limits.v_min());
            } else {
                for v in [arc.start.v, arc.end.v] {
                    prop_assert!(limits.contains(v), "{arc:?} leaves the limits {limits:?}");
                }
            }
            if arc.u == 0.0 {
                prop_assert!(
                    arc.start.v == limits.v_max() || arc.start.v == limits.v_min(),
                    "a coast away from the limits: {arc:?}"
                );
            }
        } else {
            prop_assert!(arc.u != 0.0, "a coast without limits: {arc:?}");
        }
        previous = Some(arc);
    }
    prop_assert!(solution.switches() <= 2);
    prop_assert_ne!(solution.profile(), "irregular");
    let times: Vec<f64> = solution.switches_iter().map(|s| s.t).collect();
    prop_assert!(times.windows(2).all(|pair| pair[0] <= pair[1]));
    prop_assert_eq!(times.first().copied(), solution.switch().map(|s| s.t));
    Ok(())
}

/// The interval of x(T) reachable with v(T) = vt and no velocity limit, or `None` when
/// v(T) = vt itself is out of reach.
fn reachable_x(problem: &Problem, duration: f64) -> Option<(f64, f64)> {
    let (a, b) = (problem.u_max(), -problem.u_min());
    let (x0, v0) = (problem.x0(), problem.v0());
    let dv = problem.target().v() - v0;
    let t = duration;
    if dv > a * t || dv < -b * t {
        return None;
    }
    // Largest: +a on [0, τ], −b after, with a·τ − b·(T − τ) = Δv.
    let tau = ((dv + b * t) / (a + b)).clamp(0.0, t);
    let high = x0 + v0 * t + a * (t * tau - 0.5 * tau * tau) - 0.5 * b * (t - tau) * (t - tau);
    // Smallest: −b on [0, τ'], +a after.
    let tau = ((a * t - dv) / (a + b)).clamp(0.0, t);
    let low = x0 + v0 * t - b * (t * tau - 0.5 * tau * tau) + 0.5 * a * (t - tau) * (t - tau);
    Some((low, high))
}

fn check_no_faster_schedule(solution: &Solution) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    prop_assume!(problem.limits().is_none());
    let (length, _) = scale(problem);
    let t_final = solution.t_final();
    let xt = problem.target().x();
    let slack = 1e-9 * length;
    let (low, high) = reachable_x(problem, t_final)
        .ok_or_else(|| TestCaseError::fail("v_target out of reach at t_final"))?;
    prop_assert!(low - slack <= xt && xt <= high + slack, "{low} {xt} {high}");
    // Shorter durations, down to nothing: the target is out of reach.
    for k in 1..=200 {
        let t = t_final * (1.0 - f64::from(k) / 200.0).min(1.0 - 1e-6);
        if let Some((low, high)) = reachable_x(problem, t) {
            prop_assert!(
                xt < low - slack || xt > high + slack,
                "reachable in {t} < {t_final}: [{low}, {high}] holds {xt}"
            );
        }
    }
    Ok(())
}

fn check_time_to_go(solution: &Solution, fraction: f64) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let t_final = solution.t_final();
    prop_assume!(t_final > 0.0);
    // Toward a moving target the time to go jumps across the last arc's half of the
    // curve (just beyond it the path overshoots and loops back, about 2·|v_target|/u
    // longer), so a state on the last arc, rounded to f64, may land on either side.
    // There the property is checked only up to the last arc.
    let last_start = solution.arcs().last().map_or(0.0, |arc| arc.t_start);
    let t = if problem.target().v() != 0.0 && last_start > 0.0 {
        last_start * fraction
    } else {
        t_final * fraction
    };
    // Also on the braking arc: from any of its states the schedule brakes on to the
    // same limit.
    let state = solution.state_at(t).state;
    let rest = Problem::general(
        PhaseState::start(state.x, state.v).expect("finite"),
        problem.target(),
        problem.bounds(),
        problem.limits(),
    )
    .expect("valid");
    let rest = solve(&rest).expect("solvable");
    prop_assert!(
        (rest.t_final() - (t_final - t)).abs() <= 1e-9 * t_final,
        "from t = {t}: {} to go, expected {}",
        rest.t_final(),
        t_final - t
    );
    Ok(())
}

fn any_bounds() -> impl Strategy<Value = (f64, f64)> {
    (0.01..100.0f64, 0.01..100.0f64).prop_map(|(b, a)| (-b, a))
}

fn any_state() -> impl Strategy<Value = (f64, f64)> {
    (-100.0..100.0f64, -20.0..20.0f64)
}

fn any_limits() -> impl Strategy<Value = Option<(f64, f64)>> {
    prop::option::of((0.1..30.0f64, 0.1..30.0f64).prop_map(|(low, high)| (-low, high)))
}

prop_compose! {
    fn any_problem()(
        start in any_state(),
        target in any_state(),
        bounds in any_bounds(),
        limits in any_limits(),
    ) -> Problem {
        let target = match limits {
            Some((v_min, v_max)) => (target.0, target.1.clamp(v_min, v_max)),
            None => target,
        };
        problem(start, target, bounds, limits)
    }
}

proptest! {
    #![proptest_config(crate::persisted(2000))]

    #[test]
    fn the_arcs_integrate_to_the_target_within_the_bounds_and_limits(problem in any_problem()) {
        let solution = solve(&problem).expect("solvable");
        check_structure(&solution)?;
    }

    #[test]
    fn no_schedule_found_by_a_search_arrives_sooner(
        start in any_state(), target in any_state(), bounds in any_bounds(),
    ) {
        let solution = solved(start, target, bounds, None);
        check_no_faster_schedule(&solution)?;
    }

    #[test]
    fn the_time_to_go_falls_at_rate_one_along_the_path(
        problem in any_problem(), fraction in 0.0..1.0f64,
    ) {
        let solution = solve(&problem).expect("solvable");
        check_time_to_go(&solution, fraction)?;
    }

    #[test]
    fn the_general_path_gives_the_classic_answers_on_classic_problems(
        x0 in -1e3..1e3f64, v0 in -1e3..1e3f64, u_max in 1e-3..1e3f64,
    ) {
        let classic = solve(&Problem::new(x0, v0, u_max).expect("valid")).expect("solvable");
        // A limit too high to matter sends the classic problem through the general path.
        let general = solved((x0, v0), (0.0, 0.0), (-u_max, u_max), Some((-1e300, 1e300)));
        let t = classic.t_final();
        prop_assert!((general.t_final() - t).abs() <= 4.0 * f64::EPSILON * t, "{} vs {t}", general.t_final());
        prop_assert_eq!(general.arcs().len(), classic.arcs().len());
        for (g, c) in general.arcs().iter().zip(classic.arcs()) {
            prop_assert_eq!(g.u, c.u);
            prop_assert!((g.t_end - c.t_end).abs() <= 4.0 * f64::EPSILON * t);
        }
    }

    #[test]
    fn huge_and_tiny_magnitudes_are_solved_exactly_too(
        start in any_state(), target in any_state(), bounds in any_bounds(),
        limits in any_limits(), exponent in -100i32..100,
    ) {
        // Every length times 4^k and time times 2^k: the same problem in other units.
        let k = f64::powi(2.0, exponent);
        let length = k * k;
        let limits = limits.map(|(low, high)| (low * k, high * k));
        let target = match limits {
            Some((v_min, v_max)) => (target.0, (target.1 * k).clamp(v_min, v_max) / k),
            None => target,
        };
        let scaled = problem(
            (start.0 * length, start.1 * k),
            (target.0 * length, target.1 * k),
            bounds,
            limits,
        );
        let solution = solve(&scaled).expect("solvable");
        check_structure(&solution)?;
        let unit = problem(start, target, bounds, limits.map(|(low, high)| (low / k, high / k)));
        let reference = solve(&unit).expect("solvable");
        let t_unit = reference.t_final() * k;
        prop_assert!(
            (solution.t_final() - t_unit).abs() <= 1e-13 * t_unit.max(f64::MIN_POSITIVE),
            "{} vs {}", solution.t_final(), t_unit
        );
    }
}

#[test]
fn a_far_target_under_a_speed_limit_is_reached_by_a_trapezoid() {
    // From rest to rest 10 m away, |u| ≤ 1, |v| ≤ 2: 2 s up to 2 m/s (2 m), 3 s at
    // 2 m/s (6 m), 2 s down (2 m). (By hand: t = d/v_max + v_max/u.)
    let solution = solved((0.0, 0.0), (10.0, 0.0), (-1.0, 1.0), Some((-2.0, 2.0)));
    assert_eq!(solution.profile(), "bang_coast_bang");
    assert_eq!(solution.t_final(), 10.0 / 2.0 + 2.0 / 1.0);
    let switches: Vec<f64> = solution.switches_iter().map(|s| s.t).collect();
    assert_eq!(switches, [2.0, 5.0]);
    assert_eq!(solution.arcs()[1].u, 0.0);
}

#[test]
fn a_peak_exactly_at_the_limit_has_no_coast() {
    // Rest to rest over 4 m at |u| ≤ 1 peaks at √(u·d) = 2 m/s.
    let solution = solved((0.0, 0.0), (4.0, 0.0), (-1.0, 1.0), Some((-2.0, 2.0)));
    assert_eq!(solution.profile(), "bang_bang");
    assert_eq!(solution.t_final(), 4.0);
    assert_eq!(solution.arcs()[0].end.v, 2.0);
}

#[test]
fn a_start_faster_than_the_limit_brakes_back_to_it_first() {
    let solution = solved((0.0, 5.0), (100.0, 0.0), (-1.0, 1.0), Some((-2.0, 2.0)));
    assert_eq!(solution.profile(), "brake_then_coast_bang");
    let brake = solution.arcs()[0];
    assert_eq!((brake.u, brake.t_end, brake.end.v), (-1.0, 3.0, 2.0));
    // Braking from 5 to 2 m/s covers (25 − 4)/2 = 10.5 m; braking from 2 to 0 covers 2.
    assert_eq!(brake.end.x, 10.5);
    assert_eq!(solution.t_final(), 3.0 + (100.0 - 10.5 - 2.0) / 2.0 + 2.0);
    check_structure(&solution).expect("consistent");
}

#[test]
fn a_start_past_the_target_and_too_fast_brakes_then_comes_back() {
    // Braked to (10.5, 2): past the target, so it brakes on through 0 and returns.
    let solution = solved((0.0, 5.0), (10.0, 0.0), (-1.0, 1.0), Some((-2.0, 2.0)));
    assert_eq!(solution.profile(), "brake_then_bang_bang");
    assert_eq!(solution.switches(), 1);
    check_structure(&solution).expect("consistent");
    // From (10.5, 2) under −1 then +1 to (10, 0): peak speed R with R² = 2 + 0.5 = 2.5
    // (braking from 2 to −R covers (4 − R²)/2, pushing back from −R to 0 covers R²/2).
    let r = 2.5f64.sqrt();
    let expected = 3.0 + (2.0 + r) + r;
    assert!((solution.t_final() - expected).abs() <= 4.0 * f64::EPSILON * expected);
}

#[test]
fn a_moving_target_is_met_at_its_velocity() {
    let solution = solved((0.0, 0.0), (5.0, 3.0), (-2.0, 2.0), None);
    assert_eq!(solution.arcs().last().map(|arc| arc.end.v), Some(3.0));
    check_structure(&solution).expect("consistent");
    check_no_faster_schedule(&solution).expect("optimal");
}

#[test]
fn the_target_equal_to_the_start_needs_nothing() {
    let solution = solved((3.0, -1.0), (3.0, -1.0), (-1.0, 2.0), Some((-2.0, 2.0)));
    assert!(solution.arcs().is_empty());
    assert_eq!((solution.t_final(), solution.profile()), (0.0, "rest"));
}

#[test]
fn a_start_on_the_curve_through_the_target_takes_one_arc() {
    // Braking at 1 m/s² from 2 m/s stops after 2 m: (3, 2) is on the braking half of the
    // curve through (5, 0).
    let solution = solved((3.0, 2.0), (5.0, 0.0), (-1.0, 4.0), None);
    assert_eq!(solution.profile(), "bang");
    assert_eq!(solution.t_final(), 2.0);
}

#[test]
fn the_general_solver_agrees_with_the_classic_one_on_the_classic_problem() {
    // A limit too high to matter sends the classic problem through the general solver.
    for (x0, v0, u_max) in [
        (8.0, 2.0, 3.0),
        (-5.0, -1.0, 10.0),
        (1e-9, 3e4, 1e-3),
        (-7.0, 9.0, 0.5),
    ] {
        let classic = solve(&Problem::new(x0, v0, u_max).expect("valid")).expect("solvable");
        let general = solved((x0, v0), (0.0, 0.0), (-u_max, u_max), Some((-1e300, 1e300)));
        let relative = (classic.t_final() - general.t_final()).abs() / classic.t_final();
        assert!(
            relative <= 2.0 * f64::EPSILON,
            "{x0} {v0} {u_max}: {relative}"
        );
        assert_eq!(classic.case(), general.case());
        assert_eq!(classic.switches(), general.switches());
    }
}

#[test]
fn an_asymmetric_thruster_takes_longer_to_brake() {
    // Push at 3, brake at 1: rest to rest over d peaks at R² = 2·d·(a·b)/(a + b).
    let (a, b, d) = (3.0f64, 1.0f64, 6.0f64);
    let solution = solved((0.0, 0.0), (d, 0.0), (-b, a), None);
    let r = (2.0 * d * a * b / (a + b)).sqrt();
    let expected = r / a + r / b;
    assert!((solution.t_final() - expected).abs() <= 4.0 * f64::EPSILON * expected);
    let first = solution.arcs()[0];
    assert!((first.t_end - r / a).abs() <= 4.0 * f64::EPSILON * expected);
}

#[test]
fn the_switching_curve_of_an_extreme_problem_is_finite() {
    // Found by the solver fuzz target: a target far faster than a tiny bound can follow
    // made 0 × ∞ at the target's own point of the curve.
    let problem = problem(
        (4.549015744964479e-308, 5.89723104518263e-306),
        (5.411157587663e-312, -3.023107565111871e56),
        (-7.972998812635107e-113, 1.0656017256583769e-255),
        None,
    );
    let Ok(solution) = solve(&problem) else {
        return;
    };
    for arc in solution.switching_curve_arcs() {
        for value in [arc.t_end, arc.start.x, arc.start.v, arc.end.x, arc.end.v] {
            assert!(value.is_finite(), "{arc:?}");
        }
    }
    let curve = solution.switching_curve(201);
    assert!(
        curve
            .x
            .iter()
            .chain(&curve.v)
            .all(|value| value.is_finite())
    );
}

#[test]
fn the_switching_curve_reaches_a_speed_limit_near_the_path_and_lies_on_the_curve() {
    // Issue 29: at x0 = 8, v0 = 2, u_max = 3, v_max = 3 the curve stopped at v ≈ 2.3, short of
    // the limit the page draws, so the regions above it were shaded wrong. The path's velocities
    // lie in [−3, 2]: both limits are within twice the curve's margin.
    let near = problem((8.0, 2.0), (0.0, 0.0), (-3.0, 3.0), Some((-3.0, 3.0)));
    let solution = solve(&near).expect("a solution");
    let arcs = solution.switching_curve_arcs();
    let coasts: Vec<f64> = arcs
        .iter()
        .filter(|arc| arc.u == 0.0)
        .map(|arc| arc.start.v)
        .collect();
    assert!(
        coasts.contains(&3.0) && coasts.contains(&-3.0),
        "coast lines at both limits: {arcs:?}"
    );
    for arc in arcs.iter().filter(|arc| arc.u != 0.0) {
        // Each half-parabola ends at the target, and its far end is on x = −v|v|/(2·u_max),
        // reached at a limit.
        assert!(arc.end.x == 0.0 && arc.end.v == 0.0, "{arc:?}");
        assert_eq!(arc.start.v.abs(), 3.0, "{arc:?}");
        let x = -arc.start.v * arc.start.v.abs() / 6.0;
        assert!(
            (arc.start.x - x).abs() <= 1e-12,
            "{arc:?} is off the curve at {x}"
        );
    }
    // A limit far beyond the path is not reached: the curve keeps its margin over the path.
    let far = problem((8.0, 2.0), (0.0, 0.0), (-3.0, 3.0), Some((-40.0, 40.0)));
    let arcs = solve(&far).expect("a solution").switching_curve_arcs();
    assert!(
        arcs.iter()
            .all(|arc| arc.u != 0.0 && arc.start.v.abs() < 40.0),
        "{arcs:?}"
    );
}
