//! bangbang's many-axes answers against `tests/oracle/axes.py`: every axis's arcs
//! integrated again at 40 digits from the axis's start (each arc's end state, the
//! target, the limits along the way), the phase-synchronized axes held proportional, and
//! Ruckig (PyPI `ruckig`, its own C++) on the same inputs: `Synchronization.Time`,
//! `Phase` and `None`, and `minimum_duration` for a given duration, in second order
//! (`max_jerk` infinite) and third order.

use crate::driver::{Draw, Report, ask, python_has};
use bangbang::control::axes::{AxisInput, Order, Problem, Solution, Synchronization, solve};
use serde_json::{Value, json};

const INSTALL: &str = "pip install mpmath ruckig";

/// Random cases per run; `AXES_ORACLE_CASES` asks for more.
const CASES: usize = 1000;

/// A second-order axis: any start and target velocity inside its limits, asymmetric
/// bounds, a velocity limit or not.
fn second_axis(draw: &mut Draw) -> AxisInput {
    let a_max = draw.wide(1.0).abs();
    let a_min = if draw.coin() {
        -a_max
    } else {
        -draw.wide(1.0).abs()
    };
    let limited = !draw.next().is_multiple_of(3);
    let v_max = draw.wide(1.0).abs();
    let v_min = if draw.coin() {
        -v_max
    } else {
        -draw.wide(1.0).abs()
    };
    let (lo, hi) = if limited {
        (v_min, v_max)
    } else {
        (-2.0 * v_max, 2.0 * v_max)
    };
    let moving = !draw.next().is_multiple_of(4);
    AxisInput {
        x0: draw.wide(1.0),
        v0: if moving { draw.within(lo, hi) } else { 0.0 },
        x_target: draw.wide(1.0),
        v_target: if moving && draw.coin() {
            draw.within(lo, hi)
        } else {
            0.0
        },
        v_max: limited.then_some(v_max),
        v_min: (limited && v_min != -v_max).then_some(v_min),
        a_max: Some(a_max),
        a_min: (a_min != -a_max).then_some(a_min),
        ..AxisInput::default()
    }
}

/// A third-order axis from rest to rest, each limit present or not, asymmetric or not.
fn third_axis(draw: &mut Draw) -> AxisInput {
    let some = |draw: &mut Draw| (!draw.next().is_multiple_of(4)).then(|| draw.wide(1.0).abs());
    let v_max = some(draw);
    let a_max = some(draw);
    let v_min = v_max.filter(|_| draw.coin()).map(|_| -draw.wide(1.0).abs());
    let a_min = a_max.filter(|_| draw.coin()).map(|_| -draw.wide(1.0).abs());
    AxisInput {
        x0: draw.wide(1.0),
        x_target: draw.wide(1.0),
        v_max,
        v_min,
        a_max,
        a_min,
        j_max: Some(draw.wide(1.0).abs()),
        ..AxisInput::default()
    }
}

fn random_case(draw: &mut Draw, index: usize) -> (Vec<AxisInput>, Synchronization, f64) {
    let n = 2 + (draw.next() % 5) as usize;
    let third = index % 2 == 1;
    let mut axes: Vec<AxisInput> = (0..n)
        .map(|_| {
            if third {
                third_axis(draw)
            } else {
                second_axis(draw)
            }
        })
        .collect();
    let sync = [
        Synchronization::Time,
        Synchronization::Phase,
        Synchronization::None,
    ][(index / 2) % 3];
    if sync == Synchronization::Phase && !third && draw.coin() {
        along_the_line(draw, &mut axes);
    }
    // A quarter of the timed cases ask for a duration: this factor of the least one.
    let stretch = if sync != Synchronization::None && draw.next().is_multiple_of(4) {
        1.0 + 2.0 * draw.unit()
    } else {
        0.0
    };
    (axes, sync, stretch)
}

/// Start and target velocities along the straight line from start to target, inside
/// every axis's limits, so that phase synchronization applies.
fn along_the_line(draw: &mut Draw, axes: &mut [AxisInput]) {
    let moves: Vec<f64> = axes.iter().map(|a| a.x_target - a.x0).collect();
    let length = moves.iter().map(|d| d * d).sum::<f64>().sqrt();
    let room = axes
        .iter()
        .zip(&moves)
        .map(|(axis, d)| {
            let v = axis
                .v_max
                .unwrap_or(f64::INFINITY)
                .min(-axis.v_min.unwrap_or(f64::NEG_INFINITY));
            let v = if v.is_finite() { v } else { 1.0 };
            v * length / d.abs()
        })
        .fold(f64::INFINITY, f64::min);
    let (c0, cf) = (room * draw.within(-1.0, 1.0), room * draw.within(-1.0, 1.0));
    for (axis, d) in axes.iter_mut().zip(&moves) {
        axis.v0 = c0 * d / length;
        axis.v_target = if draw.coin() { cf * d / length } else { 0.0 };
    }
    if axes.iter().any(|a| a.v_target != 0.0) {
        for (axis, d) in axes.iter_mut().zip(&moves) {
            axis.v_target = cf * d / length;
        }
    }
}

fn optional(value: Option<f64>) -> Value {
    value.map_or(Value::Null, Value::from)
}

fn case_json(
    inputs: &[AxisInput],
    problem: &Problem,
    solution: &Solution,
    caps: &[(f64, f64)],
) -> Value {
    let axes: Vec<Value> = inputs
        .iter()
        .zip(&solution.axes)
        .zip(caps)
        .map(|((input, axis), &(v_cap, a_cap))| {
            let arcs: Vec<Value> = axis
                .arcs
                .iter()
                .map(|arc| {
                    json!({
                        "control": axis.control(arc), "t_start": arc.t_start, "t_end": arc.t_end,
                        "start": [arc.start.x, arc.start.v, arc.start.a],
                        "end": [arc.end.x, arc.end.v, arc.end.a],
                    })
                })
                .collect();
            json!({
                "x0": input.x0, "v0": input.v0, "x_target": input.x_target, "v_target": input.v_target,
                "v_max": optional(input.v_max), "v_min": optional(input.v_min),
                "a_max": optional(input.a_max), "a_min": optional(input.a_min),
                "j_max": optional(input.j_max), "v_cap": v_cap, "a_cap": a_cap,
                "t_min": axis.t_min, "blocked": axis.blocked, "arcs": arcs,
            })
        })
        .collect();
    json!({
        "order": if problem.order() == Order::Second { 2 } else { 3 },
        "requested": problem.synchronization().name(),
        "synchronization": solution.synchronization.name(),
        "duration": optional(problem.duration()),
        "t_final": solution.t_final,
        "axes": axes,
    })
}

/// Where an axis has no velocity (or acceleration) limit, Ruckig gets one 100 times the
/// largest that any of bangbang's profiles of the case reach, so it cannot bind.
fn caps(solutions: &[&Solution], n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let (mut v, mut a) = (1.0f64, 1.0f64);
            for solution in solutions {
                for arc in &solution.axes[k].arcs {
                    v = v.max(arc.start.v.abs()).max(arc.end.v.abs());
                    a = a.max(arc.start.a.abs()).max(arc.end.a.abs());
                }
            }
            (100.0 * v, 100.0 * a)
        })
        .collect()
}

/// Moves Ruckig is reported to fail on, as two third-order axes from rest to rest: the
/// first axis is the issue's, the second a plain one (v = a = j = 1 over 1).
/// pantor/ruckig#201 (and #80, #109): v = a = j = 1 over 7599 takes 7599 + 2 s, past
/// Ruckig's duration cap; #141: a valid profile dropped by a one-ulp comparison; #194 and
/// #27: large limits.
// The inputs as the issues print them (more digits than an f64 keeps).
#[allow(clippy::excessive_precision)]
fn ruckig_issues() -> Vec<(&'static str, Vec<AxisInput>)> {
    let axis = |x0: f64, x_target: f64, v: f64, a: f64, j: f64| AxisInput {
        x0,
        x_target,
        v_max: Some(v),
        a_max: Some(a),
        j_max: Some(j),
        ..AxisInput::default()
    };
    let plain = axis(0.0, 1.0, 1.0, 1.0, 1.0);
    vec![
        ("#201", vec![axis(0.0, 7599.0, 1.0, 1.0, 1.0), plain]),
        (
            "#141",
            vec![axis(0.0049921875, 0.005, 0.1, 2.5, 2000.0), plain],
        ),
        (
            "#194",
            vec![
                axis(
                    0.0,
                    719.0,
                    546.454545454545,
                    27272.72727272725,
                    1363636.363636363,
                ),
                plain,
            ],
        ),
        (
            "#27",
            vec![axis(100.0, 1000.0, 2000.0, 18000.0, 190000.0), plain],
        ),
    ]
}

#[test]
fn many_axes_arrive_exactly_within_their_limits_and_agree_with_ruckig() {
    if !python_has("mpmath, ruckig", INSTALL) {
        return;
    }
    let count = std::env::var("AXES_ORACLE_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(CASES);
    let mut draw = Draw(0xA7E5_0028_5EED_0001);
    let mut cases = Vec::new();
    let mut refused = Vec::new();
    let issues = ruckig_issues();
    for (issue, inputs) in &issues {
        for sync in [Synchronization::Time, Synchronization::Phase] {
            let problem = Problem::new(inputs, sync, None).expect("valid");
            let solution = solve(&problem).unwrap_or_else(|error| panic!("{issue}: {error}"));
            let mut case = case_json(
                inputs,
                &problem,
                &solution,
                &caps(&[&solution], inputs.len()),
            );
            case["ruckig_issue"] = Value::from(*issue);
            cases.push(case);
        }
    }
    for index in 0..count {
        let (inputs, sync, stretch) = random_case(&mut draw, index);
        let least = Problem::new(&inputs, sync, None).and_then(|p| solve(&p).map(|s| (p, s)));
        let (problem, solution) = match least {
            Ok(pair) => pair,
            Err(error) => {
                refused.push(format!("{inputs:?} {sync:?}: {error}"));
                continue;
            }
        };
        let alone = solve(&Problem::new(&inputs, Synchronization::None, None).expect("valid"))
            .expect("solved");
        let (problem, solution) = if stretch > 0.0 {
            let asked =
                Problem::new(&inputs, sync, Some(stretch * solution.t_final)).expect("valid");
            match solve(&asked) {
                Ok(stretched) => (asked, stretched),
                // Inside a blocked span: refused, and the least-time answer is checked.
                Err(_) => (problem, solution),
            }
        } else {
            (problem, solution)
        };
        let caps = caps(&[&solution, &alone], inputs.len());
        cases.push(case_json(&inputs, &problem, &solution, &caps));
    }
    let Report {
        text,
        summary,
        agreed,
    } = ask("axes.py", &cases);
    assert!(refused.is_empty(), "{refused:#?}");
    assert_eq!(summary["cases"], cases.len(), "{text}");
    assert!(agreed, "disagreements: {text}");
    assert_eq!(summary["ruckig"]["disagree"], 0, "{text}");
    // Every reported case is solved and checked above; Ruckig 0.19.4 still fails on #201
    // (past its duration cap), #141 and #194 (its step 1), in both synchronizations.
    let reported = summary["ruckig"]["issues"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    assert_eq!(reported.len(), 2 * issues.len(), "{text}");
    for issue in ["#201", "#141", "#194"] {
        let failed = reported
            .iter()
            .filter(|r| r["issue"] == issue && r["ruckig"] != "Result.Working")
            .count();
        assert_eq!(failed, 2, "{issue}: {text}");
    }
    // Some time-synchronized moves end later than their slowest axis alone could,
    // because another axis is blocked then; Ruckig agrees on those too.
    assert!(
        summary["ruckig"]["past_a_blocked_span"]
            .as_u64()
            .unwrap_or(0)
            > 0,
        "{text}"
    );
    // Every synchronization and both orders were compared with Ruckig.
    for key in [
        "time2",
        "time3",
        "phase2",
        "phase3",
        "none2",
        "none3",
        "duration2",
        "duration3",
    ] {
        assert!(
            summary["ruckig"]["agree"][key].as_u64().unwrap_or(0) > 10,
            "{key}: {text}"
        );
    }
}
