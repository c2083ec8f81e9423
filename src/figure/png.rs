//! A figure's SVG as a PNG, rasterized by resvg with the fonts bundled into the binary
//! (DejaVu Sans, regular and bold, under `static/vendor/fonts/`), so a PNG is the same
//! on every machine, one without any system font included.
//!
//! All of it is behind the default `png` feature. A build without it (the fuzz build)
//! keeps [`render`], which then answers [`RenderError::NotBuilt`].

#[cfg(feature = "png")]
use resvg::{tiny_skia, usvg};
use std::fmt;
#[cfg(feature = "png")]
use std::sync::{Arc, OnceLock};

#[cfg(feature = "png")]
const REGULAR: &[u8] = include_bytes!("../../static/vendor/fonts/DejaVuSans.ttf");
#[cfg(feature = "png")]
const BOLD: &[u8] = include_bytes!("../../static/vendor/fonts/DejaVuSans-Bold.ttf");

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

/// The bundled fonts, loaded once, on the first PNG.
#[cfg(feature = "png")]
fn fonts() -> &'static usvg::FontdbResolver {
    static FONTS: OnceLock<usvg::FontdbResolver> = OnceLock::new();
    FONTS.get_or_init(|| {
        usvg::FontdbResolver::new(|| {
            let mut fonts = usvg::fontdb::Database::new();
            fonts.load_font_data(REGULAR.to_vec());
            fonts.load_font_data(BOLD.to_vec());
            Arc::new(fonts)
        })
    })
}

#[cfg(feature = "png")]
fn options() -> &'static usvg::Options {
    static OPTIONS: OnceLock<usvg::Options> = OnceLock::new();
    OPTIONS.get_or_init(|| usvg::Options {
        font_family: "DejaVu Sans".to_owned(),
        ..usvg::Options::default()
    })
}

/// The SVG document `svg` as PNG bytes, at the size the document states: [`parse`],
/// [`rasterize`], [`encode`].
#[cfg(feature = "png")]
pub fn render(svg: &str) -> Result<Vec<u8>, RenderError> {
    let tree = parse(svg)?;
    let pixmap = rasterize(&tree)?;
    encode(&pixmap).map_err(|why| RenderError::Encode(why.to_string()))
}

/// The SVG read into resvg's tree, its text shaped with the bundled fonts into outlines.
#[cfg(feature = "png")]
pub fn parse(svg: &str) -> Result<usvg::Tree, RenderError> {
    let resolvers = usvg::Resolvers {
        font: fonts(),
        ..usvg::Resolvers::default()
    };
    usvg::Tree::from_str(svg, options(), &resolvers)
        .map_err(|why| RenderError::Parse(why.to_string()))
}

/// The tree drawn into pixels, anti-aliased, at the document's size.
#[cfg(feature = "png")]
pub fn rasterize(tree: &usvg::Tree) -> Result<tiny_skia::Pixmap, RenderError> {
    let size = tree.size().to_int_size();
    let (width, height) = (size.width(), size.height());
    let mut pixmap =
        tiny_skia::Pixmap::new(width, height).ok_or(RenderError::Size { width, height })?;
    resvg::render(tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    Ok(pixmap)
}

/// The pixmap as an 8-bit PNG, with the `png` crate's fastest settings: fdeflate's
/// ultra-fast mode and the Up filter on every row. tiny-skia's own `encode_png` uses the
/// crate's default (`Balanced`: zlib level 6 and a filter chosen row by row), which took
/// half of a 1200×630 figure's time (bench/README.md). A figure paints its background, so
/// every pixel is opaque: it is written as RGB, a quarter fewer bytes to filter and pack,
/// and RGBA only if some pixel is not. The pixels are the same either way.
#[cfg(feature = "png")]
pub fn encode(pixmap: &tiny_skia::Pixmap) -> Result<Vec<u8>, png::EncodingError> {
    let opaque = pixmap.pixels().iter().all(|pixel| pixel.alpha() == u8::MAX);
    let (colour, channels) = if opaque {
        (png::ColorType::Rgb, 3)
    } else {
        (png::ColorType::Rgba, 4)
    };
    let mut data = Vec::with_capacity(pixmap.pixels().len() * channels);
    for pixel in pixmap.pixels() {
        // tiny-skia keeps premultiplied alpha; PNG wants it straight (the same bytes
        // when opaque).
        let color = pixel.demultiply();
        data.extend_from_slice(&[color.red(), color.green(), color.blue()]);
        if !opaque {
            data.push(color.alpha());
        }
    }
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
    encoder.set_color(colour);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fastest);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&data)?;
    writer.finish()?;
    Ok(out)
}

/// Without the `png` feature there is no rasterizer: every PNG is [`RenderError::NotBuilt`].
#[cfg(not(feature = "png"))]
pub fn render(_svg: &str) -> Result<Vec<u8>, RenderError> {
    Err(RenderError::NotBuilt)
}
