//! Property tests of the many-axes core over wide ranges (twelve decades of distance,
//! bounds and velocities): every axis's arcs, integrated here from its start, reach its
//! target within its limits; a synchronized move ends every axis at t_final; and time
//! synchronization's t_final is the least time every axis can keep, so just before it
//! some axis is either not yet able to arrive or inside one of its blocked spans.

use bangbang::control::axes::{AxisInput, AxisSolution, Problem, Solution, Synchronization, solve};
use proptest::prelude::*;

fn magnitude() -> impl Strategy<Value = f64> {
    (-6.0f64..6.0).prop_map(|e| 10f64.powf(e))
}

fn signed() -> impl Strategy<Value = f64> {
    (magnitude(), any::<bool>()).prop_map(|(m, negative)| if negative { -m } else { m })
}

/// A second-order axis: a bound, maybe a velocity limit, start and target velocities
/// inside it.
fn second_axis() -> impl Strategy<Value = AxisInput> {
    (
        signed(),
        signed(),
        magnitude(),
        magnitude(),
        proptest::option::of(magnitude()),
        -1.0f64..1.0,
        -1.0f64..1.0,
    )
        .prop_map(|(x0, x_target, a_max, a_down, v_max, s0, sf)| {
            let room = v_max.unwrap_or(a_max);
            AxisInput {
                x0,
                x_target,
                v0: s0 * room,
                v_target: sf * room,
                a_max: Some(a_max),
                a_min: Some(-a_down),
                v_max,
                ..AxisInput::default()
            }
        })
}

/// A third-order axis from rest to rest, each limit given or not.
fn third_axis() -> impl Strategy<Value = AxisInput> {
    (
        signed(),
        signed(),
        magnitude(),
        proptest::option::of(magnitude()),
        proptest::option::of(magnitude()),
    )
        .prop_map(|(x0, x_target, j_max, a_max, v_max)| AxisInput {
            x0,
            x_target,
            j_max: Some(j_max),
            a_max,
            v_max,
            ..AxisInput::default()
        })
}

fn problem() -> impl Strategy<Value = (Vec<AxisInput>, Synchronization)> {
    let sync = prop_oneof![
        Just(Synchronization::Time),
        Just(Synchronization::Phase),
        Just(Synchronization::None)
    ];
    prop_oneof![
        (proptest::collection::vec(second_axis(), 1..6), sync.clone()),
        (proptest::collection::vec(third_axis(), 1..6), sync),
    ]
}

/// (x, v, a) at the end of the axis's last arc, each arc integrated here from its own
/// start state with only its control and duration (an arc's start must be the last one's
/// end, and its end what the integration gives); whether the arcs chain so; and whether
/// every state on the way kept the limits. Integrating arc by arc, not from x0 through
/// all of them, holds each arc to its own accuracy: with absolute times, a very short jerk
/// arc's duration is known only to a rounding unit of its t_end, and a long plateau after
/// it would carry that acceleration error into every later state.
fn integrated(input: &AxisInput, axis: &AxisSolution) -> ((f64, f64, f64), bool, bool) {
    let (mut x, mut v, mut a) = (input.x0, input.v0, 0.0f64);
    let v_max = input.v_max.unwrap_or(f64::INFINITY);
    let v_min = input.v_min.unwrap_or(-v_max);
    let a_max = input.a_max.unwrap_or(f64::INFINITY);
    let a_min = input.a_min.unwrap_or(-a_max);
    let slack = |limit: f64| 1e-9 * limit.abs();
    // An arc's duration is t_end − t_start, each an f64: it is known to δ = a few
    // rounding units of t_end, so a state may be off by δ times its sensitivity to the
    // duration, beyond 1e-12 of its scale.
    let close = |got: f64, want: f64, scale: f64, sensitivity: f64, t_end: f64| {
        (got - want).abs()
            <= 1e-12 * scale.max(got.abs()) + 4.0 * f64::EPSILON * t_end * sensitivity + 1e-300
    };
    let (mut kept, mut chained) = (true, true);
    for arc in axis.arcs.iter() {
        chained &= arc.start.x == x && arc.start.v == v;
        (x, v) = (arc.start.x, arc.start.v);
        a = if input.j_max.is_none() {
            axis.control(arc)
        } else {
            arc.start.a
        };
        let d = arc.t_end - arc.t_start;
        let j = if input.j_max.is_some() { arc.u } else { 0.0 };
        kept &= a <= a_max + slack(a_max) && a >= a_min - slack(a_min);
        if j != 0.0 && (0.0..d).contains(&(-a / j)) {
            let tau = -a / j;
            let turn = v + a * tau + 0.5 * j * tau * tau;
            kept &= turn <= v_max + slack(v_max) && turn >= v_min - slack(v_min);
        }
        let scale_x = x.abs() + v.abs() * d + a.abs() * d * d + j.abs() * d * d * d;
        let scale_v = v.abs() + a.abs() * d + j.abs() * d * d;
        // How x and v move with the duration, over [d, d + δ].
        let long = d + 4.0 * f64::EPSILON * arc.t_end;
        let (rate_x, rate_v) = (
            v.abs() + a.abs() * long + 0.5 * j.abs() * long * long,
            a.abs() + j.abs() * long,
        );
        x += d * (v + d * (a / 2.0 + j * d / 6.0));
        v += d * (a + j * d / 2.0);
        a += j * d;
        let ok = close(arc.end.x, x, scale_x, rate_x, arc.t_end)
            && close(arc.end.v, v, scale_v, rate_v, arc.t_end);
        chained &= ok;
        (x, v) = (arc.end.x, arc.end.v);
        kept &= v <= v_max + slack(v_max) && v >= v_min - slack(v_min);
    }
    ((x, v, a), kept, chained)
}

fn check(inputs: &[AxisInput], solution: &Solution) -> Result<(), TestCaseError> {
    for (input, axis) in inputs.iter().zip(&solution.axes) {
        let ((x, v, a), kept, chained) = integrated(input, axis);
        prop_assert!(chained, "the arcs do not chain: {input:?} {axis:?}");
        let peak_v = axis
            .arcs
            .iter()
            .map(|arc| arc.end.v.abs())
            .fold(input.v0.abs(), f64::max);
        let peak_a = axis
            .arcs
            .iter()
            .map(|arc| arc.start.a.abs().max(arc.end.a.abs()))
            .fold(0.0, f64::max);
        let peak_j = axis.arcs.iter().map(|arc| arc.u.abs()).fold(0.0, f64::max);
        // The arcs carry absolute times, so a short arc late in a long move has its
        // duration to a rounding unit of t_final: each state is held to that times its rate.
        let rounding = 16.0 * f64::EPSILON * solution.t_final;
        let scale = input.x0.abs().max(input.x_target.abs()) + peak_v * solution.t_final;
        prop_assert!(
            (x - input.x_target).abs() <= 1e-9 * scale + rounding * peak_v,
            "x {x} for {input:?}"
        );
        prop_assert!(
            (v - input.v_target).abs() <= 1e-9 * peak_v + rounding * peak_a,
            "v {v} for {input:?}"
        );
        prop_assert!(
            input.j_max.is_none() || a.abs() <= 1e-9 * peak_a + rounding * peak_j,
            "a {a} for {input:?}"
        );
        prop_assert!(kept, "a limit passed: {input:?} {axis:?}");
        if solution.synchronization != Synchronization::None && !axis.arcs.is_empty() {
            prop_assert_eq!(axis.t_end(), solution.t_final);
        }
        prop_assert!(solution.t_final >= axis.t_min * (1.0 - 1e-12));
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::persisted(2000))]

    #[test]
    fn every_axis_reaches_its_target_within_its_limits((inputs, sync) in problem()) {
        let Ok(problem) = Problem::new(&inputs, sync, None) else {
            return Err(TestCaseError::reject("not a valid problem"));
        };
        let solution = solve(&problem).expect("solvable in range");
        check(&inputs, &solution)?;
    }

    #[test]
    fn time_synchronization_ends_at_the_least_time_every_axis_can_keep(
        inputs in proptest::collection::vec(second_axis(), 2..5),
    ) {
        let problem = Problem::new(&inputs, Synchronization::Time, None).expect("valid");
        let solution = solve(&problem).expect("solvable");
        let t = solution.t_final;
        // Just before t_final, some axis cannot arrive: too soon, or blocked.
        let before = t * (1.0 - 1e-9);
        let someone_cannot = solution.axes.iter().any(|axis| {
            before < axis.t_min || axis.blocked.iter().any(|&(lo, hi)| before > lo && before < hi)
        });
        prop_assert!(t == 0.0 || someone_cannot, "{t} is not the least: {solution:?}");
        // And at t_final none is blocked.
        for axis in &solution.axes {
            prop_assert!(axis.blocked.iter().all(|&(lo, hi)| !(t > lo && t < hi)));
        }
    }
}
