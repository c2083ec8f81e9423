//! The jerk-limited model's figures, drawn from a jerk [`Solution`]'s arcs.
//!
//! On an arc of constant jerk j lasting T, x(τ) = x₀ + v₀τ + a₀τ²/2 + jτ³/6 is a cubic, so
//! x(t) is one cubic Bézier with control points x₀ + v₀T/3 and x₁ − v₁T/3 at t₀ + T/3 and
//! t₀ + 2T/3; v(τ) = v₀ + a₀τ + jτ²/2 is a parabola, one quadratic Bézier over time and in
//! the (v, a) plane (a is linear in τ), with control point P₀ + (T/2)·P₀′; a(t) is a line.
//! The comparison sets a(t) beside the double integrator's bang-bang u(t) for the same move.

use crate::control::Arcs;
use crate::control::jerk::{Arc, Solution};
use crate::control::{self, ControlBounds, PhaseState, VelocityLimits};
use crate::figure::parts::{self, control_colour};
use crate::figure::ticks::fixed3;
use crate::figure::{Axis, Chart, Dash, LegendEntry, Marker, Path, Point, Segment, Stroke};

parts::model_charts! {
    /// The jerk model's charts.
    JerkChart of Solution, described by describe, titled then with_guides {
        /// The (v, a) plane.
        Phase = "phase" => phase,
        /// x(t) and v(t).
        Motion = "motion" => motion,
        /// a(t).
        Acceleration = "acceleration" => acceleration,
        /// The control, j(t).
        Control = "control" => control,
        /// a(t) beside the double integrator's bang-bang u(t) for the same move.
        Compare = "compare" => compare,
    }
}

/// The switch guides on every chart over time.
fn with_guides(chart: JerkChart, solution: &Solution, mut drawn: Chart) -> Chart {
    if chart != JerkChart::Phase {
        drawn.guides.extend(switch_guides(solution));
    }
    drawn
}

fn describe(solution: &Solution, chart: &str) -> String {
    let problem = solution.problem();
    let pieces = parts::control_words(solution.arcs(), "j", "m/s³");
    let nothing = "The start is the target at rest: nothing to do.";
    let plan = parts::plan(&pieces, "jerk", nothing);
    format!(
        "{chart} of the time-optimal jerk-limited move, |j| ≤ {} m/s³, from x0 = {} m, \
         v0 = {} m/s, a0 = {} m/s² to rest at x = {} m. {plan} It arrives at t_final = {} s.",
        fixed3(problem.j_max()),
        fixed3(problem.x0()),
        fixed3(problem.v0()),
        fixed3(problem.a0()),
        fixed3(problem.x_target()),
        fixed3(solution.t_final())
    )
}

fn switch_guides(solution: &Solution) -> Vec<Stroke> {
    let ends = |arc: &Arc| [arc.start.x, arc.start.v, arc.start.a, arc.end.x, arc.u];
    parts::time_guides(solution, ends, None)
}

fn phase(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let strokes = solution
        .arcs()
        .iter()
        .map(|arc| {
            let half = (arc.t_end - arc.t_start) / 2.0;
            Stroke {
                path: Path {
                    start: Point::new(arc.start.v, arc.start.a),
                    segments: vec![Segment::Quad {
                        control: Point::new(
                            arc.start.v + arc.start.a * half,
                            arc.start.a + arc.u * half,
                        ),
                        end: Point::new(arc.end.v, arc.end.a),
                    }],
                },
                colour: control_colour(arc.u),
                width: 3.0,
                dash: Dash::Solid,
            }
        })
        .collect();
    Chart {
        description: "The (v, a) plane (velocity across, acceleration up)".to_owned(),
        x_axis: Axis::new("velocity v (m/s)", vec![0.0]),
        y_axis: Axis::new("acceleration a (m/s²)", vec![0.0]),
        strokes,
        markers: vec![
            Marker {
                at: Point::new(problem.v0(), problem.a0()),
                colour: "c-x",
                label: "start".to_owned(),
                ring: false,
                time: None,
            },
            Marker {
                at: Point::new(0.0, 0.0),
                colour: "c-curve",
                label: "rest".to_owned(),
                ring: true,
                time: None,
            },
        ],
        legend: jerk_legend(solution),
        ..Chart::default()
    }
}

fn jerk_legend(solution: &Solution) -> Vec<LegendEntry> {
    parts::control_legend(solution, "j", "m/s³", "j = 0 (at a limit)")
}

fn motion(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let mut position = Path::new(Point::new(0.0, problem.x0()));
    let mut velocity = Path::new(Point::new(0.0, problem.v0()));
    for arc in solution.arcs() {
        let duration = arc.t_end - arc.t_start;
        let (third, half) = (duration / 3.0, duration / 2.0);
        position.segments.push(Segment::Cubic {
            c1: Point::new(arc.t_start + third, arc.start.x + arc.start.v * third),
            c2: Point::new(arc.t_end - third, arc.end.x - arc.end.v * third),
            end: Point::new(arc.t_end, arc.end.x),
        });
        velocity.segments.push(Segment::Quad {
            control: Point::new(arc.t_start + half, arc.start.v + arc.start.a * half),
            end: Point::new(arc.t_end, arc.end.v),
        });
    }
    parts::motion_chart(position, velocity)
}

fn acceleration(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let mut path = Path::new(Point::new(0.0, problem.a0()));
    for arc in solution.arcs() {
        path.segments
            .push(Segment::Line(Point::new(arc.t_end, arc.end.a)));
    }
    let mut include = vec![0.0];
    if let Some(a_max) = problem.a_max() {
        include.extend([-a_max, a_max]);
    }
    Chart {
        description: "The acceleration a(t) over time".to_owned(),
        x_axis: Axis::new("time t (s)", vec![0.0]),
        y_axis: Axis::new("acceleration a (m/s²)", include),
        strokes: vec![Stroke {
            path,
            colour: "c-overlay",
            width: 2.5,
            dash: Dash::Solid,
        }],
        legend: vec![LegendEntry {
            label: "acceleration a (m/s²)".to_owned(),
            colour: "c-overlay",
            dash: Dash::Solid,
        }],
        ..Chart::default()
    }
}

fn control(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let strokes = parts::control_steps(solution);
    Chart {
        description: "The jerk j(t), the control, over time".to_owned(),
        x_axis: Axis::new("time t (s)", vec![0.0, solution.t_final()]),
        y_axis: Axis::new(
            "jerk j (m/s³)",
            vec![-problem.j_max(), problem.j_max(), 0.0],
        ),
        strokes,
        legend: jerk_legend(solution),
        ..Chart::default()
    }
}

/// The double integrator's time-optimal move for the same start, target and velocity limit,
/// with u_max the acceleration limit (or the S-curve's peak |a| when there is none), as the
/// page compares them; `None` when there is no such bound (a move at rest).
pub fn bang_bang(solution: &Solution) -> Option<control::Solution> {
    let problem = solution.problem();
    let peak = solution
        .arcs()
        .iter()
        .flat_map(|arc| [arc.start.a.abs(), arc.end.a.abs()])
        .fold(0.0, f64::max);
    let u_max = problem.a_max().unwrap_or(peak);
    let limits = match problem.v_max() {
        Some(v_max) => Some(VelocityLimits::new(-v_max, v_max).ok()?),
        None => None,
    };
    let double = control::Problem::general(
        PhaseState::start(problem.x0(), problem.v0()).ok()?,
        PhaseState::target(problem.x_target(), 0.0).ok()?,
        ControlBounds::new(-u_max, u_max).ok()?,
        limits,
    )
    .ok()?;
    control::solve(&double).ok()
}

fn compare(solution: &Solution) -> Chart {
    let mut chart = acceleration(solution);
    chart.description =
        "The acceleration a(t) of the S-curve beside the bang-bang control u(t) of the double \
         integrator for the same move"
            .to_owned();
    chart.y_axis.label = "a, u (m/s²)".to_owned();
    chart.legend = vec![LegendEntry {
        label: "S-curve acceleration a (m/s²)".to_owned(),
        colour: "c-overlay",
        dash: Dash::Solid,
    }];
    if let Some(bang) = bang_bang(solution) {
        let mut steps = Path::new(Point::new(
            0.0,
            bang.arcs().first().map_or(0.0, |arc| arc.u),
        ));
        for arc in bang.arcs() {
            steps
                .segments
                .push(Segment::Line(Point::new(arc.t_start, arc.u)));
            steps
                .segments
                .push(Segment::Line(Point::new(arc.t_end, arc.u)));
        }
        // Under the S-curve, dashed, so that each shows where they meet.
        chart.strokes.insert(
            0,
            Stroke {
                path: steps,
                colour: "c-minus",
                width: 2.0,
                dash: Dash::Dashed,
            },
        );
        let u_max = bang.problem().u_max();
        chart.y_axis.include.extend([-u_max, u_max]);
        chart.x_axis.include.push(bang.t_final());
        chart.legend.push(LegendEntry {
            label: format!(
                "bang-bang u(t), u_max {} m/s²: t_final {} s",
                fixed3(u_max),
                fixed3(bang.t_final())
            ),
            colour: "c-minus",
            dash: Dash::Dashed,
        });
    }
    chart
}
