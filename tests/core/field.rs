//! The time-to-go field and its isochrones (`bangbang::control::double::field`), checked against
//! computations that do not share the isochrone's construction:
//!
//! * the general solver (itself checked against a 60-digit enumeration in
//!   `tests/oracle.rs`) solves every point of an isochrone of level t in time t, to
//!   1e-9 relative; toward a moving target the points where the curve runs along the
//!   switching curve (where the time-to-go jumps) instead lie on that curve, computed
//!   here from its equation, with a single arc along it of at most t;
//! * with no velocity limit, a search over durations (the greedy extremes of the
//!   reachable positions, as in `tests/general.rs`, a linear-programming argument that
//!   knows nothing of switching curves) reaches the target from each such point in time
//!   t and in no shorter time;
//! * each curve is closed, its consecutive points are near each other, and it winds
//!   once round the target at rest;
//! * every value of the field is a solve from its node, bit for bit.

use bangbang::control::Arcs;
use bangbang::control::double::field::{
    ARC_POINTS, Axis, DEFAULT_LEVELS, FieldError, Grid, default_levels, isochrone, time_to_go_field,
};
use bangbang::control::{ControlBounds, CurvePoints, PhaseState, Problem, VelocityLimits, solve};
use proptest::prelude::*;

fn problem(
    (xt, vt): (f64, f64),
    (u_min, u_max): (f64, f64),
    limits: Option<(f64, f64)>,
) -> Problem {
    Problem::general(
        PhaseState::start(0.0, 0.0).expect("finite start"),
        PhaseState::target(xt, vt).expect("finite target"),
        ControlBounds::new(u_min, u_max).expect("valid bounds"),
        limits.map(|(v_min, v_max)| VelocityLimits::new(v_min, v_max).expect("valid limits")),
    )
    .expect("a valid problem")
}

fn t_final(problem: &Problem, (x, v): (f64, f64)) -> f64 {
    let start = PhaseState::start(x, v).expect("a finite point");
    solve(&problem.with_start(start))
        .expect("solvable")
        .t_final()
}

fn points(curve: &CurvePoints) -> Vec<(f64, f64)> {
    curve
        .x
        .iter()
        .copied()
        .zip(curve.v.iter().copied())
        .collect()
}

/// The size of the positions an isochrone of level t is made of: the target's, the
/// distance covered in time t at full effort from the target's speed, and the braking
/// distance of the fastest speed on the way.
fn length_scale(problem: &Problem, t: f64) -> f64 {
    let (a, b) = (problem.u_max(), -problem.u_min());
    let target = problem.target();
    let speed = target.v().abs() + a.max(b) * t;
    target.x().abs() + target.v().abs() * t + a.max(b) * t * t + speed * speed / a.min(b)
}

/// How far (x, v) is from the switching curve through the target, from its equation:
/// x = xT + (v² − vT²)/(2a) for v ≤ vT, x = xT − (v² − vT²)/(2b) for v ≥ vT; and the
/// duration of the single arc along it into the target.
fn off_switching_curve(problem: &Problem, (x, v): (f64, f64)) -> (f64, f64) {
    let (a, b) = (problem.u_max(), -problem.u_min());
    let (xt, vt) = (problem.target().x(), problem.target().v());
    if v <= vt {
        ((x - xt - (v * v - vt * vt) / (2.0 * a)).abs(), (vt - v) / a)
    } else {
        ((x - xt + (v * v - vt * vt) / (2.0 * b)).abs(), (v - vt) / b)
    }
}

/// Every point has time-to-go t, or lies on the switching curve with a single arc
/// along it of at most t (toward a moving target: the stretch where the time-to-go
/// jumps). A point is a rounded one, and near the switching curve the time-to-go is not
/// Lipschitz (a start off the curve by ε gets a switch that adds about 2·√(ε/u): see
/// the solver's notes on degenerate cases), so a point whose own time-to-go misses t by
/// more than 1e-9 relative still passes when the box of its rounding (8 units of the
/// numbers it is made of) holds times on both sides of t, all within 1e-5 of it.
/// Returns how many points were on the stretch of the jump (on the curve, with less
/// than t along it).
fn check_levels(problem: &Problem, t: f64, curve: &CurvePoints) -> Result<usize, TestCaseError> {
    let length = length_scale(problem, t);
    let speed = problem.target().v().abs() + problem.u_max().max(-problem.u_min()) * t;
    let (dx, dv) = (8.0 * f64::EPSILON * length, 8.0 * f64::EPSILON * speed);
    let mut on_jump = 0;
    for point in points(curve) {
        let time = t_final(problem, point);
        if (time - t).abs() <= 1e-9 * t {
            continue;
        }
        let times: Vec<f64> = [-1.0, 0.0, 1.0]
            .into_iter()
            .flat_map(|i| [-1.0, 0.0, 1.0].map(move |j| (i, j)))
            .map(|(i, j)| t_final(problem, (point.0 + i * dx, point.1 + j * dv)))
            .collect();
        let (low, high) = extent(&times);
        if low <= t * (1.0 + 1e-9) && high >= t * (1.0 - 1e-9) && high - low <= 1e-5 * t {
            continue;
        }
        let (distance, along) = off_switching_curve(problem, point);
        prop_assert!(
            distance <= 16.0 * f64::EPSILON * length && along <= t * (1.0 + 1e-9),
            "{point:?}: time-to-go {time} (around it {low} to {high}), level {t}, \
             {distance} off the switching curve, {along} along it"
        );
        if along < t * (1.0 - 1e-9) {
            on_jump += 1;
        }
    }
    Ok(on_jump)
}

/// Closed (the first point repeated at the end) and ordered: no step is more than a
/// tenth of the curve's extent, and the curve has at least one arc's points.
fn check_closed(curve: &CurvePoints) -> Result<(), TestCaseError> {
    let points = points(curve);
    prop_assert!(points.len() > ARC_POINTS, "{} points", points.len());
    prop_assert_eq!(points.first(), points.last());
    let (x_lo, x_hi) = extent(&curve.x);
    let (v_lo, v_hi) = extent(&curve.v);
    let (dx, dv) = (x_hi - x_lo, v_hi - v_lo);
    prop_assert!(dx > 0.0 && dv > 0.0);
    for pair in points.windows(2) {
        let step = ((pair[1].0 - pair[0].0) / dx).hypot((pair[1].1 - pair[0].1) / dv);
        prop_assert!(step <= 0.1, "a step of {step} of the extent: {pair:?}");
    }
    Ok(())
}

fn extent(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &value| {
            (lo.min(value), hi.max(value))
        })
}

/// The number of times the closed polygon winds round `centre`.
fn winding(curve: &CurvePoints, (cx, cv): (f64, f64)) -> f64 {
    let points = points(curve);
    let angle: f64 = points
        .windows(2)
        .map(|pair| {
            let (x0, v0) = (pair[0].0 - cx, pair[0].1 - cv);
            let (x1, v1) = (pair[1].0 - cx, pair[1].1 - cv);
            (x0 * v1 - v0 * x1).atan2(x0 * x1 + v0 * v1)
        })
        .sum();
    angle / std::f64::consts::TAU
}

/// The interval of x(T) reachable from (x0, v0) with v(T) = vt and no velocity limit
/// (the greedy extremes of x(T) = x0 + v0·T + ∫(T − s)·u(s) ds under ∫u = vt − v0), or
/// `None` when v(T) = vt is out of reach. As in `tests/general.rs`.
fn reachable_x(problem: &Problem, (x0, v0): (f64, f64), t: f64) -> Option<(f64, f64)> {
    let (a, b) = (problem.u_max(), -problem.u_min());
    let mut dv = problem.target().v() - v0;
    // A start on a single arc into the target, rounded, may be a rounding unit out of
    // reach: within that it is taken as on the arc.
    let slack = 1e-12 * (dv.abs() + a.max(b) * t);
    if dv > a * t + slack || dv < -b * t - slack {
        return None;
    }
    dv = dv.clamp(-b * t, a * t);
    let tau = ((dv + b * t) / (a + b)).clamp(0.0, t);
    let high = x0 + v0 * t + a * (t * tau - 0.5 * tau * tau) - 0.5 * b * (t - tau) * (t - tau);
    let tau = ((a * t - dv) / (a + b)).clamp(0.0, t);
    let low = x0 + v0 * t - b * (t * tau - 0.5 * tau * tau) + 0.5 * a * (t - tau) * (t - tau);
    Some((low, high))
}

/// From `point` the target is reachable in time t, and in no duration below it.
fn check_by_search(problem: &Problem, t: f64, point: (f64, f64)) -> Result<(), TestCaseError> {
    let xt = problem.target().x();
    // The rounding of the interval's ends, no more: a level point next to the jump of a
    // moving target is a few millionths from a start that arrives sooner.
    let (a, b) = (problem.u_max(), -problem.u_min());
    let slack = 1e-11 * (point.0.abs() + point.1.abs() * t + a.max(b) * t * t + xt.abs());
    let (low, high) = reachable_x(problem, point, t)
        .ok_or_else(|| TestCaseError::fail(format!("{point:?}: v_target out of reach in {t}")))?;
    prop_assert!(
        low - slack <= xt && xt <= high + slack,
        "{point:?}: [{low}, {high}] misses {xt}"
    );
    for k in 1..=200 {
        let shorter = t * (1.0 - f64::from(k) / 200.0).min(1.0 - 1e-6);
        if let Some((low, high)) = reachable_x(problem, point, shorter) {
            prop_assert!(
                xt < low - slack || xt > high + slack,
                "{point:?}: reachable in {shorter} < {t}: [{low}, {high}] holds {xt}"
            );
        }
    }
    Ok(())
}

/// The curve bounds the starts that arrive within t: over a 15 × 15 lattice of its box
/// (widened by a fifth), a start the curve winds round has time-to-go at most t, and one
/// outside it more than t. Starts within 1e-6 of the level, or within 1e-3 of the box
/// of a point of the curve (its chords stray from the parabolas by about 2e-4), are
/// left out.
fn check_encloses_the_sublevel_set(
    problem: &Problem,
    t: f64,
    curve: &CurvePoints,
) -> Result<(), TestCaseError> {
    let (x_lo, x_hi) = extent(&curve.x);
    let (v_lo, v_hi) = extent(&curve.v);
    let (dx, dv) = (x_hi - x_lo, v_hi - v_lo);
    let near_the_curve = |(x, v): (f64, f64)| {
        let points = points(curve);
        points.windows(2).any(|pair| {
            let (ax, av) = ((pair[0].0 - x) / dx, (pair[0].1 - v) / dv);
            let (bx, bv) = ((pair[1].0 - x) / dx, (pair[1].1 - v) / dv);
            let (sx, sv) = (bx - ax, bv - av);
            let along =
                (-(ax * sx + av * sv) / (sx * sx + sv * sv).max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            (ax + along * sx).hypot(av + along * sv) < 1e-3
        })
    };
    for i in 0..15 {
        for j in 0..15 {
            let x = x_lo - 0.1 * dx + 1.2 * dx * (f64::from(i) + 0.5) / 15.0;
            let v = v_lo - 0.1 * dv + 1.2 * dv * (f64::from(j) + 0.5) / 15.0;
            let time = t_final(problem, (x, v));
            if (time - t).abs() <= 1e-6 * t || near_the_curve((x, v)) {
                continue;
            }
            let inside = winding(curve, (x, v)).abs() > 0.5;
            prop_assert_eq!(
                inside,
                time <= t,
                "({}, {}): time-to-go {}, level {}, inside: {}",
                x,
                v,
                time,
                t,
                inside
            );
        }
    }
    Ok(())
}

fn any_bounds() -> impl Strategy<Value = (f64, f64)> {
    (0.05..20.0f64, 0.05..20.0f64).prop_map(|(b, a)| (-b, a))
}

fn any_limits() -> impl Strategy<Value = (f64, f64)> {
    (0.2..8.0f64, 0.2..8.0f64).prop_map(|(low, high)| (-low, high))
}

fn any_level() -> impl Strategy<Value = f64> {
    (-2.0..1.5f64).prop_map(|e| 10f64.powf(e))
}

proptest! {
    #![proptest_config(crate::persisted(300))]

    #[test]
    fn every_point_of_an_isochrone_toward_a_target_at_rest_is_solved_in_its_time(
        xt in -10.0..10.0f64, bounds in any_bounds(), t in any_level(),
    ) {
        let problem = problem((xt, 0.0), bounds, None);
        let curve = isochrone(&problem, t).expect("an isochrone");
        prop_assert_eq!(check_levels(&problem, t, &curve)?, 0);
        check_closed(&curve)?;
        prop_assert!((winding(&curve, (xt, 0.0)).abs() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn with_velocity_limits_every_point_is_solved_in_its_time(
        xt in -10.0..10.0f64, bounds in any_bounds(), limits in any_limits(), t in any_level(),
    ) {
        let problem = problem((xt, 0.0), bounds, Some(limits));
        let curve = isochrone(&problem, t).expect("an isochrone");
        prop_assert_eq!(check_levels(&problem, t, &curve)?, 0);
        check_closed(&curve)?;
        check_encloses_the_sublevel_set(&problem, t, &curve)?;
        prop_assert!((winding(&curve, (xt, 0.0)).abs() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn toward_a_moving_target_each_point_is_on_the_level_or_on_the_jump(
        xt in -10.0..10.0f64, vt in -4.0..4.0f64, bounds in any_bounds(),
        limits in proptest::option::of(any_limits()), t in any_level(),
    ) {
        let limits = limits.map(|(low, high): (f64, f64)| (low.min(vt - 0.1), high.max(vt + 0.1)));
        let problem = problem((xt, vt), bounds, limits);
        let curve = isochrone(&problem, t).expect("an isochrone");
        check_levels(&problem, t, &curve)?;
        check_closed(&curve)?;
        check_encloses_the_sublevel_set(&problem, t, &curve)?;
    }

    #[test]
    fn a_target_at_a_velocity_limit_has_closed_isochrones(
        xt in -10.0..10.0f64, bounds in any_bounds(), limits in any_limits(),
        high in any::<bool>(), t in any_level(),
    ) {
        let vt = if high { limits.1 } else { limits.0 };
        let problem = problem((xt, vt), bounds, Some(limits));
        let curve = isochrone(&problem, t).expect("an isochrone");
        check_levels(&problem, t, &curve)?;
        check_closed(&curve)?;
    }

    #[test]
    fn a_search_over_durations_finds_each_level_point_reachable_in_t_and_not_sooner(
        xt in -10.0..10.0f64, vt in -3.0..3.0f64, bounds in any_bounds(), t in any_level(),
    ) {
        let problem = problem((xt, vt), bounds, None);
        let curve = isochrone(&problem, t).expect("an isochrone");
        // Every eighth point, and each only where it is on the level (not on the jump).
        for point in points(&curve).into_iter().step_by(8) {
            if (t_final(&problem, point) - t).abs() <= 1e-9 * t {
                check_by_search(&problem, t, point)?;
            }
        }
    }

    #[test]
    fn the_field_is_a_solve_from_every_node(
        xt in -10.0..10.0f64, vt in -2.0..2.0f64, bounds in any_bounds(),
        limits in proptest::option::of(any_limits()),
        (x_from, x_span) in (-20.0..10.0f64, 0.1..30.0f64),
        (v_from, v_span) in (-8.0..4.0f64, 0.1..12.0f64),
        (nx, nv) in (2..12usize, 2..12usize),
    ) {
        let limits = limits.map(|(low, high): (f64, f64)| (low.min(vt - 0.1), high.max(vt + 0.1)));
        let problem = problem((xt, vt), bounds, limits);
        let grid = Grid::new((x_from, x_from + x_span), nx, (v_from, v_from + v_span), nv)
            .expect("a grid");
        let field = time_to_go_field(&problem, grid).expect("a field");
        let grid = field.grid();
        prop_assert_eq!(grid.x().len(), nx);
        prop_assert_eq!(grid.v().len(), nv);
        prop_assert_eq!((grid.x()[0], grid.x()[nx - 1]), (x_from, x_from + x_span));
        prop_assert_eq!((grid.v()[0], grid.v()[nv - 1]), (v_from, v_from + v_span));
        prop_assert!(grid.x().windows(2).all(|pair| pair[0] < pair[1]));
        let mut values = Vec::new();
        for (i, row) in field.rows().enumerate() {
            prop_assert_eq!(row.len(), nx);
            for (j, &value) in row.iter().enumerate() {
                let solved = t_final(&problem, (grid.x()[j], grid.v()[i]));
                prop_assert_eq!(value.to_bits(), solved.to_bits(), "({}, {})", grid.x()[j], grid.v()[i]);
                values.push(value);
            }
        }
        prop_assert_eq!(values.len(), nx * nv);
        prop_assert_eq!(field.t_min(), values.iter().copied().fold(f64::INFINITY, f64::min));
        prop_assert_eq!(field.t_max(), values.iter().copied().fold(0.0, f64::max));
    }

    #[test]
    fn the_field_is_a_solve_from_every_node_at_any_magnitude(
        x_scale in -6.0..9.0f64, u_scale in -6.0..6.0f64, vt in -1.0..1.0f64,
        bounds in any_bounds(), limited in any::<bool>(), classic in any::<bool>(),
    ) {
        let (x_scale, u_scale) = (10f64.powf(x_scale), 10f64.powf(u_scale));
        let v_scale = (x_scale * u_scale).sqrt();
        let (u_min, u_max) = if classic { (-u_scale, u_scale) } else { (bounds.0 * u_scale, bounds.1 * u_scale) };
        let target = if classic { (0.0, 0.0) } else { (0.3 * x_scale, vt * v_scale) };
        let limits = (limited && !classic).then_some((-1.5 * v_scale, 1.2 * v_scale));
        let problem = problem(target, (u_min, u_max), limits);
        let grid = Grid::new((-x_scale, 2.0 * x_scale), 9, (-3.0 * v_scale, v_scale), 7)
            .expect("a grid");
        let field = time_to_go_field(&problem, grid).expect("a field");
        for (i, row) in field.rows().enumerate() {
            for (j, &value) in row.iter().enumerate() {
                let node = (field.grid().x()[j], field.grid().v()[i]);
                prop_assert_eq!(value.to_bits(), t_final(&problem, node).to_bits(), "{:?}", node);
            }
        }
    }

    #[test]
    fn across_the_apis_ranges_nothing_panics_and_every_point_is_finite(
        (xt, vt) in (-1e12..1e12f64, -1e12..1e12f64),
        (b, a) in (-12.0..12.0f64, -12.0..12.0f64),
        limits in proptest::option::of((-12.0..12.0f64, -12.0..12.0f64)),
        t in -12.0..12.0f64,
    ) {
        let (a, b, t) = (10f64.powf(a), 10f64.powf(b), 10f64.powf(t));
        let limits = limits.map(|(low, high)| {
            (-(10f64.powf(low)).max(1.5 * vt.abs()), 10f64.powf(high).max(1.5 * vt.abs()))
        });
        let problem = problem((xt, vt), (-b, a), limits);
        let curve = isochrone(&problem, t).expect("within the API's ranges nothing overflows");
        prop_assert!(curve.x.iter().chain(&curve.v).all(|value| value.is_finite()));
        prop_assert_eq!(curve.x.first(), curve.x.last());
        let grid = Grid::new((-1e12, 1e12), 3, (-1e12, 1e12), 3).expect("a grid");
        let field = time_to_go_field(&problem, grid).expect("a field");
        prop_assert!(field.t_final().iter().all(|t| t.is_finite() && *t >= 0.0));
    }
}

/// The worked example of the textbook case (x0 = 8, v0 = 2, u_max = 3: t_final =
/// (2 + 2√26)/3, module docs of `solve`): the isochrone of that level passes through
/// the start, within the spacing of its points.
#[test]
fn the_isochrone_of_the_worked_example_passes_through_its_start() {
    let problem = problem((0.0, 0.0), (-3.0, 3.0), None);
    let t = (2.0 + 2.0 * 26f64.sqrt()) / 3.0;
    let curve = isochrone(&problem, t).expect("an isochrone");
    let nearest = points(&curve)
        .into_iter()
        .map(|(x, v)| (x - 8.0).hypot(v - 2.0))
        .fold(f64::INFINITY, f64::min);
    let (x_lo, x_hi) = extent(&curve.x);
    assert!(nearest < 0.02 * (x_hi - x_lo), "{nearest}");
}

/// The corners of an isochrone toward the origin at rest with |u| ≤ 1: the starts of
/// the single arcs of duration t, (∓t²/2, ±t), and, with a limit v_max < t, where the
/// coast at it begins, (−v_max·(t − v_max) − v_max²/2, v_max): each is a point.
#[test]
fn every_corner_is_a_point_of_the_curve() {
    let t = 3.0;
    let has = |curve: &CurvePoints, (x, v): (f64, f64)| {
        points(curve)
            .iter()
            .any(|&(px, pv)| (px - x).abs() <= 1e-12 && (pv - v).abs() <= 1e-12)
    };
    let free = isochrone(&problem((0.0, 0.0), (-1.0, 1.0), None), t).expect("an isochrone");
    assert!(has(&free, (-4.5, 3.0)) && has(&free, (4.5, -3.0)));
    let limited =
        isochrone(&problem((0.0, 0.0), (-1.0, 1.0), Some((-1.0, 1.0))), t).expect("an isochrone");
    assert!(has(&limited, (-4.5, 3.0)) && has(&limited, (4.5, -3.0)));
    assert!(has(&limited, (-2.5, 1.0)) && has(&limited, (2.5, -1.0)));
}

#[test]
fn default_levels_are_round_ascending_and_within_the_corners() {
    let problem = problem((0.0, 0.0), (-3.0, 3.0), None);
    let grid = Grid::new((-10.0, 10.0), 5, (-5.0, 5.0), 5).expect("a grid");
    let levels = default_levels(&problem, &grid).expect("levels");
    let corner_max = [(-10.0, -5.0), (10.0, -5.0), (-10.0, 5.0), (10.0, 5.0)]
        .into_iter()
        .map(|corner| t_final(&problem, corner))
        .fold(0.0, f64::max);
    assert!(!levels.is_empty() && levels.len() <= DEFAULT_LEVELS);
    assert!(levels.windows(2).all(|pair| pair[0] < pair[1]));
    assert!(*levels.last().expect("a level") <= corner_max);
    // Equal steps of a round size: 1, 2, 2.5 or 5 times a power of ten.
    let step = levels[0];
    let mantissa = step / 10f64.powf(step.log10().floor());
    assert!(
        [1.0, 2.0, 2.5, 5.0]
            .iter()
            .any(|m| (mantissa - m).abs() < 1e-9),
        "{step}"
    );
    for (k, level) in levels.iter().enumerate() {
        assert!(
            (level - step * (k + 1) as f64).abs() <= 1e-12 * level,
            "{levels:?}"
        );
    }
}

#[test]
fn a_level_that_is_not_positive_and_finite_is_refused() {
    let problem = problem((0.0, 0.0), (-1.0, 1.0), None);
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            isochrone(&problem, t),
            Err(FieldError::Level { .. })
        ));
    }
}

#[test]
fn a_grid_axis_must_be_finite_ascending_and_of_two_points() {
    let cases = [
        ((1.0, 1.0), 3, (0.0, 1.0), 3, Axis::X),
        ((2.0, 1.0), 3, (0.0, 1.0), 3, Axis::X),
        ((f64::NAN, 1.0), 3, (0.0, 1.0), 3, Axis::X),
        ((0.0, 1.0), 1, (0.0, 1.0), 3, Axis::X),
        ((0.0, 1.0), 3, (0.0, f64::INFINITY), 3, Axis::V),
        ((0.0, 1.0), 3, (-f64::MAX, f64::MAX), 3, Axis::V),
        ((0.0, 1.0), 3, (0.0, 1.0), 0, Axis::V),
    ];
    for (x, nx, v, nv, axis) in cases {
        match Grid::new(x, nx, v, nv) {
            Err(FieldError::Axis { axis: got, .. }) => assert_eq!(got, axis, "{x:?} {v:?}"),
            other => panic!("{x:?} {nx} {v:?} {nv}: {other:?}"),
        }
    }
}

/// Toward the target (0, −1) with |u| ≤ 1, a start just left of the target passes
/// beside it and must loop round (push up to a positive speed, brake back), while the
/// target itself is there at once: the time-to-go jumps at the target, which is
/// therefore on the boundary of the starts that arrive within any short t.
#[test]
fn toward_a_moving_target_the_curve_runs_through_the_target_where_the_time_jumps() {
    let problem = problem((0.0, -1.0), (-1.0, 1.0), None);
    for t in [0.5, 1.5] {
        let curve = isochrone(&problem, t).expect("an isochrone");
        assert!(points(&curve).contains(&(0.0, -1.0)), "level {t}");
        let left = t_final(&problem, (-1e-6, -1.0));
        assert!(left > t, "{left}");
    }
}

/// A grid large enough to be shared out among the cores gives, node for node and in order,
/// the same bits as one solve per node.
#[test]
fn a_large_field_computed_on_every_core_is_a_solve_from_every_node_in_order() {
    for (target, bounds, limits) in [
        ((0.0, 0.0), (-3.0, 3.0), None),
        ((-1.0, 0.5), (-1.0, 3.0), Some((-4.0, 4.0))),
        ((2.0, -0.25), (-2.0, 0.5), Some((-1.0, 1.5))),
    ] {
        let problem = problem(target, bounds, limits);
        let (nx, nv) = (131, 97);
        let grid = Grid::new((-12.0, 9.0), nx, (-6.0, 5.0), nv).expect("a grid");
        let field = time_to_go_field(&problem, grid).expect("a field");
        let grid = field.grid();
        let mut rows = 0;
        for (i, row) in field.rows().enumerate() {
            rows += 1;
            assert_eq!(row.len(), nx);
            for (j, &value) in row.iter().enumerate() {
                let solved = t_final(&problem, (grid.x()[j], grid.v()[i]));
                assert_eq!(
                    value.to_bits(),
                    solved.to_bits(),
                    "({}, {})",
                    grid.x()[j],
                    grid.v()[i]
                );
            }
        }
        assert_eq!(rows, nv);
        let least = field
            .t_final()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let largest = field.t_final().iter().copied().fold(0.0, f64::max);
        assert_eq!((field.t_min(), field.t_max()), (least, largest));
    }
}
