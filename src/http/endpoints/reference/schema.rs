//! A schema in words: what type it is (with links to named schemas), its range, sizes,
//! default and examples, its properties and alternatives, and example bodies.

use super::field;
use super::text::{esc, plain, plain_json, prose, slug, text};
use serde_json::Value;
use std::fmt::Write;

const SCHEMA_PREFIX: &str = "#/components/schemas/";

/// A schema's structure: its properties (recursively, for inline objects), its
/// alternatives, what else an object may hold. `depth` keeps inline nesting finite.
pub(super) fn schema_block(schema: &Value, depth: usize) -> String {
    let mut out = String::new();
    if depth > 6 || schema.get("$ref").is_some() {
        return out;
    }
    if depth == 0 {
        let notes = constraints(schema);
        let _ = write!(out, "<p>Type: {}", type_of(schema));
        if !notes.is_empty() {
            let _ = write!(out, "; {}", notes.join("; "));
        }
        out.push_str(".</p>\n");
    }
    for key in ["oneOf", "anyOf", "allOf"] {
        let Some(variants) = schema[key].as_array() else {
            continue;
        };
        let _ = write!(
            out,
            "<p>{}:</p>\n<ol>\n",
            match key {
                "oneOf" => "Exactly one of",
                "anyOf" => "Any of",
                _ => "All of",
            }
        );
        for variant in variants {
            let _ = writeln!(
                out,
                "<li>{}{}{}</li>",
                type_of(variant),
                prose(text(variant, "description").unwrap_or("")),
                schema_block(variant, depth + 1)
            );
        }
        out.push_str("</ol>\n");
    }
    let items = &schema["items"];
    if items.is_object() && items.get("$ref").is_none() && depth > 0 {
        out.push_str(&schema_block(items, depth + 1));
    }
    if let Some(properties) = schema["properties"].as_object() {
        let required = required_names(schema);
        out.push_str("<dl class=\"fields\">\n");
        for (name, property) in properties {
            let mut head = type_of(property);
            if required.contains(&name.as_str()) {
                head.push_str(" · required");
            }
            let mut more = schema_block(property, depth + 1);
            if let Some(items) = property["items"].as_object()
                && items.get("$ref").is_none()
                && items.get("properties").is_some()
            {
                more.push_str(&schema_block(&property["items"], depth + 1));
            }
            field(
                &mut out,
                name,
                &head,
                text(property, "description").unwrap_or(""),
                &constraints(property),
                &more,
            );
        }
        out.push_str("</dl>\n");
    }
    match &schema["additionalProperties"] {
        Value::Bool(false) => out.push_str("<p>No other properties are accepted.</p>\n"),
        extra if extra.is_object() => {
            let _ = writeln!(out, "<p>Any other property: {}.</p>", type_of(extra));
        }
        _ => {}
    }
    out
}

/// What a schema is, in a few words, with a link to a named schema.
pub(super) fn type_of(schema: &Value) -> String {
    if let Some(reference) = text(schema, "$ref") {
        let name = reference.strip_prefix(SCHEMA_PREFIX).unwrap_or(reference);
        return format!("<a href=\"#schema-{}\">{}</a>", slug(name), esc(name));
    }
    let types: Vec<&str> = match &schema["type"] {
        Value::String(one) => vec![one.as_str()],
        Value::Array(many) => many.iter().filter_map(Value::as_str).collect(),
        _ => Vec::new(),
    };
    let mut words: Vec<String> = types
        .iter()
        .map(|kind| match *kind {
            "array" => format!("array of {}", type_of(&schema["items"])),
            other => other.to_owned(),
        })
        .collect();
    if words.is_empty() {
        words.push(
            if schema["oneOf"].is_array() || schema["anyOf"].is_array() {
                "one of the forms below"
            } else if schema["allOf"].is_array() {
                "all of the forms below"
            } else if schema["properties"].is_object() {
                "object"
            } else {
                "any JSON value"
            }
            .to_owned(),
        );
    }
    let mut summary = words.join(" or ");
    if let Some(format) = text(schema, "format") {
        let _ = write!(summary, " ({})", esc(format));
    }
    if let Some(values) = schema["enum"].as_array() {
        let values: Vec<String> = values
            .iter()
            .map(|value| format!("<code>{}</code>", esc(&plain(value))))
            .collect();
        let _ = write!(summary, ", one of {}", values.join(", "));
    }
    summary
}

/// A schema's range, sizes, default and examples, as short notes.
pub(super) fn constraints(schema: &Value) -> Vec<String> {
    let number = |key: &str| schema.get(key).map(plain);
    let mut notes = Vec::new();
    match (number("minimum"), number("maximum")) {
        (Some(low), Some(high)) => notes.push(format!("from {low} to {high}")),
        (Some(low), None) => notes.push(format!("at least {low}")),
        (None, Some(high)) => notes.push(format!("at most {high}")),
        (None, None) => {}
    }
    if let Some(low) = number("exclusiveMinimum") {
        notes.push(format!("greater than {low}"));
    }
    if let Some(high) = number("exclusiveMaximum") {
        notes.push(format!("less than {high}"));
    }
    for (key, words) in [
        ("minItems", "at least {} items"),
        ("maxItems", "at most {} items"),
        ("minLength", "at least {} characters"),
        ("maxLength", "at most {} characters"),
    ] {
        if let Some(n) = number(key) {
            notes.push(words.replace("{}", &n));
        }
    }
    if let Some(pattern) = text(schema, "pattern") {
        notes.push(format!("matching <code>{}</code>", esc(pattern)));
    }
    if let Some(default) = schema.get("default") {
        notes.push(format!("default <code>{}</code>", esc(&plain(default))));
    }
    let examples = schema["examples"]
        .as_array()
        .into_iter()
        .flatten()
        .chain(schema.get("example"));
    for example in examples {
        notes.push(format!("example <code>{}</code>", esc(&plain(example))));
    }
    notes
}

/// The examples given for one media type, as preformatted blocks.
pub(super) fn media_examples(item: &Value) -> String {
    let mut out = String::new();
    let named = item["examples"].as_object().into_iter().flatten();
    let examples = item
        .get("example")
        .map(|example| (None, example))
        .into_iter()
        .chain(named.map(|(name, example)| (Some(name), &example["value"])));
    for (name, example) in examples {
        let shown = match example {
            Value::String(text) => text.clone(),
            other => serde_json::to_string_pretty(other).unwrap_or_default(),
        };
        let _ = write!(
            out,
            "<p>Example{}:</p>\n<pre><code>{}</code></pre>\n",
            name.map(|name| format!(" {}", esc(name)))
                .unwrap_or_default(),
            esc(shown.trim_end())
        );
    }
    out
}

/// A JSON body built from the examples of a named object schema's properties (the
/// required ones first), or `None` if it has none.
pub(super) fn body_example(doc: &Value, schema: &Value) -> Option<String> {
    let name = text(schema, "$ref")?.strip_prefix(SCHEMA_PREFIX)?;
    let target = &doc["components"]["schemas"][name];
    let properties = target["properties"].as_object()?;
    let required = required_names(target);
    let ordered = required
        .iter()
        .copied()
        .chain(properties.keys().map(String::as_str))
        .filter_map(|key| {
            let property = properties.get(key)?;
            let example = match &property["examples"][0] {
                Value::Null => property.get("example")?,
                first => first,
            }
            .clone();
            Some((key, example))
        });
    let mut seen = Vec::new();
    let mut parts = Vec::new();
    for (key, example) in ordered {
        if !seen.contains(&key) {
            seen.push(key);
            parts.push(format!("{}: {}", Value::from(key), plain_json(&example)));
        }
    }
    (!parts.is_empty()).then(|| format!("{{{}}}", parts.join(", ")))
}

/// The names an object schema lists as required.
fn required_names(schema: &Value) -> Vec<&str> {
    schema["required"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_range_a_default_and_an_example_are_stated() {
        let schema = json!({"type": "integer", "minimum": 2, "maximum": 10000, "default": 200,
                            "examples": [400]});
        assert_eq!(
            constraints(&schema),
            [
                "from 2 to 10000",
                "default <code>200</code>",
                "example <code>400</code>"
            ]
        );
        assert_eq!(
            type_of(&json!({"type": ["number", "null"], "format": "double"})),
            "number or null (double)"
        );
        assert_eq!(
            type_of(&json!({"type": "array", "items": {"$ref": "#/components/schemas/ArcBody"}})),
            "array of <a href=\"#schema-ArcBody\">ArcBody</a>"
        );
    }
}
