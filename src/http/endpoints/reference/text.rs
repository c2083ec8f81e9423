//! Text for the reference: escaping, the document's CommonMark (paragraphs and code
//! spans), numbers as a reader writes them, anchors.

use serde_json::Value;
use std::fmt::Write;

/// A `$ref` to another part of the document followed, or the value itself.
pub(super) fn resolve<'a>(doc: &'a Value, value: &'a Value) -> &'a Value {
    match text(value, "$ref").and_then(|reference| reference.strip_prefix('#')) {
        Some(pointer) => doc.pointer(pointer).unwrap_or(value),
        None => value,
    }
}

pub(super) fn text<'a>(value: &'a Value, key: &str) -> Option<&'a str> {
    value.get(key)?.as_str()
}

/// A value as a reader writes it: strings bare, numbers short (`1e12`, `8`), the rest
/// as JSON.
pub(super) fn plain(value: &Value) -> String {
    match value {
        Value::String(text) => text.clone(),
        other => plain_json(other),
    }
}

pub(super) fn plain_json(value: &Value) -> String {
    match value {
        Value::Number(number) => match number.as_f64() {
            Some(x) if number.is_f64() || x.abs() >= 1e6 => short_number(x),
            _ => number.to_string(),
        },
        other => other.to_string(),
    }
}

pub(super) fn short_number(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e6 || x.abs() < 1e-3) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// An anchor-safe form of a name.
pub(super) fn slug(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '-'
            }
        })
        .collect::<String>()
        .trim_matches('-')
        .to_owned()
}

/// HTML-escapes text for an element or a quoted attribute.
pub(super) fn esc(text: &str) -> String {
    crate::figure::escape_markup(text, "&#39;")
}

/// A description's paragraphs (blank-line separated), with code spans.
pub(super) fn prose(text: &str) -> String {
    text.split("\n\n")
        .map(str::trim)
        .filter(|paragraph| !paragraph.is_empty())
        .map(|paragraph| format!("<p>{}</p>\n", inline(paragraph)))
        .collect()
}

/// One run of text: escaped, line breaks joined, `code` spans marked.
pub(super) fn inline(text: &str) -> String {
    let joined = text.trim().replace('\n', " ");
    let mut out = String::new();
    for (i, part) in joined.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{}</code>", esc(part));
        } else {
            out.push_str(&esc(part));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn numbers_read_as_written_and_text_cannot_become_markup() {
        assert_eq!(plain(&json!(1_000_000_000_000_u64)), "1e12");
        assert_eq!(plain(&json!(1e-12)), "1e-12");
        assert_eq!(plain(&json!(8.0)), "8");
        assert_eq!(plain(&json!(-0.5)), "-0.5");
        assert_eq!(plain(&json!(200)), "200");
        assert_eq!(
            inline("a `<iframe>` & <b>"),
            "a <code>&lt;iframe&gt;</code> &amp; &lt;b&gt;"
        );
        assert_eq!(slug("jerk/solve x"), "jerk-solve-x");
    }
}
