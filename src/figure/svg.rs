//! The SVG writer: lays a [`Chart`] out in a frame (title, legend, axes, ticks, the plot)
//! and writes every path with the command that draws it exactly.
//!
//! Sizes scale with the frame (a 1600×1000 figure is an 800×500 one at twice the size),
//! so a figure reads the same at any size. Coordinates are written to a thousandth of a
//! pixel.

use super::palette::{Paint, Palette};
use super::{Chart, Dash, Frame, Path, Point, Segment, Stroke, path_box};
use std::fmt::Write;

mod markers;
mod panel;

/// The font the figure names first: the one bundled for PNG rendering, then what a
/// browser showing the SVG has.
pub const FONT_FAMILY: &str = "DejaVu Sans, Verdana, Arial, sans-serif";

/// The frame the layout's lengths below are given in px of: another frame scales them
/// all by `k`, its width's or its height's ratio to this one's (the smaller), within
/// [`SCALE_RANGE`].
const REFERENCE_FRAME: (f64, f64) = (800.0, 500.0);
const SCALE_RANGE: (f64, f64) = (0.5, 5.0);
/// The title's font size, and every other text's.
const TITLE_SIZE: f64 = 15.0;
const TEXT_SIZE: f64 = 12.0;
/// The margins around the plots: the title and the legend above, the y axis's ticks and
/// label on the left, the x axis's below.
const MARGIN_TOP: f64 = 60.0;
const MARGIN_LEFT: f64 = 62.0;
const MARGIN_RIGHT: f64 = 18.0;
const MARGIN_BOTTOM: f64 = 46.0;
/// The space between a chart and the one below it, and their shares of the height.
const PANEL_GAP: f64 = 14.0;
const PANEL_SHARES: [f64; 2] = [0.56, 0.44];
/// The data ranges are padded by these fractions of their span on each side.
const X_PADDING: f64 = 0.04;
const Y_PADDING: f64 = 0.08;
/// The baselines of the title and of the legend's row.
const TITLE_BASELINE: f64 = 24.0;
const LEGEND_BASELINE: f64 = 46.0;
/// A legend entry: the sample of its line (its length, width and height above the
/// baseline), its label's start after the sample's, and the space before the next.
const LEGEND_SAMPLE_LENGTH: f64 = 22.0;
const LEGEND_SAMPLE_WIDTH: f64 = 2.5;
const LEGEND_SAMPLE_RISE: f64 = 4.0;
const LEGEND_LABEL_OFFSET: f64 = 28.0;
const LEGEND_ENTRY_GAP: f64 = 18.0;

/// The plot's rectangle in px and the map from chart coordinates into it.
struct Plot {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: (f64, f64),
    y: (f64, f64),
}

impl Plot {
    fn px(&self, p: Point) -> (f64, f64) {
        (
            self.left + (p.x - self.x.0) / (self.x.1 - self.x.0) * self.width,
            self.top + self.height - (p.y - self.y.0) / (self.y.1 - self.y.0) * self.height,
        )
    }

    /// Pixels per chart unit, across and up.
    fn scale(&self) -> (f64, f64) {
        (
            self.width / (self.x.1 - self.x.0),
            self.height / (self.y.1 - self.y.0),
        )
    }
}

/// A range padded by `fraction` of its span on each side; an empty span gets a unit
/// (or a tenth of the value) either side, so that a point still lies inside.
fn padded((lo, hi): (f64, f64), fraction: f64) -> (f64, f64) {
    if !lo.is_finite() || !hi.is_finite() || lo > hi {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    if span <= f64::EPSILON * lo.abs().max(hi.abs()) || span == 0.0 {
        let half = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - half, hi + half);
    }
    let pad = span * fraction;
    // Beyond the f64 range the padding is dropped rather than overflowing.
    let padded = (lo - pad, hi + pad);
    if padded.0.is_finite() && padded.1.is_finite() && (padded.1 - padded.0).is_finite() {
        padded
    } else {
        (lo, hi)
    }
}

fn finite_path(path: &Path) -> bool {
    let finite = |p: &Point| p.x.is_finite() && p.y.is_finite();
    finite(&path.start)
        && path.segments.iter().all(|segment| match segment {
            Segment::Line(end) => finite(end),
            Segment::Quad { control, end } => finite(control) && finite(end),
            Segment::Cubic { c1, c2, end } => finite(c1) && finite(c2) && finite(end),
            Segment::Circle {
                centre,
                radius,
                end,
                ..
            } => finite(centre) && radius.is_finite() && finite(end),
        })
}

/// The chart's extent: every stroke, every marker and the axes' `include` values.
fn extent(chart: &Chart) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = x;
    let mut include = |(x_lo, x_hi, y_lo, y_hi): (f64, f64, f64, f64)| {
        x = (x.0.min(x_lo), x.1.max(x_hi));
        y = (y.0.min(y_lo), y.1.max(y_hi));
    };
    for stroke in chart.strokes.iter().filter(|s| finite_path(&s.path)) {
        include(path_box(&stroke.path));
    }
    for marker in &chart.markers {
        if marker.at.x.is_finite() && marker.at.y.is_finite() {
            include((marker.at.x, marker.at.x, marker.at.y, marker.at.y));
        }
    }
    for &value in chart.x_axis.include.iter().filter(|v| v.is_finite()) {
        x = (x.0.min(value), x.1.max(value));
    }
    for &value in chart.y_axis.include.iter().filter(|v| v.is_finite()) {
        y = (y.0.min(value), y.1.max(value));
    }
    (x, y)
}

/// Text as XML character data or an attribute value.
fn escape(text: &str) -> String {
    super::escape_markup(text, "&apos;")
}

/// A number as an SVG coordinate: three decimals, no "-0".
fn n(value: f64) -> String {
    let text = format!("{value:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    match text {
        "-0" | "" => "0".to_owned(),
        text => text.to_owned(),
    }
}

fn paint_attributes(kind: &str, paint: &Paint) -> String {
    if paint.opacity < 1.0 {
        format!(
            r#"{kind}="{}" {kind}-opacity="{}""#,
            paint.hex,
            n(paint.opacity)
        )
    } else {
        format!(r#"{kind}="{}""#, paint.hex)
    }
}

/// The `d` attribute of a path in the plot.
fn path_data(path: &Path, plot: &Plot) -> String {
    let (sx, sy) = plot.scale();
    let mut d = String::new();
    let (x, y) = plot.px(path.start);
    let _ = write!(d, "M{} {}", n(x), n(y));
    for segment in &path.segments {
        match *segment {
            Segment::Line(end) => {
                let (x, y) = plot.px(end);
                let _ = write!(d, "L{} {}", n(x), n(y));
            }
            Segment::Quad { control, end } => {
                let ((cx, cy), (x, y)) = (plot.px(control), plot.px(end));
                let _ = write!(d, "Q{} {} {} {}", n(cx), n(cy), n(x), n(y));
            }
            Segment::Cubic { c1, c2, end } => {
                let ((ax, ay), (bx, by), (x, y)) = (plot.px(c1), plot.px(c2), plot.px(end));
                let _ = write!(
                    d,
                    "C{} {} {} {} {} {}",
                    n(ax),
                    n(ay),
                    n(bx),
                    n(by),
                    n(x),
                    n(y)
                );
            }
            Segment::Circle {
                radius,
                end,
                counter_clockwise,
                large,
                ..
            } => {
                // SVG's sweep-flag 1 turns toward +y, which is down on the screen:
                // clockwise as the reader sees it. The chart's y is up, so its
                // counter-clockwise arc (as the reader sees it too) is sweep-flag 0.
                let (x, y) = plot.px(end);
                let _ = write!(
                    d,
                    "A{} {} 0 {} {} {} {}",
                    n(radius * sx),
                    n(radius * sy),
                    u8::from(large),
                    u8::from(!counter_clockwise),
                    n(x),
                    n(y)
                );
            }
        }
    }
    d
}

fn dash_attribute(dash: Dash, k: f64) -> String {
    match dash {
        Dash::Solid => String::new(),
        Dash::Dashed => format!(r#" stroke-dasharray="{} {}""#, n(7.0 * k), n(4.0 * k)),
        Dash::Dotted => format!(
            r#" stroke-dasharray="{} {}" stroke-linecap="round""#,
            n(0.5 * k),
            n(4.0 * k)
        ),
    }
}

fn stroke_element(out: &mut String, stroke: &Stroke, plot: &Plot, palette: &Palette, k: f64) {
    if !finite_path(&stroke.path) {
        return;
    }
    let _ = writeln!(
        out,
        r#"<path d="{}" fill="none" {} stroke-width="{}" stroke-linejoin="round"{}/>"#,
        path_data(&stroke.path, plot),
        paint_attributes("stroke", &palette.paint(stroke.colour)),
        n(stroke.width * k),
        dash_attribute(stroke.dash, k)
    );
}

/// A rough width of a line of text in the bundled font, to place the legend's entries.
fn text_width(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * size * 0.6
}

/// The figure of `chart` (and of the chart below it, if any) in `frame`.
pub fn write(chart: &Chart, frame: Frame) -> String {
    let palette = Palette::of(frame.theme);
    let (w, h) = (f64::from(frame.width), f64::from(frame.height));
    let k = (w / REFERENCE_FRAME.0)
        .min(h / REFERENCE_FRAME.1)
        .clamp(SCALE_RANGE.0, SCALE_RANGE.1);
    let panels: Vec<&Chart> = std::iter::once(chart)
        .chain(chart.below.as_deref())
        .collect();
    let plots = layout(&panels, frame, k);
    let mut out = String::with_capacity(8192);
    header(&mut out, chart, frame, palette, k);
    legend(&mut out, &panels, palette, k);
    let last = panels.len() - 1;
    for (index, (panel, plot)) in panels.iter().zip(&plots).enumerate() {
        let x_axis = (index == last).then_some(panels[last].x_axis.label.as_str());
        panel::write(&mut out, panel, plot, palette, k, x_axis, index);
    }
    out.push_str("</svg>\n");
    out
}

/// The plots' rectangles, one under the other: the chart's, and the one's under it on
/// the same x axis if any. The upper one gets a little more of the height, and both the
/// x range of the two.
fn layout(panels: &[&Chart], frame: Frame, k: f64) -> Vec<Plot> {
    let (w, h) = (f64::from(frame.width), f64::from(frame.height));
    let top = MARGIN_TOP * k;
    let (left, right, bottom) = (MARGIN_LEFT * k, MARGIN_RIGHT * k, MARGIN_BOTTOM * k);
    let x = panels
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |x, panel| {
            let (lo, hi) = extent(panel).0;
            (x.0.min(lo), x.1.max(hi))
        });
    let gap = PANEL_GAP * k;
    let height = (h - top - bottom).max(1.0);
    let shares: &[f64] = if panels.len() > 1 {
        &PANEL_SHARES
    } else {
        &[1.0]
    };
    let usable = if panels.len() > 1 {
        (height - gap).max(2.0)
    } else {
        height
    };
    let mut plot_top = top;
    panels
        .iter()
        .zip(shares)
        .map(|(panel, share)| {
            let plot = Plot {
                left,
                top: plot_top,
                width: (w - left - right).max(1.0),
                height: (usable * share).max(1.0),
                x: padded(x, X_PADDING),
                y: padded(extent(panel).1, Y_PADDING),
            };
            plot_top += plot.height + gap;
            plot
        })
        .collect()
}

/// The opening of the figure: the `svg` element, the title and description it is
/// labelled by, the background, and the title as text at the top.
fn header(out: &mut String, chart: &Chart, frame: Frame, palette: &Palette, k: f64) {
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" role="img" aria-labelledby="figure-title figure-desc" font-family="{FONT_FAMILY}">"#,
        frame.width, frame.height, frame.width, frame.height
    );
    let _ = writeln!(
        out,
        r#"<title id="figure-title">{}</title>"#,
        escape(&chart.title)
    );
    let _ = writeln!(
        out,
        r#"<desc id="figure-desc">{}</desc>"#,
        escape(&chart.description)
    );
    let _ = writeln!(
        out,
        r#"<rect width="{}" height="{}" {}/>"#,
        frame.width,
        frame.height,
        paint_attributes("fill", &palette.paint("chart-bg"))
    );
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" font-size="{}" font-weight="bold" {}>{}</text>"#,
        n(MARGIN_LEFT * k),
        n(TITLE_BASELINE * k),
        n(TITLE_SIZE * k),
        paint_attributes("fill", &palette.paint("chart-title")),
        escape(&chart.title)
    );
}

/// The legend, one row under the title: each panel's entries in turn, a sample of the
/// line and its label.
fn legend(out: &mut String, panels: &[&Chart], palette: &Palette, k: f64) {
    let text = paint_attributes("fill", &palette.paint("chart-text"));
    let text_size = TEXT_SIZE * k;
    let mut at = MARGIN_LEFT * k;
    for entry in panels.iter().flat_map(|panel| &panel.legend) {
        let y = LEGEND_BASELINE * k;
        let _ = writeln!(
            out,
            r#"<path d="M{} {}h{}" {} stroke-width="{}"{}/>"#,
            n(at),
            n(y - LEGEND_SAMPLE_RISE * k),
            n(LEGEND_SAMPLE_LENGTH * k),
            paint_attributes("stroke", &palette.paint(entry.colour)),
            n(LEGEND_SAMPLE_WIDTH * k),
            dash_attribute(entry.dash, k)
        );
        let _ = writeln!(
            out,
            r#"<text x="{}" y="{}" font-size="{}" {text}>{}</text>"#,
            n(at + LEGEND_LABEL_OFFSET * k),
            n(y),
            n(text_size),
            escape(&entry.label)
        );
        at += LEGEND_LABEL_OFFSET * k + text_width(&entry.label, text_size) + LEGEND_ENTRY_GAP * k;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_are_short_and_never_negative_zero() {
        assert_eq!(n(1.0), "1");
        assert_eq!(n(-0.0001), "0");
        assert_eq!(n(12.3456), "12.346");
        assert_eq!(n(-2.5), "-2.5");
    }

    #[test]
    fn text_is_escaped() {
        assert_eq!(escape(r#"a<b & "c"'"#), "a&lt;b &amp; &quot;c&quot;&apos;");
    }

    #[test]
    fn an_empty_range_is_widened_around_its_value() {
        assert_eq!(padded((0.0, 0.0), 0.1), (-1.0, 1.0));
        assert_eq!(padded((5.0, 5.0), 0.1), (4.5, 5.5));
        assert_eq!(padded((f64::INFINITY, f64::NEG_INFINITY), 0.1), (-1.0, 1.0));
        let (lo, hi) = padded((-f64::MAX, f64::MAX), 0.1);
        assert!(lo.is_finite() && hi.is_finite());
    }

    #[test]
    fn labels_of_markers_close_together_do_not_cover_each_other() {
        use crate::figure::{Marker, Point, Theme};
        let marker = |x: f64, label: &str| Marker {
            at: Point::new(x, 0.0),
            colour: "c-switch",
            label: label.to_owned(),
            ring: false,
            time: None,
        };
        let chart = Chart {
            x_axis: crate::figure::Axis {
                label: "x".into(),
                include: vec![0.0, 10.0],
            },
            y_axis: crate::figure::Axis {
                label: "y".into(),
                include: vec![-1.0, 1.0],
            },
            markers: vec![
                marker(5.0, "first label"),
                marker(5.01, "second label"),
                marker(5.02, "third label"),
                marker(5.03, "fourth label"),
            ],
            ..Chart::default()
        };
        let svg = write(
            &chart,
            Frame {
                width: 800,
                height: 500,
                theme: Theme::Light,
            },
        );
        let drawn = ["first", "second", "third", "fourth"]
            .iter()
            .filter(|word| svg.contains(&format!(">{word} label<")))
            .count();
        // Right, left and below: three places, and the fourth label is left out.
        assert_eq!(drawn, 3, "{svg}");
    }
}
