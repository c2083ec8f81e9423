//! The swing-free crane's figures, drawn from a [`Solution`]'s arcs: the trolley's
//! position p(t), the load's sway q(t) beside the plain bang-bang move's, and the
//! trolley's acceleration u(t).
//!
//! On an arc of constant u the trolley's p(τ) = p₀ + v₀τ + uτ²/2 is a parabola, one
//! quadratic Bézier (`Q`) with its control point at (t₀ + T/2, p₀ + v₀T/2). The sway q is a
//! sinusoid about −u/ω², drawn as cubic Hermite pieces of at most π/8 of phase
//! ([`parts::hermite`]). Each chart runs on past the move to
//! [`Solution::watch_horizon`], with the trolley at rest, as the page shows it: the
//! swing-free load hangs still, and the plain move's load swings on.

use crate::control::Arcs;
use crate::control::crane::{Arc, CraneState, Solution};
use crate::figure::parts;
use crate::figure::ticks::fixed3;
use crate::figure::{Axis, Chart, Dash, LegendEntry, Path, Point, Segment, Stroke};

parts::model_charts! {
    /// The crane's charts.
    CraneChart of Solution, described by describe, titled then over_horizon {
        /// The trolley's position p(t).
        Position = "position" => position,
        /// The load's offset q(t) from below the trolley, and the plain move's.
        Sway = "sway" => sway,
        /// The trolley's acceleration u(t), the control.
        Control = "control" => control,
    }
}

/// Every chart runs over time to the [`horizon`], with the switch guides.
fn over_horizon(_: CraneChart, solution: &Solution, mut drawn: Chart) -> Chart {
    let ends = |arc: &Arc| [arc.start.p, arc.start.v, arc.start.q, arc.end.p, arc.u];
    let guides = parts::time_guides(solution, ends, Some(horizon(solution)));
    drawn.guides.extend(guides);
    drawn.x_axis = Axis::new("time t (s)", vec![0.0, horizon(solution)]);
    drawn
}

/// The end of every chart's time axis: the later of the two moves, and the watch after.
fn horizon(solution: &Solution) -> f64 {
    solution.watch_horizon()
}

fn describe(solution: &Solution, chart: &str) -> String {
    let problem = solution.problem();
    let pieces = parts::control_words(solution.arcs(), "u", "m/s²");
    let plain = solution.bang_bang();
    let rope = problem.length().map_or(String::new(), |length| {
        format!(", a rope of {} m", fixed3(length))
    });
    format!(
        "{chart} of the time-optimal swing-free move of a crane's trolley by x_target = {} m, \
         |u| ≤ {} m/s²{rope}, a sway frequency ω = {} rad/s: from rest to rest with no sway \
         left. The trolley's acceleration is {}. It arrives at t_final = {} s. The plain \
         bang-bang move takes {} s and leaves the load swinging ±{} m.",
        fixed3(problem.x_target()),
        fixed3(problem.a_max()),
        fixed3(problem.omega()),
        pieces.join(", then "),
        fixed3(solution.t_final()),
        fixed3(plain.t_final),
        fixed3(plain.residual_sway)
    )
}

fn position(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let mut path = Path::new(Point::new(0.0, 0.0));
    for arc in solution.arcs() {
        let half = (arc.t_end - arc.t_start) / 2.0;
        path.segments.push(Segment::Quad {
            control: Point::new(arc.t_start + half, arc.start.p + arc.start.v * half),
            end: Point::new(arc.t_end, arc.end.p),
        });
    }
    let end = path.end();
    path.segments
        .push(Segment::Line(Point::new(horizon(solution), end.y)));
    Chart {
        description: "The trolley's position p(t) over time".to_owned(),
        y_axis: Axis::new("trolley position p (m)", vec![0.0, problem.x_target()]),
        strokes: vec![Stroke {
            path,
            colour: "c-x",
            width: 2.5,
            dash: Dash::Solid,
        }],
        legend: vec![LegendEntry {
            label: "trolley position p (m)".to_owned(),
            colour: "c-x",
            dash: Dash::Solid,
        }],
        ..Chart::default()
    }
}

/// q(t) over pieces of constant acceleration `(t_start, t_end, u, state at t_start)`.
fn sway_path(pieces: &[(f64, f64, f64, CraneState)], omega: f64) -> Path {
    let mut path = Path::new(Point::new(0.0, 0.0));
    for &(t_start, t_end, u, from) in pieces {
        let count = parts::sinusoid_pieces(omega, t_end - t_start);
        parts::hermite(&mut path, t_start, t_end, count, |t| {
            let state = from.after(u, t - t_start, omega);
            (state.q, state.w)
        });
    }
    path
}

fn sway(solution: &Solution) -> Chart {
    let problem = solution.problem();
    let omega = problem.omega();
    let end = horizon(solution);
    let mut swing_free: Vec<(f64, f64, f64, CraneState)> = solution
        .arcs()
        .iter()
        .map(|arc| (arc.t_start, arc.t_end, arc.u, arc.start))
        .collect();
    if let Some(last) = solution.arcs().last() {
        // At rest at the target with no sway: the load hangs still.
        let rest = CraneState { v: 0.0, ..last.end };
        swing_free.push((last.t_end, end, 0.0, rest));
    }
    // The plain move, then the trolley at rest and the load swinging freely.
    let bang_bang: Vec<(f64, f64, f64, CraneState)> = solution
        .bang_bang_arcs(end)
        .iter()
        .map(|arc| (arc.t_start, arc.t_end, arc.u, arc.start))
        .collect();
    let residual = solution.bang_bang().residual_sway;
    let (strokes, legend) = parts::series([
        (
            sway_path(&swing_free, omega),
            "c-x",
            Dash::Solid,
            "swing-free move",
        ),
        (
            sway_path(&bang_bang, omega),
            "c-overlay",
            Dash::Dashed,
            "plain bang-bang move",
        ),
    ]);
    Chart {
        description: "The load's sway q(t), its offset from below the trolley, over time, \
                      beside the plain bang-bang move's"
            .to_owned(),
        y_axis: Axis::new("sway q (m)", vec![0.0, -residual, residual]),
        legend,
        strokes,
        ..Chart::default()
    }
}

fn control(solution: &Solution) -> Chart {
    let a_max = solution.problem().a_max();
    Chart {
        description: "The trolley's acceleration u(t), the control, over time".to_owned(),
        y_axis: Axis::new("acceleration u (m/s²)", vec![-a_max, a_max, 0.0]),
        strokes: parts::control_steps(solution),
        legend: parts::control_legend(solution, "u", "m/s²", "u = 0"),
        ..Chart::default()
    }
}
