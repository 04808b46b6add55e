//! Numbers typed or pasted by a person, with a decimal point or a decimal comma.
//!
//! A typed number may use either separator, whatever the page's setting: the slides print
//! "−0,87", a calculator shows "-0.87", and both mean the same. What cannot be told apart is
//! refused rather than guessed: "1,250" where the point is the decimal separator may be 1.25 or
//! 1250 (a thousands separator), so it is refused with both readings; no number may hold both
//! separators ("1,234.5") or one of them twice ("1.234.567").
//!
//! | text | [`Separator::Point`] | [`Separator::Comma`] |
//! |---|---|---|
//! | `0,87`, `0.87` | 0.87 | 0.87 |
//! | `−0,5` (U+2212) | −0.5 | −0.5 |
//! | `1,5e3` | 1500 | 1500 |
//! | `1,250` | refused (1.25 or 1250?) | 1.25 |
//! | `1.250` | 1.25 | refused (1.25 or 1250?) |
//! | `1,234.5`, `1 234` | refused | refused |
//!
//! A pasted matrix ([`parse_numbers`]) has one row per line; its values are separated by tabs,
//! semicolons or spaces, and by commas only where the point is the decimal separator (under the
//! comma, "0,5" is one number).

use thiserror::Error;

use super::{Separator, escape_within};

/// Why a text is not a number.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ParseNumberError {
    /// Nothing but spaces.
    #[error("nothing was typed")]
    Empty,
    /// Not a decimal or exponent form at all (`abc`, `1 234`, `NaN`).
    #[error("“{0}” is not a number")]
    NotANumber(String),
    /// Both separators, or one of them twice: a thousands separator (`1,234.5`, `1.234.567`).
    #[error("“{0}” has a thousands separator: type the number without it, e.g. 1234.5")]
    Grouped(String),
    /// The other separator than the page's, followed by exactly three digits: a decimal
    /// separator or a thousands separator (`1,250` under the point).
    #[error("“{text}” could be {as_decimal} or {as_thousands}: type {as_decimal} for the first")]
    Ambiguous {
        /// The text as typed.
        text: String,
        /// The reading with a decimal separator, written with the page's (`1.250`).
        as_decimal: String,
        /// The reading with a thousands separator (`1250`).
        as_thousands: String,
    },
}

/// Why a pasted block is not a table of numbers.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ParseNumbersError {
    /// A value is not a number; `row` and `column` count from 1.
    #[error("row {row}, value {column}: {source}")]
    Value {
        /// The line, from 1 (blank lines are not counted).
        row: usize,
        /// The value in the line, from 1.
        column: usize,
        /// Why it is not a number.
        source: ParseNumberError,
    },
    /// Two separators (tab, `;`, or `,` under the point) with nothing between them.
    #[error("row {row}, value {column} is empty")]
    EmptyCell {
        /// The line, from 1 (blank lines are not counted).
        row: usize,
        /// The value in the line, from 1.
        column: usize,
    },
}

/// `s` quoted in a message: escaped, and cut after 40 characters.
fn quoted(s: &str) -> String {
    escape_within(s, 40)
}

/// Whether `int` and `frac` around a separator read as a thousands group: one to three digits
/// that are not all zero, then exactly three digits (`1,250`, `−12.000`; not `0,875`, `1,25`).
fn looks_grouped(int: &str, frac: &str) -> bool {
    let int = int.trim_start_matches(['-', '+']);
    (1..=3).contains(&int.len())
        && int.bytes().all(|b| b.is_ascii_digit())
        && int.bytes().any(|b| b != b'0')
        && frac.len() == 3
        && frac.bytes().all(|b| b.is_ascii_digit())
}

/// The number `text` reads as, where `decimal` is the page's decimal separator: a decimal or
/// exponent form (`2.5`, `-0,1`, `1e-3`, `1,5e3`, `inf`) with either separator, the minus as
/// `-` or U+2212, and spaces around it ignored.
///
/// # Errors
/// [`ParseNumberError`] when the text is empty, not a number (NaN included), holds a thousands
/// separator, or uses the other separator than `decimal` in a way that could be either (see the
/// module docs).
pub fn parse_number(text: &str, decimal: Separator) -> Result<f64, ParseNumberError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(ParseNumberError::Empty);
    }
    let t = t.replace('−', "-");
    let points = t.matches('.').count();
    let commas = t.matches(',').count();
    if (points > 0 && commas > 0) || points + commas > 1 {
        return Err(ParseNumberError::Grouped(quoted(text.trim())));
    }
    let (own, other) = match decimal {
        Separator::Point => ('.', ','),
        Separator::Comma => (',', '.'),
    };
    if let Some((int, frac)) = t.split_once(other)
        && looks_grouped(int, frac)
    {
        return Err(ParseNumberError::Ambiguous {
            text: quoted(text.trim()),
            as_decimal: format!("{int}{own}{frac}"),
            as_thousands: format!("{int}{frac}"),
        });
    }
    match t.replace(',', ".").parse::<f64>() {
        Ok(v) if !v.is_nan() => Ok(v),
        _ => Err(ParseNumberError::NotANumber(quoted(text.trim()))),
    }
}

/// A pasted block of numbers (a matrix from a spreadsheet, a CSV file, a slide), row by row:
/// one row per line (blank lines skipped), values separated by tabs, `;` or spaces, and by `,`
/// only when `decimal` is [`Separator::Point`]. Each value reads as [`parse_number`] reads it.
/// The rows may differ in length: the caller checks the shape it wants.
///
/// # Errors
/// [`ParseNumbersError`] naming the first value (row and column from 1) that is not a number,
/// or that is empty between two separators (a separator at the end of a line is allowed).
pub fn parse_numbers(text: &str, decimal: Separator) -> Result<Vec<Vec<f64>>, ParseNumbersError> {
    let cell_separator =
        |c: char| c == '\t' || c == ';' || (c == ',' && decimal == Separator::Point);
    let mut rows = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let row_number = rows.len() + 1;
        let mut row = Vec::new();
        let cells: Vec<&str> = line.split(cell_separator).collect();
        let last = cells.len() - 1;
        for (i, cell) in cells.iter().enumerate() {
            let words: Vec<&str> = cell.split_whitespace().collect();
            if words.is_empty() {
                // "1;2;" ends with a separator; "1;;2" has an empty cell.
                if i == last {
                    continue;
                }
                return Err(ParseNumbersError::EmptyCell {
                    row: row_number,
                    column: row.len() + 1,
                });
            }
            for word in words {
                let v = parse_number(word, decimal).map_err(|source| ParseNumbersError::Value {
                    row: row_number,
                    column: row.len() + 1,
                    source,
                })?;
                row.push(v);
            }
        }
        rows.push(row);
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    const BOTH: [Separator; 2] = [Separator::Point, Separator::Comma];

    fn close(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn either_separator_reads_under_either_setting() {
        for sep in BOTH {
            for (text, v) in [
                ("0,87", 0.87),
                ("0.87", 0.87),
                ("−0,5", -0.5),
                ("-0.5", -0.5),
                (" −0,71 ", -0.71),
                ("1e-3", 1e-3),
                ("1,5e3", 1500.0),
                ("2.5E-7", 2.5e-7),
                ("−1,5e−3", -1.5e-3),
                ("+3", 3.0),
                ("0,875", 0.875),
                (",5", 0.5),
                ("343,16", 343.16),
                ("inf", f64::INFINITY),
            ] {
                let got = parse_number(text, sep).unwrap();
                assert!(close(got, v), "{text} under {sep:?}: {got}");
            }
        }
    }

    #[test]
    fn a_thousands_separator_is_refused_not_guessed() {
        for sep in BOTH {
            for text in ["1,234.5", "1.234,5", "1.234.567", "1,234,567"] {
                assert!(
                    matches!(parse_number(text, sep), Err(ParseNumberError::Grouped(_))),
                    "{text} under {sep:?}"
                );
            }
            assert!(matches!(
                parse_number("1 234", sep),
                Err(ParseNumberError::NotANumber(_))
            ));
        }
        // The page's own separator is always the decimal one…
        assert!(close(
            parse_number("1,250", Separator::Comma).unwrap(),
            1.25
        ));
        assert!(close(
            parse_number("1.250", Separator::Point).unwrap(),
            1.25
        ));
        // …the other one, before three digits, could be a thousands separator.
        let e = parse_number("1,250", Separator::Point).unwrap_err();
        assert_eq!(
            e.to_string(),
            "“1,250” could be 1.250 or 1250: type 1.250 for the first"
        );
        assert_eq!(
            parse_number("−12.000", Separator::Comma),
            Err(ParseNumberError::Ambiguous {
                text: "−12.000".into(),
                as_decimal: "-12,000".into(),
                as_thousands: "-12000".into(),
            })
        );
        // Not a thousands group: a zero before it, or not three digits after it.
        assert!(close(
            parse_number("0,125", Separator::Point).unwrap(),
            0.125
        ));
        assert!(close(parse_number("1,25", Separator::Point).unwrap(), 1.25));
        assert!(close(
            parse_number("1,2500", Separator::Point).unwrap(),
            1.25
        ));
    }

    #[test]
    fn what_is_not_a_number_says_so() {
        for sep in BOTH {
            assert_eq!(parse_number("", sep), Err(ParseNumberError::Empty));
            assert_eq!(parse_number("   ", sep), Err(ParseNumberError::Empty));
            for text in ["abc", "NaN", "1,5x", "e3", "--1", "1e", "0x10"] {
                assert!(
                    matches!(
                        parse_number(text, sep),
                        Err(ParseNumberError::NotANumber(_))
                    ),
                    "{text}"
                );
            }
        }
        assert_eq!(
            parse_number("abc", Separator::Comma)
                .unwrap_err()
                .to_string(),
            "“abc” is not a number"
        );
        // A hostile text is quoted escaped.
        let e = parse_number("1\u{1b}[2J", Separator::Point).unwrap_err();
        assert!(!e.to_string().chars().any(char::is_control), "{e}");
    }

    #[test]
    fn a_pasted_matrix_reads_row_by_row() {
        let spreadsheet = "1\t0\t0\t3\n0\t1\t0\t-1\r\n0\t0\t1\t-5\n0\t0\t0\t1\n";
        for sep in BOTH {
            let m = parse_numbers(spreadsheet, sep).unwrap();
            assert_eq!(m.len(), 4);
            assert_eq!(m[1], [0.0, 1.0, 0.0, -1.0]);
            assert_eq!(m[3], [0.0, 0.0, 0.0, 1.0]);
        }
        // CSV with the point; spaces after the commas.
        let csv = "0.5, -0.87\n0.87, 0.5";
        assert_eq!(
            parse_numbers(csv, Separator::Point).unwrap(),
            [[0.5, -0.87], [0.87, 0.5]]
        );
        // The slides with the comma: semicolons, tabs or spaces between the values.
        for text in [
            "0,5; −0,87\n0,87; 0,5",
            "0,5\t−0,87\n0,87\t0,5",
            "0,5  −0,87\n\n  0,87 0,5  \n",
            "0,5;−0,87;\n0,87;0,5;",
        ] {
            assert_eq!(
                parse_numbers(text, Separator::Comma).unwrap(),
                [[0.5, -0.87], [0.87, 0.5]],
                "{text:?}"
            );
        }
        // Under the point a comma separates values: "0,5" is two of them.
        assert_eq!(
            parse_numbers("0,5", Separator::Point).unwrap(),
            [[0.0, 5.0]]
        );
        // Under the comma, a point still reads as a decimal point.
        assert_eq!(
            parse_numbers("0.5 1,5", Separator::Comma).unwrap(),
            [[0.5, 1.5]]
        );
        assert_eq!(
            parse_numbers("", Separator::Point).unwrap(),
            Vec::<Vec<f64>>::new()
        );
    }

    #[test]
    fn a_bad_value_is_named_by_row_and_column() {
        let e = parse_numbers("1 2\n3 x 4", Separator::Point).unwrap_err();
        assert_eq!(e.to_string(), "row 2, value 2: “x” is not a number");
        assert_eq!(
            parse_numbers("1;;2", Separator::Comma).unwrap_err(),
            ParseNumbersError::EmptyCell { row: 1, column: 2 }
        );
        assert!(matches!(
            parse_numbers("1,250 2", Separator::Comma),
            Ok(ref rows) if rows == &[vec![1.25, 2.0]]
        ));
        assert!(matches!(
            parse_numbers("1.5 1.250,5", Separator::Comma),
            Err(ParseNumbersError::Value {
                row: 1,
                column: 2,
                source: ParseNumberError::Grouped(_)
            })
        ));
    }
}
