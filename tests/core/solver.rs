//! The control core, checked against independent computations: hand-derived known
//! cases, exact integration of the returned arcs, re-solving along the path, and a
//! brute-force search over switch times.

use bangbang::control::Arcs;
use bangbang::control::{Case, Problem, ProblemParameter, Solution, solve};
use proptest::prelude::*;

fn solved(x0: f64, v0: f64, u_max: f64) -> Solution {
    let problem = Problem::new(x0, v0, u_max).expect("a valid problem");
    solve(&problem).expect("a representable answer")
}

fn close(actual: f64, expected: f64, tolerance: f64) -> bool {
    (actual - expected).abs() <= tolerance * expected.abs().max(1.0)
}

/// Exact integration of constant control u over dt, written out here on purpose
/// instead of calling the crate.
fn integrate(x: f64, v: f64, u: f64, dt: f64) -> (f64, f64) {
    let du = u * dt;
    (x + dt * (v + 0.5 * du), v + du)
}

// x0 = 8, v0 = 2, u_max = 3. σ = 8 + 2·2/6 > 0: above the curve, brake first (u = −3).
// Under u = −3 the energy x + v²/6 stays 8 + 4/6 = 26/3. The arc meets the lower branch
// of the curve, x = v²/6 (v < 0), where 2·v²/6 = 26/3, so v = −√26 ≈ −5.09902 and
// x = 26/6 ≈ 4.33333. Reaching v = −√26 from v = 2 at rate 3 takes (2 + √26)/3 ≈ 2.36634 s;
// braking from −√26 to 0 at rate 3 takes √26/3 ≈ 1.69967 s more: t_final ≈ 4.06601 s.
#[test]
fn the_worked_example_brakes_then_pushes() {
    let solution = solved(8.0, 2.0, 3.0);
    let switch = solution.switch().expect("one switch");
    let root = 26f64.sqrt();
    assert_eq!(solution.case(), Case::AboveCurve);
    assert!(close(switch.t, (2.0 + root) / 3.0, 1e-14));
    assert!(close(switch.v, -root, 1e-14));
    assert!(close(switch.x, 26.0 / 6.0, 1e-14));
    assert!(close(solution.t_final(), (2.0 + 2.0 * root) / 3.0, 1e-14));
    assert!((switch.t - 2.36634).abs() < 5e-6);
    assert!((switch.v + 5.09902).abs() < 5e-6);
    assert!((solution.t_final() - 4.06601).abs() < 5e-6);
    assert_eq!(solution.first_control(), Some(-3.0));
    assert_eq!(solution.second_control(), Some(3.0));
    assert_eq!(solution.switches(), 1);
}

// x0 = −5, v0 = −1, u_max = 10. σ = −5 − 1/20 < 0: below the curve, push first (u = +10).
// Under u = +10, x − v²/20 stays −5 − 1/20 = −101/20. The arc meets the upper branch,
// x = −v²/20 (v > 0), where −2·v²/20 = −101/20: v = √50.5 ≈ 7.10634. From v = −1 that takes
// (1 + √50.5)/10 ≈ 0.81063 s, then √50.5/10 ≈ 0.71063 s of braking: t_final ≈ 1.52127 s.
// (The seed's 0.63 s and 1.26 s contradict its own formulas.)
#[test]
fn the_second_worked_example_pushes_then_brakes() {
    let solution = solved(-5.0, -1.0, 10.0);
    let switch = solution.switch().expect("one switch");
    let root = 50.5f64.sqrt();
    assert_eq!(solution.case(), Case::BelowCurve);
    assert!(close(switch.t, (1.0 + root) / 10.0, 1e-14));
    assert!(close(switch.v, root, 1e-14));
    assert!(close(switch.x, -50.5 / 20.0, 1e-14));
    assert!(close(solution.t_final(), (1.0 + 2.0 * root) / 10.0, 1e-14));
    assert!((switch.t - 0.81063).abs() < 5e-6);
    assert!((solution.t_final() - 1.52127).abs() < 5e-6);
    assert_eq!(solution.first_control(), Some(10.0));
    assert_eq!(solution.second_control(), Some(-10.0));
}

// From rest at x0 = 1 with u_max = 1 the motion is symmetric: brake to the midpoint
// x = 1/2 in time t with t²/2 = 1/2, so t_switch = 1, v_switch = −1, t_final = 2 = 2·t_switch.
#[test]
fn from_rest_the_switch_comes_at_half_time() {
    let solution = solved(1.0, 0.0, 1.0);
    let switch = solution.switch().expect("one switch");
    assert!(close(switch.t, 1.0, 1e-15));
    assert!(close(switch.v, -1.0, 1e-15));
    assert!(close(switch.x, 0.5, 1e-15));
    assert!(close(solution.t_final(), 2.0, 1e-15));
}

// x0 = 0, v0 = 1, u_max = 1: σ = 1/2 > 0, brake. x + v²/2 stays 1/2; the lower branch
// x = v²/2 is met at v² = 1/2, v = −1/√2, after 1 + 1/√2 s; t_final = 1 + 2/√2 = 1 + √2.
#[test]
fn moving_through_the_target_overshoots_and_comes_back() {
    let solution = solved(0.0, 1.0, 1.0);
    let switch = solution.switch().expect("one switch");
    assert!(close(switch.t, 1.0 + 0.5f64.sqrt(), 1e-15));
    assert!(close(switch.v, -(0.5f64.sqrt()), 1e-15));
    assert!(close(solution.t_final(), 1.0 + 2f64.sqrt(), 1e-15));
}

// x0 = −2, v0 = 2, u_max = 1 lies on the curve (−v|v|/2 = −2): brake at −1 for 2 s, no switch.
#[test]
fn a_state_on_the_curve_needs_no_switch() {
    let solution = solved(-2.0, 2.0, 1.0);
    assert_eq!(solution.case(), Case::OnCurve);
    assert_eq!(solution.switches(), 0);
    assert_eq!(solution.switch(), None);
    assert_eq!(solution.second_control(), None);
    assert_eq!(solution.first_control(), Some(-1.0));
    assert!(close(solution.t_final(), 2.0, 1e-15));
    assert_eq!(solution.arcs().len(), 1);
}

#[test]
fn at_the_origin_nothing_is_done() {
    let solution = solved(0.0, -0.0, 5.0);
    assert_eq!(solution.case(), Case::Origin);
    assert_eq!(solution.t_final(), 0.0);
    assert_eq!(solution.first_control(), None);
    assert!(solution.arcs().is_empty());
    let samples = solution.sample(50);
    assert_eq!(samples.t, vec![0.0]);
    assert_eq!(
        (samples.state.x[0], samples.state.v[0], samples.u[0]),
        (0.0, 0.0, 0.0)
    );
}

#[test]
fn u_max_of_zero_is_rejected_and_named() {
    let err = Problem::new(1.0, 1.0, 0.0).unwrap_err();
    assert_eq!(err.field().name(), "u_max");
    assert!(Problem::new(1.0, 1.0, -2.0).is_err());
    assert_eq!(
        Problem::new(f64::NAN, 1.0, 1.0).unwrap_err().field().name(),
        "x0"
    );
    assert_eq!(
        Problem::new(1.0, f64::INFINITY, 1.0)
            .unwrap_err()
            .field()
            .name(),
        "v0"
    );
}

#[test]
fn an_answer_too_large_for_f64_is_an_error_not_an_infinity() {
    let problem = Problem::new(1.0, 1e300, 1e-300).unwrap();
    assert!(solve(&problem).is_err());
}

// x0 = −2 + 4ε, v0 = 2, u_max = 1 is two rounding units of 2 above the curve (x = −2):
// σ = x0 + 2 is exactly 4ε = 2⁻⁵⁰ (Sterbenz). Brake first; s·v0 > 0, so r = √(U·σ) = 2⁻²⁵
// and t_final = (v0 + 2r)/U = 2 + 2⁻²⁴ ≈ 2 + 6e-8: far more than a rounding unit of 2,
// so the state must not be treated as on the curve.
#[test]
fn a_state_two_rounding_units_off_the_curve_keeps_its_switch() {
    let x0 = -2.0 + 4.0 * f64::EPSILON;
    let solution = solved(x0, 2.0, 1.0);
    assert_eq!(solution.case(), Case::AboveCurve);
    let expected = 2.0 + 2f64.powi(-24);
    assert!((solution.t_final() - expected).abs() <= 4.0 * f64::EPSILON);
    let samples = solution.sample(5);
    assert_eq!(samples.t[0], 0.0);
    assert_eq!(samples.u[0], -1.0);
}

// x0 = −0.446727485203222, v0 = 2.9605393528354256, u_max = 9.81: a state so close to the
// curve that σ = x0 + v0|v0|/(2U) loses most digits in plain arithmetic. Here σ is
// evaluated independently with exact rational arithmetic on the binary values (integers
// scaled by powers of two), then t_switch = |σ|/(r + |v0|) with r = √(U|σ| + v0²) since
// s·v0 < 0 below the curve.
#[test]
fn near_the_curve_the_switch_time_is_accurate_to_rounding() {
    let (x0, v0, u_max): (f64, f64, f64) = (-0.446727485203222, 2.9605393528354256, 9.81);
    let sigma = exact_sigma(x0, v0, u_max);
    assert!(sigma != 0.0);
    let solution = solved(x0, v0, u_max);
    let r = (u_max * sigma.abs() + v0 * v0).sqrt();
    let expected = sigma.abs() / (r + v0.abs());
    let t_switch = solution.switch().expect("a switch").t;
    assert!(
        (t_switch - expected).abs() <= 1e-12 * expected,
        "{t_switch} vs {expected}"
    );
}

/// σ = x + v|v|/(2u) rounded once from its exact value: each f64 is m·2^e exactly, so
/// 2u·x + v|v| is an exact integer combination at a common scale (i128 suffices for
/// these moderate inputs), divided by 2u at the end.
fn exact_sigma(x: f64, v: f64, u: f64) -> f64 {
    fn parts(value: f64) -> (i128, i32) {
        let bits = value.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i32;
        let mantissa = (bits & ((1 << 52) - 1)) as i128 | (1 << 52);
        let sign = if value < 0.0 { -1 } else { 1 };
        (sign * mantissa, exponent - 1075)
    }
    let (mx, ex) = parts(x);
    let (mv, ev) = parts(v);
    let (mu, eu) = parts(u);
    // 2u·x = 2·mu·mx·2^(eu+ex); v|v| = mv·|mv|·2^(2ev).
    let (a, ea) = (2 * mu * mx, eu + ex);
    let (b, eb) = (mv * mv.abs(), 2 * ev);
    let low = ea.min(eb);
    let sum = (a << (ea - low)) + (b << (eb - low));
    // sum·2^low / (2u) = sum / (2·mu) · 2^(low − eu)
    let quotient = sum as f64 / (2 * mu) as f64;
    quotient * 2f64.powi(low - eu)
}

// x0 = 0, v0 = 1e-200, u_max = 1e200: σ = v0²/(2U) = 5e-601 > 0, so brake first;
// t_final = (1 + √2)·v0/U ≈ 2.4e-400, far below the smallest positive f64 (4.9e-324).
// The correctly rounded answer is 0: the solver says so rather than inventing a time.
#[test]
fn times_below_the_f64_range_round_to_zero() {
    let solution = solved(0.0, 1e-200, 1e200);
    assert_eq!(solution.t_final(), 0.0);
    assert_eq!(solution.case(), Case::AboveCurve);
    assert!(solution.arcs().iter().all(|arc| arc.t_end == 0.0));
}

/// Largest |x| and |v| along the path, from the arcs and the turn point, computed here.
fn path_scale(solution: &Solution) -> (f64, f64) {
    let (mut x, mut v) = (0f64, 0f64);
    for arc in solution.arcs() {
        x = x.max(arc.start.x.abs()).max(arc.end.x.abs());
        v = v.max(arc.start.v.abs()).max(arc.end.v.abs());
        if arc.start.v * arc.end.v < 0.0 {
            let (x_turn, _) = integrate(arc.start.x, arc.start.v, arc.u, -arc.start.v / arc.u);
            x = x.max(x_turn.abs());
        }
    }
    (x, v)
}

/// Integrates the arcs one after the other from (x0, v0), checks each stated end and
/// the final state; residuals are relative to the path's scale.
fn check_arcs_reach_the_origin(solution: &Solution, tolerance: f64) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let (x_scale, v_scale) = path_scale(solution);
    let (mut x, mut v, mut t) = (problem.x0(), problem.v0(), 0.0);
    for arc in solution.arcs() {
        prop_assert_eq!(arc.t_start, t);
        prop_assert!(arc.t_end >= arc.t_start);
        prop_assert_eq!(arc.u.abs(), problem.u_max());
        prop_assert!((arc.start.x - x).abs() <= tolerance * x_scale);
        prop_assert!((arc.start.v - v).abs() <= tolerance * v_scale);
        (x, v) = integrate(x, v, arc.u, arc.t_end - arc.t_start);
        t = arc.t_end;
        prop_assert!(
            (arc.end.x - x).abs() <= tolerance * x_scale,
            "arc end x {} vs integrated {}",
            arc.end.x,
            x
        );
        prop_assert!((arc.end.v - v).abs() <= tolerance * v_scale);
    }
    prop_assert_eq!(t, solution.t_final());
    prop_assert!(
        x.abs() <= tolerance * x_scale,
        "final x {x} (scale {x_scale})"
    );
    prop_assert!(
        v.abs() <= tolerance * v_scale,
        "final v {v} (scale {v_scale})"
    );
    Ok(())
}

/// Found by the solver fuzz target: x runs from −0.30·MAX to +0.78·MAX on the first arc,
/// so the distance covered mid-arc exceeds f64::MAX although every state is finite.
/// Each sample is checked against exact integration done here in units scaled by 2⁻⁶⁰⁰,
/// where nothing overflows, and against the energy invariant of the first arc.
#[test]
fn states_near_the_top_of_the_range_do_not_overflow_mid_arc() {
    let (x0, v0, u_max) = (
        -5.3369014941225e307,
        1.4572195762110348e306,
        5.486144516377135e303,
    );
    let solution = solved(x0, v0, u_max);
    let arc = solution.arcs()[0];
    assert_eq!(arc.u, -u_max);
    let scale = 2f64.powi(-600);
    let energy = x0 * scale + (v0 * scale) * (v0 * scale) / (2.0 * u_max * scale);
    let samples = solution.sample(1000);
    let mut checked = 0;
    for i in 0..samples.len() {
        let (t, x, v) = (samples.t[i], samples.state.x[i], samples.state.v[i]);
        assert!(x.is_finite() && v.is_finite(), "t = {t}: ({x}, {v})");
        if t > arc.t_end {
            continue;
        }
        let (x_ref, v_ref) = integrate(x0 * scale, v0 * scale, arc.u * scale, t);
        assert!(
            close(x * scale, x_ref, 1e-12),
            "t = {t}: x {x} vs {}",
            x_ref / scale
        );
        assert!(
            close(v * scale, v_ref, 1e-12),
            "t = {t}: v {v} vs {}",
            v_ref / scale
        );
        let e = x * scale + (v * scale) * (v * scale) / (2.0 * u_max * scale);
        assert!(close(e, energy, 1e-12), "t = {t}: energy {e} vs {energy}");
        checked += 1;
    }
    assert!(checked > 500, "only {checked} samples on the first arc");
}

/// Each sample against exact integration done here, in units scaled by 2⁻⁶⁰⁰ where
/// nothing overflows, forward from the start of the sample's arc.
fn check_samples_in_scaled_units(solution: &Solution, n: usize) {
    let scale = 2f64.powi(-600);
    let samples = solution.sample(n);
    for i in 0..samples.len() {
        let (t, x, v) = (samples.t[i], samples.state.x[i], samples.state.v[i]);
        assert!(x.is_finite() && v.is_finite(), "t = {t}: ({x}, {v})");
        let arc = solution
            .arcs()
            .iter()
            .find(|arc| t <= arc.t_end)
            .expect("an arc");
        let (x_ref, v_ref) = integrate(
            arc.start.x * scale,
            arc.start.v * scale,
            arc.u * scale,
            t - arc.t_start,
        );
        // Forward integration over the arc cancels down to the arc's own size: errors
        // are relative to it.
        let v_size = arc.start.v.abs().max(arc.end.v.abs()) * scale;
        let x_size = arc.start.x.abs().max(arc.end.x.abs()).max(x.abs()) * scale;
        assert!(
            (x * scale - x_ref).abs() <= 1e-12 * x_size,
            "t = {t}: x {x} vs {}",
            x_ref / scale
        );
        assert!(
            (v * scale - v_ref).abs() <= 1e-12 * v_size,
            "t = {t}: v {v} vs {}",
            v_ref / scale
        );
    }
}

/// Found in review: the first arc turns within a rounding unit of f64::MAX, and the
/// scaled-back state rounded past it to infinity.
#[test]
fn a_turning_point_at_the_edge_of_the_range_samples_finitely() {
    let solution = solved(
        -1.7976931348623151e308,
        7.2776230740481e297,
        7.365522594040195e286,
    );
    let (x_extent, v_extent) = solution.extent();
    assert!(
        x_extent.is_finite() && v_extent.is_finite(),
        "{x_extent}, {v_extent}"
    );
    check_samples_in_scaled_units(&solution, 3);
    check_samples_in_scaled_units(&solution, 1001);
    check_switching_curve(&solution).expect("the curve");
}

/// Found in review: with a subnormal u_max, |v|/u_max overflows although the curve's
/// x = v²/(2·u_max) is in range, and the curve's end was clamped off the curve.
#[test]
fn the_switching_curve_of_a_tiny_bound_stays_on_the_curve() {
    let solution = solved(1.28e308, -1.6, 1e-308);
    check_switching_curve(&solution).expect("the curve");
}

/// Where (x0, v0, u_max) is solved: its path's extent and `count` samples of it are finite,
/// within the extent where `bounded`, and its switching curve passes [`check_switching_curve`].
fn check_finite_path(
    x0: f64,
    v0: f64,
    u_max: f64,
    count: usize,
    bounded: bool,
) -> Result<(), TestCaseError> {
    let problem = Problem::new(x0, v0, u_max).unwrap();
    let Ok(solution) = solve(&problem) else {
        return Ok(());
    };
    let (x_extent, v_extent) = solution.extent();
    prop_assert!(
        x_extent.is_finite() && v_extent.is_finite(),
        "{:?}",
        problem
    );
    let samples = solution.sample(count);
    for i in 0..samples.len() {
        let (x, v) = (samples.state.x[i], samples.state.v[i]);
        prop_assert!(
            x.is_finite() && v.is_finite(),
            "{:?} at t = {}",
            problem,
            samples.t[i]
        );
        prop_assert!(!bounded || (x.abs() <= x_extent && v.abs() <= v_extent));
    }
    check_switching_curve(&solution)
}

/// The switching-curve points for the phase plane: finite, on the curve
/// x = −v|v|/(2·u_max) (checked in logarithms, so nothing overflows in the check),
/// symmetric, and spanning the trajectory's extent unless that part of the curve lies
/// beyond the f64 range.
fn check_switching_curve(solution: &Solution) -> Result<(), TestCaseError> {
    let problem = solution.problem();
    let u_max = problem.u_max();
    let n = 33;
    let curve = solution.switching_curve(n);
    prop_assert_eq!(curve.x.len(), n);
    prop_assert_eq!(curve.v.len(), n);
    for (&x, &v) in curve.x.iter().zip(&curve.v) {
        prop_assert!(
            x.is_finite() && v.is_finite(),
            "{:?}: ({}, {})",
            problem,
            x,
            v
        );
        prop_assert!(
            x == 0.0 || x.signum() == -v.signum(),
            "{:?}: ({}, {})",
            problem,
            x,
            v
        );
        let log_expected = 2.0 * v.abs().ln() - std::f64::consts::LN_2 - u_max.ln();
        if x.abs() == f64::MAX {
            // Where the span is capped, the end point may round up past the range.
            prop_assert!(
                (log_expected - f64::MAX.ln()).abs() < 1e-12,
                "{:?}: ({}, {}) is clamped off the curve",
                problem,
                x,
                v
            );
        } else if x.abs() >= f64::MIN_POSITIVE {
            prop_assert!(
                (x.abs().ln() - log_expected).abs() < 1e-12,
                "{:?}: ({}, {}) is off the curve",
                problem,
                x,
                v
            );
        } else {
            // Rounded to a subnormal or to zero: the exact value is that small too.
            prop_assert!(
                log_expected < f64::MIN_POSITIVE.ln() + 1e-9,
                "{:?}: ({}, {}) is off the curve",
                problem,
                x,
                v
            );
        }
    }
    prop_assert_eq!(curve.v[0], -curve.v[n - 1]);
    let (x_extent, v_extent) = solution.extent();
    let (x_reach, v_reach) = (curve.x[0], curve.v[n - 1]);
    let capped = v_reach == f64::MAX || x_reach >= f64::MAX * (1.0 - 1e-12);
    prop_assert!(
        v_reach >= v_extent || capped,
        "{:?}: v up to {} of {}",
        problem,
        v_reach,
        v_extent
    );
    prop_assert!(
        x_reach >= x_extent * (1.0 - 1e-12) || capped,
        "{:?}: x up to {} of {}",
        problem,
        x_reach,
        x_extent
    );
    prop_assert!(v_reach > 0.0);
    Ok(())
}

/// A number spread over many orders of magnitude, both signs, and zero.
fn wide(max_exponent: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        12 => (-max_exponent..max_exponent, any::<bool>())
            .prop_map(|(exponent, negative)| {
                let magnitude = 10f64.powf(exponent);
                if negative { -magnitude } else { magnitude }
            }),
    ]
}

fn positive(max_exponent: f64) -> impl Strategy<Value = f64> {
    (-max_exponent..max_exponent).prop_map(|exponent| 10f64.powf(exponent))
}

/// The page's own ranges, where most teaching happens.
fn classroom() -> impl Strategy<Value = (f64, f64, f64)> {
    (-10.0..10.0f64, -5.0..5.0f64, 1.0..50.0f64)
}

proptest! {
    #![proptest_config(crate::persisted(10_000))]

    #[test]
    fn the_arcs_integrated_exactly_end_at_the_origin(
        x0 in wide(100.0), v0 in wide(100.0), u_max in positive(100.0)
    ) {
        let solution = solved(x0, v0, u_max);
        check_arcs_reach_the_origin(&solution, 1e-9)?;
    }

    #[test]
    fn extreme_magnitudes_give_finite_answers_or_an_overflow_error(
        x0 in wide(307.0), v0 in wide(307.0), u_max in positive(307.0)
    ) {
        let problem = Problem::new(x0, v0, u_max).unwrap();
        match solve(&problem) {
            Ok(solution) => {
                let values = [solution.t_final()]
                    .into_iter()
                    .chain(solution.arcs().iter().flat_map(|arc| {
                        [arc.u, arc.t_start, arc.t_end, arc.start.x, arc.start.v, arc.end.x, arc.end.v]
                    }));
                for value in values {
                    prop_assert!(value.is_finite());
                }
                let switch = solution.switch();
                if let Some(switch) = switch {
                    prop_assert!(0.0 <= switch.t && switch.t <= solution.t_final());
                }
                // A solved problem's path is inside the f64 range, so every sample on it
                // is finite, including those where the formula's intermediates are not.
                let samples = solution.sample(64);
                for value in samples.state.x.iter().chain(&samples.state.v).chain(&samples.t) {
                    prop_assert!(value.is_finite(), "{:?}", problem);
                }
                // Durations below the normal f64 range are rounded (to subnormals or 0),
                // so exact integration cannot close the path there; see
                // times_below_the_f64_range_round_to_zero.
                if solution.t_final() >= f64::MIN_POSITIVE {
                    check_arcs_reach_the_origin(&solution, 1e-9)?;
                }
            }
            Err(_) => {
                // Only when the answer really is out of range: estimate the time and the
                // distances in logarithms, independently of the solver.
                let (lx, lv, lu) = (x0.abs().log10(), v0.abs().log10(), u_max.log10());
                let time = (lv - lu).max((lx - lu) / 2.0);
                let distance = lx.max(2.0 * lv - lu);
                let speed = lv.max((lx + lu) / 2.0);
                prop_assert!(time.max(distance).max(speed) > 306.0,
                    "overflow reported for log10 t≈{time}, x≈{distance}, v≈{speed}");
            }
        }
    }

    /// Paths that span most of the f64 range: x0 anywhere in it, and a braking
    /// distance v0²/(2·u_max) of up to twice f64::MAX. Log-uniform magnitudes seldom
    /// land here, where a formula's intermediates overflow first.
    #[test]
    fn paths_across_the_whole_f64_range_sample_finitely(
        x_fraction in -1.0..1.0f64,
        braking_fraction in 0.0..2.0f64,
        forward in any::<bool>(),
        u_exponent in 250.0..306.0f64,
    ) {
        let u_max = 10f64.powf(u_exponent);
        let x0 = x_fraction * f64::MAX;
        let speed = (2.0 * braking_fraction).sqrt() * u_max.sqrt() * f64::MAX.sqrt();
        let v0 = if forward { speed } else { -speed };
        check_finite_path(x0, v0, u_max, 257, true)?;
    }

    /// The switching-curve points for the phase plane, over the whole f64 range.
    #[test]
    fn the_switching_curve_points_lie_on_the_curve_and_span_the_path(
        x0 in wide(308.0), v0 in wide(308.0), u_max in positive(308.25)
    ) {
        let problem = Problem::new(x0, v0, u_max).unwrap();
        let Ok(solution) = solve(&problem) else { return Ok(()) };
        check_switching_curve(&solution)?;
    }

    /// Starts near −MAX whose first arc turns near +MAX: the whole path is as wide as
    /// the f64 range allows.
    #[test]
    fn paths_from_edge_to_edge_of_the_range_sample_finitely(
        x_fraction in 0.999_999..1.0f64,
        speed_fraction in 0.999_999..1.0f64,
        u_exponent in 200.0..300.0f64,
    ) {
        let u_max = 10f64.powf(u_exponent);
        let x0 = -x_fraction * f64::MAX;
        // v0²/(2·u_max) = 2·MAX·f²: the turning point is near MAX.
        let v0 = 2.0 * u_max.sqrt() * f64::MAX.sqrt() * speed_fraction;
        check_finite_path(x0, v0, u_max, 101, false)?;
    }

    #[test]
    fn the_switch_comes_between_start_and_finish(
        x0 in wide(50.0), v0 in wide(50.0), u_max in positive(50.0)
    ) {
        let solution = solved(x0, v0, u_max);
        if let Some(switch) = solution.switch() {
            prop_assert!(0.0 <= switch.t);
            prop_assert!(switch.t <= solution.t_final());
            prop_assert_eq!(solution.switches(), 1);
        }
        prop_assert!(solution.t_final() >= 0.0);
    }
}

proptest! {
    #![proptest_config(crate::persisted(2_000))]

    /// Bellman: from the state reached at time t on the optimal path, the optimal time
    /// to go is t_final − t. Near the second arc the state is on the curve only to
    /// rounding, and the time to go grows like 2·√(δσ/U) on one side of the curve, so
    /// the tolerance carries that square-root term for δσ of a few ulps.
    #[test]
    fn the_remaining_time_falls_at_rate_one(
        x0 in wide(30.0), v0 in wide(30.0), u_max in positive(30.0), fraction in 0.0..1.0f64
    ) {
        let solution = solved(x0, v0, u_max);
        let t = solution.t_final() * fraction;
        let state = solution.state_at(t).state;
        let rest = solved(state.x, state.v, u_max);
        let reach = state.x.abs() + state.v * state.v / (2.0 * u_max);
        let tolerance = 1e-9 * solution.t_final() + 2.0 * (16.0 * f64::EPSILON * reach / u_max).sqrt();
        prop_assert!(
            (rest.t_final() - (solution.t_final() - t)).abs() <= tolerance,
            "at t = {t}: time to go {} vs {}", rest.t_final(), solution.t_final() - t
        );
    }

    /// Across the curve the time to go changes continuously: a small step δ either side
    /// of a curve point changes it by at most about 2·√(δ/U), and not by a jump.
    #[test]
    fn the_final_time_is_continuous_across_the_switching_curve(
        v in wide(30.0), u_max in positive(30.0), step in prop_oneof![Just(1e-6), Just(1e-10)]
    ) {
        prop_assume!(v != 0.0);
        let x = -v * v.abs() / (2.0 * u_max);
        let on = solved(x, v, u_max).t_final();
        let delta = step * x.abs();
        let bound = 3.0 * (delta / u_max).sqrt() + 1e-12 * on
            + 2.0 * (f64::EPSILON * x.abs() / u_max).sqrt();
        for side in [-1.0, 1.0] {
            let near = solved(x + side * delta, v, u_max).t_final();
            prop_assert!((near - on).abs() <= bound, "side {side}: {near} vs {on} (bound {bound})");
        }
        // x itself is rounded, so "on" may be off the curve by a rounding unit, which
        // costs at most 2·√(|δσ|/U) with |δσ| ≤ ε·|x|.
        let rounding = 2.0 * (f64::EPSILON * x.abs() / u_max).sqrt();
        prop_assert!((on - v.abs() / u_max).abs() <= rounding + 1e-12 * on);
    }

    #[test]
    fn samples_follow_the_arcs_and_include_the_switch_exactly(
        (x0, v0, u_max) in classroom(), n in 2usize..400
    ) {
        let solution = solved(x0, v0, u_max);
        let samples = solution.sample(n);
        let len = samples.len();
        prop_assert!(len == n || len == n + 1);
        prop_assert_eq!(samples.state.x.len(), len);
        prop_assert_eq!(samples.state.v.len(), len);
        prop_assert_eq!(samples.u.len(), len);
        prop_assert_eq!(samples.t[0], 0.0);
        prop_assert_eq!(samples.t[len - 1], solution.t_final());
        prop_assert!(samples.t.windows(2).all(|pair| pair[0] < pair[1]));
        if let Some(switch) = solution.switch() {
            prop_assert!(samples.t.contains(&switch.t));
        }
        prop_assert_eq!(samples.u[len - 1], 0.0);
        let (x_scale, v_scale) = path_scale(&solution);
        for i in 0..len {
            let t = samples.t[i];
            let arc = solution.arcs().iter().find(|arc| t < arc.t_end);
            let Some(arc) = arc else { continue };
            prop_assert_eq!(samples.u[i], arc.u);
            let (x, v) = integrate(arc.start.x, arc.start.v, arc.u, t - arc.t_start);
            prop_assert!((samples.state.x[i] - x).abs() <= 1e-9 * x_scale);
            prop_assert!((samples.state.v[i] - v).abs() <= 1e-9 * v_scale);
        }
    }
}

/// All one-switch bang-bang schedules that end at rest at the origin, found by scanning
/// the first arc's length on a grid and refining sign changes by bisection. Returns the
/// shortest total time and its switch time.
///
/// With first control u1 for τ1 and u2 = −u1 for τ2, the final velocity is
/// v0 + u1·(τ1 − τ2), so τ2 = τ1 + v0/u1, and the final position is a function of τ1 alone.
fn brute_force_fastest(x0: f64, v0: f64, u_max: f64) -> Option<(f64, f64)> {
    // A feasible (not optimal) plan bounds the search: stop, then go from rest.
    let stop = v0.abs() / u_max;
    let x_stopped = x0 + v0 * stop / 2.0;
    let horizon = 1.01 * (stop + 2.0 * (x_stopped.abs() / u_max).sqrt()) + 1e-9;
    let mut best: Option<(f64, f64)> = None;
    for u1 in [u_max, -u_max] {
        let first = (-v0 / u1).max(0.0);
        let x_final = |tau1: f64| {
            let tau2 = tau1 + v0 / u1;
            let (x, v) = integrate(x0, v0, u1, tau1);
            integrate(x, v, -u1, tau2).0
        };
        let steps = 20_000;
        let mut previous = (first, x_final(first));
        let mut consider = |tau1: f64| {
            let total = tau1 + tau1 + v0 / u1;
            if best.is_none_or(|(time, _)| total < time) {
                best = Some((total, tau1));
            }
        };
        if previous.1 == 0.0 {
            consider(first);
        }
        for i in 1..=steps {
            let tau = first + (horizon - first) * (i as f64 / steps as f64);
            let value = x_final(tau);
            if value == 0.0 {
                consider(tau);
            } else if previous.1 * value < 0.0 {
                let (mut lo, mut hi) = (previous.0, tau);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if (x_final(mid) < 0.0) == (x_final(lo) < 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                consider(0.5 * (lo + hi));
            }
            previous = (tau, value);
        }
    }
    best
}

proptest! {
    #![proptest_config(crate::persisted(300))]

    #[test]
    fn no_bang_bang_schedule_found_by_search_is_faster(
        (x0, v0, u_max) in classroom()
    ) {
        let solution = solved(x0, v0, u_max);
        prop_assume!(solution.case() != Case::Origin);
        let (fastest, switch_time) = brute_force_fastest(x0, v0, u_max)
            .expect("the search finds the schedules that reach the origin");
        let t_final = solution.t_final();
        prop_assert!(fastest >= t_final * (1.0 - 1e-9), "search found {fastest} < {t_final}");
        prop_assert!(fastest <= t_final * (1.0 + 1e-7), "search's best {fastest} vs {t_final}");
        let solver_switch = solution.switch().map_or(0.0, |switch| switch.t);
        // On the curve the search's best has τ1 = 0 or τ2 = 0 (a single arc).
        if solution.switch().is_some() {
            prop_assert!((switch_time - solver_switch).abs() <= 1e-6 * t_final,
                "switch {switch_time} vs {solver_switch}");
        }
    }
}
