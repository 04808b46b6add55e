//! Rounding for display only, and the texts copied to the clipboard: the core's values are
//! never changed. The numbers come from the core's one formatter ([`wvp_core::format`]), with
//! the page's decimal separator ([`Digits`]); code (Copy as GLM code) always has the point.

use wvp_core::format::{Format, INPUT, Separator, TABLE};

/// How the page writes a number: how many decimals, and which decimal separator
/// ([`crate::display::Display::digits`]). A bare `usize` converts to it with the point, so
/// `num(v, 3)` keeps meaning what it meant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Digits {
    /// Decimals shown.
    pub decimals: usize,
    /// The decimal separator.
    pub decimal: Separator,
}

impl Digits {
    /// The same separator with `decimals` decimals.
    #[must_use]
    pub const fn with(self, decimals: usize) -> Self {
        Self { decimals, ..self }
    }

    /// The same with `n` more decimals.
    #[must_use]
    pub const fn more(self, n: usize) -> Self {
        self.with(self.decimals + n)
    }

    /// The same with at least `n` decimals.
    #[must_use]
    pub fn at_least(self, n: usize) -> Self {
        self.with(self.decimals.max(n))
    }

    /// What separates the values of a list in a text: `, ` with the point, `; ` with the comma
    /// (where `(0,5, 1)` could not be read).
    #[must_use]
    pub const fn list_separator(self) -> &'static str {
        match self.decimal {
            Separator::Point => ", ",
            Separator::Comma => "; ",
        }
    }
}

impl From<usize> for Digits {
    fn from(decimals: usize) -> Self {
        Self {
            decimals,
            decimal: Separator::Point,
        }
    }
}

/// `v` with `digits` decimals and a real minus sign ([`TABLE`]); "−0.00" is shown as "0.00",
/// and magnitudes from 1e9 up in exponent form (`1e308`, not 309 digits).
#[must_use]
pub fn num(v: f64, digits: impl Into<Digits>) -> String {
    let d = digits.into();
    Format {
        decimal: d.decimal,
        ..TABLE
    }
    .with_decimals(d.decimals)
    .format(v)
}

/// A number short enough for an input field ([`INPUT`]): up to six decimals, trailing zeros
/// dropped, and exponent notation for very large or small magnitudes (`1e308`, `2.5e-7`).
#[must_use]
pub fn short(v: f64) -> String {
    INPUT.format(v)
}

/// [`short`] with `decimal` as the decimal separator (`-0,5`): what an input shows, and reads
/// back ([`crate::number_input::parse`] takes either separator).
#[must_use]
pub fn short_in(v: f64, decimal: Separator) -> String {
    Format { decimal, ..INPUT }.format(v)
}

/// "(x, y, z)" with each component rounded; "(x; y; z)" with the decimal comma.
#[must_use]
pub fn tuple(v: &[f64], digits: impl Into<Digits>) -> String {
    let d = digits.into();
    let parts: Vec<String> = v.iter().map(|x| num(*x, d)).collect();
    format!("({})", parts.join(d.list_separator()))
}

/// "a + bi − cj + dk" with each component rounded and signs folded in.
#[must_use]
pub fn quaternion(q: wvp_core::Quaternion, digits: impl Into<Digits>) -> String {
    let d = digits.into();
    let term = |v: f64| {
        if v < 0.0 {
            format!(" − {}", num(-v, d))
        } else {
            format!(" + {}", num(v, d))
        }
    };
    format!("{}{}i{}j{}k", num(q.a, d), term(q.b), term(q.c), term(q.d))
}

/// `text`, a formula or value that the core wrote with the point (`T(0.5, −1, 2)`,
/// `cos 30° = 0.866`), with `decimal`: under the comma a point between two digits becomes a
/// comma, and a comma and space between two numbers becomes `; ` so that the list stays
/// readable (`T(0,5; −1; 2)`). With the point, `text` itself.
#[must_use]
pub fn localize(text: &str, decimal: Separator) -> std::borrow::Cow<'_, str> {
    if decimal == Separator::Point || !text.contains(['.', ',']) {
        return std::borrow::Cow::Borrowed(text);
    }
    let chars: Vec<char> = text.chars().collect();
    let at = |i: usize| chars.get(i).copied();
    let mut out = String::with_capacity(text.len() + 4);
    for (i, &c) in chars.iter().enumerate() {
        let before = i.checked_sub(1).and_then(at);
        let digit_before = before.is_some_and(|b| b.is_ascii_digit());
        match c {
            '.' if digit_before && at(i + 1).is_some_and(|a| a.is_ascii_digit()) => out.push(','),
            ',' if (digit_before || before == Some('°'))
                && at(i + 1) == Some(' ')
                && at(i + 2).is_some_and(|n| n.is_ascii_digit() || n == '−' || n == '-') =>
            {
                out.push(';');
            }
            _ => out.push(c),
        }
    }
    std::borrow::Cow::Owned(out)
}

/// A number as a spreadsheet or a compiler reads it: ASCII minus, full precision (the shortest
/// text that reads back as the same f64).
#[must_use]
pub fn plain(v: f64) -> String {
    let s = format!("{v:?}");
    let s = s.strip_suffix(".0").unwrap_or(&s);
    if s == "-0" { "0".into() } else { s.into() }
}

/// [`plain`] with `decimal` as the decimal separator: what a spreadsheet set to that language
/// reads as a number (`-0,5`).
#[must_use]
pub fn plain_in(v: f64, decimal: Separator) -> String {
    let s = plain(v);
    match decimal {
        Separator::Point => s,
        Separator::Comma => s.replace('.', ","),
    }
}

/// What separates the cells of a CSV line: `,` with the decimal point, `;` with the decimal
/// comma (as spreadsheets in decimal-comma languages write and read CSV).
#[must_use]
pub const fn csv_separator(decimal: Separator) -> u8 {
    match decimal {
        Separator::Point => b',',
        Separator::Comma => b';',
    }
}

/// The rows of a matrix separated by tabs and line breaks, each number with `decimal`: pastes
/// into a spreadsheet as sixteen number cells.
#[must_use]
pub fn copy_plain(rows: &[[f64; 4]; 4], decimal: Separator) -> String {
    rows.iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(|v| plain_in(*v, decimal)).collect();
            cells.join("\t")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The rows of a matrix as CSV: `0.5,1` with the decimal point, `0,5;1` with the comma.
#[must_use]
pub fn copy_csv(rows: &[[f64; 4]; 4], decimal: Separator) -> String {
    let sep = char::from(csv_separator(decimal)).to_string();
    rows.iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(|v| plain_in(*v, decimal)).collect();
            cells.join(&sep)
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A `glm::mat4` initializer of the matrix: GLM's constructor takes the sixteen values column
/// by column, so the rows as printed are transposed here. It is C++ code, so its numbers have
/// the decimal point and the comma between them whatever the page's decimal separator is:
/// there is deliberately no separator to pass.
#[must_use]
pub fn copy_glm(name: &str, symbol: &str, rows: &[[f64; 4]; 4]) -> String {
    let ident: String = symbol
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    let columns: Vec<String> = (0..4)
        .map(|c| {
            let col: Vec<String> = (0..4).map(|r| plain(rows[r][c])).collect();
            format!("    {}", col.join(", "))
        })
        .collect();
    format!(
        "// {name} ({symbol}). glm::mat4 takes its values column by column: each line below is\n\
         // one column of the matrix as printed (translation in the last one).\n\
         glm::mat4 {ident} = glm::mat4(\n{}\n);",
        columns.join(",\n")
    )
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    #[test]
    fn short_numbers_fit_an_input_field() {
        assert_eq!(short(1e308), "1e308");
        assert_eq!(short(-2.5e-7), "-2.5e-7");
        assert_eq!(short(1e20), "1e20");
        assert_eq!(short(120.0), "120");
        assert_eq!(short(-0.5), "-0.5");
        assert_eq!(short(0.1 + 0.2), "0.3");
        assert_eq!(short(-0.0), "0");
        assert_eq!(short(1_234_567.0), "1234567");
        assert_eq!(short(12_345_678.0), "1.235e7");
        for v in [1e308, -2.5e-7, 120.0, 9_999_999.0, 0.000_123_4] {
            assert!(short(v).chars().count() <= 10, "{v}: {}", short(v));
        }
    }

    /// The formatters as they were before the core's one formatter.
    fn old_num(v: f64, precision: usize) -> String {
        if v.is_nan() {
            return "NaN".into();
        }
        if v.is_infinite() {
            return if v > 0.0 {
                "∞".into()
            } else {
                "−∞".into()
            };
        }
        let s = format!("{v:.precision$}");
        let negative_zero = s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.');
        if negative_zero {
            s[1..].to_string()
        } else {
            s.replace('-', "−")
        }
    }

    fn old_short(v: f64) -> String {
        if !v.is_finite() {
            return format!("{v}");
        }
        let a = v.abs();
        if a != 0.0 && !(1e-4..1e7).contains(&a) {
            let s = format!("{v:.3e}");
            return match s.split_once('e') {
                Some((m, e)) => {
                    let m = m.trim_end_matches('0').trim_end_matches('.');
                    format!("{m}e{e}")
                }
                None => s,
            };
        }
        let s = format!("{v:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" { "0".into() } else { s.into() }
    }

    fn values() -> Vec<f64> {
        let mut v = vec![
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
        ];
        for e in -320..=308 {
            for m in [1.0, -1.0, 1.234_567_89, -4.999_95, 9.999_999_9] {
                v.push(m * 10f64.powi(e));
            }
        }
        v
    }

    #[test]
    fn num_and_short_write_what_they_wrote() {
        for v in values() {
            assert_eq!(short(v), old_short(v), "{v:e}");
            for p in 0..=6 {
                if v.abs() < 1e9 || !v.is_finite() {
                    assert_eq!(num(v, p), old_num(v, p), "{v:e} at {p}");
                }
            }
        }
    }

    #[test]
    fn num_never_spells_out_309_digits() {
        // Before: "1000…000.00", 312 characters (issue 18, item 7).
        assert_eq!(num(1e308, 2), "1e308");
        assert_eq!(num(-1.5e10, 3), "−1.5e10");
        assert_eq!(num(f64::MAX, 0), "2e308");
        assert_eq!(num(999_999_999.0, 1), "999999999.0");
    }

    #[test]
    fn copies_are_plain_ascii_numbers() {
        let rows = [
            [-0.5, 0.25, 0.0, 3.0],
            [0.0, 1.0, -0.0, -1.0],
            [1e-20, 0.0, 1.0, -5.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let t = copy_plain(&rows, Separator::Point);
        assert!(t.is_ascii());
        assert_eq!(t.lines().next(), Some("-0.5\t0.25\t0\t3"));
        let csv = copy_csv(&rows, Separator::Point);
        assert_eq!(csv.lines().nth(2), Some("1e-20,0,1,-5"));
        for line in csv.lines() {
            for cell in line.split(',') {
                assert!(cell.parse::<f64>().is_ok(), "{cell}");
            }
        }
    }

    #[test]
    fn copies_follow_the_decimal_comma_but_code_does_not() {
        let rows = [
            [-0.5, 0.25, 0.0, 3.0],
            [0.0, 1.0, 0.0, -1.0],
            [1.5e-20, 0.0, 1.0, -5.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let t = copy_plain(&rows, Separator::Comma);
        assert_eq!(t.lines().next(), Some("-0,5\t0,25\t0\t3"));
        let csv = copy_csv(&rows, Separator::Comma);
        assert_eq!(csv.lines().next(), Some("-0,5;0,25;0;3"));
        assert_eq!(csv.lines().nth(2), Some("1,5e-20;0;1;-5"));
        let back = wvp_core::format::parse_numbers(&csv, Separator::Comma).unwrap();
        assert_eq!(back[0], [-0.5, 0.25, 0.0, 3.0]);
        // GLM code is C++: the point, whatever the page shows.
        let code = copy_glm("Scale", "S", &rows);
        assert!(code.contains("    -0.5, 0, 1.5e-20, 0,\n"), "{code}");
        assert!(!code.contains("0,5"), "{code}");
    }

    #[test]
    fn formulas_of_the_core_follow_the_comma() {
        let f = "T(0.5, −1, 2) · R(30°, 0, 1) = 0.866";
        assert_eq!(localize(f, Separator::Point), f);
        assert_eq!(
            localize(f, Separator::Comma),
            "T(0,5; −1; 2) · R(30°; 0; 1) = 0,866"
        );
        // Prose commas and full stops are not numbers.
        assert_eq!(
            localize("needs M_V, which. Rows 1.", Separator::Comma),
            "needs M_V, which. Rows 1."
        );
    }

    #[test]
    fn the_decimal_comma_reaches_every_number_text() {
        let comma = Digits {
            decimals: 2,
            decimal: Separator::Comma,
        };
        assert_eq!(num(343.156, comma), "343,16");
        assert_eq!(num(-0.8731, comma), "−0,87");
        assert_eq!(num(-0.8731, 2), "−0.87");
        assert_eq!(num(1.0, comma.more(1)), "1,000");
        assert_eq!(tuple(&[0.5, -1.0], comma), "(0,50; −1,00)");
        assert_eq!(tuple(&[0.5, -1.0], 2), "(0.50, −1.00)");
        let q = wvp_core::Quaternion::new(0.5, -0.26, 0.0, 1.0);
        assert_eq!(quaternion(q, comma.with(1)), "0,5 − 0,3i + 0,0j + 1,0k");
        assert_eq!(short_in(-0.5, Separator::Comma), "-0,5");
        assert_eq!(short_in(-2.5e-7, Separator::Comma), "-2,5e-7");
        assert_eq!(short_in(-0.5, Separator::Point), short(-0.5));
    }

    #[test]
    fn glm_code_lists_the_columns() {
        let rows = [
            [1.0, 0.0, 0.0, 3.0],
            [0.0, 1.0, 0.0, -1.0],
            [0.0, 0.0, 1.0, -5.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let code = copy_glm("Translation", "T", &rows);
        assert!(code.is_ascii());
        assert!(code.contains("glm::mat4 T = glm::mat4("));
        // The last column holds the translation.
        assert!(code.contains("    3, -1, -5, 1\n);"), "{code}");
        assert!(code.contains("    1, 0, 0, 0,"));
    }
}
