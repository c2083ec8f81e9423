//! The harmonic oscillator's figures (x″ + ω²x = u), drawn from a [`Solution`]'s arcs.
//!
//! On an arc of constant u the state turns clockwise at the rate ω about (u/ω², 0) in the
//! (x, v/ω) plane, so in that plane each arc is an arc of a circle, one SVG `A`, and so is
//! each semicircle of the switching curve. Over time x(t) and v(t) are sinusoids, which no
//! Bézier is exactly: they are cubic Hermite pieces of at most π/8 of phase, within
//! 6.2·10⁻⁵ of the amplitude ([`parts::hermite`]), as the page draws them.

use crate::control::Arcs;
use crate::control::oscillator::{Arc, Solution, rotate};
use crate::figure::parts::{self, control_colour};
use crate::figure::ticks::fixed3;
use crate::figure::{Axis, Chart, Dash, LegendEntry, Path, Point, Segment, Stroke};

/// The most switches a figure draws: past it a chart is a blur of arcs, and its SVG
/// megabytes. The endpoint refuses larger ones with a 422 naming the start.
pub const MAX_FIGURE_SWITCHES: usize = 1000;

parts::model_charts! {
    /// The oscillator's charts.
    OscillatorChart of Solution, described by describe, titled then with_guides {
        /// The (x, v/ω) plane with the switching curve.
        Phase = "phase" => phase,
        /// x(t) and v(t).
        Motion = "motion" => motion,
        /// u(t).
        Control = "control" => control,
    }
}

/// The zero line and the switch guides on every chart over time.
fn with_guides(chart: OscillatorChart, solution: &Solution, mut drawn: Chart) -> Chart {
    if chart != OscillatorChart::Phase {
        let ends = |arc: &Arc| [arc.start.x, arc.start.v, arc.end.x, arc.end.v, arc.u];
        let guides = parts::time_guides(solution, ends, Some(solution.t_final()));
        drawn.guides.extend(guides);
    }
    drawn
}

/// How many pieces of the control `<desc>` spells out before it summarizes the rest.
const SPELLED_OUT: usize = 6;

fn describe(solution: &Solution, chart: &str) -> String {
    let problem = solution.problem();
    let arcs = solution.arcs();
    let pieces = parts::control_words(arcs.iter().take(SPELLED_OUT), "u", "m/s²");
    let plan = match arcs.len() {
        0 => "The start is the origin at rest: nothing to do.".to_owned(),
        n if n <= SPELLED_OUT => format!("The time-optimal control is {}.", pieces.join(", then ")),
        n => format!(
            "The time-optimal control is {}, and so on: {} switches in all, every π/ω = {} s.",
            pieces.join(", then "),
            n - 1,
            fixed3(std::f64::consts::PI / problem.omega())
        ),
    };
    format!(
        "{chart} of the time-optimal control of the harmonic oscillator x″ + ω²x = u, \
         ω = {} rad/s, |u| ≤ {} m/s², from x0 = {} m, v0 = {} m/s to rest at the origin. \
         {plan} It arrives at t_final = {} s.",
        fixed3(problem.omega()),
        fixed3(problem.u_max()),
        fixed3(problem.x0()),
        fixed3(problem.v0()),
        fixed3(solution.t_final())
    )
}

/// The arc in the (x, v/ω) plane: clockwise about (u/ω², 0), by ω·(t_end − t_start).
fn circle(arc: &Arc, omega: f64) -> Path {
    let centre = Point::new(arc.u / (omega * omega), 0.0);
    let start = Point::new(arc.start.x, arc.start.v / omega);
    Path {
        start,
        segments: vec![Segment::Circle {
            centre,
            radius: (start.x - centre.x).hypot(start.y),
            end: Point::new(arc.end.x, arc.end.v / omega),
            counter_clockwise: false,
            large: omega * (arc.t_end - arc.t_start) > std::f64::consts::PI,
        }],
    }
}

fn phase(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let omega = problem.omega();
    // The curve runs out past the path: draw the semicircles that reach the x range the
    // path sweeps (each of its circles, whole) and the origin.
    let (x_lo, x_hi) = solution.arcs().iter().fold(
        (problem.x0().min(0.0), problem.x0().max(0.0)),
        |(lo, hi), arc| {
            let c = arc.u / (omega * omega);
            let r = (arc.start.x - c).hypot(arc.start.v / omega);
            (lo.min(c - r), hi.max(c + r))
        },
    );
    // Each semicircle of the switching curve, on the side where v has the sign of −u:
    // below the axis (counter-clockwise from its west end) for u > 0, above it for u < 0.
    let mut strokes: Vec<Stroke> = solution
        .switching_curve()
        .iter()
        .filter(|arc| arc.x_center - arc.radius <= x_hi && arc.x_center + arc.radius >= x_lo)
        .map(|arc| Stroke {
            path: Path {
                start: Point::new(arc.x_center - arc.radius, 0.0),
                segments: vec![Segment::Circle {
                    centre: Point::new(arc.x_center, 0.0),
                    radius: arc.radius,
                    end: Point::new(arc.x_center + arc.radius, 0.0),
                    counter_clockwise: arc.u > 0.0,
                    large: false,
                }],
            },
            colour: "c-curve",
            width: 1.75,
            dash: Dash::Dashed,
        })
        .collect();
    strokes.extend(solution.arcs().iter().map(|arc| Stroke {
        path: circle(arc, omega),
        colour: control_colour(arc.u),
        width: 3.0,
        dash: Dash::Solid,
    }));
    let markers = parts::phase_markers(
        Point::new(problem.x0(), problem.v0() / omega),
        solution
            .arcs()
            .iter()
            .skip(1)
            .map(|arc| (arc.t_start, Point::new(arc.start.x, arc.start.v / omega))),
        Point::new(0.0, 0.0),
    );
    let legend = parts::phase_legend(controls(solution));
    Chart {
        description: "The phase plane (position x across, v/ω up)".to_owned(),
        x_axis: Axis::new("position x (m)", vec![0.0]),
        y_axis: Axis::new("v/ω (m)", vec![0.0]),
        strokes,
        markers,
        legend,
        ..Chart::default()
    }
}

fn controls(solution: &Solution) -> Vec<LegendEntry> {
    parts::control_legend(solution, "u", "m/s²", "u = 0")
}

fn motion(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let omega = problem.omega();
    let mut position = Path::new(Point::new(0.0, problem.x0()));
    let mut velocity = Path::new(Point::new(0.0, problem.v0()));
    for arc in solution.arcs() {
        let pieces = parts::sinusoid_pieces(omega, arc.t_end - arc.t_start);
        parts::hermite(&mut position, arc.t_start, arc.t_end, pieces, |t| {
            let state = rotate(arc, t, omega);
            (state.x, state.v)
        });
        parts::hermite(&mut velocity, arc.t_start, arc.t_end, pieces, |t| {
            let state = rotate(arc, t, omega);
            (state.v, arc.u - omega * omega * state.x)
        });
    }
    parts::motion_chart(position, velocity)
}

fn control(solution: &Solution) -> Chart {
    let u_max = solution.problem().u_max();
    Chart {
        description: "The control u(t) over time".to_owned(),
        x_axis: Axis::new("time t (s)", vec![0.0, solution.t_final()]),
        y_axis: Axis::new("control u (m/s²)", vec![-u_max, u_max, 0.0]),
        strokes: parts::control_steps(solution),
        legend: controls(solution),
        ..Chart::default()
    }
}
