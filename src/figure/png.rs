//! A figure's SVG as a PNG, rasterized by resvg with the fonts bundled into the binary
//! (DejaVu Sans, regular and bold, under `static/vendor/fonts/`), so a PNG is the same
//! on every machine, one without any system font included.
//!
//! The rasterizer (`raster`) is behind the default `png` feature. A build without it (the
//! fuzz build) keeps [`render`], which then answers [`RenderError::NotBuilt`].

use std::fmt;

#[cfg(feature = "png")]
mod raster;
#[cfg(feature = "png")]
pub use raster::{encode, parse, rasterize, render};

/// Why an SVG could not be made a PNG (never expected for the SVG this module's
/// sibling writes; reported rather than panicking).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RenderError {
    Parse(String),
    Size {
        width: u32,
        height: u32,
    },
    Encode(String),
    /// This build has no rasterizer (it was built without the `png` feature).
    NotBuilt,
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Parse(why) => write!(f, "the figure's SVG could not be read: {why}"),
            RenderError::Size { width, height } => {
                write!(f, "a {width}×{height} image could not be allocated")
            }
            RenderError::Encode(why) => write!(f, "the PNG could not be encoded: {why}"),
            RenderError::NotBuilt => f.write_str(
                "this server was built without PNG figures (the `png` feature); ask for the SVG",
            ),
        }
    }
}

impl std::error::Error for RenderError {}

/// Without the `png` feature there is no rasterizer: every PNG is [`RenderError::NotBuilt`].
#[cfg(not(feature = "png"))]
pub fn render(_svg: &str) -> Result<Vec<u8>, RenderError> {
    Err(RenderError::NotBuilt)
}
