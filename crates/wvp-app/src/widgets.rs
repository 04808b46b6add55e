//! Small reusable pieces: matrix grids, seed notes, error boxes, labelled number inputs.

use egui::{Color32, RichText, Ui};
use wvp_core::notes::SeedNote;
use wvp_core::pipeline::MatrixInfo;

use crate::format::num;
use crate::theme;

/// The width of the widest number of `rows` as shown, at least [`GRID_MIN_COL`].
fn cell_width(ui: &Ui, rows: &[Vec<f64>], precision: usize) -> f32 {
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    rows.iter()
        .flatten()
        .map(|v| {
            ui.painter()
                .layout_no_wrap(num(*v, precision), font.clone(), Color32::WHITE)
                .size()
                .x
        })
        .fold(GRID_MIN_COL, f32::max)
}

/// A grid of numbers, right-aligned in columns of one fixed width, in a monospace font.
pub fn grid(ui: &mut Ui, id: &str, rows: &[Vec<f64>], precision: usize) {
    let cell = cell_width(ui, rows, precision);
    let height = ui.text_style_height(&egui::TextStyle::Monospace);
    egui::Grid::new(id)
        .spacing([GRID_SPACING, 1.0])
        .min_col_width(cell)
        .max_col_width(cell)
        .show(ui, |ui| {
            for row in rows {
                for v in row {
                    ui.allocate_ui_with_layout(
                        egui::vec2(cell, height),
                        egui::Layout::right_to_left(egui::Align::Center),
                        |ui| ui.label(RichText::new(num(*v, precision)).monospace()),
                    );
                }
                ui.end_row();
            }
        });
}

/// The width a [`matrix`] block takes: four columns of its widest number and the spacing
/// between them. Known before drawing, so a row of blocks can be laid out without squeezing one.
#[must_use]
pub fn matrix_width(ui: &Ui, m: &MatrixInfo, precision: usize) -> f32 {
    let rows: Vec<Vec<f64>> = m.rows().iter().map(|r| r.to_vec()).collect();
    4.0 * cell_width(ui, &rows, precision) + 3.0 * GRID_SPACING + 8.0
}

const GRID_MIN_COL: f32 = 28.0;
const GRID_SPACING: f32 = 6.0;

/// A matrix with its symbol, name and formula above it, in a block of [`matrix_width`].
pub fn matrix(ui: &mut Ui, m: &MatrixInfo, precision: usize, context: &str) {
    matrix_with(ui, m, precision, context, |_| {});
}

/// [`matrix`], with more content (e.g. the comparison with the slide) inside the same block.
pub fn matrix_with(
    ui: &mut Ui,
    m: &MatrixInfo,
    precision: usize,
    context: &str,
    below: impl FnOnce(&mut Ui),
) {
    let width = matrix_width(ui, m, precision);
    ui.allocate_ui(egui::vec2(width, 0.0), |ui| {
        ui.set_width(width);
        ui.vertical(|ui| {
            ui.label(RichText::new(m.symbol).strong())
                .on_hover_text(format!("{}: {}", m.name, m.formula));
            let rows: Vec<Vec<f64>> = m.rows().iter().map(|r| r.to_vec()).collect();
            grid(ui, &format!("{context}/{}", m.key), &rows, precision);
            ui.add(egui::Label::new(RichText::new(&m.formula).small().weak()).wrap());
            below(ui);
        });
    });
}

/// A seed note, collapsed to its title.
pub fn note(ui: &mut Ui, n: &SeedNote) {
    egui::CollapsingHeader::new(
        RichText::new(format!("Seed note · {} · {}", n.severity.label(), n.title))
            .color(theme::NOTE),
    )
    .id_salt(n.id)
    .show(ui, |ui| note_body(ui, n));
}

/// The body of a note: what the slide says, what is right, why, and the evidence.
pub fn note_body(ui: &mut Ui, n: &SeedNote) {
    ui.label(RichText::new(n.location).weak());
    ui.label(RichText::new("Slide says").strong());
    ui.label(&n.slide_says);
    ui.label(RichText::new("Correct").strong());
    ui.label(&n.correct);
    ui.label(&n.explanation);
    if !n.evidence.is_empty() {
        egui::Grid::new(("evidence", n.id))
            .striped(true)
            .show(ui, |ui| {
                ui.label(RichText::new("Evidence").strong());
                ui.label(RichText::new("Following the slide").strong());
                ui.label(RichText::new("Correct").strong());
                ui.end_row();
                for e in &n.evidence {
                    ui.label(&e.label);
                    ui.label(RichText::new(&e.slide).monospace());
                    ui.label(RichText::new(&e.correct).monospace().color(theme::OK));
                    ui.end_row();
                }
            });
    }
}

/// A red message where the user is looking.
pub fn error(ui: &mut Ui, text: &str) {
    egui::Frame::group(ui.style())
        .stroke(egui::Stroke::new(1.0, theme::ERROR))
        .show(ui, |ui| {
            ui.colored_label(theme::ERROR, text);
        });
}

/// A number input with a label that screen readers and UI tests can find.
pub fn number(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    speed: f64,
    suffix: &str,
) -> egui::Response {
    ui.horizontal(|ui| {
        let l = ui.label(label);
        ui.add(
            egui::DragValue::new(value)
                .speed(speed)
                .max_decimals(6)
                .suffix(suffix),
        )
        .labelled_by(l.id)
    })
    .inner
}

/// Three labelled inputs on one row, e.g. x, y, z of a position.
pub fn vec3(ui: &mut Ui, label: &str, names: [&str; 3], v: &mut [f64; 3], speed: f64) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(label);
        for (name, c) in names.iter().zip(v.iter_mut()) {
            let l = ui.label(RichText::new(*name).weak());
            changed |= ui
                .add(egui::DragValue::new(c).speed(speed).max_decimals(6))
                .labelled_by(l.id)
                .changed();
        }
    });
    changed
}

/// A coloured tag, e.g. "behind the camera".
pub fn tag(ui: &mut Ui, text: &str, colour: Color32) {
    ui.add(egui::Label::new(RichText::new(text).small().color(colour)).wrap());
}
