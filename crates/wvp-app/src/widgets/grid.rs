//! Grids of numbers: each number formatted and measured once, the cells marked where they
//! differ from the slide, and the grid as the table a screen reader reads.

use std::sync::Arc;

use egui::{Galley, Ui};
use wvp_core::pipeline::MatrixInfo;
use wvp_core::seed::{Comparison, TableKey};

use crate::a11y;
use crate::format::{Digits, num};
use crate::theme;

/// How a cell compares with the slide's printed value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mark {
    /// The slide prints nothing here (or comparing is off).
    #[default]
    None,
    /// The computed value rounds to the printed one.
    Same,
    /// It does not: the cell gets the "differs" background.
    Differs,
}

/// Per-cell marks of a table of `rows` × `cols` from the comparisons of table `key`.
#[must_use]
pub fn marks(cmp: &[Comparison], key: TableKey, rows: usize, cols: usize) -> Vec<Vec<Mark>> {
    let mut m = vec![vec![Mark::None; cols]; rows];
    for c in cmp.iter().filter(|c| c.table == key) {
        if let Some(cell) = m.get_mut(c.row).and_then(|r| r.get_mut(c.col)) {
            *cell = if c.matches { Mark::Same } else { Mark::Differs };
        }
    }
    m
}

/// The numbers of a grid as shown: each formatted and laid out once (a frame would otherwise
/// lay each out again for every width asked of it), and the width of its columns: that of the
/// widest number, at least `GRID_MIN_COL` (the narrowest a column of numbers is drawn).
///
/// In a part of the page that is not painted ([`unseen`]) the numbers are only formatted, and
/// measured by their glyphs' advances ([`MonoWidths`]): their text is all a screen reader
/// needs, and shaping every number of every matrix out of sight cost most of a frame.
pub struct Cells {
    numbers: Vec<Vec<Number>>,
    /// A column's width, its padding included.
    width: f32,
}

/// One number of [`Cells`]: laid out to be painted, or only its text and width.
enum Number {
    Laid(Arc<Galley>),
    Unseen { text: String, width: f32 },
}

impl Number {
    fn text(&self) -> &str {
        match self {
            Self::Laid(g) => g.text(),
            Self::Unseen { text, .. } => text,
        }
    }

    fn width(&self) -> f32 {
        match self {
            Self::Laid(g) => g.size().x,
            Self::Unseen { width, .. } => *width,
        }
    }
}

impl Cells {
    /// The cells of `rows` at `precision` decimals (and its decimal separator).
    #[must_use]
    pub fn new(ui: &Ui, rows: &[Vec<f64>], precision: impl Into<Digits>) -> Self {
        let precision = precision.into();
        let font = egui::TextStyle::Monospace.resolve(ui.style());
        // In the colour [`grid`] paints them in: a galley's colour is part of what egui caches
        // it by, so the galley measured is the one painted.
        let colour = theme::of(ui).text;
        let mut widths = unseen(ui).then(|| MonoWidths::new(font.clone()));
        let mut lay = |v: f64| {
            let text = num(v, precision);
            match widths.as_mut() {
                None => Number::Laid(ui.painter().layout_no_wrap(text, font.clone(), colour)),
                Some(widths) => Number::Unseen {
                    width: widths.of(ui, &text),
                    text,
                },
            }
        };
        // At least as wide as a one-digit negative number, so that matrices with and without
        // minus signs line up alike.
        let narrowest = lay(-1.0).width();
        let numbers: Vec<Vec<Number>> = rows
            .iter()
            .map(|row| row.iter().map(|v| lay(*v)).collect())
            .collect();
        let widest = numbers
            .iter()
            .flatten()
            .map(Number::width)
            .fold(GRID_MIN_COL.max(narrowest), f32::max);
        Self {
            numbers,
            width: (widest + 2.0 * CELL_PAD).ceil(),
        }
    }

    /// The width of a row of `columns` cells and the spacing between them.
    #[expect(clippy::cast_precision_loss, reason = "a handful of columns")]
    fn row_width(&self, columns: usize) -> f32 {
        columns as f32 * self.width + columns.saturating_sub(1) as f32 * GRID_SPACING
    }
}

/// Whether `ui` paints nothing: a part of the page out of sight that is laid out only for its
/// widgets and their accessibility nodes (see [`crate::page::section`]). Text that only
/// painting needs is not laid out there.
#[must_use]
pub fn unseen(ui: &Ui) -> bool {
    ui.opacity() <= 0.0
}

/// Widths of text in a monospace font without laying it out: the sum of its glyphs' advances
/// (a monospace font is not kerned), each character's looked up once, for a part of the page
/// that is not painted.
pub struct MonoWidths {
    font: egui::FontId,
    /// The advances of ASCII characters looked up so far (NaN: not yet).
    ascii: [f32; 128],
}

impl MonoWidths {
    /// Widths in `font`.
    #[must_use]
    pub fn new(font: egui::FontId) -> Self {
        Self {
            font,
            ascii: [f32::NAN; 128],
        }
    }

    /// The width of `text`.
    pub fn of(&mut self, ui: &Ui, text: &str) -> f32 {
        let mut width = 0.0;
        for c in text.chars() {
            let known = self.ascii.get(c as usize).copied().filter(|w| !w.is_nan());
            width += known.unwrap_or_else(|| {
                let w = ui.ctx().fonts_mut(|f| f.glyph_width(&self.font, c));
                if let Some(slot) = self.ascii.get_mut(c as usize) {
                    *slot = w;
                }
                w
            });
        }
        width
    }
}

/// What a screen reader gives as a table's caption: its name ("M_W · World matrix") and its
/// formula or convention.
#[derive(Debug, Clone, Copy)]
pub struct Caption<'a> {
    /// The table's name.
    pub name: &'a str,
    /// Its formula, if any.
    pub description: Option<&'a str>,
}

/// A grid of numbers, right-aligned in columns of one fixed width, in a monospace font; cells
/// marked [`Mark::Differs`] get the palette's "differs" background. For a screen reader it is
/// the table `name`, its cells the numbers as shown.
pub fn grid(
    ui: &mut Ui,
    name: &str,
    rows: &[Vec<f64>],
    precision: impl Into<Digits>,
    marks: &[Vec<Mark>],
) {
    let cells = Cells::new(ui, rows, precision);
    grid_of(
        ui,
        &cells,
        marks,
        Caption {
            name,
            description: None,
        },
    );
}

/// [`grid`] of cells already laid out.
///
/// Every cell has the same, known size, so the grid needs no `egui::Grid`, which would measure
/// its columns in an extra pass the first time it is shown (a whole extra layout of the page in
/// its first frame).
pub(super) fn grid_of(ui: &mut Ui, cells: &Cells, marks: &[Vec<Mark>], caption: Caption<'_>) {
    let cell = cells.width;
    let height = ui.text_style_height(&egui::TextStyle::Monospace).ceil();
    let p = theme::of(ui);
    ui.vertical(|ui| {
        let columns = cells.numbers.iter().map(Vec::len).max().unwrap_or(0);
        a11y::table(
            ui,
            caption.name,
            caption.description,
            cells.numbers.len(),
            columns,
        );
        let semantics = a11y::on(ui);
        ui.spacing_mut().item_spacing = egui::vec2(GRID_SPACING, GRID_ROW_SPACING);
        for (r, row) in cells.numbers.iter().enumerate() {
            ui.horizontal(|ui| {
                a11y::row(ui, r);
                for (c, number) in row.iter().enumerate() {
                    let mark = marks
                        .get(r)
                        .and_then(|m| m.get(c))
                        .copied()
                        .unwrap_or_default();
                    // The space and place `allocate_exact_size` gives, without the widget it
                    // makes for each cell: a number needs no hit test.
                    let size = egui::vec2(cell, height);
                    let (id, frame) = ui.allocate_space(size);
                    let rect = ui.layout().align_size_within_rect(size, frame);
                    if semantics {
                        a11y::cell(ui, id, rect, egui::Role::Cell, (r, c), number.text());
                    }
                    let Number::Laid(galley) = number else {
                        continue;
                    };
                    if mark == Mark::Differs {
                        ui.painter().rect_filled(rect, 2.0, p.diff_bg);
                    }
                    // Where `Painter::text` would put it: right-aligned, centred.
                    let at = egui::Align2::RIGHT_CENTER.anchor_size(
                        rect.right_center() - egui::vec2(CELL_PAD, 0.0),
                        galley.size(),
                    );
                    ui.painter().galley(at.min, Arc::clone(galley), p.text);
                }
            });
        }
    });
}

/// The width a [`matrix`](super::matrix) block takes: four columns of its widest number and the spacing
/// between them. Known before drawing, so a row of blocks can be laid out without squeezing one.
#[must_use]
pub fn matrix_width(cells: &Cells) -> f32 {
    cells.row_width(4) + 8.0
}

/// The cells of a matrix as [`matrix`](super::matrix) shows them.
#[must_use]
pub fn matrix_cells(ui: &Ui, m: &MatrixInfo, precision: impl Into<Digits>) -> Cells {
    let rows: Vec<Vec<f64>> = m.rows().iter().map(|r| r.to_vec()).collect();
    Cells::new(ui, &rows, precision)
}

const GRID_MIN_COL: f32 = 28.0;
const GRID_SPACING: f32 = 4.0;
const GRID_ROW_SPACING: f32 = 1.0;
const CELL_PAD: f32 = 2.0;

#[cfg(test)]
mod tests {
    use super::*;
    use egui::Color32;

    #[test]
    fn a_number_measured_by_its_glyphs_is_as_wide_as_laid_out() {
        // An unseen part takes the space it takes when painted: its numbers' widths from the
        // glyphs' advances match egui's layout of them, with either separator and sign.
        let ctx = egui::Context::default();
        let mut checked = 0;
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            let font = egui::TextStyle::Monospace.resolve(ui.style());
            let mut widths = MonoWidths::new(font.clone());
            for text in [
                "0.00",
                "−0.87",
                "-1",
                "12345.678",
                "1,25",
                "−1.00e−7",
                "—",
                "6.90",
            ] {
                let laid = ui
                    .painter()
                    .layout_no_wrap(text.to_owned(), font.clone(), Color32::WHITE)
                    .size()
                    .x;
                let measured = widths.of(ui, text);
                assert!(
                    (laid - measured).abs() < 0.5,
                    "{text}: laid out {laid}, measured {measured}"
                );
                assert!(measured > 0.0, "{text}");
                checked += 1;
            }
        });
        out.textures_delta.clear();
        assert_eq!(checked, 8);
    }
}
