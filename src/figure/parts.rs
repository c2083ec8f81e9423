//! The pieces every model's charts are built from: the colour of a control, the guides at
//! the switch instants, a piecewise-constant control drawn as steps, a legend of the
//! controls used, and the position-and-velocity pair of series.

use super::ticks::fixed3;
use super::{Dash, LegendEntry, Path, Point, Stroke};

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
pub fn control_legend(
    values: impl IntoIterator<Item = f64>,
    symbol: &str,
    unit: &str,
    at_rest: &str,
) -> Vec<LegendEntry> {
    let mut seen: Vec<f64> = Vec::new();
    for value in values {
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

/// x(t) solid and v(t) dashed, in the page's colours for them, and their legend.
pub fn motion_series(position: Path, velocity: Path) -> (Vec<Stroke>, Vec<LegendEntry>) {
    let series = [
        (position, "c-x", Dash::Solid, "position x (m)"),
        (velocity, "c-v", Dash::Dashed, "velocity v (m/s)"),
    ];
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
