//! The OpenAPI document as YAML that YAML 1.1 readers read alike.
//!
//! The YAML writer prints `1e-12`, which YAML 1.2 reads as a number but YAML 1.1
//! (PyYAML, SnakeYAML, hence most Java and Python generators) reads as the string
//! "1e-12": its float needs a dot in the mantissa and a sign in the exponent
//! (`[-+]?([0-9][0-9_]*)?\.[0-9.]*([eE][-+][0-9]+)?`). [`yaml_1_1_numbers`] rewrites
//! such a number as `1.0e-12`, which both versions read as the same float.
//!
//! Only plain scalars that are a whole number token are rewritten: a quoted string,
//! a number inside a sentence, or a line of a block scalar (`|`, `>`) is left alone.

/// Rewrites every plain exponent-form number of a block-style YAML document into the
/// form YAML 1.1 reads as a float: a dot in the mantissa, a sign in the exponent.
pub fn yaml_1_1_numbers(yaml: &str) -> String {
    let mut out = String::with_capacity(yaml.len() + 64);
    // Inside a block scalar: the indentation of the line that opened it.
    let mut block_of: Option<usize> = None;
    for line in yaml.split_inclusive('\n') {
        let content = line.trim_end_matches(['\n', '\r']);
        let indent = content.len() - content.trim_start().len();
        if let Some(opener) = block_of {
            if content.trim().is_empty() || indent > opener {
                out.push_str(line);
                continue;
            }
            block_of = None;
        }
        let (prefix, value) = split_value(content);
        if is_block_indicator(value) {
            block_of = Some(indent);
            out.push_str(line);
            continue;
        }
        match yaml_1_1_float(value) {
            Some(number) => {
                out.push_str(prefix);
                out.push_str(&number);
                out.push_str(&line[content.len()..]);
            }
            None => out.push_str(line),
        }
    }
    out
}

/// Splits a line into what precedes its scalar value (indentation, `- ` markers, a
/// plain `key: `) and the value.
fn split_value(line: &str) -> (&str, &str) {
    let mut start = line.len() - line.trim_start().len();
    while line[start..].starts_with("- ") {
        start += 2;
    }
    let rest = &line[start..];
    // A plain key holds no quote and ends at the first ": ".
    if !rest.starts_with(['"', '\''])
        && let Some(colon) = rest.find(": ")
    {
        start += colon + 2;
    }
    line.split_at(start)
}

fn is_block_indicator(value: &str) -> bool {
    matches!(value.trim_end(), "|" | "|-" | "|+" | ">" | ">-" | ">+")
}

/// `1e-12` → `1.0e-12`, `2.5E7` → `2.5e+7`; `None` for anything that is not a plain
/// number with an exponent, or is one YAML 1.1 reads as a float already.
fn yaml_1_1_float(token: &str) -> Option<String> {
    let token = token.trim_end();
    let (mantissa, exponent) = token.split_once(['e', 'E'])?;
    let digits = mantissa.strip_prefix(['-', '+']).unwrap_or(mantissa);
    let (whole, fraction) = match digits.split_once('.') {
        Some((whole, fraction)) => (whole, Some(fraction)),
        None => (digits, None),
    };
    let all_digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let exponent_digits = exponent.strip_prefix(['-', '+']).unwrap_or(exponent);
    if !all_digits(whole)
        || fraction.is_some_and(|f| !all_digits(f))
        || !all_digits(exponent_digits)
    {
        return None;
    }
    let sign = &mantissa[..mantissa.len() - digits.len()];
    let fraction = fraction.unwrap_or("0");
    let exponent_sign = if exponent.starts_with('-') { "-" } else { "+" };
    Some(format!(
        "{sign}{whole}.{fraction}e{exponent_sign}{exponent_digits}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponent_numbers_get_a_dot_and_a_signed_exponent() {
        assert_eq!(yaml_1_1_float("1e-12").as_deref(), Some("1.0e-12"));
        assert_eq!(yaml_1_1_float("-2.5E7").as_deref(), Some("-2.5e+7"));
        assert_eq!(yaml_1_1_float("1e300").as_deref(), Some("1.0e+300"));
        for not_a_number in ["1e", "e5", "1.e5", "x1e5", "1e5x", "0.5", "12", "'1e-6'"] {
            assert_eq!(yaml_1_1_float(not_a_number), None, "{not_a_number}");
        }
    }

    #[test]
    fn only_plain_number_values_change() {
        let yaml = "\
a:
  minimum: 1e-12
  list:
  - 1e-6
  - - 3e2
  example: u_max from 1e-12 to 1e12
  quoted: '1e-6'
  description: |-
    minimum: 1e-5
    - 1e-5
  after: 4e-3
";
        let expected = "\
a:
  minimum: 1.0e-12
  list:
  - 1.0e-6
  - - 3.0e+2
  example: u_max from 1e-12 to 1e12
  quoted: '1e-6'
  description: |-
    minimum: 1e-5
    - 1e-5
  after: 4.0e-3
";
        assert_eq!(yaml_1_1_numbers(yaml), expected);
    }
}
