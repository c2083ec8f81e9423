//! `/figure/{file}` and `/jerk/figure/{file}`: a chart of a solution as an image, SVG or
//! PNG, at an address that names the problem, so a figure is always the exact answer to
//! its parameters (see [`crate::figure`] for the drawing).
//!
//! The parameters are those of the model's `/solve` with `width`, `height` and `theme`;
//! bad input gets the same problem+json as `/solve`, never an image of an error.
//!
//! A PNG is rasterized on the render pool ([`crate::figure::pool`]: threads of its own at
//! a lower priority), at most [`crate::http::Config::png_renderers`] at once (by default
//! one fewer than the cores), so that rendering cannot take every core from the solver; a PNG asked for while every renderer is busy is refused at once
//! with 503 and `Retry-After` rather than queued.

use crate::control::double::Problem;
use crate::control::jerk;
use crate::figure::double::DoubleChart;
use crate::figure::jerk::JerkChart;
use crate::figure::pool::Refused;
use crate::figure::{Chart, Frame, Theme, png};
use crate::http::contract::error::{self, ApiError, ProblemBody, ProblemKind};
use crate::http::contract::params::{FromParams, FromQuery, Params};
use crate::http::contract::problem::{jerk_problem, jerk_solved, problem_params, solved};
use crate::http::contract::response::documented_by_spec;
use crate::http::contract::spec::{self, Operation};
use crate::http::middleware::security::RETRY_AFTER_SECONDS;
use axum::Extension;
use axum::extract::Path;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use std::borrow::Cow;
use utoipa::openapi::RefOr;
use utoipa::openapi::schema::{ObjectBuilder, Schema, SchemaType, Type};
use utoipa::{PartialSchema, ToSchema};
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new()
        .routes(routes!(figure))
        .routes(routes!(jerk_figure))
}

/// The image formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Svg,
    Png,
}

impl Format {
    const ALL: [Format; 2] = [Format::Svg, Format::Png];

    fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }

    fn content_type(self) -> &'static str {
        match self {
            Format::Svg => "image/svg+xml",
            Format::Png => "image/png",
        }
    }
}

/// Every file name of a model's charts, `phase.svg`, `phase.png`, …
fn file_names(charts: &[&'static str]) -> Vec<String> {
    charts
        .iter()
        .flat_map(|chart| {
            Format::ALL
                .iter()
                .map(move |format| format!("{chart}.{}", format.extension()))
        })
        .collect()
}

/// The chart and format a file name asks for, or a 404 that lists the names there are.
fn parse_file<C: Copy>(
    file: &str,
    charts: &[C],
    name: fn(C) -> &'static str,
) -> Result<(C, Format), ApiError> {
    let found = file.rsplit_once('.').and_then(|(stem, extension)| {
        let chart = charts.iter().copied().find(|chart| name(*chart) == stem)?;
        let format = Format::ALL
            .into_iter()
            .find(|format| format.extension() == extension)?;
        Some((chart, format))
    });
    found.ok_or_else(|| {
        let names: Vec<&str> = charts.iter().map(|chart| name(*chart)).collect();
        ApiError::parameter(
            ProblemKind::NotFound,
            "file",
            format!(
                "file {file:?} is not a figure: the figures are {}, each .svg or .png",
                names.join(", ")
            ),
        )
    })
}

/// The frame parameters: `width`, `height`, `theme`.
fn frame(params: &mut Params) -> Result<Frame, ApiError> {
    let count = |value: Option<u64>, spec: &spec::Spec| {
        let value = value.unwrap_or_else(|| spec::count_default(spec));
        u32::try_from(value).unwrap_or(crate::figure::MAX_SIDE)
    };
    let width = count(
        params.optional_count(&spec::FIGURE_WIDTH)?,
        &spec::FIGURE_WIDTH,
    );
    let height = count(
        params.optional_count(&spec::FIGURE_HEIGHT)?,
        &spec::FIGURE_HEIGHT,
    );
    let theme = params
        .optional_choice(&spec::THEME)?
        .unwrap_or_else(|| spec::choice_default(&spec::THEME));
    Ok(Frame {
        width,
        height,
        theme: if theme == Theme::Dark.name() {
            Theme::Dark
        } else {
            Theme::Light
        },
    })
}

/// The parameters of `/figure/{file}`: the double integrator's problem and the frame.
#[derive(Debug, Clone, Copy)]
pub struct FigureRequest {
    pub problem: Problem,
    pub frame: Frame,
}

impl FromParams for FigureRequest {
    const OPERATION: &'static Operation = &spec::FIGURE;
    fn from_params(params: &mut Params) -> Result<FigureRequest, ApiError> {
        Ok(FigureRequest {
            problem: problem_params(params)?,
            frame: frame(params)?,
        })
    }
}
documented_by_spec!(FigureRequest, "FigureRequest");

/// The parameters of `/jerk/figure/{file}`: the jerk problem and the frame.
#[derive(Debug, Clone, Copy)]
pub struct JerkFigureRequest {
    pub problem: jerk::Problem,
    pub frame: Frame,
}

impl FromParams for JerkFigureRequest {
    const OPERATION: &'static Operation = &spec::JERK_FIGURE;
    fn from_params(params: &mut Params) -> Result<JerkFigureRequest, ApiError> {
        Ok(JerkFigureRequest {
            problem: jerk_problem(params)?,
            frame: frame(params)?,
        })
    }
}
documented_by_spec!(JerkFigureRequest, "JerkFigureRequest");

/// The `file` path parameter's schema: one of a model's file names.
fn file_schema(charts: &[&'static str]) -> RefOr<Schema> {
    ObjectBuilder::new()
        .schema_type(SchemaType::new(Type::String))
        .enum_values(Some(file_names(charts)))
        .description(Some("The chart and the image format"))
        .into()
}

/// The double integrator's figure files.
pub struct FigureFile;

impl PartialSchema for FigureFile {
    fn schema() -> RefOr<Schema> {
        file_schema(&DoubleChart::ALL.map(DoubleChart::name))
    }
}

impl ToSchema for FigureFile {
    fn name() -> Cow<'static, str> {
        Cow::Borrowed("FigureFile")
    }
}

/// The jerk model's figure files.
pub struct JerkFigureFile;

impl PartialSchema for JerkFigureFile {
    fn schema() -> RefOr<Schema> {
        file_schema(&JerkChart::ALL.map(JerkChart::name))
    }
}

impl ToSchema for JerkFigureFile {
    fn name() -> Cow<'static, str> {
        Cow::Borrowed("JerkFigureFile")
    }
}

pub use crate::figure::pool::RenderPool;

/// One fewer renderer than the cores, at least one, so a core is left for the solver.
pub fn default_renderers() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    cores.saturating_sub(1).max(1)
}

fn image_response(format: Format, file: &str, body: Vec<u8>) -> Response {
    let disposition = HeaderValue::from_str(&format!("inline; filename=\"{file}\""))
        .unwrap_or(HeaderValue::from_static("inline"));
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static(format.content_type()),
            ),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        body,
    )
        .into_response()
}

/// The chart in the asked format: the SVG at once, the PNG on the render pool. A PNG asks
/// the pool first and lays out and writes its chart on a renderer thread, so a refused
/// PNG (503) costs the async workers next to nothing: under a flood of PNG requests they
/// stay free for `/solve` (bench/figures_load.sh).
async fn answer(
    chart: impl FnOnce() -> Chart + Send + 'static,
    format: Format,
    frame: Frame,
    file: &str,
    pool: &RenderPool,
) -> Response {
    if format == Format::Svg {
        return image_response(format, file, chart().svg(frame).into_bytes());
    }
    match pool.run(move || png::render(&chart().svg(frame))).await {
        Ok(Ok(bytes)) => image_response(format, file, bytes),
        Ok(Err(err)) => ApiError::new(ProblemKind::Internal, err.to_string()).into_response(),
        Err(Refused::Busy) => error::retry_later(
            &ApiError::new(
                ProblemKind::Unavailable,
                "every PNG renderer is busy; retry after the time in the Retry-After header, \
                 or ask for the SVG",
            ),
            RETRY_AFTER_SECONDS,
        ),
        Err(Refused::Failed) => {
            ApiError::new(ProblemKind::Internal, "the PNG renderer failed").into_response()
        }
    }
}

/// A chart of the double integrator's solution, as SVG or PNG.
///
/// `phase` (the phase plane with the switching curve, the path, the start, the switch
/// and the target), `motion` (x(t) and v(t)) or `control` (u(t)), drawn exactly from the
/// solution's arcs (a parabola is one SVG `Q`), with the headline numbers in its title.
/// The parameters are `/solve`'s, with the image's `width`, `height` and `theme`.
#[utoipa::path(
    get,
    path = "/figure/{file}",
    tag = "figures",
    params(
        ("file" = inline(FigureFile), Path, description = "The chart and the format: phase, motion or control, .svg or .png"),
        FigureRequest
    ),
    responses(
        (status = 200, description = "The figure", content(
            (String = "image/svg+xml"),
            (Vec<u8> = "image/png")
        )),
        (status = 400, description = "Malformed query, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 404, description = "No figure of that name", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter, or an answer too large to represent", body = ProblemBody, content_type = "application/problem+json"),
        (status = 503, description = "Every PNG renderer is busy (Retry-After)", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn figure(
    Path(file): Path<String>,
    Extension(pool): Extension<RenderPool>,
    FromQuery(request): FromQuery<FigureRequest>,
) -> Response {
    let (chart, format) = match parse_file(&file, &DoubleChart::ALL, DoubleChart::name) {
        Ok(found) => found,
        Err(err) => return err.into_response(),
    };
    match solved(&request.problem) {
        Ok(solution) => {
            answer(
                move || chart.chart(&solution),
                format,
                request.frame,
                &file,
                &pool,
            )
            .await
        }
        Err(err) => err.into_response(),
    }
}

/// A chart of the jerk-limited solution, as SVG or PNG.
///
/// `phase` (the (v, a) plane), `motion` (x(t) and v(t): a cubic is one SVG `C`),
/// `acceleration` (a(t)) or `control` (the jerk j(t)). The parameters are
/// `/jerk/solve`'s, with the image's `width`, `height` and `theme`.
#[utoipa::path(
    get,
    path = "/jerk/figure/{file}",
    tag = "figures",
    params(
        ("file" = inline(JerkFigureFile), Path, description = "The chart and the format: phase, motion, acceleration or control, .svg or .png"),
        JerkFigureRequest
    ),
    responses(
        (status = 200, description = "The figure", content(
            (String = "image/svg+xml"),
            (Vec<u8> = "image/png")
        )),
        (status = 400, description = "Malformed query, duplicate or unknown parameter", body = ProblemBody, content_type = "application/problem+json"),
        (status = 404, description = "No figure of that name", body = ProblemBody, content_type = "application/problem+json"),
        (status = 422, description = "Missing, mistyped or out-of-range parameter, or an answer too large to represent", body = ProblemBody, content_type = "application/problem+json"),
        (status = 503, description = "Every PNG renderer is busy (Retry-After)", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
pub async fn jerk_figure(
    Path(file): Path<String>,
    Extension(pool): Extension<RenderPool>,
    FromQuery(request): FromQuery<JerkFigureRequest>,
) -> Response {
    let (chart, format) = match parse_file(&file, &JerkChart::ALL, JerkChart::name) {
        Ok(found) => found,
        Err(err) => return err.into_response(),
    };
    match jerk_solved(&request.problem) {
        Ok(solution) => {
            answer(
                move || chart.chart(&solution),
                format,
                request.frame,
                &file,
                &pool,
            )
            .await
        }
        Err(err) => err.into_response(),
    }
}

/// A link preview of a page: its phase plane as a PNG and the words beside it.
#[derive(Debug, Clone, PartialEq)]
pub struct Preview {
    /// The figure's path and query, `/figure/phase.png?x0=8&v0=2&u_max=3&width=1200&height=630`.
    pub image: String,
    pub width: u64,
    pub height: u64,
    /// The headline, "t_final 4.066 s, one switch at 2.366 s".
    pub headline: String,
    /// What the figure shows, in words (its `<desc>`).
    pub description: String,
}

/// The size of a link preview's image (the one social sites show large).
pub const PREVIEW_WIDTH: u64 = 1200;
pub const PREVIEW_HEIGHT: u64 = 630;

/// The preview of the page whose query is `page_query` (`model=jerk&x0=…`), its image
/// at most `max_width` × `max_height` (keeping the preview's shape): the page's own
/// problem parameters, and for a required one the page leaves out, the table's example
/// (the page starts from it too). `None` when the page's problem has no answer (the
/// page itself then shows the error).
pub fn preview(page_query: &str, max_width: u64, max_height: u64) -> Option<Preview> {
    let pairs: Vec<(String, String)> = form_urlencoded::parse(page_query.as_bytes())
        .map(|(name, value)| (name.into_owned(), value.into_owned()))
        .collect();
    let jerk_model = pairs
        .iter()
        .any(|(name, value)| name == "model" && value == "jerk");
    let (path, operation) = if jerk_model {
        ("/jerk/figure/phase.png", &spec::JERK_FIGURE)
    } else {
        ("/figure/phase.png", &spec::FIGURE)
    };
    let scale = (max_width as f64 / PREVIEW_WIDTH as f64)
        .min(max_height as f64 / PREVIEW_HEIGHT as f64)
        .min(1.0);
    let min_side = match spec::FIGURE_WIDTH.kind {
        spec::Kind::Count { min, .. } => min,
        _ => 1,
    };
    let width = ((PREVIEW_WIDTH as f64 * scale).floor() as u64).max(min_side);
    let height = ((PREVIEW_HEIGHT as f64 * scale).floor() as u64).max(min_side);
    let mut query = form_urlencoded::Serializer::new(String::new());
    for spec in operation.params {
        let frame_names = [
            spec::FIGURE_WIDTH.name,
            spec::FIGURE_HEIGHT.name,
            spec::THEME.name,
        ];
        if frame_names.contains(&spec.name) {
            continue;
        }
        match pairs.iter().find(|(name, _)| name == spec.name) {
            Some((_, value)) => {
                query.append_pair(spec.name, value);
            }
            None if spec.required => {
                query.append_pair(spec.name, &spec.example?.to_string());
            }
            None => {}
        }
    }
    query.append_pair(spec::FIGURE_WIDTH.name, &width.to_string());
    query.append_pair(spec::FIGURE_HEIGHT.name, &height.to_string());
    let query = query.finish();
    let chart = if jerk_model {
        let mut params = Params::from_query(Some(&query), operation).ok()?;
        let request = JerkFigureRequest::from_params(&mut params).ok()?;
        JerkChart::Phase.chart(&jerk_solved(&request.problem).ok()?)
    } else {
        let mut params = Params::from_query(Some(&query), operation).ok()?;
        let request = FigureRequest::from_params(&mut params).ok()?;
        DoubleChart::Phase.chart(&solved(&request.problem).ok()?)
    };
    Some(Preview {
        image: format!("{path}?{query}"),
        width,
        height,
        headline: chart.title,
        description: chart.description,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_name_is_a_chart_and_a_format() {
        assert_eq!(
            parse_file("phase.png", &DoubleChart::ALL, DoubleChart::name),
            Ok((DoubleChart::Phase, Format::Png))
        );
        assert!(parse_file("phase", &DoubleChart::ALL, DoubleChart::name).is_err());
        assert!(parse_file("phase.gif", &DoubleChart::ALL, DoubleChart::name).is_err());
        assert!(parse_file(".svg", &DoubleChart::ALL, DoubleChart::name).is_err());
        let err = parse_file("sway.svg", &DoubleChart::ALL, DoubleChart::name)
            .err()
            .map(|err| err.to_string())
            .unwrap_or_default();
        assert!(err.contains("phase, motion, control"), "{err}");
    }

    #[test]
    fn a_preview_keeps_the_pages_problem_and_fills_what_it_leaves_out() {
        let preview = preview("x0=8&v0=2&u_max=3&field=1", 100_000, 100_000);
        let preview = preview.expect("a preview of a valid page");
        assert_eq!(
            preview.image,
            "/figure/phase.png?x0=8&v0=2&u_max=3&width=1200&height=630"
        );
        assert!(preview.headline.contains("4.066 s"), "{}", preview.headline);
        let bare = super::preview("", 600, 600).expect("the page's own start");
        assert_eq!((bare.width, bare.height), (600, 315));
        assert!(bare.image.contains("x0=") && bare.image.contains("u_max="));
        let jerk = super::preview("model=jerk&x0=-4&v0=0&j_max=1", 1200, 630)
            .expect("the jerk model's page");
        assert!(
            jerk.image.starts_with("/jerk/figure/phase.png?x0=-4"),
            "{}",
            jerk.image
        );
        assert!(super::preview("x0=8&v0=2&u_max=-3", 1200, 630).is_none());
    }
}
