//! A model's `<model>/figure/{file}` (`/figure/{file}` for the double integrator): a chart
//! of a solution as an image, SVG or PNG, at an address that names the problem, so a
//! figure is always the exact answer to its parameters (see [`crate::figure`] for the
//! drawing). The endpoint is written once, in [`models`], and each model invokes it in
//! its own endpoint file; the pages' link previews are in [`preview`].
//!
//! The parameters are those of the model's `/solve` with `width`, `height` and `theme`;
//! bad input gets the same problem+json as `/solve`, never an image of an error.
//!
//! A PNG is rasterized on the render pool ([`crate::figure::pool`]: threads of its own at
//! a lower priority), at most [`crate::http::Config::png_renderers`] at once (by default
//! one fewer than the cores), so that rendering cannot take every core from the solver;
//! a PNG asked for while every renderer is busy is refused at once with 503 and
//! `Retry-After` rather than queued.

pub(crate) mod models;
mod preview;

pub use crate::figure::pool::RenderPool;
pub use preview::{PREVIEW_HEIGHT, PREVIEW_WIDTH, Preview, preview};

use crate::figure::pool::Refused;
use crate::figure::{Chart, Frame, Theme, png};
use crate::http::contract::error::{self, ApiError, ProblemKind};
use crate::http::contract::params::Params;
use crate::http::contract::spec;
use crate::http::middleware::security::RETRY_AFTER_SECONDS;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use utoipa::openapi::RefOr;
use utoipa::openapi::schema::{ObjectBuilder, Schema, SchemaType, Type};

/// The image formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Format {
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
pub(crate) fn parse_file<C: Copy>(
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
pub(crate) fn frame(params: &mut Params) -> Result<Frame, ApiError> {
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
    let theme = params.choice_or_default(&spec::THEME)?;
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

/// The `file` path parameter's schema: one of a model's file names.
pub(crate) fn file_schema(charts: &[&'static str]) -> RefOr<Schema> {
    ObjectBuilder::new()
        .schema_type(SchemaType::new(Type::String))
        .enum_values(Some(file_names(charts)))
        .description(Some("The chart and the image format"))
        .into()
}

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
pub(crate) async fn answer(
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
        Ok(Err(err @ png::RenderError::NotBuilt)) => {
            ApiError::new(ProblemKind::NotImplemented, err.to_string()).into_response()
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::double::DoubleChart;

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
}
