//! The many-axes figures: `path`, the tool's path in the plane of the first two axes
//! for none, time and phase synchronization at once, and `motion`, the first two axes'
//! velocities over time for the synchronization asked.
//!
//! Between two consecutive arc boundaries of either axis, each position is a polynomial
//! of degree at most 3 in t, so the planar path P(t) = (x₁, x₂) is one cubic Bézier:
//! P(t₀), P(t₀) + (T/3)·P′(t₀), P(t₁) − (T/3)·P′(t₁), P(t₁), with P′ = (v₁, v₂). A
//! velocity is a polynomial of degree at most 2 over t: one quadratic Bézier per piece,
//! with control point (t₀ + T/2, v(t₀) + (T/2)·a(t₀)). Both are exact.

use super::AxesRequest;
use crate::control::axes::{self, Problem, Solution, Synchronization};
use crate::figure::ticks::fixed3;
use crate::figure::{Axis, Chart, Dash, LegendEntry, Marker, Path, Point, Segment, Stroke};
use crate::http::contract::error::ApiError;
use crate::http::contract::params::{FromParams, FromQuery, Params};
use crate::http::contract::response::documented_by_spec;
use crate::http::contract::spec::Operation;
use crate::http::endpoints::figure::{self, RenderPool};
use axum::response::{IntoResponse, Response};

/// The figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxesChart {
    Path,
    Motion,
}

impl AxesChart {
    pub const ALL: [AxesChart; 2] = [AxesChart::Path, AxesChart::Motion];

    pub fn name(self) -> &'static str {
        match self {
            AxesChart::Path => "path",
            AxesChart::Motion => "motion",
        }
    }
}

/// The three synchronizations, each in its colour and dash.
const STYLES: [(Synchronization, &str, Dash); 3] = [
    (Synchronization::None, "c-curve", Dash::Dotted),
    (Synchronization::Time, "c-plus", Dash::Solid),
    (Synchronization::Phase, "c-overlay", Dash::Dashed),
];

/// Every instant where an arc of the first two axes begins or ends, and t_final.
fn boundaries(solution: &Solution) -> Vec<f64> {
    let mut times: Vec<f64> = solution
        .axes
        .iter()
        .take(2)
        .flat_map(|axis| axis.arcs.iter().map(|arc| arc.t_end))
        .collect();
    times.push(0.0);
    times.push(solution.t_final);
    times.sort_by(f64::total_cmp);
    times.dedup();
    times
}

/// The first two axes' path in their plane (a lone axis moves along x₁).
fn planar(solution: &Solution) -> Path {
    let at = |t: f64| {
        let first = solution.axes[0].state_at(t);
        let second = solution.axes.get(1).map(|axis| axis.state_at(t));
        let (x2, v2) = second.map_or((0.0, 0.0), |s| (s.x, s.v));
        (Point::new(first.x, x2), (first.v, v2))
    };
    let times = boundaries(solution);
    let mut path = Path::new(at(0.0).0);
    for pair in times.windows(2) {
        let (t0, t1) = (pair[0], pair[1]);
        let third = (t1 - t0) / 3.0;
        let (p0, d0) = at(t0);
        let (p1, d1) = end_of(solution, t1);
        path.segments.push(Segment::Cubic {
            c1: Point::new(p0.x + third * d0.0, p0.y + third * d0.1),
            c2: Point::new(p1.x - third * d1.0, p1.y - third * d1.1),
            end: p1,
        });
    }
    path
}

/// Position and velocity of the first two axes at the end of the arcs that end at `t`
/// (the arc's own end state, not the next arc's start).
fn end_of(solution: &Solution, t: f64) -> (Point, (f64, f64)) {
    let state = |k: usize| {
        solution.axes.get(k).map(|axis| {
            axis.arcs
                .iter()
                .find(|arc| arc.t_start < t && t <= arc.t_end)
                .map_or_else(
                    || axis.state_at(t),
                    |arc| crate::control::jerk::JerkState::from_tuple(arc.state_at(t)),
                )
        })
    };
    let first = state(0).unwrap_or_default();
    let second = state(1).unwrap_or_default();
    (Point::new(first.x, second.x), (first.v, second.v))
}

fn solved_as(problem: &Problem, sync: Synchronization) -> Result<Solution, axes::AxesError> {
    axes::solve(&problem.with_synchronization(sync))
}

/// The path chart: none, time and phase at once.
fn path_chart(problem: &Problem, solutions: &[(Synchronization, Solution)]) -> Chart {
    let mut chart = Chart {
        x_axis: Axis {
            label: "x₁ (m)".to_owned(),
            include: Vec::new(),
        },
        y_axis: Axis {
            label: "x₂ (m)".to_owned(),
            include: Vec::new(),
        },
        ..Chart::default()
    };
    let mut words = Vec::new();
    for (sync, solution) in solutions {
        let Some(&(_, colour, dash)) = STYLES.iter().find(|(s, _, _)| s == sync) else {
            continue;
        };
        chart.strokes.push(Stroke {
            path: planar(solution),
            colour,
            width: 2.5,
            dash,
        });
        let label = format!("{} {} s", sync.name(), fixed3(solution.t_final));
        words.push(label.clone());
        chart.legend.push(LegendEntry {
            label,
            colour,
            dash,
        });
    }
    let axes = problem.axes();
    let x2 = |k: usize, f: fn(&axes::Axis) -> f64| axes.get(k).map_or(0.0, f);
    chart.markers.push(Marker {
        at: Point::new(axes[0].x0, x2(1, |a| a.x0)),
        colour: "c-curve",
        label: "start".to_owned(),
        ring: false,
        time: None,
    });
    chart.markers.push(Marker {
        at: Point::new(axes[0].x_target, x2(1, |a| a.x_target)),
        colour: "c-marker-ring",
        label: "target".to_owned(),
        ring: true,
        time: None,
    });
    chart.title = format!("The path of the first two axes: {}", words.join(", "));
    chart.description = format!(
        "The tool's path in the plane of axes 1 and 2 from the start to the target, for each synchronization: {}. Phase synchronization keeps to the straight line; time synchronization arrives together on a curved path; none lets each axis finish alone.",
        words.join(", ")
    );
    chart
}

/// v(t) of the first two axes.
fn motion_chart(solution: &Solution) -> Chart {
    let mut chart = Chart {
        x_axis: Axis {
            label: "t (s)".to_owned(),
            include: vec![0.0, solution.t_final],
        },
        y_axis: Axis {
            label: "v (m/s)".to_owned(),
            include: vec![0.0],
        },
        ..Chart::default()
    };
    let times = |k: usize| {
        let mut times: Vec<f64> = solution.axes[k].arcs.iter().map(|arc| arc.t_end).collect();
        times.insert(0, 0.0);
        times.push(solution.t_final);
        times.sort_by(f64::total_cmp);
        times.dedup();
        times
    };
    for (k, (colour, dash)) in [("c-x", Dash::Solid), ("c-v", Dash::Dashed)]
        .into_iter()
        .enumerate()
        .take(solution.axes.len())
    {
        let axis = &solution.axes[k];
        let mut path = Path::new(Point::new(0.0, axis.state_at(0.0).v));
        for pair in times(k).windows(2) {
            let (t0, t1) = (pair[0], pair[1]);
            let start = axis.state_at(t0);
            let end = axis
                .arcs
                .iter()
                .find(|arc| arc.t_start < t1 && t1 <= arc.t_end)
                .map_or(axis.state_at(t1).v, |arc| arc.state_at(t1).1);
            let half = 0.5 * (t1 - t0);
            path.segments.push(Segment::Quad {
                control: Point::new(t0 + half, start.v + half * start.a),
                end: Point::new(t1, end),
            });
        }
        chart.strokes.push(Stroke {
            path,
            colour,
            width: 2.5,
            dash,
        });
        chart.legend.push(LegendEntry {
            label: format!(
                "v{} (axis {}, alone {} s)",
                k + 1,
                k + 1,
                fixed3(axis.t_min)
            ),
            colour,
            dash,
        });
    }
    chart.title = format!(
        "Velocities, {} synchronization: t_final {} s",
        solution.synchronization.name(),
        fixed3(solution.t_final)
    );
    chart.description = format!(
        "The velocity of axes 1 and 2 over time with {} synchronization, arriving at {} s; each axis alone would take its own least time, given in the legend.",
        solution.synchronization.name(),
        fixed3(solution.t_final)
    );
    chart
}

/// The figure's parameters: the problem (query form) and the frame.
#[derive(Debug, Clone)]
pub struct AxesFigureRequest {
    pub request: AxesRequest,
    pub frame: crate::figure::Frame,
}

impl FromParams for AxesFigureRequest {
    const OPERATION: &'static Operation = &super::parameters::AXES_FIGURE;
    fn from_params(params: &mut Params) -> Result<AxesFigureRequest, ApiError> {
        let problem = super::request::from_lists(params)?;
        Ok(AxesFigureRequest {
            request: AxesRequest {
                problem,
                naming: super::request::Naming::Lists,
                samples: 0,
                csv: false,
            },
            frame: figure::frame(params)?,
        })
    }
}
documented_by_spec!(AxesFigureRequest, "AxesFigureRequest");

/// The file names of `/axes/figure/{file}`.
pub struct AxesFigureFile;

impl utoipa::PartialSchema for AxesFigureFile {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        figure::file_schema(&AxesChart::ALL.map(AxesChart::name))
    }
}

impl utoipa::ToSchema for AxesFigureFile {
    fn name() -> std::borrow::Cow<'static, str> {
        std::borrow::Cow::Borrowed("AxesFigureFile")
    }
}

/// The chart for a problem: the three paths, or the asked synchronization's velocities.
pub fn chart(kind: AxesChart, request: &AxesRequest) -> Result<Chart, ApiError> {
    let problem = &request.problem;
    match kind {
        AxesChart::Motion => Ok(motion_chart(&request.solved()?)),
        AxesChart::Path => {
            // A duration one of the other synchronizations cannot keep (the straight line
            // is slower) leaves that path out; the one asked must be solvable.
            let mut solutions = Vec::with_capacity(3);
            for (sync, _, _) in STYLES {
                match solved_as(problem, sync) {
                    Ok(solution) => solutions.push((sync, solution)),
                    Err(error) if sync == problem.synchronization() => {
                        return Err(request.naming.refused(&error));
                    }
                    Err(_) => {}
                }
            }
            Ok(path_chart(problem, &solutions))
        }
    }
}

/// A chart of the many-axes move, as SVG or PNG.
///
/// `path` (the tool's path in the plane of axes 1 and 2, for none, time and phase
/// synchronization at once; a given duration applies to time and phase) or `motion`
/// (v(t) of axes 1 and 2 for the synchronization asked). The parameters are the GET
/// form of `/axes/solve`, with the image's `width`, `height` and `theme`.
#[utoipa::path(
    get,
    path = "/axes/figure/{file}",
    tag = "figures",
    params(
        ("file" = inline(AxesFigureFile), Path, description = "The chart and the format: path or motion, .svg or .png"),
        AxesFigureRequest
    ),
    responses(
        (status = 200, description = "The figure", content((String = "image/svg+xml"), (Vec<u8> = "image/png"))),
        (status = 404, description = "No figure of that name", body = crate::http::contract::error::ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter, or a problem the axes cannot solve (see /axes/solve)", body = crate::http::contract::error::ProblemBody, content_type = "application/problem+json"),
        (status = 503, description = "Every PNG renderer is busy (Retry-After)", body = crate::http::contract::error::ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn axes_figure(
    axum::extract::Path(file): axum::extract::Path<String>,
    axum::Extension(pool): axum::Extension<RenderPool>,
    FromQuery(request): FromQuery<AxesFigureRequest>,
) -> Response {
    let (kind, format) = match figure::parse_file(&file, &AxesChart::ALL, AxesChart::name) {
        Ok(found) => found,
        Err(err) => return err.into_response(),
    };
    let chart = match chart(kind, &request.request) {
        Ok(chart) => chart,
        Err(err) => return err.into_response(),
    };
    figure::answer(
        move || chart,
        format,
        request.frame,
        &format!("bangbang-axes-{file}"),
        &pool,
    )
    .await
}

/// The chart of this model's link preview: the three paths.
pub fn preview_chart(params: &mut Params) -> Option<Chart> {
    let request = AxesFigureRequest::from_params(params).ok()?;
    chart(AxesChart::Path, &request.request).ok()
}
