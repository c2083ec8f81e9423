//! The pieces every model's charts are built from: the colour of a control, the guides at
//! the switch instants, a piecewise-constant control drawn as steps, a legend of the
//! controls used, the position-and-velocity pair of series, the controls in words, the
//! headline and the switching chart.

use super::double::headline;
use super::switching;
use super::ticks::fixed3;
use super::{Axis, Chart, Dash, LegendEntry, Marker, Path, Point, Segment, Stroke};
use crate::control::arc::{Arc, Arcs};
use crate::control::certificate::{Costate, Uncertified};

/// The palette's colour for a control: pushing, braking, or at rest on a limit.
pub fn control_colour(value: f64) -> &'static str {
    if value > 0.0 {
        "c-plus"
    } else if value < 0.0 {
        "c-minus"
    } else {
        "c-curve"
    }
}

/// Thin dotted verticals at the switch instants, reaching ±`reach` (the plot clips them).
pub fn switch_guides(times: impl IntoIterator<Item = f64>, reach: f64) -> Vec<Stroke> {
    times
        .into_iter()
        .map(|t| Stroke {
            path: Path::line(Point::new(t, -reach), Point::new(t, reach)),
            colour: "c-switch",
            width: 1.0,
            dash: Dash::Dotted,
        })
        .collect()
}

/// A reach beyond every value a chart of these magnitudes shows: four times the largest.
pub fn reach(values: impl IntoIterator<Item = f64>) -> f64 {
    values
        .into_iter()
        .fold(1.0f64, |reach, value| reach.max(value.abs()))
        * 4.0
}

/// The line v = 0 (or u = 0) across the time axis, and well past both ends.
pub fn zero_line(t_final: f64) -> Stroke {
    let span = t_final.max(1.0);
    Stroke {
        path: Path::line(Point::new(-span, 0.0), Point::new(2.0 * span, 0.0)),
        colour: "chart-axis",
        width: 1.0,
        dash: Dash::Solid,
    }
}

/// The control of `solution` over time, as [`steps`].
pub fn control_steps<A: Arcs>(solution: &A) -> Vec<Stroke> {
    steps(
        solution
            .arcs()
            .iter()
            .map(|arc| (arc.t_start, arc.t_end, arc.u)),
    )
}

/// A piecewise-constant control from its pieces `(t_start, t_end, value)`: a bar of the
/// control's colour per piece, joined at each switch by a thin vertical.
pub fn steps(pieces: impl IntoIterator<Item = (f64, f64, f64)>) -> Vec<Stroke> {
    let mut strokes = Vec::new();
    let mut previous: Option<f64> = None;
    for (t_start, t_end, value) in pieces {
        if let Some(before) = previous {
            strokes.push(Stroke {
                path: Path::line(Point::new(t_start, before), Point::new(t_start, value)),
                colour: "c-switch",
                width: 1.5,
                dash: Dash::Solid,
            });
        }
        strokes.push(Stroke {
            path: Path::line(Point::new(t_start, value), Point::new(t_end, value)),
            colour: control_colour(value),
            width: 3.0,
            dash: Dash::Solid,
        });
        previous = Some(value);
    }
    strokes
}

/// One legend entry per control used, in order of first use: `symbol = +3.000 unit`, or
/// `at_rest` for 0.
pub fn control_legend<A: Arcs>(
    solution: &A,
    symbol: &str,
    unit: &str,
    at_rest: &str,
) -> Vec<LegendEntry> {
    let mut seen: Vec<f64> = Vec::new();
    for value in solution.arcs().iter().map(|arc| arc.u) {
        if !seen.contains(&value) {
            seen.push(value);
        }
    }
    seen.into_iter()
        .map(|value| LegendEntry {
            label: if value == 0.0 {
                at_rest.to_owned()
            } else if value > 0.0 {
                format!("{symbol} = +{} {unit}", fixed3(value))
            } else {
                format!("{symbol} = {} {unit}", fixed3(value))
            },
            colour: control_colour(value),
            dash: Dash::Solid,
        })
        .collect()
}

/// The motion chart: x(t) solid and v(t) dashed, in the page's colours for them, with
/// their legend, over time from 0.
pub fn motion_chart(position: Path, velocity: Path) -> Chart {
    let (strokes, legend) = series([
        (position, "c-x", Dash::Solid, "position x (m)"),
        (velocity, "c-v", Dash::Dashed, "velocity v (m/s)"),
    ]);
    Chart {
        description: "Position x(t) and velocity v(t) over time".to_owned(),
        x_axis: Axis::new("time t (s)", vec![0.0]),
        y_axis: Axis::new("x (m), v (m/s)", vec![0.0]),
        strokes,
        legend,
        ..Chart::default()
    }
}

/// Series of a chart, each a path in a colour and dash with its label, as strokes and
/// their legend.
pub fn series<const N: usize>(
    series: [(Path, &'static str, Dash, &str); N],
) -> (Vec<Stroke>, Vec<LegendEntry>) {
    let legend = series
        .iter()
        .map(|(_, colour, dash, label)| LegendEntry {
            label: (*label).to_owned(),
            colour,
            dash: *dash,
        })
        .collect();
    let strokes = series
        .into_iter()
        .map(|(path, colour, dash, _)| Stroke {
            path,
            colour,
            width: 2.5,
            dash,
        })
        .collect();
    (strokes, legend)
}

/// A phase plane's markers: the start, each switch `(t, point)` labelled with its
/// instant, and the target as a ring.
pub fn phase_markers(
    start: Point,
    switches: impl IntoIterator<Item = (f64, Point)>,
    target: Point,
) -> Vec<Marker> {
    let mut markers = vec![Marker {
        at: start,
        colour: "c-x",
        label: "start".to_owned(),
        ring: false,
        time: None,
    }];
    markers.extend(switches.into_iter().map(|(t, at)| Marker {
        at,
        colour: "c-switch",
        label: format!("switch, t = {} s", fixed3(t)),
        ring: false,
        time: Some(t),
    }));
    markers.push(Marker {
        at: target,
        colour: "c-curve",
        label: "target".to_owned(),
        ring: true,
        time: None,
    });
    markers
}

/// A phase plane's legend: the switching curve, dashed, then the controls used.
pub fn phase_legend(controls: Vec<LegendEntry>) -> Vec<LegendEntry> {
    let mut legend = vec![LegendEntry {
        label: "switching curve".to_owned(),
        colour: "c-curve",
        dash: Dash::Dashed,
    }];
    legend.extend(controls);
    legend
}

/// The most pieces one arc of a sinusoid is cut into.
const MAX_PIECES: usize = 4096;

/// The pieces a sinusoid of angular frequency `omega` needs over `duration`: at most π/8
/// of its phase each, so the Hermite cubics of [`hermite`] stay within 6.2·10⁻⁵ of its
/// amplitude (h⁴/384 for a piece of phase h), under a pixel at any size a figure may have.
pub fn sinusoid_pieces(omega: f64, duration: f64) -> usize {
    let pieces = (omega * duration / (std::f64::consts::PI / 8.0)).ceil();
    if pieces.is_finite() && pieces >= 1.0 {
        (pieces as usize).min(MAX_PIECES)
    } else {
        1
    }
}

/// Appends to `path` the smooth quantity `at(t) = (value, slope)` over [t0, t1] as `pieces`
/// cubic Béziers: on each piece the cubic Hermite curve through both ends with both
/// slopes, whose control points are y₀ + h·y₀′/3 and y₁ − h·y₁′/3 at a third of the way
/// in from each end. It is exact for a polynomial of degree three or less.
pub fn hermite(path: &mut Path, t0: f64, t1: f64, pieces: usize, at: impl Fn(f64) -> (f64, f64)) {
    let count = pieces.max(1);
    let mut a = t0;
    let (mut ya, mut da) = at(a);
    for k in 1..=count {
        let b = if k == count {
            t1
        } else {
            t0 + (t1 - t0) * k as f64 / count as f64
        };
        let (yb, db) = at(b);
        let third = (b - a) / 3.0;
        path.segments.push(Segment::Cubic {
            c1: Point::new(a + third, ya + third * da),
            c2: Point::new(b - third, yb - third * db),
            end: Point::new(b, yb),
        });
        (a, ya, da) = (b, yb, db);
    }
}

/// The plan in words for a chart's `<desc>`: "The time-optimal {what} is {pieces, then
/// …}.", or `nothing` where there are no pieces (the start is the target).
pub fn plan(pieces: &[String], what: &str, nothing: &str) -> String {
    if pieces.is_empty() {
        return nothing.to_owned();
    }
    format!("The time-optimal {what} is {}.", pieces.join(", then "))
}

/// Each arc's control in words for a chart's `<desc>`:
/// `{symbol} = {u} {unit} from {t_start} s to {t_end} s`.
pub fn control_words<'a, S: 'a>(
    arcs: impl IntoIterator<Item = &'a Arc<S>>,
    symbol: &str,
    unit: &str,
) -> Vec<String> {
    arcs.into_iter()
        .map(|arc| {
            format!(
                "{symbol} = {} {unit} from {} s to {} s",
                fixed3(arc.u),
                fixed3(arc.t_start),
                fixed3(arc.t_end)
            )
        })
        .collect()
}

/// The switching chart of `solution`: its certificate's switching function drawn over
/// the model's `control` chart, described by `describe`.
pub fn switching_chart<A: Arcs, const N: usize, C: Costate<N>>(
    solution: &A,
    certificate: Result<C, Uncertified>,
    control: Chart,
    describe: impl Fn(&str) -> String,
) -> Chart {
    let arcs = solution.arcs().iter();
    let controls = arcs.map(|arc| (arc.t_start, arc.t_end, arc.u)).collect();
    switching::of(certificate, controls, control, describe)
}

/// `chart` with the headline every model's charts share (t_final and the switch
/// instants of `solution`) and its description put in words by `describe`.
pub fn titled<A: Arcs>(solution: &A, mut chart: Chart, describe: impl Fn(&str) -> String) -> Chart {
    let switch_times: Vec<f64> = solution.switch_times().collect();
    chart.title = headline(solution.t_final(), &switch_times);
    chart.description = describe(&chart.description);
    chart
}

/// The guides of a chart over time: the zero line out to `zero_until` (when given),
/// then the verticals at the switches of `solution`, reaching past every value that
/// `values` reads off its arcs.
pub fn time_guides<A: Arcs, const K: usize>(
    solution: &A,
    values: impl Fn(&Arc<A::State>) -> [f64; K],
    zero_until: Option<f64>,
) -> Vec<Stroke> {
    let reach = reach(solution.arcs().iter().flat_map(values));
    let zero = zero_until.map(zero_line);
    zero.into_iter()
        .chain(switch_guides(solution.switch_times(), reach))
        .collect()
}

/// A model's charts: the enum (its own charts, then `Switching`, the switching function
/// σ(t) above the control), `ALL` in the order a figure's URL lists them, each one's
/// `name` in that URL, `drawable` (the switching function needs the answer's certificate)
/// and `chart`. Each own chart is drawn by its function; with `titled then finish`, it
/// gets the headline ([`titled`]) and then `finish(chart, solution, drawn)` (the switch
/// guides, say). The switching chart is drawn on the control chart ([`switching_chart`]).
macro_rules! model_charts {
    (
        $(#[$meta:meta])*
        $chart:ident of $solution:ty, described by $describe:path $(, titled then $finish:path)? {
            $($(#[$doc:meta])* $variant:ident = $name:literal => $draw:path,)+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $chart {
            $($(#[$doc])* $variant,)+
            /// The switching function σ(t) above the control (needs the answer's certificate).
            Switching,
        }

        impl $chart {
            /// Every chart, by the name a figure's URL gives it.
            pub const ALL: [$chart; [$($name,)+ "switching"].len()] =
                [$($chart::$variant,)+ $chart::Switching];

            pub fn name(self) -> &'static str {
                match self {
                    $($chart::$variant => $name,)+
                    $chart::Switching => "switching",
                }
            }

            /// Why this chart cannot be drawn for `solution`: the switching function needs
            /// the answer's certificate.
            pub fn drawable(
                self,
                solution: &$solution,
            ) -> Result<(), $crate::control::certificate::Uncertified> {
                match self {
                    $chart::Switching => solution.certificate().map(|_| ()),
                    _ => Ok(()),
                }
            }

            /// The chart of `solution`.
            pub fn chart(self, solution: &$solution) -> $crate::figure::Chart {
                let words = |chart: &str| $describe(solution, chart);
                let drawn = match self {
                    $($chart::$variant => $draw(solution),)+
                    $chart::Switching => {
                        let control = $chart::Control.chart(solution);
                        let certificate = solution.certificate();
                        return $crate::figure::parts::switching_chart(
                            solution,
                            certificate,
                            control,
                            words,
                        );
                    }
                };
                $(let drawn = $finish(self, solution, $crate::figure::parts::titled(solution, drawn, words));)?
                drawn
            }
        }
    };
}
pub(crate) use model_charts;

#[cfg(test)]
mod tests {
    use super::*;

    /// The point of a cubic Bézier from `p0` at the parameter `s`.
    fn on_cubic(p0: Point, segment: &Segment, s: f64) -> Point {
        let Segment::Cubic { c1, c2, end } = *segment else {
            panic!("a cubic");
        };
        let r = 1.0 - s;
        let mix = |a: f64, b: f64, c: f64, d: f64| {
            r * r * r * a + 3.0 * r * r * s * b + 3.0 * r * s * s * c + s * s * s * d
        };
        Point::new(mix(p0.x, c1.x, c2.x, end.x), mix(p0.y, c1.y, c2.y, end.y))
    }

    #[test]
    fn hermite_pieces_of_a_sinusoid_stay_within_its_bound_and_a_cubic_is_exact() {
        let omega = 3.0;
        let duration = 5.0;
        let pieces = sinusoid_pieces(omega, duration);
        assert_eq!(
            pieces,
            (omega * duration / (std::f64::consts::PI / 8.0)).ceil() as usize
        );
        let mut path = Path::new(Point::new(0.0, 0.0));
        hermite(&mut path, 0.0, duration, pieces, |t| {
            ((omega * t).sin(), omega * (omega * t).cos())
        });
        assert_eq!(path.segments.len(), pieces);
        let mut from = path.start;
        let mut worst: f64 = 0.0;
        for segment in &path.segments {
            for k in 1..8 {
                let p = on_cubic(from, segment, f64::from(k) / 8.0);
                worst = worst.max((p.y - (omega * p.x).sin()).abs());
            }
            from = segment.end();
        }
        assert!(worst < 6.3e-5, "{worst}");
        assert!((path.end().x - duration).abs() < 1e-15);

        let cubic = |t: f64| (t * t * t - 2.0 * t, 3.0 * t * t - 2.0);
        let mut path = Path::new(Point::new(-1.0, cubic(-1.0).0));
        hermite(&mut path, -1.0, 2.0, 1, cubic);
        let p = on_cubic(path.start, &path.segments[0], 0.3);
        assert!((p.y - cubic(p.x).0).abs() < 1e-12, "{p:?}");
        assert_eq!(sinusoid_pieces(1.0, 0.0), 1);
        assert_eq!(sinusoid_pieces(f64::INFINITY, 1.0), 1);
        assert_eq!(sinusoid_pieces(1e9, 1e9), 4096);
    }
}
