//! The double integrator's figures: the phase plane, the motion x(t) and v(t), and the
//! control u(t), drawn from a [`Solution`]'s arcs.
//!
//! On an arc of constant control u lasting T, x(τ) = x₀ + v₀τ + uτ²/2 and v(τ) = v₀ + uτ
//! are polynomials of degree two at most, so the arc is one quadratic Bézier both in the
//! phase plane and over time. Its control point is where the tangents at the two ends
//! meet, P₀ + (T/2)·P₀′: (x₀ + v₀T/2, v₀ + uT/2) in the phase plane, (t₀ + T/2, x₀ + v₀T/2)
//! for x(t). v(t) and u(t) are straight lines.

use super::parts::{self, control_colour};
use super::ticks::fixed3;
use super::{Axis, Chart, Dash, LegendEntry, Path, Point, Segment, Stroke};
use crate::control::Arcs;
use crate::control::{Arc, Solution};

parts::model_charts! {
    /// The double integrator's charts.
    DoubleChart of Solution, described by describe {
        Phase = "phase" => phase,
        Motion = "motion" => motion,
        Control = "control" => control,
    }
}

/// The arc in the phase plane, one quadratic Bézier (a straight line while coasting).
fn phase_segment(arc: &Arc) -> Segment {
    let half = (arc.t_end - arc.t_start) / 2.0;
    let end = Point::new(arc.end.x, arc.end.v);
    if arc.u == 0.0 {
        return Segment::Line(end);
    }
    Segment::Quad {
        control: Point::new(arc.start.x + arc.start.v * half, arc.start.v + arc.u * half),
        end,
    }
}

/// The headline: "t_final 4.066 s, one switch at 2.366 s".
pub fn headline(t_final: f64, switch_times: &[f64]) -> String {
    let at = |times: &[f64]| {
        let mut words: Vec<String> = times.iter().map(|t| format!("{} s", fixed3(*t))).collect();
        match words.len() {
            0 => String::new(),
            1 => words.remove(0),
            _ => {
                let last = words.pop().unwrap_or_default();
                format!("{} and {last}", words.join(", "))
            }
        }
    };
    let switches = match switch_times.len() {
        0 => "no switch".to_owned(),
        1 => format!("one switch at {}", at(switch_times)),
        count @ 2..=4 => format!(
            "{} switches at {}",
            ["", "", "two", "three", "four"][count],
            at(switch_times)
        ),
        count => format!("{count} switches"),
    };
    format!("t_final {} s, {switches}", fixed3(t_final))
}

fn switch_times(solution: &Solution) -> Vec<f64> {
    solution.switches_iter().map(|switch| switch.t).collect()
}

/// The start, the problem in words, and the answer, for `<desc>`.
fn describe(solution: &Solution, chart: &str) -> String {
    let problem = solution.problem();
    let (start, target) = (problem.start(), problem.target());
    let controls = parts::control_words(solution.arcs(), "u", "m/s²");
    let plan = parts::plan(
        &controls,
        "control",
        "The start is the target: nothing to do.",
    );
    format!(
        "{chart} of the time-optimal move of the double integrator ẍ = u, {} ≤ u ≤ {} m/s², \
         from x0 = {} m, v0 = {} m/s to x = {} m, v = {} m/s. {plan} It arrives at \
         t_final = {} s.",
        fixed3(problem.u_min()),
        fixed3(problem.u_max()),
        fixed3(start.x()),
        fixed3(start.v()),
        fixed3(target.x()),
        fixed3(target.v()),
        fixed3(solution.t_final())
    )
}

fn phase(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let (start, target) = (problem.start(), problem.target());
    let mut strokes: Vec<Stroke> = solution
        .switching_curve_arcs()
        .iter()
        .map(|arc| Stroke {
            path: Path {
                start: Point::new(arc.start.x, arc.start.v),
                segments: vec![phase_segment(arc)],
            },
            colour: "c-curve",
            width: 1.75,
            dash: Dash::Dashed,
        })
        .collect();
    strokes.extend(solution.arcs().iter().map(|arc| Stroke {
        path: Path {
            start: Point::new(arc.start.x, arc.start.v),
            segments: vec![phase_segment(arc)],
        },
        colour: control_colour(arc.u),
        width: 3.0,
        dash: Dash::Solid,
    }));
    let markers = parts::phase_markers(
        Point::new(start.x(), start.v()),
        solution
            .switches_iter()
            .map(|switch| (switch.t, Point::new(switch.x, switch.v))),
        Point::new(target.x(), target.v()),
    );
    let legend = parts::phase_legend(controls(solution));
    Chart {
        title: headline(solution.t_final(), &switch_times(solution)),
        description: describe(solution, "The phase plane (position across, velocity up)"),
        x_axis: Axis::new("position x (m)", vec![]),
        y_axis: Axis::new("velocity v (m/s)", vec![]),
        guides: vec![],
        strokes,
        markers,
        legend,
        fills: vec![],
        below: None,
    }
}

/// The controls the solution uses, as a legend.
fn controls(solution: &Solution) -> Vec<LegendEntry> {
    parts::control_legend(solution, "u", "m/s²", "coast, u = 0")
}

/// The guides of a chart over time: the zero line and the switch instants.
fn time_guides(solution: &Solution) -> Vec<Stroke> {
    let reach = parts::reach(
        solution
            .arcs()
            .iter()
            .flat_map(|arc| [arc.start.x, arc.start.v, arc.end.x, arc.end.v, arc.u]),
    );
    let mut guides = vec![parts::zero_line(solution.t_final())];
    guides.extend(parts::switch_guides(switch_times(solution), reach));
    guides
}

fn motion(solution: &Solution) -> Chart {
    let start = solution.problem().start();
    let mut position = Path::new(Point::new(0.0, start.x()));
    let mut velocity = Path::new(Point::new(0.0, start.v()));
    for arc in solution.arcs() {
        let half = (arc.t_end - arc.t_start) / 2.0;
        position.segments.push(Segment::Quad {
            control: Point::new(arc.t_start + half, arc.start.x + arc.start.v * half),
            end: Point::new(arc.t_end, arc.end.x),
        });
        velocity
            .segments
            .push(Segment::Line(Point::new(arc.t_end, arc.end.v)));
    }
    let chart = parts::motion_chart(position, velocity);
    Chart {
        title: headline(solution.t_final(), &switch_times(solution)),
        description: describe(solution, &chart.description),
        guides: time_guides(solution),
        ..chart
    }
}

fn control(solution: &Solution) -> Chart {
    let problem = solution.problem();
    Chart {
        title: headline(solution.t_final(), &switch_times(solution)),
        description: describe(solution, "The control u(t) over time"),
        x_axis: Axis::new("time t (s)", vec![0.0, solution.t_final()]),
        y_axis: Axis::new(
            "control u (m/s²)",
            vec![problem.u_min(), problem.u_max(), 0.0],
        ),
        guides: time_guides(solution),
        strokes: parts::control_steps(solution),
        markers: vec![],
        legend: controls(solution),
        fills: vec![],
        below: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_headline_counts_switches_in_words() {
        assert_eq!(
            headline(4.066013, &[2.36634]),
            "t_final 4.066 s, one switch at 2.366 s"
        );
        assert_eq!(headline(0.0, &[]), "t_final 0.000 s, no switch");
        assert_eq!(
            headline(7.0, &[2.0, 5.0]),
            "t_final 7.000 s, two switches at 2.000 s and 5.000 s"
        );
        assert_eq!(
            headline(7.0, &[1.0, 2.0, 5.0]),
            "t_final 7.000 s, three switches at 1.000 s, 2.000 s and 5.000 s"
        );
    }
}
