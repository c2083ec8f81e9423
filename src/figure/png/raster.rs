//! The rasterizer: resvg with the bundled fonts, and the `png` crate's encoder.

use super::RenderError;
use resvg::{tiny_skia, usvg};
use std::sync::{Arc, OnceLock};

const REGULAR: &[u8] = include_bytes!("../../../static/vendor/fonts/DejaVuSans.ttf");
const BOLD: &[u8] = include_bytes!("../../../static/vendor/fonts/DejaVuSans-Bold.ttf");

/// The bundled fonts, loaded once, on the first PNG.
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

fn options() -> &'static usvg::Options {
    static OPTIONS: OnceLock<usvg::Options> = OnceLock::new();
    OPTIONS.get_or_init(|| usvg::Options {
        font_family: "DejaVu Sans".to_owned(),
        ..usvg::Options::default()
    })
}

/// The SVG document `svg` as PNG bytes, at the size the document states: [`parse`],
/// [`rasterize`], [`encode`].
pub fn render(svg: &str) -> Result<Vec<u8>, RenderError> {
    let tree = parse(svg)?;
    let pixmap = rasterize(&tree)?;
    encode(&pixmap).map_err(|why| RenderError::Encode(why.to_string()))
}

/// The SVG read into resvg's tree, its text shaped with the bundled fonts into outlines.
pub fn parse(svg: &str) -> Result<usvg::Tree, RenderError> {
    let resolvers = usvg::Resolvers {
        font: fonts(),
        ..usvg::Resolvers::default()
    };
    usvg::Tree::from_str(svg, options(), &resolvers)
        .map_err(|why| RenderError::Parse(why.to_string()))
}

/// The tree drawn into pixels, anti-aliased, at the document's size.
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
