//! The page's colours, read from `static/styles.css`, so that a figure and the page it
//! stands for are drawn in the same palette and each colour is stated once.
//!
//! The stylesheet declares the palette as custom properties (`--chart-bg: #ffffff;`) in
//! its first `:root` block (light) and again in the `:root` block inside
//! `@media (prefers-color-scheme: dark)`. Both blocks are read once, on first use; a name
//! the dark block leaves out falls back to the light value.

use std::collections::HashMap;
use std::sync::OnceLock;

const STYLESHEET: &str = include_str!("../../static/styles.css");

/// Light or dark, as the page follows `prefers-color-scheme`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Theme {
    Light,
    Dark,
}

impl Theme {
    /// The theme's name as the `theme` parameter spells it.
    pub fn name(self) -> &'static str {
        match self {
            Theme::Light => "light",
            Theme::Dark => "dark",
        }
    }
}

/// One theme's custom properties, name (without the leading `--`) to value.
#[derive(Debug, Clone)]
pub struct Palette {
    colours: HashMap<String, String>,
}

impl Palette {
    /// The palette of `theme`.
    pub fn of(theme: Theme) -> &'static Palette {
        static PALETTES: OnceLock<(Palette, Palette)> = OnceLock::new();
        let (light, dark) = PALETTES.get_or_init(|| parse(STYLESHEET));
        match theme {
            Theme::Light => light,
            Theme::Dark => dark,
        }
    }

    /// The value of `--name`, as the stylesheet writes it (`#d55e00`, `rgb(213 94 0 / 9%)`),
    /// or black where the stylesheet has no such property (a test checks that every name
    /// the figures use is declared).
    pub fn colour(&self, name: &str) -> &str {
        self.value(name).unwrap_or("#000000")
    }

    /// The value of `--name` with `var(--other)` references followed (a few deep, so a
    /// loop in the stylesheet cannot hang a figure).
    fn value(&self, name: &str) -> Option<&str> {
        let mut value = self.colours.get(name)?.as_str();
        for _ in 0..8 {
            let Some(other) = value
                .strip_prefix("var(--")
                .and_then(|rest| rest.strip_suffix(')'))
            else {
                return Some(value);
            };
            value = self.colours.get(other.trim())?.as_str();
        }
        None
    }

    /// `--name` as an SVG paint: a `#rrggbb` colour and an opacity in [0, 1]. The
    /// stylesheet's `rgb(r g b / a%)` (CSS Color 4) is split so that every SVG reader,
    /// older ones and the PNG rasterizer included, reads it alike.
    pub fn paint(&self, name: &str) -> Paint {
        self.value(name).and_then(Paint::parse).unwrap_or(Paint {
            hex: "#000000".to_owned(),
            opacity: 1.0,
        })
    }

    /// Whether the stylesheet declares `--name` for this theme.
    pub fn has(&self, name: &str) -> bool {
        self.colours.contains_key(name)
    }
}

/// A colour as SVG writes it: `fill="#rrggbb" fill-opacity="…"`.
#[derive(Debug, Clone, PartialEq)]
pub struct Paint {
    pub hex: String,
    pub opacity: f64,
}

impl Paint {
    /// `#rgb`, `#rrggbb`, `rgb(r g b)`, `rgb(r g b / a)` or `rgb(r, g, b)`, with `a` a
    /// fraction or a percentage; `None` for anything else.
    fn parse(value: &str) -> Option<Paint> {
        let value = value.trim();
        if let Some(hex) = value.strip_prefix('#') {
            let digits: Vec<u8> = match hex.len() {
                3 => hex
                    .chars()
                    .map(|c| u8::from_str_radix(&c.to_string(), 16).ok().map(|d| d * 17))
                    .collect::<Option<_>>()?,
                6 => (0..3)
                    .map(|i| u8::from_str_radix(hex.get(2 * i..2 * i + 2)?, 16).ok())
                    .collect::<Option<_>>()?,
                _ => return None,
            };
            return Some(Paint::rgb(&digits, 1.0));
        }
        let inner = value.strip_prefix("rgb(")?.strip_suffix(')')?;
        let (channels, alpha) = match inner.split_once('/') {
            Some((channels, alpha)) => (channels, Some(alpha.trim())),
            None => (inner, None),
        };
        let digits: Vec<u8> = channels
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|part| !part.is_empty())
            .map(|part| part.parse::<u8>().ok())
            .collect::<Option<_>>()?;
        if digits.len() != 3 {
            return None;
        }
        let opacity = match alpha {
            None => 1.0,
            Some(alpha) => match alpha.strip_suffix('%') {
                Some(percent) => percent.trim().parse::<f64>().ok()? / 100.0,
                None => alpha.parse::<f64>().ok()?,
            },
        };
        Some(Paint::rgb(&digits, opacity.clamp(0.0, 1.0)))
    }

    fn rgb(digits: &[u8], opacity: f64) -> Paint {
        Paint {
            hex: format!("#{:02x}{:02x}{:02x}", digits[0], digits[1], digits[2]),
            opacity,
        }
    }
}

/// The light palette (the first `:root` block) and the dark one (the `:root` block
/// inside the `prefers-color-scheme: dark` media query, over the light values).
fn parse(css: &str) -> (Palette, Palette) {
    let light = root_block(css).map(properties).unwrap_or_default();
    let mut dark = light.clone();
    if let Some(media) = css.find("prefers-color-scheme: dark")
        && let Some(block) = root_block(&css[media..])
    {
        dark.extend(properties(block));
    }
    (Palette { colours: light }, Palette { colours: dark })
}

/// The text between the braces of the first `:root {` in `css`.
fn root_block(css: &str) -> Option<&str> {
    let start = css.find(":root")?;
    let open = start + css[start..].find('{')? + 1;
    let close = open + css[open..].find('}')?;
    Some(&css[open..close])
}

/// The `--name: value;` declarations of a block, comments left out.
fn properties(block: &str) -> HashMap<String, String> {
    let mut text = String::with_capacity(block.len());
    let mut rest = block;
    while let Some(start) = rest.find("/*") {
        text.push_str(&rest[..start]);
        rest = rest[start..]
            .find("*/")
            .map_or("", |end| &rest[start + end + 2..]);
    }
    text.push_str(rest);
    text.split(';')
        .filter_map(|declaration| {
            let (name, value) = declaration.split_once(':')?;
            let name = name.trim().strip_prefix("--")?;
            Some((name.to_owned(), value.trim().to_owned()))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_themes_read_the_stylesheet_and_differ() {
        let (light, dark) = (Palette::of(Theme::Light), Palette::of(Theme::Dark));
        for name in ["chart-bg", "chart-text", "c-plus", "c-minus", "c-curve"] {
            assert!(light.has(name) && dark.has(name), "--{name} is declared");
        }
        assert_ne!(light.colour("chart-bg"), dark.colour("chart-bg"));
        assert!(light.colour("c-plus").starts_with('#'));
    }

    #[test]
    fn css_colours_become_svg_paints() {
        let paint = |value: &str| Paint::parse(value);
        assert_eq!(paint("#d55e00").map(|p| p.hex), Some("#d55e00".to_owned()));
        assert_eq!(paint("#fff").map(|p| p.hex), Some("#ffffff".to_owned()));
        let region = paint("rgb(213 94 0 / 9%)").expect("CSS Color 4 rgb()");
        assert_eq!(region.hex, "#d55e00");
        assert!((region.opacity - 0.09).abs() < 1e-12);
        assert_eq!(
            paint("rgb(1, 2, 3)").map(|p| p.hex),
            Some("#010203".to_owned())
        );
        assert_eq!(paint("rgb(1 2 3 / 0.5)").map(|p| p.opacity), Some(0.5));
        assert_eq!(paint("blue"), None);
        assert_eq!(paint("#12345"), None);
        assert_eq!(paint("rgb(300 0 0)"), None);
    }

    #[test]
    fn a_reference_to_another_property_is_followed_in_its_own_theme() {
        let css = ":root { --surface: #fff; --chart-bg: var(--surface); --loop: var(--loop); }\n\
                   @media (prefers-color-scheme: dark) { :root { --surface: #161a21; } }";
        let (light, dark) = parse(css);
        assert_eq!(light.colour("chart-bg"), "#fff");
        assert_eq!(dark.colour("chart-bg"), "#161a21");
        assert_eq!(light.colour("loop"), "#000000");
    }

    #[test]
    fn a_property_the_dark_block_leaves_out_keeps_its_light_value() {
        let css = ":root { --a: #111; /* note: --z: #999; */ --b: rgb(1 2 3 / 9%); }\n\
                   @media (prefers-color-scheme: dark) { :root { --a: #eee; } }";
        let (light, dark) = parse(css);
        assert_eq!(light.colour("a"), "#111");
        assert_eq!(dark.colour("a"), "#eee");
        assert_eq!(dark.colour("b"), "rgb(1 2 3 / 9%)");
        assert!(!light.has("z"), "a commented-out declaration is not read");
    }
}
