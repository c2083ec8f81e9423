//! What every model's figure takes besides its problem: the image's size and theme. Each
//! model's figure operation is in the model's own file of the table.

use super::parameter::{DefaultValue, Kind, Spec};

/// A side of the image (px): from 16 to the largest a figure draws.
const fn side(name: &'static str, default: u64) -> Spec {
    let max = crate::figure::MAX_SIDE as u64;
    Spec::of(name, Kind::Count { min: 16, max })
        .default(DefaultValue::Count(default))
        .unit("px")
}

pub static FIGURE_WIDTH: Spec = side("width", 800).describe("Width of the image in px, 16 … 4096.");
pub static FIGURE_HEIGHT: Spec =
    side("height", 500).describe("Height of the image in px, 16 … 4096.");
pub static THEME: Spec = Spec::of("theme", Kind::Choice(&["light", "dark"]))
    .default(DefaultValue::Choice("light"))
    .describe("light or dark: the page's palette in either colour scheme.");

/// The frame every figure takes after its problem.
pub const FRAME: [&Spec; 3] = [&FIGURE_WIDTH, &FIGURE_HEIGHT, &THEME];
