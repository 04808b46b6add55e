//! Rounding for display only, and the texts copied to the clipboard: the core's values are
//! never changed. The numbers come from the core's one formatter ([`wvp_core::format`]).

use wvp_core::format::{INPUT, TABLE};

/// `v` with `precision` decimals and a real minus sign ([`TABLE`]); "−0.00" is shown as "0.00",
/// and magnitudes from 1e9 up in exponent form (`1e308`, not 309 digits).
#[must_use]
pub fn num(v: f64, precision: usize) -> String {
    TABLE.with_decimals(precision).format(v)
}

/// A number short enough for an input field ([`INPUT`]): up to six decimals, trailing zeros
/// dropped, and exponent notation for very large or small magnitudes (`1e308`, `2.5e-7`).
#[must_use]
pub fn short(v: f64) -> String {
    INPUT.format(v)
}

/// "(x, y, z)" with each component rounded.
#[must_use]
pub fn tuple(v: &[f64], precision: usize) -> String {
    let parts: Vec<String> = v.iter().map(|x| num(*x, precision)).collect();
    format!("({})", parts.join(", "))
}

/// "a + bi − cj + dk" with each component rounded and signs folded in.
#[must_use]
pub fn quaternion(q: wvp_core::Quaternion, precision: usize) -> String {
    let term = |v: f64| {
        if v < 0.0 {
            format!(" − {}", num(-v, precision))
        } else {
            format!(" + {}", num(v, precision))
        }
    };
    format!(
        "{}{}i{}j{}k",
        num(q.a, precision),
        term(q.b),
        term(q.c),
        term(q.d)
    )
}

/// A number as a spreadsheet or a compiler reads it: ASCII minus, full precision (the shortest
/// text that reads back as the same f64).
#[must_use]
pub fn plain(v: f64) -> String {
    let s = format!("{v:?}");
    let s = s.strip_suffix(".0").unwrap_or(&s);
    if s == "-0" { "0".into() } else { s.into() }
}

/// The rows of a matrix separated by tabs and line breaks: pastes into a spreadsheet as
/// sixteen number cells.
#[must_use]
pub fn copy_plain(rows: &[[f64; 4]; 4]) -> String {
    rows.iter()
        .map(|r| r.iter().map(|v| plain(*v)).collect::<Vec<_>>().join("\t"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The rows of a matrix as CSV.
#[must_use]
pub fn copy_csv(rows: &[[f64; 4]; 4]) -> String {
    rows.iter()
        .map(|r| r.iter().map(|v| plain(*v)).collect::<Vec<_>>().join(","))
        .collect::<Vec<_>>()
        .join("\n")
}

/// A `glm::mat4` initializer of the matrix: GLM's constructor takes the sixteen values column
/// by column, so the rows as printed are transposed here.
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
        let t = copy_plain(&rows);
        assert!(t.is_ascii());
        assert_eq!(t.lines().next(), Some("-0.5\t0.25\t0\t3"));
        let csv = copy_csv(&rows);
        assert_eq!(csv.lines().nth(2), Some("1e-20,0,1,-5"));
        for line in csv.lines() {
            for cell in line.split(',') {
                assert!(cell.parse::<f64>().is_ok(), "{cell}");
            }
        }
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
