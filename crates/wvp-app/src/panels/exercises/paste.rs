//! Reading numbers typed or pasted into an exercise's cells: one cell's text, or a whole matrix
//! from a spreadsheet (tabs and line breaks), CSV (commas or semicolons) or GLM code
//! (`glm::mat4(…)`, whose constructor takes the matrix COLUMN by column).
//!
//! The decimal comma is read where it cannot be a separator: in one cell (`0,87`), and in a
//! paste whose values are separated by tabs, `;` or spaces (`0,87\t-0,5`). In a paste that
//! separates its values by commas (CSV, GLM), the comma separates and the point is the decimal
//! separator.

use std::fmt;

/// Why a text is not the numbers a part asks for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PasteError {
    /// A piece of the text is not a number.
    NotANumber(String),
    /// The text holds another count of numbers than the part has cells.
    Count {
        /// The part's cells.
        expected: usize,
        /// The numbers found.
        found: usize,
    },
}

impl fmt::Display for PasteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotANumber(t) => write!(f, "“{t}” is not a number"),
            Self::Count { expected, found } => {
                write!(f, "it holds {found} numbers where {expected} are asked for")
            }
        }
    }
}

impl std::error::Error for PasteError {}

/// The numbers of a paste, in the order the text has them.
#[derive(Debug, Clone, PartialEq)]
pub struct Pasted {
    /// The numbers.
    pub values: Vec<f64>,
    /// Whether they come column by column (GLM's matrix constructors take columns).
    pub column_major: bool,
}

/// The number one cell's `text` reads as, `None` when it is empty; accepts `0.87`, `0,87`,
/// `−0.5` (U+2212), `1e-3`, a C++ float suffix (`0.5f`) and a simple fraction (`1/2`).
///
/// # Errors
/// [`PasteError::NotANumber`] when the text is not one of those.
pub fn cell(text: &str) -> Result<Option<f64>, PasteError> {
    let t = text.trim();
    if t.is_empty() {
        return Ok(None);
    }
    number(t, true).map(Some)
}

/// Reads one number; with `comma`, a lone comma is the decimal separator.
fn number(text: &str, comma: bool) -> Result<f64, PasteError> {
    let refuse = || PasteError::NotANumber(shown(text));
    let mut t = text.trim().replace(['−', '–'], "-").replace('+', "");
    if comma && t.matches(',').count() == 1 && !t.contains('.') {
        t = t.replace(',', ".");
    }
    if let Some((n, d)) = t.split_once('/') {
        let (n, d) = (plain(n).ok_or_else(refuse)?, plain(d).ok_or_else(refuse)?);
        return if d == 0.0 { Err(refuse()) } else { Ok(n / d) };
    }
    plain(&t).ok_or_else(refuse)
}

/// A finite number in Rust's syntax, allowing a C++ float suffix.
fn plain(t: &str) -> Option<f64> {
    let t = t.trim();
    let t = t.strip_suffix(['f', 'F']).unwrap_or(t);
    // "inf" and "nan" parse in Rust; no answer is either.
    if t.chars()
        .any(|c| c.is_ascii_alphabetic() && c != 'e' && c != 'E')
    {
        return None;
    }
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// At most 40 characters, without control characters, for a message.
fn shown(text: &str) -> String {
    text.chars().filter(|c| !c.is_control()).take(40).collect()
}

/// Whether `text` is GLM (or GLSL) code: a `mat`, `vec` or `quat` constructor.
fn is_glm(text: &str) -> bool {
    let lower = text.to_ascii_lowercase();
    [
        "mat2", "mat3", "mat4", "vec2", "vec3", "vec4", "quat", "dmat", "dvec",
    ]
    .iter()
    .any(|n| lower.contains(n))
        && text.contains('(')
}

/// The numbers of a pasted text (see the module's docs for the formats it reads).
///
/// # Errors
/// [`PasteError::NotANumber`] for a piece that is not a number.
pub fn parse(text: &str) -> Result<Pasted, PasteError> {
    let text = text.replace('\r', "");
    if is_glm(&text) {
        return glm(&text);
    }
    // Brackets of a JSON or a maths-style matrix separate like spaces.
    let text: String = text
        .chars()
        .map(|c| if "[](){}|".contains(c) { ' ' } else { c })
        .collect();
    let (separator, comma): (fn(char) -> bool, bool) = if text.contains('\t') {
        (|c| c == '\t' || c == '\n', true)
    } else if text.contains(';') {
        (|c| c == ';' || c == '\n', true)
    } else if text.contains(',') && commas_separate(&text) {
        (|c| c == ',' || c == '\n', false)
    } else {
        (char::is_whitespace, true)
    };
    let values = text
        .split(separator)
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| number(p, comma))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Pasted {
        values,
        column_major: false,
    })
}

/// Whether the commas of `text` separate values (CSV: `1,2,3`, `1, 2`), rather than being
/// decimal commas between values that spaces separate (`0,87 -0,5`).
fn commas_separate(text: &str) -> bool {
    text.lines().any(|line| {
        let tokens: Vec<&str> = line.split_whitespace().collect();
        // "1, 2" or "1 ,2": a comma beside a space; "1,2,3": one token with several commas.
        tokens.len() <= 1 && line.matches(',').count() > 1
            || line.contains(", ")
            || line.contains(" ,")
            || tokens
                .iter()
                .any(|t| t.starts_with(',') || t.ends_with(','))
            || tokens.len() == 1 && line.contains(',') && line.contains('.')
    })
}

/// GLM code: every number between the constructor's parentheses, in its (column) order.
fn glm(text: &str) -> Result<Pasted, PasteError> {
    let start = text.find('(').map_or(0, |i| i + 1);
    let lower = text.to_ascii_lowercase();
    let column_major = lower.contains("mat");
    let mut values = Vec::new();
    for token in without_calls(&text[start..]).split([',', '(', ')', ';']) {
        let t = token.trim();
        if !t.is_empty() {
            values.push(number(t, false)?);
        }
    }
    Ok(Pasted {
        values,
        column_major,
    })
}

/// `text` without the names of the constructors it calls (`glm::vec4(` becomes `(`); a word
/// that is not a call stays, to be refused as a number.
fn without_calls(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        // A letter right after a digit or point belongs to the number (`1e-3`, `0.5f`).
        let after_number = i > 0 && (chars[i - 1].is_ascii_digit() || chars[i - 1] == '.');
        if !(c.is_ascii_alphabetic() || c == '_') || after_number {
            out.push(c);
            i += 1;
            continue;
        }
        let end = (i..chars.len())
            .find(|&j| !(chars[j].is_ascii_alphanumeric() || chars[j] == '_' || chars[j] == ':'))
            .unwrap_or(chars.len());
        let next = chars[end..].iter().find(|c| !c.is_whitespace());
        if next != Some(&'(') {
            out.extend(&chars[i..end]);
        }
        i = end;
    }
    out
}

impl Pasted {
    /// The numbers for a part of `rows` × `cols` cells, row by row; a matrix from GLM code is
    /// transposed from its columns, and GLM's one-number form (`glm::mat4(1.0f)`) fills the
    /// diagonal.
    ///
    /// # Errors
    /// [`PasteError::Count`] when the paste holds another count of numbers.
    pub fn cells(&self, rows: usize, cols: usize) -> Result<Vec<f64>, PasteError> {
        let n = rows * cols;
        if self.column_major && self.values.len() == 1 && rows == cols && rows > 1 {
            let d = self.values[0];
            return Ok((0..n)
                .map(|i| if i / cols == i % cols { d } else { 0.0 })
                .collect());
        }
        if self.values.len() != n {
            return Err(PasteError::Count {
                expected: n,
                found: self.values.len(),
            });
        }
        if self.column_major && rows > 1 && cols > 1 {
            // values[c * rows + r] is row r of column c.
            Ok((0..n)
                .map(|i| self.values[(i % cols) * rows + i / cols])
                .collect())
        } else {
            Ok(self.values.clone())
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    fn cells(text: &str, rows: usize, cols: usize) -> Vec<f64> {
        parse(text).unwrap().cells(rows, cols).unwrap()
    }

    #[test]
    fn one_cell_reads_points_commas_and_the_real_minus() {
        assert_eq!(cell("0.87"), Ok(Some(0.87)));
        assert_eq!(cell("0,87"), Ok(Some(0.87)));
        assert_eq!(cell(" −0,87 "), Ok(Some(-0.87)));
        assert_eq!(cell("-1e-3"), Ok(Some(-0.001)));
        assert_eq!(cell("0.5f"), Ok(Some(0.5)));
        assert_eq!(cell("1/2"), Ok(Some(0.5)));
        assert_eq!(cell(""), Ok(None));
        assert_eq!(cell("  "), Ok(None));
        for bad in ["abc", "1/0", "inf", "NaN", "1,2,3", "1.2,3", "0.8.7"] {
            assert!(cell(bad).is_err(), "{bad}");
        }
        assert_eq!(cell("x1").unwrap_err().to_string(), "“x1” is not a number");
    }

    #[test]
    fn a_spreadsheet_paste_fills_row_by_row_with_either_decimal_separator() {
        let expected = vec![0.87, -0.5, 0.0, 3.0, 0.5, 0.87, 0.0, -1.0];
        for text in [
            "0.87\t-0.5\t0\t3\n0.5\t0.87\t0\t-1\n",
            "0,87\t-0,5\t0\t3\r\n0,5\t0,87\t0\t-1",
            "0,87;-0,5;0;3\n0,5;0,87;0;-1",
            "0,87 −0,5 0 3\n0,5 0,87 0 -1",
            "0.87 -0.5 0 3\n0.5 0.87 0 -1",
            "0.87,-0.5,0,3\n0.5,0.87,0,-1",
            "0.87, -0.5, 0, 3\n0.5, 0.87, 0, -1",
            "[[0.87, -0.5, 0, 3], [0.5, 0.87, 0, -1]]",
        ] {
            assert_eq!(cells(text, 2, 4), expected, "{text:?}");
        }
    }

    #[test]
    fn glm_code_is_read_column_by_column() {
        // GLM's mat4 constructor takes columns: the translation (3, −1, −5) is its last four.
        let code = "glm::mat4 T = glm::mat4(\n  1.0f, 0.0f, 0.0f, 0.0f,\n  0.0f, 1.0f, 0.0f, 0.0f,\n  \
                    0.0f, 0.0f, 1.0f, 0.0f,\n  3.0f, -1.0f, -5.0f, 1.0f);";
        assert_eq!(
            cells(code, 4, 4),
            vec![
                1.0, 0.0, 0.0, 3.0, //
                0.0, 1.0, 0.0, -1.0, //
                0.0, 0.0, 1.0, -5.0, //
                0.0, 0.0, 0.0, 1.0,
            ],
            "the translation in the last column"
        );
        let nested = "glm::mat2(glm::vec2(1, 2), glm::vec2(3, 4))";
        assert_eq!(cells(nested, 2, 2), vec![1.0, 3.0, 2.0, 4.0]);
        assert_eq!(
            cells("glm::mat3(2.0f)", 3, 3),
            vec![2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0]
        );
        // A vector or quaternion keeps its order (glm::quat is w, x, y, z: a, b, c, d).
        assert_eq!(cells("glm::vec3(1.5, -2, 0)", 3, 1), vec![1.5, -2.0, 0.0]);
        assert_eq!(
            cells("glm::quat(0.71f, 0.0f, 0.71f, 0.0f)", 1, 4),
            vec![0.71, 0.0, 0.71, 0.0]
        );
    }

    #[test]
    fn a_paste_of_another_size_or_with_words_is_refused_with_a_reason() {
        assert_eq!(
            parse("1\t2\n3\t4").unwrap().cells(4, 4),
            Err(PasteError::Count {
                expected: 16,
                found: 4
            })
        );
        assert_eq!(
            parse("1\tx\n3\t4").unwrap_err(),
            PasteError::NotANumber("x".into())
        );
        assert!(parse("glm::mat2(1, two, 3, 4)").is_err());
        let e = parse("1 2 3").unwrap().cells(2, 2).unwrap_err();
        assert_eq!(e.to_string(), "it holds 3 numbers where 4 are asked for");
    }
}
