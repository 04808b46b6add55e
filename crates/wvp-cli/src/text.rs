//! Text helpers for the human-readable formats: rounded numbers, aligned columns and wrapped
//! prose (control characters in messages are escaped by `wvp_core::format::escape`).

use wvp_core::format::TERMINAL;

/// `v` rounded to `precision` decimals ([`TERMINAL`]), with an ASCII minus so the text pastes
/// into any calculator; a value that rounds to zero prints without a sign ("0.00", not "-0.00"),
/// and magnitudes from 1e9 up in exponent form (`1e308`, not 309 digits).
#[must_use]
pub fn fixed(v: f64, precision: usize) -> String {
    TERMINAL.with_decimals(precision).format(v)
}

/// The width of `s` in terminal columns, counting each char as one (the tables hold digits,
/// Latin letters and a few symbols such as ×, ≤ and −).
#[must_use]
pub fn width(s: &str) -> usize {
    s.chars().count()
}

/// How a column's cells line up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    /// Text.
    Left,
    /// Numbers.
    Right,
}

/// Rows of cells printed in aligned columns, two spaces apart.
#[derive(Debug, Clone, Default)]
pub struct Grid {
    align: Vec<Align>,
    rows: Vec<Vec<String>>,
}

impl Grid {
    /// An empty grid with these column alignments; columns beyond them align left.
    #[must_use]
    pub fn new(align: &[Align]) -> Self {
        Self {
            align: align.to_vec(),
            rows: Vec::new(),
        }
    }

    /// Adds a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    /// The grid, each line indented by `indent` spaces, trailing blanks trimmed.
    #[must_use]
    pub fn render(&self, indent: usize) -> String {
        let columns = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..columns)
            .map(|c| {
                self.rows
                    .iter()
                    .filter_map(|r| r.get(c))
                    .map(|s| width(s))
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut out = String::new();
        for row in &self.rows {
            let mut line = " ".repeat(indent);
            for (c, cell) in row.iter().enumerate() {
                if c > 0 {
                    line.push_str("  ");
                }
                let pad = " ".repeat(widths[c].saturating_sub(width(cell)));
                match self.align.get(c).copied().unwrap_or(Align::Left) {
                    Align::Left => {
                        line.push_str(cell);
                        line.push_str(&pad);
                    }
                    Align::Right => {
                        line.push_str(&pad);
                        line.push_str(cell);
                    }
                }
            }
            out.push_str(line.trim_end());
            out.push('\n');
        }
        out
    }
}

/// `text` wrapped at spaces so lines stay within `max` columns, every line but the first
/// indented by `indent` spaces; `first_used` columns of the first line are already taken.
///
/// Runs of spaces inside a line are kept (the notes align matrix columns with them); the spaces
/// at a break are dropped. A word longer than a line stays whole.
#[must_use]
pub fn wrap(text: &str, indent: usize, first_used: usize, max: usize) -> String {
    let mut out = String::new();
    let mut used = first_used;
    let mut line_empty = true;
    let mut gap = 0;
    for word in text.split(' ') {
        if word.is_empty() {
            gap += 1;
            continue;
        }
        let w = width(word);
        let spaces = gap + 1;
        gap = 0;
        if !line_empty && used + spaces + w > max {
            out.push('\n');
            out.push_str(&" ".repeat(indent));
            used = indent;
            line_empty = true;
        }
        if !line_empty {
            out.push_str(&" ".repeat(spaces));
            used += spaces;
        }
        out.push_str(word);
        used += w;
        line_empty = false;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_and_signs() {
        assert_eq!(fixed(-0.7727, 2), "-0.77");
        assert_eq!(fixed(-0.001, 2), "0.00");
        assert_eq!(fixed(-0.0, 0), "0");
        assert_eq!(fixed(274.55, 0), "275");
        assert_eq!(fixed(f64::NAN, 2), "NaN");
        assert_eq!(fixed(f64::NEG_INFINITY, 2), "-inf");
        assert_eq!(fixed(999_999_999.0, 1), "999999999.0");
    }

    #[test]
    fn extreme_numbers_are_short() {
        // Before: 1e308 as 309 digits and two decimals (issue 18, item 7).
        assert_eq!(fixed(1e308, 2), "1e308");
        assert_eq!(fixed(-1.234_567e12, 2), "-1.23e12");
    }

    #[test]
    fn grid_aligns() {
        let mut g = Grid::new(&[Align::Left, Align::Right]);
        g.row(vec!["vertex".into(), "x".into()]);
        g.row(vec!["A".into(), "-0.28".into()]);
        assert_eq!(g.render(2), "  vertex      x\n  A       -0.28\n");
    }

    #[test]
    fn wraps_words() {
        assert_eq!(wrap("aa bb cc", 2, 0, 5), "aa bb\n  cc");
        assert_eq!(wrap("averylongword b", 2, 0, 5), "averylongword\n  b");
        assert_eq!(wrap("a  b   c", 0, 0, 7), "a  b\nc");
        assert_eq!(wrap(" a", 0, 0, 9), "a");
    }
}
