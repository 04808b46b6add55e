//! Numbers as CSS and ARIA write them, and as a reader types them into a field.

/// A number as CSS and ARIA write it: no trailing `.0`, no exponent for ordinary values.
#[must_use]
pub fn number(v: f64) -> String {
    if v.is_finite() && v.fract().abs() < f64::EPSILON && v.abs() < 1e15 {
        // Exact: an integer below 2^53 prints as one.
        #[expect(clippy::cast_possible_truncation)]
        let i = v as i64;
        i.to_string()
    } else {
        let s = format!("{v}");
        if s == "-0" { "0".to_owned() } else { s }
    }
}

/// The number in a field's text, as a reader types it: `90`, `-1.5`, `1,5` (decimal comma),
/// `−2` (Unicode minus), `45°` (a unit after it). `None` when there is no number.
#[must_use]
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim().replace(['\u{2212}', '\u{2013}'], "-");
    let t = if t.contains('.') {
        t.replace(',', "")
    } else {
        t.replace(',', ".")
    };
    let t: String = t.chars().filter(|c| !c.is_whitespace()).collect();
    // The longest prefix that parses: "45°" -> 45, "1e3 m" -> 1000.
    let end = t
        .char_indices()
        .take_while(|(_, c)| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'))
        .map(|(i, c)| i + c.len_utf8())
        .last()?;
    (1..=end)
        .rev()
        .filter(|&n| t.is_char_boundary(n))
        .find_map(|n| t[..n].parse::<f64>().ok())
        .filter(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_typed() {
        assert_eq!(parse_number("90"), Some(90.0));
        assert_eq!(parse_number(" -1.5 "), Some(-1.5));
        assert_eq!(parse_number("1,5"), Some(1.5));
        assert_eq!(parse_number("\u{2212}2"), Some(-2.0));
        assert_eq!(parse_number("45°"), Some(45.0));
        assert_eq!(parse_number("1e3 m"), Some(1000.0));
        assert_eq!(parse_number("1,000.5"), Some(1000.5));
        assert_eq!(parse_number("abc"), None);
        assert_eq!(parse_number(""), None);
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(3.0), "3");
    }
}
