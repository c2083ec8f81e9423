//! Axis ticks and the way numbers are written in a figure: as the page writes them
//! (`static/js/format.js`), with a true minus sign (U+2212) and three decimals for values.

/// The minus sign of typeset text.
pub const MINUS: char = '\u{2212}';

/// Round tick values in [min, max], about `count` of them, at a step of 1, 2 or 5 times a
/// power of ten. A span that is empty or not finite gets the one tick `min` (step 1).
pub fn nice_ticks(min: f64, max: f64, count: usize) -> (f64, Vec<f64>) {
    let span = max - min;
    if !span.is_finite() || span <= 0.0 {
        return (1.0, vec![min]);
    }
    let raw = span / count.max(1) as f64;
    let power = 10f64.powf(raw.log10().floor());
    let fraction = raw / power;
    let factor = match fraction {
        f if f < 1.5 => 1.0,
        f if f < 3.5 => 2.0,
        f if f < 7.5 => 5.0,
        _ => 10.0,
    };
    let step = factor * power;
    let first = (min / step - 1e-9).ceil();
    let mut values = Vec::new();
    let mut k = first;
    // A span of a few steps: the loop is bounded by count + 2 at this step size.
    while k * step <= max + step * 1e-9 && values.len() <= count.max(1) * 3 + 2 {
        let value = k * step;
        values.push(if value.abs() < step * 1e-9 {
            0.0
        } else {
            value
        });
        k += 1.0;
    }
    (step, values)
}

/// A tick label: as few decimals as the step needs; exponent notation for very large
/// or very small steps.
pub fn tick_label(value: f64, step: f64) -> String {
    let magnitude = value.abs().max(step.abs());
    let text = if magnitude >= 1e6 || (step > 0.0 && step < 1e-4) {
        if value == 0.0 {
            "0".to_owned()
        } else {
            let digits =
                (magnitude.log10().floor() - step.log10().floor()).clamp(0.0, 3.0) as usize;
            exponent(value, digits)
        }
    } else {
        let decimals = (-(step.log10() + 1e-9).floor()).clamp(0.0, 6.0) as usize;
        format!("{value:.decimals$}")
    };
    typeset(text)
}

/// A value with three decimals, "4.066", "−3.000"; a value that rounds to zero has no sign.
pub fn fixed3(value: f64) -> String {
    if !value.is_finite() {
        return "—".to_owned();
    }
    if value.abs() >= 1e9 {
        return typeset(exponent(value, 3));
    }
    typeset(format!("{value:.3}"))
}

/// "1.500e3" as JavaScript's toExponential writes it, "1.500e+3".
fn exponent(value: f64, digits: usize) -> String {
    let text = format!("{value:.digits$e}");
    match text.split_once('e') {
        Some((mantissa, power)) if !power.starts_with('-') => format!("{mantissa}e+{power}"),
        _ => text,
    }
}

/// A leading "-" as the typographic minus; "-0.000" (a value that rounds to zero) unsigned.
fn typeset(text: String) -> String {
    if let Some(unsigned) = text.strip_prefix('-') {
        if unsigned.chars().all(|c| c == '0' || c == '.') {
            return unsigned.to_owned();
        }
        return format!("{MINUS}{unsigned}");
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_span() {
        let (step, values) = nice_ticks(-0.3, 4.2, 5);
        assert_eq!(step, 1.0);
        assert_eq!(values, vec![0.0, 1.0, 2.0, 3.0, 4.0]);
        let (step, values) = nice_ticks(-5.1, 8.7, 6);
        assert_eq!(step, 2.0);
        assert_eq!(values.first(), Some(&-4.0));
        assert_eq!(values.last(), Some(&8.0));
        assert_eq!(nice_ticks(3.0, 3.0, 5), (1.0, vec![3.0]));
        assert_eq!(nice_ticks(f64::NAN, 1.0, 5).1.len(), 1);
    }

    #[test]
    fn labels_use_the_steps_decimals_and_a_true_minus() {
        assert_eq!(tick_label(-2.0, 1.0), "\u{2212}2");
        assert_eq!(tick_label(0.30000000000000004, 0.1), "0.3");
        assert_eq!(tick_label(-0.0, 0.5), "0.0");
        assert_eq!(tick_label(2.5e6, 5e5), "2.5e+6");
        assert_eq!(fixed3(4.066013), "4.066");
        assert_eq!(fixed3(-3.0), "\u{2212}3.000");
        assert_eq!(fixed3(-0.0001), "0.000");
        assert_eq!(fixed3(f64::NAN), "—");
    }
}
