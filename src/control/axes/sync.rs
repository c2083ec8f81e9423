//! Timing the axes together: each alone (`none`), all ending at the least common time
//! (`time`), or all on one straight line (`phase`).

use super::problem::{AxesError, Axis, Order, Parameter, Problem, Synchronization};
use super::second::{self, Blocked};
use super::solution::{AxisSolution, Pieces, Solution};
use super::third;

/// Solves the problem: every axis's arcs, ending together unless `none`.
pub fn solve(problem: &Problem) -> Result<Solution, AxesError> {
    let order = problem.order();
    let timings = problem
        .axes()
        .iter()
        .enumerate()
        .map(|(k, axis)| {
            let timing = timing(order, axis);
            if timing.t_min.is_finite() {
                Ok(timing)
            } else {
                Err(too_large(k, axis))
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    let requested = problem.synchronization();
    let solution = match requested {
        Synchronization::None => each_alone(problem, timings),
        Synchronization::Time => time(problem, timings, requested, None)?,
        Synchronization::Phase => match line(problem) {
            Ok(line) => phase(problem, timings, &line)?,
            Err(reason) => time(problem, timings, requested, Some(reason))?,
        },
    };
    // A move whose states or times floating point cannot hold (a huge move under a tiny
    // bound, or bounds so small they are subnormal) is refused, not answered with
    // infinities or arcs that run backward.
    for (k, axis) in solution.axes.iter().enumerate() {
        let finite = |s: &crate::control::jerk::JerkState| {
            s.x.is_finite() && s.v.is_finite() && s.a.is_finite()
        };
        let broken = axis.arcs.iter().any(|arc| {
            !arc.t_end.is_finite()
                || arc.t_end < arc.t_start
                || !arc.u.is_finite()
                || !finite(&arc.end)
        });
        if !solution.t_final.is_finite() || broken {
            return Err(too_large(k, &problem.axes()[k]));
        }
    }
    Ok(solution)
}

/// An axis's least time, its blocked spans, and its fastest profile (which, in third
/// order, every later time slows down).
struct Timing {
    t_min: f64,
    blocked: Vec<Blocked>,
    fastest: Pieces,
}

fn timing(order: Order, axis: &Axis) -> Timing {
    match order {
        Order::Second => {
            let (t_min, blocked, fastest) = second::timing(axis);
            Timing {
                t_min,
                blocked,
                fastest,
            }
        }
        Order::Third => {
            let fastest = third::fastest(axis);
            Timing {
                t_min: fastest.iter().map(|&(_, d)| d).sum::<f64>() + 0.0,
                blocked: Vec::new(),
                fastest,
            }
        }
    }
}

/// An axis's profile that ends at exactly `t`.
fn profile(order: Order, axis: &Axis, timing: &Timing, t: f64) -> Pieces {
    match order {
        Order::Second if t == timing.t_min => timing.fastest,
        Order::Second => second::profile(axis, t),
        Order::Third => third::slowed(&timing.fastest, timing.t_min, t),
    }
}

fn too_large(k: usize, axis: &Axis) -> AxesError {
    AxesError::rule(
        Some(k),
        Parameter::XTarget,
        axis.x_target,
        "the move is too large or its limits too small to be timed in floating point: bring x0 and x_target closer, or the limits up".to_owned(),
    )
}

fn limiting(timings: &[Timing]) -> usize {
    (0..timings.len()).fold(0, |best, k| {
        if timings[k].t_min > timings[best].t_min {
            k
        } else {
            best
        }
    })
}

fn each_alone(problem: &Problem, timings: Vec<Timing>) -> Solution {
    let order = problem.order();
    let limiting_axis = limiting(&timings);
    let axes = problem
        .axes()
        .iter()
        .zip(timings)
        .map(|(axis, timing)| {
            let pieces = profile(order, axis, &timing, timing.t_min);
            AxisSolution::new(
                *axis,
                order,
                timing.t_min,
                timing.blocked,
                &pieces,
                timing.t_min,
            )
        })
        .collect::<Vec<_>>();
    Solution {
        order,
        requested: Synchronization::None,
        synchronization: Synchronization::None,
        reason: None,
        t_final: axes.iter().map(AxisSolution::t_end).fold(0.0, f64::max),
        limiting_axis,
        axes,
    }
}

/// The least time at which every axis can arrive: the slowest axis's least time, moved
/// past every blocked span it falls in; then the asked duration, checked against it.
fn time(
    problem: &Problem,
    timings: Vec<Timing>,
    requested: Synchronization,
    reason: Option<String>,
) -> Result<Solution, AxesError> {
    let order = problem.order();
    let mut limiting_axis = limiting(&timings);
    let mut t = timings[limiting_axis].t_min;
    while let Some((k, &(_, hi))) = timings.iter().enumerate().find_map(|(k, timing)| {
        timing
            .blocked
            .iter()
            .find(|&&(lo, hi)| t > lo && t < hi)
            .map(|span| (k, span))
    }) {
        t = hi;
        limiting_axis = k;
    }
    if let Some(duration) = problem.duration() {
        let spans: Vec<&[Blocked]> = timings
            .iter()
            .map(|timing| timing.blocked.as_slice())
            .collect();
        t = checked_duration(duration, t, &spans, false)?;
    }
    let axes = problem
        .axes()
        .iter()
        .zip(timings)
        .map(|(axis, timing)| {
            let pieces = profile(order, axis, &timing, t);
            AxisSolution::new(*axis, order, timing.t_min, timing.blocked, &pieces, t)
        })
        .collect();
    Ok(Solution {
        order,
        requested,
        synchronization: Synchronization::Time,
        reason,
        t_final: t,
        limiting_axis,
        axes,
    })
}

/// The asked duration, if every axis can arrive then.
/// `line` says the spans are the straight-line move's, not an axis's.
fn checked_duration(
    duration: f64,
    least: f64,
    spans: &[&[Blocked]],
    line: bool,
) -> Result<f64, AxesError> {
    let who = if line {
        "the straight-line move"
    } else {
        "every axis"
    };
    if duration < least {
        return Err(AxesError::rule(
            None,
            Parameter::Duration,
            duration,
            format!(
                "duration must be at least {least}, the least time at which {who} can arrive (got {duration})"
            ),
        ));
    }
    for (k, blocked) in spans.iter().enumerate() {
        if let Some(&(lo, hi)) = blocked
            .iter()
            .find(|&&(lo, hi)| duration > lo && duration < hi)
        {
            let mover = if line {
                "the straight-line move".to_owned()
            } else {
                format!("axis {}", k + 1)
            };
            return Err(AxesError::rule(
                None,
                Parameter::Duration,
                duration,
                format!(
                    "{mover} cannot arrive between {lo} and {hi}: choose a duration of at most {lo} or at least {hi} (got {duration})"
                ),
            ));
        }
    }
    Ok(duration)
}

/// The straight line: the unit direction of the move, and the one-axis problem along it.
struct Line {
    direction: Vec<f64>,
    axis: Axis,
}

/// The line through start and target, when the start's and the target's velocities lie
/// along it; otherwise why not.
fn line(problem: &Problem) -> Result<Line, String> {
    let axes = problem.axes();
    let moves: Vec<f64> = axes.iter().map(|a| a.x_target - a.x0).collect();
    let starts: Vec<f64> = axes.iter().map(|a| a.v0).collect();
    let ends: Vec<f64> = axes.iter().map(|a| a.v_target).collect();
    let reference = [&moves, &starts, &ends].into_iter().find(|v| norm(v) > 0.0);
    let Some(reference) = reference else {
        let direction = vec![0.0; axes.len()];
        return Ok(Line {
            axis: line_axis(axes, &direction, None, [0.0; 3]),
            direction,
        });
    };
    let scale = norm(reference);
    let direction: Vec<f64> = reference.iter().map(|c| c / scale).collect();
    let mut along = [0.0; 3];
    for (i, (vector, what)) in [
        (&moves, "move"),
        (&starts, "start velocity"),
        (&ends, "target velocity"),
    ]
    .into_iter()
    .enumerate()
    {
        let component: f64 = vector.iter().zip(&direction).map(|(c, d)| c * d).sum();
        let off = vector
            .iter()
            .zip(&direction)
            .map(|(c, d)| (c - component * d).abs())
            .fold(0.0, f64::max);
        if off > 1e-12 * norm(vector).max(f64::MIN_POSITIVE) {
            return Err(format!(
                "the {what} is not along the straight line from start to target, so no move keeps to that line: time synchronization was used"
            ));
        }
        along[i] = component;
    }
    Ok(Line {
        axis: line_axis(axes, &direction, None, along),
        direction,
    })
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// The one-axis problem along `direction`: distance and velocities `along`, and each
/// limit the tightest of the axes' limits scaled to the line (of axis `only`'s alone
/// when given).
fn line_axis(axes: &[Axis], direction: &[f64], only: Option<usize>, along: [f64; 3]) -> Axis {
    let mut line = Axis {
        x0: 0.0,
        v0: along[1],
        x_target: along[0],
        v_target: along[2],
        v_max: f64::INFINITY,
        v_min: f64::NEG_INFINITY,
        a_max: f64::INFINITY,
        a_min: f64::NEG_INFINITY,
        j_max: f64::INFINITY,
    };
    for (k, (axis, &d)) in axes.iter().zip(direction).enumerate() {
        if d == 0.0 || only.is_some_and(|only| only != k) {
            continue;
        }
        let (v_hi, v_lo, a_hi, a_lo) = if d > 0.0 {
            (
                axis.v_max / d,
                axis.v_min / d,
                axis.a_max / d,
                axis.a_min / d,
            )
        } else {
            (
                axis.v_min / d,
                axis.v_max / d,
                axis.a_min / d,
                axis.a_max / d,
            )
        };
        line.v_max = line.v_max.min(v_hi);
        line.v_min = line.v_min.max(v_lo);
        line.a_max = line.a_max.min(a_hi);
        line.a_min = line.a_min.max(a_lo);
        line.j_max = line.j_max.min(axis.j_max / d.abs());
    }
    line.v0 = line.v0.clamp(line.v_min, line.v_max);
    line.v_target = line.v_target.clamp(line.v_min, line.v_max);
    line
}

/// Every axis on the line's profile, scaled by its component of the direction.
fn phase(problem: &Problem, timings: Vec<Timing>, line: &Line) -> Result<Solution, AxesError> {
    let order = problem.order();
    let line_timing = timing(order, &line.axis);
    let least = if line.axis.x_target == 0.0 && line.axis.v0 == 0.0 && line.axis.v_target == 0.0 {
        0.0
    } else {
        line_timing.t_min
    };
    let t = match problem.duration() {
        Some(duration) => checked_duration(duration, least, &[&line_timing.blocked], true)?,
        None => least,
    };
    let pieces = if t > 0.0 {
        profile(order, &line.axis, &line_timing, t)
    } else {
        Pieces::default()
    };
    let limiting_axis = (0..problem.axes().len())
        .map(|k| {
            let alone = line_axis(
                problem.axes(),
                &line.direction,
                Some(k),
                [line.axis.x_target, line.axis.v0, line.axis.v_target],
            );
            (
                k,
                if line.direction[k] == 0.0 {
                    0.0
                } else {
                    timing(order, &alone).t_min
                },
            )
        })
        .fold((0, f64::NEG_INFINITY), |best, (k, t)| {
            if t > best.1 { (k, t) } else { best }
        })
        .0;
    let axes = problem
        .axes()
        .iter()
        .zip(timings)
        .zip(&line.direction)
        .map(|((axis, timing), &d)| {
            let scaled: Pieces = pieces
                .iter()
                .map(|&(u, duration)| (u * d, duration))
                .collect();
            AxisSolution::new(*axis, order, timing.t_min, timing.blocked, &scaled, t)
        })
        .collect();
    Ok(Solution {
        order,
        requested: Synchronization::Phase,
        synchronization: Synchronization::Phase,
        reason: None,
        t_final: t,
        limiting_axis,
        axes,
    })
}
