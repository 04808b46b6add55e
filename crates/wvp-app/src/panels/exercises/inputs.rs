//! The inputs of a part: a cell per number (Tab moves cell to cell in reading order), a matrix
//! pasted whole into any of its cells, options for a choice; the key beside them for a teacher.

use egui::{Event, Id, RichText, Stroke, Ui};
use wvp_core::exercise::{Key, Part, Shape, Value};

use super::paste;
use super::session::{Entry, Session, grid_of};
use crate::theme;

/// The width of a cell: a signed number with a few decimals.
const CELL_WIDTH: f32 = 70.0;

/// The width a part takes beside others: a 4 × 4 matrix and its marks.
pub const BLOCK_WIDTH: f32 = 330.0;

/// The name of cell `i` of a part of `shape` in words: "row 2, column 3", "y", "b".
#[must_use]
pub fn cell_name(shape: &Shape, i: usize) -> String {
    match shape {
        Shape::Matrix { cols, .. } => {
            let cols = (*cols).max(1);
            format!("row {}, column {}", i / cols + 1, i % cols + 1)
        }
        Shape::Quaternion => ["a", "b", "c", "d"]
            .get(i)
            .map_or_else(|| i.to_string(), |s| (*s).into()),
        Shape::Vector(n) if *n <= 4 => ["x", "y", "z", "w"]
            .get(i)
            .map_or_else(|| i.to_string(), |s| (*s).into()),
        Shape::Vector(_) => format!("entry {}", i + 1),
        Shape::Scalar | Shape::Choice(_) | Shape::Set(_) => "the value".into(),
    }
}

/// The cell's id, stable from frame to frame (the paste looks for the focused one).
fn cell_id(part: &str, i: usize) -> Id {
    Id::unique(("exercise-cell", part, i))
}

/// The mark of each cell of part `i` at the last check: `Some(true)` right, `Some(false)` wrong.
fn marks(session: &Session, i: usize, n: usize) -> Vec<Option<bool>> {
    let mut out = vec![None; n];
    let id = session.exercise.parts[i].id;
    if let Some(r) = session
        .report
        .as_ref()
        .and_then(|r| r.parts.iter().find(|p| p.id == id))
        && r.answered
    {
        for (m, c) in out.iter_mut().zip(&r.cells) {
            *m = Some(*c);
        }
    }
    for u in session.unread.iter().filter(|u| u.part == i) {
        if let Some(m) = out.get_mut(u.cell) {
            *m = Some(false);
        }
    }
    // A cell edited since the check has no mark until the next one.
    if let (Some(Entry::Cells(now)), Some(Entry::Cells(then))) =
        (session.entries.get(i), session.checked.get(i))
    {
        for ((m, a), b) in out.iter_mut().zip(now).zip(then) {
            if a != b {
                *m = None;
            }
        }
    }
    out
}

/// Part `i`: its label, its inputs and, with `key` where there is room, the key beside them;
/// returns whether the key is still to be shown (under the part's marks, on a narrow screen).
/// Sets `enter` when Enter was pressed in one of its cells.
pub fn part(
    ui: &mut Ui,
    session: &mut Session,
    i: usize,
    editable: bool,
    key: Option<&Key>,
    enter: &mut bool,
) -> bool {
    let part = session.exercise.parts[i].clone();
    ui.add(egui::Label::new(RichText::new(&part.label).strong()).wrap());
    let key_value = key.and_then(|k| k.values.get(part.id));
    let cols = grid_of(&part.shape).map_or(4, |(_, c)| c);
    #[expect(clippy::cast_precision_loss)] // a few columns
    let grid_width = cols as f32 * (CELL_WIDTH + 6.0);
    let wide = ui.available_width() >= 2.0 * grid_width + 30.0;
    let mut show = |ui: &mut Ui| {
        *enter |= ui
            .add_enabled_ui(editable, |ui| entry(ui, session, i, &part))
            .inner;
    };
    match key_value {
        Some(v) if wide => {
            ui.horizontal_top(|ui| {
                ui.vertical(|ui| show(ui));
                ui.add_space(24.0);
                ui.vertical(|ui| key_beside(ui, &part, v));
            });
        }
        Some(_) | None => show(ui),
    }
    if let Some((text, problem)) = &session.pasted[i] {
        let p = theme::of(ui);
        crate::widgets::tag(ui, text, if *problem { p.error } else { p.weak });
    }
    key_value.is_some() && !wide
}

/// The key of part `i` (under it, on a narrow screen).
pub fn key_under(ui: &mut Ui, part: &Part, key: &Key) {
    if let Some(v) = key.values.get(part.id) {
        key_beside(ui, part, v);
    }
}

/// The inputs of one part.
fn entry(ui: &mut Ui, session: &mut Session, i: usize, part: &Part) -> bool {
    let mut session_enter = false;
    match &part.shape {
        Shape::Choice(options) => {
            if let Entry::Choice(picked) = &mut session.entries[i] {
                ui.horizontal_wrapped(|ui| {
                    for o in options {
                        ui.radio_value(picked, Some(o.clone()), o);
                    }
                });
            }
        }
        Shape::Set(options) => {
            if let Entry::Set(ticks) = &mut session.entries[i] {
                ui.horizontal_wrapped(|ui| {
                    for (o, t) in options.iter().zip(ticks.iter_mut()) {
                        ui.checkbox(t, o);
                    }
                });
            }
        }
        shape => {
            let (rows, cols) = grid_of(shape).unwrap_or((1, 1));
            take_paste(ui, session, i, part, rows, cols);
            let marks = marks(session, i, rows * cols);
            let Entry::Cells(cells) = &mut session.entries[i] else {
                return false;
            };
            let p = theme::of(ui);
            egui::Grid::new(("exercise-part", part.id))
                .min_col_width(CELL_WIDTH)
                .spacing([6.0, 6.0])
                .show(ui, |ui| {
                    for r in 0..rows {
                        for c in 0..cols {
                            let k = r * cols + c;
                            let name = cell_name(shape, k);
                            let colour = match marks.get(k).copied().flatten() {
                                Some(true) => Some(p.ok),
                                Some(false) => Some(p.error),
                                None => None,
                            };
                            let mut edit = egui::TextEdit::singleline(&mut cells[k])
                                .id(cell_id(part.id, k))
                                .desired_width(CELL_WIDTH)
                                .hint_text(RichText::new(short_name(shape, k)).weak());
                            if let Some(col) = colour {
                                edit = edit.text_color(col);
                            }
                            let response =
                                ui.add(edit).accessible_name(format!("{} {name}", part.id));
                            // Enter in a cell checks, as the Check button does.
                            if response.lost_focus()
                                && ui.input(|inp| inp.key_pressed(egui::Key::Enter))
                            {
                                session_enter = true;
                            }
                            if let Some(col) = colour {
                                ui.painter().rect_stroke(
                                    response.rect.expand(1.0),
                                    3.0,
                                    Stroke::new(2.0, col),
                                    egui::StrokeKind::Outside,
                                );
                            }
                        }
                        ui.end_row();
                    }
                });
        }
    }
    session_enter
}

/// The placeholder of an empty cell: the component's name (none in a matrix).
fn short_name(shape: &Shape, k: usize) -> String {
    match shape {
        // "1,2" would read as a number with a decimal comma.
        Shape::Matrix { .. } | Shape::Scalar => String::new(),
        other => cell_name(other, k),
    }
}

/// A paste of several numbers into any cell of the part fills the whole part (and the cell does
/// not get the text); one number is left to the cell.
fn take_paste(ui: &mut Ui, session: &mut Session, i: usize, part: &Part, rows: usize, cols: usize) {
    let n = rows * cols;
    let Some(focused) = ui.memory(egui::Memory::focused) else {
        return;
    };
    if !(0..n).any(|k| cell_id(part.id, k) == focused) {
        return;
    }
    let pastes: Vec<String> = ui.input(|inp| {
        inp.events
            .iter()
            .filter_map(|e| match e {
                Event::Paste(t) => Some(t.clone()),
                _ => None,
            })
            .collect()
    });
    for text in pastes {
        let whole =
            text.trim().contains(['\t', '\n', ';']) || text.contains("mat") || text.contains("vec");
        let parsed = paste::parse(&text);
        let several = parsed.as_ref().is_ok_and(|p| p.values.len() > 1);
        if !(whole || several) || n == 1 {
            continue;
        }
        ui.ctx().input_mut(|inp| {
            inp.events
                .retain(|e| !matches!(e, Event::Paste(t) if *t == text));
        });
        let what = if rows > 1 && cols > 1 {
            format!("a {rows} × {cols} matrix")
        } else {
            format!("{n} numbers")
        };
        session.pasted[i] = Some(
            match parsed.and_then(|p| {
                let glm = p.column_major;
                p.cells(rows, cols).map(|v| (v, glm))
            }) {
                Ok((values, glm)) => {
                    if let Entry::Cells(cells) = &mut session.entries[i] {
                        for (cell, v) in cells.iter_mut().zip(&values) {
                            *cell = crate::format::plain(*v);
                        }
                    }
                    let how = if glm && rows > 1 && cols > 1 {
                        " from GLM code, read column by column (GLM's constructor takes columns)"
                    } else {
                        ", row by row"
                    };
                    (format!("Pasted {what}{how}"), false)
                }
                Err(e) => (
                    format!("The paste was not used: {e} (expected {what})"),
                    true,
                ),
            },
        );
    }
}

/// The key of a part, for the teacher.
fn key_beside(ui: &mut Ui, part: &Part, value: &Value) {
    let p = theme::of(ui);
    ui.label(RichText::new("Key").strong().color(p.accent));
    match value {
        Value::Numbers(v) => {
            let (rows, cols) = grid_of(&part.shape).unwrap_or((1, v.len().max(1)));
            egui::Grid::new(("exercise-key", part.id))
                .spacing([12.0, 6.0])
                .show(ui, |ui| {
                    for r in 0..rows {
                        for c in 0..cols {
                            let x = v.get(r * cols + c).copied().unwrap_or(f64::NAN);
                            let digits = crate::format::Digits {
                                decimals: part.decimals,
                                decimal: crate::number_input::decimal(ui.ctx()),
                            };
                            let text = crate::format::num(x, digits);
                            ui.label(RichText::new(text).monospace().color(p.accent));
                        }
                        ui.end_row();
                    }
                });
        }
        Value::Choice(c) => {
            ui.label(RichText::new(c).color(p.accent));
        }
        Value::Set(s) => {
            let text = if s.is_empty() {
                "none".to_owned()
            } else {
                s.join(", ")
            };
            ui.label(RichText::new(text).color(p.accent));
        }
    }
}
