//! The other criteria at a chosen duration (`bangbang::control::double::compare`): every
//! schedule, integrated here on its own, reaches the target at rest at T within the
//! bounds; each is the least of the three on its own criterion; known closed forms from
//! the textbook cases; and the limits T → t_min. The discretized optima (an LP and a QP)
//! are in `tests/compare_oracle.rs`.

use bangbang::control::double::compare::{CompareError, Comparison, LinearArc, Schedule, compare};
use bangbang::control::{ControlBounds, Parameter, PhaseState, Problem, VelocityLimits};
use proptest::prelude::*;

fn problem(x0: f64, v0: f64, u_min: f64, u_max: f64, x_target: f64) -> Problem {
    Problem::general(
        PhaseState::start(x0, v0).expect("finite"),
        PhaseState::target(x_target, 0.0).expect("finite"),
        ControlBounds::new(u_min, u_max).expect("valid bounds"),
        None,
    )
    .expect("valid")
}

/// The state after an arc, by the polynomial of a control linear in t, from the arc's
/// own start (not the library's integrator).
fn integrate(arc: &LinearArc) -> (f64, f64) {
    let h = arc.t_end - arc.t_start;
    let (p, q) = (arc.u_start, arc.u_end);
    let k = if h > 0.0 { (q - p) / h } else { 0.0 };
    (
        arc.x_start + arc.v_start * h + p * h * h / 2.0 + k * h * h * h / 6.0,
        arc.v_start + p * h + k * h * h / 2.0,
    )
}

/// Scales for the tolerances: the distances and speeds the problem can involve.
fn scales(problem: &Problem, duration: f64) -> (f64, f64) {
    let u = problem.u_max().max(-problem.u_min());
    let v = problem.v0().abs() + u * duration;
    let x = problem.x0().abs() + problem.target().x().abs() + v * duration;
    (x, v)
}

/// Contiguous arcs over [0, T] from the start, each ending where its own integration
/// does, the last at the target at rest, and every control within the bounds.
fn check_schedule(problem: &Problem, duration: f64, schedule: &Schedule) {
    let name = schedule.criterion().name();
    let (x_scale, v_scale) = scales(problem, duration);
    let (x_tol, v_tol) = (1e-12 * x_scale, 1e-12 * v_scale);
    let arcs = schedule.arcs();
    assert!(!arcs.is_empty(), "{name}: no arcs");
    assert_eq!(arcs[0].t_start, 0.0, "{name}");
    assert_eq!(arcs.last().map(|arc| arc.t_end), Some(duration), "{name}");
    let (mut x, mut v) = (problem.x0(), problem.v0());
    let mut t = 0.0;
    for arc in arcs {
        assert_eq!(arc.t_start, t, "{name}: contiguous");
        assert!(arc.t_end > arc.t_start, "{name}: {arc:?} has no length");
        assert!(
            (arc.x_start - x).abs() <= x_tol && (arc.v_start - v).abs() <= v_tol,
            "{name}: {arc:?} does not start where the previous ended ({x}, {v})"
        );
        for u in [arc.u_start, arc.u_end] {
            assert!(
                problem.u_min() <= u && u <= problem.u_max(),
                "{name}: u = {u} out of bounds"
            );
        }
        (x, v) = integrate(arc);
        assert!(
            (arc.x_end - x).abs() <= x_tol && (arc.v_end - v).abs() <= v_tol,
            "{name}: {arc:?} integrates to ({x}, {v})"
        );
        t = arc.t_end;
    }
    assert!(
        (x - problem.target().x()).abs() <= x_tol && v.abs() <= v_tol,
        "{name}: ends at ({x}, {v}), not at the target"
    );
    assert!(schedule.t_final() <= duration, "{name}");
    assert!(schedule.peak_u() <= problem.u_max().max(-problem.u_min()));
}

fn check_comparison(problem: &Problem, comparison: &Comparison) {
    let duration = comparison.duration;
    for schedule in comparison.schedules() {
        check_schedule(problem, duration, schedule);
    }
    // A schedule meets the target only to rounding, δ ≈ ε·X. A start within δ of the
    // curve through the target is solved as the side it is on, and undoing an
    // overshoot of δ takes a detour of about τ = 2√(2δ/u) s at full effort: a schedule
    // that misses by δ instead may save up to u·τ of fuel and u²·τ of energy. That
    // (plus 1e-9 relative) is the tolerance of the comparisons.
    let u = problem.u_max().max(-problem.u_min());
    let (x_scale, _) = scales(problem, duration);
    let tau = 2.0 * (2.0 * 8.0 * f64::EPSILON * x_scale / u).sqrt();
    let fuel = comparison.min_fuel.fuel();
    let energy = comparison.min_energy.energy();
    for other in comparison.schedules() {
        assert!(
            fuel <= other.fuel() * (1.0 + 1e-9) + u * tau,
            "min_fuel's fuel {fuel} > {}'s {}",
            other.criterion().name(),
            other.fuel()
        );
        assert!(
            energy <= other.energy() * (1.0 + 1e-9) + u * u * tau,
            "min_energy's energy {energy} > {}'s {}",
            other.criterion().name(),
            other.energy()
        );
    }
    assert_eq!(comparison.time_optimal.t_final(), comparison.t_min);
    // Whatever the criterion, the velocity must change by v0: ∫|u| ≥ |v0|, to the
    // rounding of the arcs' instants (a few ε·T each, at full effort).
    assert!(fuel >= problem.v0().abs() - 16.0 * f64::EPSILON * duration * u);
}

#[test]
fn rest_to_rest_matches_the_textbook_closed_forms() {
    // From rest to rest over d in T under |u| ≤ a (Bryson and Ho, Applied Optimal
    // Control, §3.9 and §7.x): without saturation the least energy is 12·d²/T³; the
    // least fuel coasts at w = (aT − √(a²T² − 4ad))/2 and costs 2w.
    for (d, a, duration) in [(10.0, 1.0, 10.0), (3.0, 2.0, 4.0), (1.0, 5.0, 1.5)] {
        let problem = problem(0.0, 0.0, -a, a, d);
        let comparison = compare(&problem, duration).expect("long enough");
        check_comparison(&problem, &comparison);
        let peak = 6.0 * d / (duration * duration);
        if peak <= a {
            let energy = 12.0 * d * d / duration.powi(3);
            assert!((comparison.min_energy.energy() - energy).abs() <= 1e-12 * energy);
            assert!((comparison.min_energy.peak_u() - peak).abs() <= 1e-12 * peak);
        }
        let w = (a * duration - (a * a * duration * duration - 4.0 * a * d).sqrt()) / 2.0;
        let fuel = comparison.min_fuel.fuel();
        assert!(
            (fuel - 2.0 * w).abs() <= 1e-12 * fuel,
            "{fuel} vs {}",
            2.0 * w
        );
    }
}

#[test]
fn a_duration_below_the_minimum_time_is_refused_with_the_minimum() {
    let problem = problem(8.0, 2.0, -3.0, 3.0, 0.0);
    // t_min = (2 + 2√26)/3 (the worked example of the solver's documentation).
    let t_min = (2.0 + 2.0 * 26f64.sqrt()) / 3.0;
    match compare(&problem, 4.0) {
        Err(CompareError::Duration {
            duration,
            t_min: got,
        }) => {
            assert_eq!(duration, 4.0);
            assert!((got - t_min).abs() < 1e-12);
        }
        other => panic!("expected a duration error, got {other:?}"),
    }
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        assert!(matches!(
            compare(&problem, bad),
            Err(CompareError::Duration { .. })
        ));
    }
}

#[test]
fn velocity_limits_and_a_moving_target_are_named_as_unsupported() {
    let start = PhaseState::start(1.0, 0.0).expect("finite");
    let bounds = ControlBounds::new(-1.0, 1.0).expect("valid");
    let limited = Problem::general(
        start,
        PhaseState::ORIGIN,
        bounds,
        Some(VelocityLimits::new(-1.0, 1.0).expect("valid")),
    )
    .expect("valid");
    let err = compare(&limited, 10.0).expect_err("unsupported");
    assert_eq!(
        err,
        CompareError::Unsupported {
            field: Parameter::VMax
        }
    );
    let moving = Problem::general(
        start,
        PhaseState::target(0.0, 0.5).expect("finite"),
        bounds,
        None,
    )
    .expect("valid");
    let err = compare(&moving, 10.0).expect_err("unsupported");
    assert_eq!(err.field(), Some("v_target"));
}

#[test]
fn at_the_target_every_schedule_rests() {
    let problem = problem(2.0, 0.0, -1.0, 1.0, 2.0);
    let comparison = compare(&problem, 3.0).expect("any duration");
    assert_eq!(comparison.t_min, 0.0);
    for schedule in comparison.schedules() {
        check_schedule(&problem, 3.0, schedule);
        assert_eq!((schedule.fuel(), schedule.energy()), (0.0, 0.0));
        assert_eq!(schedule.t_final(), 0.0);
    }
}

#[test]
fn at_the_minimum_time_all_three_are_the_bang_bang_schedule() {
    for (x0, v0, u_min, u_max, xt) in [
        (8.0, 2.0, -3.0, 3.0, 0.0),
        (0.0, 0.0, -1.0, 2.0, 10.0),
        (-3.0, 4.0, -0.5, 1.5, 1.0),
        (5.0, -1.0, -2.0, 1.0, -4.0),
    ] {
        let problem = problem(x0, v0, u_min, u_max, xt);
        let t_min = compare(&problem, 1e9).expect("long enough").t_min;
        let comparison = compare(&problem, t_min).expect("t_min is enough");
        check_comparison(&problem, &comparison);
        let optimal = &comparison.time_optimal;
        for schedule in [&comparison.min_fuel, &comparison.min_energy] {
            let name = schedule.criterion().name();
            assert!((schedule.fuel() - optimal.fuel()).abs() <= 1e-6 * optimal.fuel());
            assert!((schedule.energy() - optimal.energy()).abs() <= 1e-6 * optimal.energy());
            assert!(
                (schedule.peak_u() - optimal.peak_u()).abs() <= 1e-9 * optimal.peak_u(),
                "{name}"
            );
        }
    }
}

#[test]
fn minimum_energy_is_not_bang_bang_and_tends_to_it_as_the_time_shrinks() {
    let problem = problem(0.0, 0.0, -1.0, 1.0, 10.0);
    let t_min = 2.0 * 10f64.sqrt();
    let mut previous_energy = f64::INFINITY;
    let mut previous_peak = 0.0;
    for factor in [3.0, 2.0, 1.5, 1.2, 1.05, 1.01, 1.0001, 1.0] {
        let comparison = compare(&problem, t_min * factor).expect("long enough");
        check_comparison(&problem, &comparison);
        let schedule = &comparison.min_energy;
        // Less time costs more energy and needs a larger peak.
        assert!(schedule.energy() >= previous_energy * (1.0 - 1e-12) || factor == 3.0);
        assert!(schedule.peak_u() >= previous_peak);
        previous_energy = schedule.energy();
        previous_peak = schedule.peak_u();
        // A ramp (u strictly between the bounds on an arc of positive length) unless
        // the time is the minimum.
        let ramps = schedule.arcs().iter().any(|arc| arc.u_start != arc.u_end);
        assert_eq!(ramps, factor > 1.0, "at {factor}·t_min");
    }
    assert_eq!(previous_peak, 1.0);
}

#[test]
fn a_start_on_its_braking_parabola_given_more_time_brakes_then_rests() {
    // x0 = −v0²/(2b): braking at once reaches the target in v0/b; the least fuel is v0,
    // which braking at once spends (one of many least-fuel schedules).
    let problem = problem(-2.0, 2.0, -1.0, 3.0, 0.0);
    let comparison = compare(&problem, 5.0).expect("long enough");
    check_comparison(&problem, &comparison);
    assert!((comparison.min_fuel.fuel() - 2.0).abs() < 1e-12);
    assert!((comparison.t_min - 2.0).abs() < 1e-12);
}

#[test]
fn one_rounding_unit_above_the_minimum_time_every_schedule_is_still_exact() {
    // Starts on the curve through the target (one arc), and off it, where the spare time
    // T − t_min is a single rounding unit and v0/b may round either side of t_min.
    for (x0, v0, u_min, u_max, xt) in [
        (-2.0, 2.0, -1.0, 3.0, 0.0),
        (-0.3, 0.7, -0.35, 2.0, 0.4),
        (1.5, -3.0, -1.0, 3.0, 0.0),
        (8.0, 2.0, -3.0, 3.0, 0.0),
        (0.0, 0.0, -1.0, 2.0, 10.0),
    ] {
        let problem = problem(x0, v0, u_min, u_max, xt);
        let t_min = compare(&problem, 1e9).expect("long enough").t_min;
        for steps in 1..4u64 {
            let duration = f64::from_bits(t_min.to_bits() + steps);
            let comparison = compare(&problem, duration).expect("just enough");
            check_comparison(&problem, &comparison);
        }
    }
}

proptest! {
    #![proptest_config(crate::persisted(4000))]

    #[test]
    fn every_schedule_reaches_the_target_within_the_bounds_and_wins_its_own_criterion(
        x0 in -50.0..50.0f64,
        v0 in -10.0..10.0f64,
        x_target in -50.0..50.0f64,
        u_max in 0.1..10.0f64,
        u_min in -10.0..-0.1f64,
        factor in prop_oneof![Just(1.0), 1.0..1.000_000_01f64, 1.0..1.001f64, 1.0..4.0f64, 4.0..100.0f64],
        on_curve in prop_oneof![Just(false), Just(false), Just(true)],
    ) {
        // A start on the curve through the target: braking (v0 > 0) or pushing (v0 < 0)
        // straight into it, one arc.
        let x0 = if on_curve {
            let u = if v0 > 0.0 { -u_min } else { -u_max };
            x_target - v0 * v0.abs() / (2.0 * u)
        } else {
            x0
        };
        let problem = problem(x0, v0, u_min, u_max, x_target);
        let duration = scaled_duration(&problem, factor).expect("a solvable problem");
        let comparison = compare(&problem, duration).expect("long enough");
        check_comparison(&problem, &comparison);
        let samples = comparison.min_energy.sample(50);
        prop_assert!(samples.t.windows(2).all(|pair| pair[0] < pair[1]));
        prop_assert_eq!(samples.t.last().copied(), Some(duration));
        for arc in &comparison.min_energy.arcs()[1..] {
            prop_assert!(samples.t.contains(&arc.t_start));
        }
    }
}

proptest! {
    #![proptest_config(crate::persisted(4000))]

    /// The formulas are homogeneous in the units of length and time, so the same
    /// relative accuracy holds across magnitudes (x from 1e-9 to 1e9, the bounds from
    /// 1e-6 to 1e6 and their ratio up to 1e12, v from 1e-4 to 1e4).
    #[test]
    fn the_accuracy_holds_from_nanometres_to_a_million_kilometres(
        problem in wide_problem(9.0, 4.0, 6.0),
        factor in prop_oneof![1.0..1.01f64, 1.0..10.0f64],
    ) {
        let duration = scaled_duration(&problem, factor).expect("a solvable problem");
        let comparison = compare(&problem, duration).expect("long enough");
        check_comparison(&problem, &comparison);
    }
}

/// `factor` times the least duration, read from the refusal of an infinite one (`factor`
/// itself where the least is zero, at the target); `None` where the problem is refused.
fn scaled_duration(problem: &Problem, factor: f64) -> Option<f64> {
    match compare(problem, f64::INFINITY) {
        Err(CompareError::Duration { t_min, .. }) => {
            Some(if t_min == 0.0 { factor } else { t_min * factor })
        }
        Err(CompareError::Solve(_)) => None,
        other => panic!("an infinite duration is refused, got {other:?}"),
    }
}

/// A problem whose positions (the start's and the target's) spread over `x` decades, its
/// velocity over `v` and its bounds over `u`; the velocity and the target are at times zero.
fn wide_problem(x: f64, v: f64, u: f64) -> impl Strategy<Value = Problem> {
    let or_zero = |decades| prop_oneof![Just(0.0), wide(decades)];
    (wide(x), or_zero(v), or_zero(x), wide(u), wide(u)).prop_map(
        |(x0, v0, x_target, u_max, u_min)| problem(x0, v0, -u_min.abs(), u_max.abs(), x_target),
    )
}

/// A magnitude spread over many decades, with either sign.
fn wide(decades: f64) -> impl Strategy<Value = f64> {
    (-decades..decades, any::<bool>()).prop_map(|(exponent, negative)| {
        let magnitude = 10f64.powf(exponent);
        if negative { -magnitude } else { magnitude }
    })
}

proptest! {
    #![proptest_config(crate::persisted(4000))]

    #[test]
    fn any_finite_input_is_answered_or_refused_never_with_a_panic_or_a_non_finite_number(
        problem in wide_problem(150.0, 150.0, 100.0),
        factor in prop_oneof![Just(1.0), 1.0..1.1f64, 1.0..1e6f64],
    ) {
        let Some(duration) = scaled_duration(&problem, factor) else {
            return Ok(());
        };
        if let Ok(comparison) = compare(&problem, duration) {
            for schedule in comparison.schedules() {
                for value in [schedule.fuel(), schedule.energy(), schedule.peak_u(), schedule.t_final()] {
                    prop_assert!(!value.is_nan(), "{}: {value}", schedule.criterion().name());
                }
                let samples = schedule.sample(20);
                prop_assert!(samples.t.iter().chain(&samples.state.x).chain(&samples.state.v).all(|value| value.is_finite()));
            }
        }
    }
}

mod min_jerk {
    use super::problem;
    use bangbang::control::double::compare::{Quintic, compare, least_duration};

    /// Composite Simpson on `n` (even) intervals: exact for the cubic u, and for the
    /// quartic (T − t)·u to O(h⁴).
    fn simpson(f: impl Fn(f64) -> f64, duration: f64, n: usize) -> f64 {
        let h = duration / n as f64;
        let inner: f64 = (1..n)
            .map(|i| f(h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f(0.0) + inner + f(duration)) * h / 3.0
    }

    fn u(quintic: &Quintic, t: f64) -> f64 {
        quintic.state_at(t).2
    }

    /// ∫(u + ε·g)'² dt with the derivative by central differences: the same
    /// discretization for every ε, so the comparison is fair.
    fn jerk_cost(quintic: &Quintic, g: impl Fn(f64) -> f64, epsilon: f64) -> f64 {
        let duration = quintic.duration;
        let delta = duration * 1e-5;
        let w = |t: f64| u(quintic, t) + epsilon * g(t);
        simpson(
            |t| {
                let (a, b) = ((t - delta).max(0.0), (t + delta).min(duration));
                ((w(b) - w(a)) / (b - a)).powi(2)
            },
            duration,
            4000,
        )
    }

    const CASES: [(f64, f64, f64, f64, f64); 6] = [
        (-10.0, 0.0, -1.0, 1.0, 0.0),
        (8.0, 2.0, -3.0, 3.0, 0.0),
        (0.0, -4.0, -2.0, 0.5, 1.0),
        (3.0, 5.0, -1.5, 2.5, -7.0),
        (0.0, 3.0, -1.0, 1.0, 0.0),
        (-2.0, 0.5, -0.3, 4.0, 2.0),
    ];

    #[test]
    fn the_quintic_integrates_to_the_target_at_rest_with_no_control_at_either_end() {
        for (x0, v0, u_min, u_max, x_target) in CASES {
            let problem = problem(x0, v0, u_min, u_max, x_target);
            let comparison = compare(&problem, 30.0).expect("30 s is enough");
            let quintic = comparison.min_jerk.quintic;
            let duration = quintic.duration;
            let scale = x0.abs() + x_target.abs() + v0.abs() * duration;
            // v(T) = v0 + ∫u and x(T) = x0 + v0·T + ∫(T − t)·u, integrated here.
            let v_end = v0 + simpson(|t| u(&quintic, t), duration, 2000);
            let x_end =
                x0 + v0 * duration + simpson(|t| (duration - t) * u(&quintic, t), duration, 2000);
            assert!(v_end.abs() <= 1e-12 * scale, "{v_end}");
            assert!((x_end - x_target).abs() <= 1e-10 * scale, "{x_end}");
            assert!(
                u(&quintic, 0.0).abs() <= 1e-15 * scale
                    && u(&quintic, duration).abs() <= 1e-15 * scale
            );
            // The columns' states are those of the integration, at every sample.
            let samples = quintic.sample(41);
            for (i, &t) in samples.t.iter().enumerate() {
                let v = v0 + simpson(|s| u(&quintic, s), t, 2000);
                let x = x0 + v0 * t + simpson(|s| (t - s) * u(&quintic, s), t, 2000);
                assert!((samples.state.v[i] - v).abs() <= 1e-11 * scale, "v at {t}");
                assert!((samples.state.x[i] - x).abs() <= 1e-10 * scale, "x at {t}");
            }
            assert_eq!(samples.state.x.last(), Some(&x_target));
            assert_eq!(samples.state.v.last(), Some(&0.0));
            // The costs against quadrature of the samples' u.
            let energy = simpson(|t| u(&quintic, t).powi(2), duration, 4000);
            let fuel = simpson(|t| u(&quintic, t).abs(), duration, 200_000);
            let peak = (0..=100_000)
                .map(|i| u(&quintic, duration * i as f64 / 100_000.0).abs())
                .fold(0.0, f64::max);
            let jerk = jerk_cost(&quintic, |_| 0.0, 0.0);
            let relative = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
            assert!(relative(quintic.energy(), energy) < 1e-10, "energy");
            assert!(relative(quintic.fuel(), fuel) < 1e-6, "fuel");
            assert!(
                quintic.peak_u() >= peak && relative(quintic.peak_u(), peak) < 1e-8,
                "peak"
            );
            assert!(relative(quintic.jerk_cost(), jerk) < 1e-6, "jerk");
            // Less energy than ∫u² of the least-energy schedule is impossible.
            assert!(quintic.energy() >= comparison.min_energy.energy() * (1.0 - 1e-12));
        }
    }

    #[test]
    fn any_perturbation_keeping_the_boundary_conditions_costs_more_jerk() {
        // g = h'' for h = τ³(1 − τ)³·τ^k: h, h' and h'' vanish at both ends, so u + ε·g
        // still starts and ends with u = 0 and reaches the target at rest.
        let g0 =
            |tau: f64| 6.0 * tau - 36.0 * tau.powi(2) + 60.0 * tau.powi(3) - 30.0 * tau.powi(4);
        let g1 = |tau: f64| {
            12.0 * tau.powi(2) - 60.0 * tau.powi(3) + 90.0 * tau.powi(4) - 42.0 * tau.powi(5)
        };
        for (x0, v0, u_min, u_max, x_target) in CASES {
            let problem = problem(x0, v0, u_min, u_max, x_target);
            let quintic = compare(&problem, 30.0).expect("enough").min_jerk.quintic;
            let duration = quintic.duration;
            let base = jerk_cost(&quintic, |_| 0.0, 0.0);
            let size = quintic.peak_u().max(1e-3);
            for epsilon in [-0.1, -0.01, 0.01, 0.1] {
                for g in [&g0 as &dyn Fn(f64) -> f64, &g1] {
                    let perturbed = jerk_cost(&quintic, |t| g(t / duration), epsilon * size);
                    assert!(perturbed > base, "ε = {epsilon}: {perturbed} ≤ {base}");
                }
            }
        }
    }

    fn fits(problem: &bangbang::control::Problem, duration: f64) -> bool {
        Quintic::new(problem.x0(), problem.v0(), problem.target().x(), duration)
            .fits(problem.u_min(), problem.u_max())
    }

    #[test]
    fn a_short_duration_has_no_columns_and_the_least_duration_is_where_it_starts_to_fit() {
        for (x0, v0, u_min, u_max, x_target) in CASES {
            let problem = problem(x0, v0, u_min, u_max, x_target);
            let t_min = compare(&problem, 1e6).expect("enough").t_min;
            let comparison = compare(&problem, t_min).expect("t_min is enough");
            let min_jerk = &comparison.min_jerk;
            assert!(!min_jerk.fits, "at t_min only bang-bang is admissible");
            let least = min_jerk.least_duration.expect("a least duration");
            assert!(fits(&problem, least), "fits at {least}");
            let below = f64::from_bits(least.to_bits() - 1);
            assert!(!fits(&problem, below), "does not fit just below {least}");
            // No fitting duration below it, on a scan a hundred times as fine as the
            // library's, nor within a rounding band either side.
            for i in 0..25_600 {
                let t = t_min + (least - t_min) * i as f64 / 25_600.0;
                assert!(!fits(&problem, t), "fits at {t} < {least}");
            }
            // And every duration above it fits, up to ten times it.
            for i in 1..=10_000 {
                let t = least * (1.0 + 9.0 * i as f64 / 10_000.0);
                assert!(fits(&problem, t), "does not fit at {t} > {least}");
            }
            let again = compare(&problem, least).expect("enough");
            assert!(again.min_jerk.fits);
        }
    }

    #[test]
    fn from_rest_the_least_duration_is_the_closed_form_of_the_peak() {
        // From rest with bounds ±m, peak |u| = (10/√3)·|D|/T², so T* = √(10|D|/(√3·m)).
        for (d, m) in [(10.0, 1.0), (0.5, 3.0), (1e4, 0.25)] {
            let expected = (10.0 * d / (3f64.sqrt() * m)).sqrt();
            let t_min = 2.0 * (d / m).sqrt();
            let least = least_duration(0.0, 0.0, d, -m, m, t_min).expect("finite");
            assert!(
                (least - expected).abs() <= 4.0 * f64::EPSILON * expected,
                "{least} vs {expected}"
            );
        }
    }
}
