//! Figures: a chart of a solution as an SVG document, and that SVG as a PNG.
//!
//! Nothing here knows about HTTP. A model's chart (the double integrator's [`double`];
//! each other model's `chart` module in its folder of [`crate::http::models`]) turns a
//! solution into a [`Chart`]: paths in the chart's own coordinates, markers, a legend, a title that
//! carries the headline numbers. [`Chart::svg`] lays it out and writes it; [`png::render`]
//! rasterizes that same SVG with a font bundled into the binary.
//!
//! Every curve is drawn exactly, from the solution's arcs, never sampled into a polyline:
//! a piece of constant control is a parabola in the phase plane and over time, which is one
//! quadratic Bézier (`Q`); a cubic over time (the jerk model's position) is one `C`; an arc
//! of a circle is one elliptical arc (`A`), since the axes' scales map a circle to an
//! axis-aligned ellipse. The plot's mapping is affine, and Bézier control points and arc
//! radii map with it, so the drawing is exact at any size.
//!
//! The colours are the page's ([`palette`], read from `static/styles.css`), so a figure
//! looks like the chart it stands for.

mod clip;
pub mod double;
pub mod palette;
pub(crate) mod parts;
pub mod png;
pub mod pool;
mod svg;
pub(crate) mod switching;
pub(crate) mod ticks;

pub use palette::{Palette, Theme};

/// The largest width or height of a figure, in px.
pub const MAX_SIDE: u32 = 4096;

/// A point in the chart's coordinates (x across, y up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub x: f64,
    pub y: f64,
}

impl Point {
    pub fn new(x: f64, y: f64) -> Point {
        Point { x, y }
    }
}

/// One piece of a path, from where the previous piece ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// A straight line to the point.
    Line(Point),
    /// A quadratic Bézier: the parabola through the current point and `end` whose tangents
    /// meet at `control`.
    Quad { control: Point, end: Point },
    /// A cubic Bézier.
    Cubic { c1: Point, c2: Point, end: Point },
    /// An arc of the circle about `centre` of radius `radius` (in the chart's units, the
    /// same on both axes), to `end`, counter-clockwise (y up) or clockwise, the long way
    /// round or the short one.
    Circle {
        centre: Point,
        radius: f64,
        end: Point,
        counter_clockwise: bool,
        large: bool,
    },
}

/// A path: a start and its pieces.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    pub start: Point,
    pub segments: Vec<Segment>,
}

impl Path {
    pub fn new(start: Point) -> Path {
        Path {
            start,
            segments: Vec::new(),
        }
    }

    /// A straight line from `from` to `to`.
    pub fn line(from: Point, to: Point) -> Path {
        Path {
            start: from,
            segments: vec![Segment::Line(to)],
        }
    }

    /// The point where the path ends.
    pub fn end(&self) -> Point {
        self.segments.last().map_or(self.start, Segment::end)
    }
}

impl Segment {
    /// The point where the piece ends.
    pub fn end(&self) -> Point {
        match *self {
            Segment::Line(end)
            | Segment::Quad { end, .. }
            | Segment::Cubic { end, .. }
            | Segment::Circle { end, .. } => end,
        }
    }
}

/// How a stroke is dashed, as the page dashes the same series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
}

/// A stroked path in one of the palette's colours (a custom property's name, without `--`).
#[derive(Debug, Clone, PartialEq)]
pub struct Stroke {
    pub path: Path,
    pub colour: &'static str,
    pub width: f64,
    pub dash: Dash,
}

/// A marked point: the start, a switch, the target.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub at: Point,
    pub colour: &'static str,
    pub label: String,
    /// A hollow ring (the target) rather than a filled dot.
    pub ring: bool,
    /// The instant the marker stands for (a switch), written as its `data-t` so that a
    /// reader of the SVG gets it to the last digit.
    pub time: Option<f64>,
}

/// A region filled with a palette colour at the palette's `--region-alpha`: σ's sign
/// shaded the way the control goes. The path is closed back to its start.
#[derive(Debug, Clone, PartialEq)]
pub struct Fill {
    pub path: Path,
    pub colour: &'static str,
}

/// A legend entry: a short line of the series' colour and dash, and its name.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendEntry {
    pub label: String,
    pub colour: &'static str,
    pub dash: Dash,
}

/// An axis: its label (with the unit) and, optionally, a range that must be shown.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Axis {
    pub label: String,
    pub include: Vec<f64>,
}

impl Axis {
    /// An axis labelled `label`, showing at least the values in `include`.
    pub fn new(label: &str, include: Vec<f64>) -> Axis {
        Axis {
            label: label.to_owned(),
            include,
        }
    }
}

/// A chart, in its own coordinates: what to draw and what it says.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chart {
    /// The headline, with the numbers ("t_final 4.066 s, one switch at 2.366 s").
    pub title: String,
    /// What the figure shows, in words, for a reader who cannot see it (`<desc>`).
    pub description: String,
    pub x_axis: Axis,
    pub y_axis: Axis,
    /// Drawn first, under everything: thin guides (an axis through zero, a switch instant).
    pub guides: Vec<Stroke>,
    pub strokes: Vec<Stroke>,
    pub markers: Vec<Marker>,
    pub legend: Vec<LegendEntry>,
    /// Drawn under the guides: shaded regions.
    pub fills: Vec<Fill>,
    /// A second plot under this one on the same x axis (σ over the control): its y axis,
    /// fills, guides, strokes, markers and legend are drawn, and its x axis's label under
    /// it; its title and description are not (this chart's say what both show).
    pub below: Option<Box<Chart>>,
}

/// A figure's size and theme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub theme: Theme,
}

impl Chart {
    /// The chart as a standalone SVG document of `frame`'s size.
    pub fn svg(&self, frame: Frame) -> String {
        svg::write(self, frame)
    }
}

/// Text escaped for markup (SVG or HTML character data, or a quoted attribute value),
/// `'` written as `apostrophe` (`&apos;` in XML, `&#39;` in HTML).
pub(crate) fn escape_markup(text: &str, apostrophe: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str(apostrophe),
            c => out.push(c),
        }
    }
    out
}

/// The smallest and largest value of a coordinate of a quadratic Bézier (p0, p1, p2).
fn quad_range(p0: f64, p1: f64, p2: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (p0.min(p2), p0.max(p2));
    let denominator = p0 - 2.0 * p1 + p2;
    if denominator != 0.0 {
        let s = (p0 - p1) / denominator;
        if s > 0.0 && s < 1.0 {
            let value = (1.0 - s) * (1.0 - s) * p0 + 2.0 * s * (1.0 - s) * p1 + s * s * p2;
            lo = lo.min(value);
            hi = hi.max(value);
        }
    }
    (lo, hi)
}

/// The smallest and largest value of a coordinate of a cubic Bézier (p0 … p3): the ends
/// and the roots in (0, 1) of the derivative, a quadratic.
fn cubic_range(p0: f64, p1: f64, p2: f64, p3: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (p0.min(p3), p0.max(p3));
    // B'(s)/3 = a s² + b s + c
    let a = -p0 + 3.0 * p1 - 3.0 * p2 + p3;
    let b = 2.0 * (p0 - 2.0 * p1 + p2);
    let c = p1 - p0;
    let mut roots = [f64::NAN; 2];
    if a.abs() <= 1e-12 * (b.abs() + c.abs()) {
        if b != 0.0 {
            roots[0] = -c / b;
        }
    } else {
        let discriminant = b * b - 4.0 * a * c;
        if discriminant >= 0.0 {
            let q = -0.5 * (b + b.signum() * discriminant.sqrt());
            roots = [q / a, if q != 0.0 { c / q } else { f64::NAN }];
        }
    }
    for s in roots {
        if s > 0.0 && s < 1.0 {
            let r = 1.0 - s;
            let value =
                r * r * r * p0 + 3.0 * r * r * s * p1 + 3.0 * r * s * s * p2 + s * s * s * p3;
            lo = lo.min(value);
            hi = hi.max(value);
        }
    }
    (lo, hi)
}

/// The angle of `p` about `centre`, in [0, 2π).
fn angle(centre: Point, p: Point) -> f64 {
    let a = (p.y - centre.y).atan2(p.x - centre.x);
    if a < 0.0 {
        a + std::f64::consts::TAU
    } else {
        a
    }
}

/// The exact bounding box of a path: (x_lo, x_hi, y_lo, y_hi).
fn path_box(path: &Path) -> (f64, f64, f64, f64) {
    let mut area = (path.start.x, path.start.x, path.start.y, path.start.y);
    let mut include = |(x_lo, x_hi): (f64, f64), (y_lo, y_hi): (f64, f64)| {
        area = (
            area.0.min(x_lo),
            area.1.max(x_hi),
            area.2.min(y_lo),
            area.3.max(y_hi),
        );
    };
    let mut from = path.start;
    for segment in &path.segments {
        match *segment {
            Segment::Line(end) => include((end.x, end.x), (end.y, end.y)),
            Segment::Quad { control, end } => include(
                quad_range(from.x, control.x, end.x),
                quad_range(from.y, control.y, end.y),
            ),
            Segment::Cubic { c1, c2, end } => include(
                cubic_range(from.x, c1.x, c2.x, end.x),
                cubic_range(from.y, c1.y, c2.y, end.y),
            ),
            Segment::Circle {
                centre,
                radius,
                end,
                counter_clockwise,
                large: _,
            } => {
                include((end.x, end.x), (end.y, end.y));
                // The circle's extreme points (east, north, west, south) that the arc passes.
                let (a0, a1) = (angle(centre, from), angle(centre, end));
                let sweep = if counter_clockwise { a1 - a0 } else { a0 - a1 };
                let sweep = if sweep <= 0.0 {
                    sweep + std::f64::consts::TAU
                } else {
                    sweep
                };
                for k in 0..4 {
                    let at = k as f64 * std::f64::consts::FRAC_PI_2;
                    let offset = if counter_clockwise { at - a0 } else { a0 - at };
                    let offset = offset.rem_euclid(std::f64::consts::TAU);
                    if offset < sweep {
                        let (sin, cos) = at.sin_cos();
                        let p = Point::new(centre.x + radius * cos, centre.y + radius * sin);
                        include((p.x, p.x), (p.y, p.y));
                    }
                }
            }
        }
        from = segment.end();
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quadratic_box_reaches_the_vertex() {
        // x(τ) = 2τ − τ², τ in [0, 2]: from 0 up to 1 and back; control (2, ...).
        assert_eq!(quad_range(0.0, 2.0, 0.0), (0.0, 1.0));
        assert_eq!(quad_range(0.0, 1.0, 2.0), (0.0, 2.0));
    }

    #[test]
    fn a_cubic_box_reaches_its_turning_points() {
        // B(s) with control values 0, 3, −3, 0: 9s(1−s)(1−2s); extremes at s = (3 ∓ √3)/6.
        let (lo, hi) = cubic_range(0.0, 3.0, -3.0, 0.0);
        let s = (3.0 - 3f64.sqrt()) / 6.0;
        let peak = 9.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
        assert!(
            (hi - peak).abs() < 1e-12 && (lo + peak).abs() < 1e-12,
            "{lo} {hi}"
        );
    }

    #[test]
    fn a_half_circle_box_includes_the_top() {
        let path = Path {
            start: Point::new(1.0, 0.0),
            segments: vec![Segment::Circle {
                centre: Point::new(0.0, 0.0),
                radius: 1.0,
                end: Point::new(-1.0, 0.0),
                counter_clockwise: true,
                large: false,
            }],
        };
        let (x_lo, x_hi, y_lo, y_hi) = path_box(&path);
        assert_eq!((x_lo, x_hi), (-1.0, 1.0));
        assert!(y_lo.abs() < 1e-15 && (y_hi - 1.0).abs() < 1e-15);
        let clockwise = Path {
            segments: vec![Segment::Circle {
                centre: Point::new(0.0, 0.0),
                radius: 1.0,
                end: Point::new(-1.0, 0.0),
                counter_clockwise: false,
                large: false,
            }],
            ..path
        };
        let (_, _, y_lo, y_hi) = path_box(&clockwise);
        assert!((y_lo + 1.0).abs() < 1e-15 && y_hi.abs() < 1e-15);
    }
}
