//! The switching function's figure, for every model: σ(t) above the control on one time
//! axis, the maximum principle's reason for the control's shape.
//!
//! σ is drawn from its exact cubic pieces ([`sigma_pieces`](crate::control::certificate::sigma_pieces)):
//! each is one SVG `C`, σ itself where σ is a polynomial (a line for the double
//! integrator, a parabola for the jerk model), within 6.2·10⁻⁵ of the amplitude where it
//! has a sinusoid (the oscillator, the crane). Between σ and zero each arc is shaded in
//! its control's colour (σ > 0 under the lower bound, σ < 0 under the upper one), and each
//! switch is a marker on σ = 0 with its instant (`data-t`).

use super::parts::{self, control_colour};
use super::ticks::fixed3;
use super::{Axis, Chart, Dash, Fill, LegendEntry, Marker, Path, Point, Segment, Stroke};
use crate::control::certificate::{Costate, SigmaPiece, Uncertified, sigma_pieces};

/// The figure of an answer whose `costate` is `certificate` and whose arcs are `arcs`
/// (`(t_start, t_end, control)`), above its `control` chart; `describe` words the
/// model's problem and answer around what the figure shows. Without a certificate, the
/// control chart alone, its description saying why (the endpoints refuse that case).
pub fn of<const N: usize, C: Costate<N>>(
    certificate: Result<C, Uncertified>,
    arcs: Vec<(f64, f64, f64)>,
    mut control: Chart,
    describe: impl Fn(&str) -> String,
) -> Chart {
    let costate = match certificate {
        Ok(costate) => costate,
        Err(why) => {
            control.description = format!("{} No switching function: {why}.", control.description);
            return control;
        }
    };
    let pieces = sigma_pieces(&costate, arcs.iter().map(|&(t0, t1, _)| (t0, t1)));
    let name = C::SWITCHING_FUNCTION
        .replace("lambda_", "λ")
        .replace(" - ", " − ");
    let lambda: Vec<String> = costate
        .initial()
        .iter()
        .map(|value| fixed3(*value))
        .collect();
    let words = format!(
        "The switching function σ = {name} of the maximum principle, with λ(0) = ({}) for \
         the state ({}), above the control: σ > 0 where the control is at its lower bound, \
         σ < 0 where it is at its upper bound, and σ = 0 at each switch",
        lambda.join(", "),
        C::STATE.join(", ")
    );
    let sigma = Sigma {
        pieces: &pieces,
        switch_times: arcs.iter().skip(1).map(|&(t0, _, _)| t0).collect(),
        arcs,
        name: format!("σ = {name}"),
    };
    chart(&sigma, control, describe(&words))
}

/// What the σ panel needs besides its pieces.
struct Sigma<'a> {
    /// σ over [0, t_final], cut at every switch.
    pieces: &'a [SigmaPiece],
    /// The arcs, `(t_start, t_end, control)`, for the shading.
    arcs: Vec<(f64, f64, f64)>,
    switch_times: Vec<f64>,
    /// Which combination of the costate σ is, for the legend ("σ = λv").
    name: String,
}

/// The figure: σ above `control` (the model's own control chart, which keeps its guides
/// and legend), with the control chart's title and `description`.
fn chart(sigma: &Sigma, control: Chart, description: String) -> Chart {
    let t_final = sigma.pieces.last().map_or(0.0, |piece| piece.t1);
    let reach = parts::reach(
        sigma
            .pieces
            .iter()
            .flat_map(|piece| [piece.s0, piece.s1, piece.t1]),
    );
    let mut guides = vec![parts::zero_line(t_final)];
    guides.extend(parts::switch_guides(
        sigma.switch_times.iter().copied(),
        reach,
    ));
    let markers = sigma
        .switch_times
        .iter()
        .map(|&t| Marker {
            at: Point::new(t, 0.0),
            colour: "c-switch",
            label: format!("σ = 0 at t = {} s", fixed3(t)),
            ring: false,
            time: Some(t),
        })
        .collect();
    Chart {
        title: control.title.clone(),
        description,
        x_axis: control.x_axis.clone(),
        y_axis: Axis::new("switching function σ", vec![0.0]),
        guides,
        strokes: vec![Stroke {
            path: curve(sigma.pieces),
            colour: "c-curve",
            width: 2.5,
            dash: Dash::Solid,
        }],
        markers,
        legend: vec![LegendEntry {
            label: sigma.name.clone(),
            colour: "c-curve",
            dash: Dash::Solid,
        }],
        fills: shading(sigma),
        below: Some(Box::new(control)),
    }
}

fn cubic(piece: &SigmaPiece) -> Segment {
    let [c1, c2] = piece.controls();
    Segment::Cubic {
        c1: Point::new(c1.0, c1.1),
        c2: Point::new(c2.0, c2.1),
        end: Point::new(piece.t1, piece.s1),
    }
}

/// σ as one path of cubics.
fn curve(pieces: &[SigmaPiece]) -> Path {
    let start = pieces
        .first()
        .map_or(Point::new(0.0, 0.0), |piece| Point::new(piece.t0, piece.s0));
    Path {
        start,
        segments: pieces.iter().map(cubic).collect(),
    }
}

/// Between σ and zero, one region per arc in the colour of its control.
fn shading(sigma: &Sigma) -> Vec<Fill> {
    sigma
        .arcs
        .iter()
        .filter(|(_, _, u)| *u != 0.0)
        .filter_map(|&(t_start, t_end, u)| {
            let inside: Vec<&SigmaPiece> = sigma
                .pieces
                .iter()
                .filter(|piece| (t_start..=t_end).contains(&((piece.t0 + piece.t1) / 2.0)))
                .collect();
            let (first, last) = (inside.first()?, inside.last()?);
            let mut path = Path::new(Point::new(first.t0, 0.0));
            path.segments
                .push(Segment::Line(Point::new(first.t0, first.s0)));
            path.segments
                .extend(inside.iter().map(|piece| cubic(piece)));
            path.segments.push(Segment::Line(Point::new(last.t1, 0.0)));
            Some(Fill {
                path,
                colour: control_colour(u),
            })
        })
        .collect()
}
