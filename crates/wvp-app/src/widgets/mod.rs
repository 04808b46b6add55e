//! Small reusable pieces: matrix grids, seed notes, error boxes, labelled number inputs.

use egui::{Color32, RichText, Ui};
use wvp_core::notes::SeedNote;
use wvp_core::pipeline::MatrixInfo;
use wvp_core::seed::{Comparison, TableKey};

use crate::a11y;
use crate::format::{Digits, short_in};
use crate::number_input::{self, Watch};
use crate::theme;

mod grid;

use grid::grid_of;
pub use grid::{Caption, Cells, Mark, MonoWidths, grid, marks, matrix_cells, matrix_width, unseen};

/// A matrix with its symbol, name and formula above it, in a block of [`matrix_width`]; with
/// `cmp`, the cells that differ from the slide are marked and a line says how it compares.
pub fn matrix(ui: &mut Ui, m: &MatrixInfo, precision: impl Into<Digits>, cmp: &[Comparison]) {
    let cells = matrix_cells(ui, m, precision);
    matrix_of(ui, m, &cells, cmp);
}

/// [`matrix`] with its cells already laid out (by [`matrix_cells`]).
pub fn matrix_of(ui: &mut Ui, m: &MatrixInfo, cells: &Cells, cmp: &[Comparison]) {
    let width = matrix_width(cells);
    let formula = crate::format::localize(&m.formula, number_input::decimal(ui.ctx()));
    ui.allocate_ui(egui::vec2(width, 0.0), |ui| {
        ui.set_width(width);
        ui.vertical(|ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new(m.symbol).strong())
                    .on_hover_text(format!("{}: {formula}", m.name).as_str());
                copy_menu(ui, m);
            });
            let marks = marks(cmp, TableKey::Matrix(m.key), 4, 4);
            // The caption is built only for a screen reader.
            let name = if a11y::on(ui) {
                format!("{} · {}", m.symbol, m.name)
            } else {
                String::new()
            };
            grid_of(
                ui,
                cells,
                &marks,
                Caption {
                    name: &name,
                    description: Some(&formula),
                },
            );
            ui.add(egui::Label::new(RichText::new(formula.as_ref()).small().weak()).wrap());
            comparison(ui, cmp, TableKey::Matrix(m.key), "values");
        });
    });
}

/// A small menu that copies a matrix as plain numbers, CSV or GLM code. The numbers and the
/// CSV follow the page's decimal separator (for a spreadsheet in the reader's language); GLM
/// code is C++ and keeps the point ([`crate::format::copy_glm`]).
fn copy_menu(ui: &mut Ui, m: &MatrixInfo) {
    let rows = m.rows();
    let decimal = number_input::decimal(ui.ctx());
    menu(ui, RichText::new("Copy").small(), &mut |ui| {
        let items = [
            (
                "Copy numbers (for a spreadsheet)",
                crate::format::copy_plain(&rows, decimal),
            ),
            ("Copy as CSV", crate::format::copy_csv(&rows, decimal)),
            (
                "Copy as GLM code",
                crate::format::copy_glm(m.name, m.symbol, &rows),
            ),
        ];
        for (label, text) in items {
            if ui.button(label).clicked() {
                ui.ctx().copy_text(text);
                ui.close();
            }
        }
    })
    .on_hover_text(format!("Copy {}", m.symbol).as_str());
}

/// A menu button that opens `content` below it: egui's [`egui::containers::menu::MenuButton`]
/// through one function that is not generic, so that every menu of the page shares one copy of
/// egui's menu code. (`Ui::menu_button` builds a sub-menu's code as well for every call, for a
/// menu inside a menu, which the page does not have: about 12 kB of WebAssembly a call.)
pub fn menu(
    ui: &mut Ui,
    label: impl Into<egui::WidgetText>,
    content: &mut dyn FnMut(&mut Ui),
) -> egui::Response {
    egui::containers::menu::MenuButton::new(label.into())
        .ui(ui, |ui| content(ui))
        .0
}

/// "Matches the slide" or "N of M differ from the slide" for table `key`; nothing when the
/// slide prints no such table or comparing is off (no comparisons).
pub fn comparison(ui: &mut Ui, cmp: &[Comparison], key: TableKey, what: &str) {
    let cells: Vec<&Comparison> = cmp.iter().filter(|c| c.table == key).collect();
    if cells.is_empty() {
        return;
    }
    let p = theme::of(ui);
    let differ = cells.iter().filter(|c| !c.matches).count();
    if differ == 0 {
        tag(
            ui,
            &format!("matches the slide ({} {what})", cells.len()),
            p.ok,
        );
    } else {
        tag(
            ui,
            &format!(
                "{differ} of {} {what} differ from the slide (marked)",
                cells.len()
            ),
            p.warn,
        );
    }
}

/// A section that opens and closes, whose title wraps instead of running off a narrow panel
/// (egui's `CollapsingHeader` keeps its title on one line).
pub fn collapsing(
    ui: &mut Ui,
    id: impl egui::AsIdSalt,
    title: RichText,
    default_open: bool,
    body: impl FnOnce(&mut Ui),
) {
    let id = ui.make_persistent_id(id);
    let mut body = Some(body);
    collapsing_at(ui, id, title, default_open, &mut |ui| {
        if let Some(body) = body.take() {
            body(ui);
        }
    });
}

/// [`collapsing`] without generics: one copy of egui's collapsing code for every section of
/// the page, not one per caller (a few kB of WebAssembly each).
fn collapsing_at(
    ui: &mut Ui,
    id: egui::Id,
    title: RichText,
    default_open: bool,
    body: &mut dyn FnMut(&mut Ui),
) {
    egui::collapsing_header::CollapsingState::load_with_default_open(ui.ctx(), id, default_open)
        .show_header(ui, |ui| {
            let r = ui.add(egui::Label::new(title).wrap().sense(egui::Sense::click()));
            if r.clicked() {
                let mut state = egui::collapsing_header::CollapsingState::load_with_default_open(
                    ui.ctx(),
                    id,
                    default_open,
                );
                state.toggle(ui);
                state.store(ui.ctx());
            }
            // A screen reader says whether the section is open ("collapsed", "expanded").
            if crate::a11y::on(ui) {
                let open = egui::collapsing_header::CollapsingState::load_with_default_open(
                    ui.ctx(),
                    id,
                    default_open,
                )
                .is_open();
                crate::a11y::set(ui, r.id, |n| n.set_expanded(open));
            }
        })
        .body(|ui| body(ui));
}

/// The seed notes about `topic`, each collapsed to its title (see [`note`]).
pub fn notes_about(ui: &mut Ui, notes: &crate::notes::Notes, topic: wvp_core::notes::Topic) {
    for n in notes.about(topic) {
        note(ui, n);
    }
}

/// A seed note, collapsed to its title.
pub fn note(ui: &mut Ui, n: &SeedNote) {
    let p = theme::of(ui);
    let title =
        RichText::new(format!("Seed note · {} · {}", n.severity.label(), n.title)).color(p.note);
    collapsing(ui, ("note", n.id), title, false, |ui| note_body(ui, n));
}

/// The body of a note: what the slide says, what is right, why, and the evidence.
pub fn note_body(ui: &mut Ui, n: &SeedNote) {
    let p = theme::of(ui);
    let para = |ui: &mut Ui, t: RichText| {
        ui.add(egui::Label::new(t).wrap());
    };
    para(ui, RichText::new(n.location).weak());
    para(ui, RichText::new("Slide says").strong());
    para(ui, RichText::new(&n.slide_says));
    para(ui, RichText::new("Correct").strong());
    para(ui, RichText::new(&n.correct));
    para(ui, RichText::new(&n.explanation));
    if !n.evidence.is_empty() {
        crate::page::scroll_horizontal(ui, ("evidence_scroll", n.id), |ui| {
            egui::Grid::new(("evidence", n.id))
                .striped(true)
                .show(ui, |ui| {
                    ui.label(RichText::new("Evidence").strong());
                    ui.label(RichText::new("Following the slide").strong());
                    ui.label(RichText::new("Correct").strong());
                    ui.end_row();
                    let decimal = number_input::decimal(ui.ctx());
                    for e in &n.evidence {
                        let (slide, correct) = (
                            crate::format::localize(&e.slide, decimal),
                            crate::format::localize(&e.correct, decimal),
                        );
                        ui.label(&e.label);
                        ui.label(RichText::new(slide.as_ref()).monospace());
                        ui.label(RichText::new(correct.as_ref()).monospace().color(p.ok));
                        ui.end_row();
                    }
                });
        });
    }
}

/// A message in the error colour, framed, where the user is looking.
pub fn error(ui: &mut Ui, text: &str) {
    let p = theme::of(ui);
    egui::Frame::group(ui.style())
        .stroke(egui::Stroke::new(1.0, p.error))
        .show(ui, |ui| {
            ui.add(egui::Label::new(RichText::new(text).color(p.error)).wrap());
        });
}

/// The width of every number input: long numbers are shown short (1e308), so an input never
/// widens the panel.
pub const INPUT_WIDTH: f32 = 76.0;

/// A drag-or-type number field that accepts `1e-3`, `−2`, `0,5` and the like, shows its value
/// with the page's decimal separator `decimal`, and tells `watch` what it could not read.
fn drag<'a>(
    value: &'a mut f64,
    speed: f64,
    suffix: &str,
    watch: &Watch,
    decimal: wvp_core::format::Separator,
) -> egui::DragValue<'a> {
    let suffix = suffix.to_string();
    egui::DragValue::new(value)
        .speed(speed)
        .custom_formatter(move |v, _| format!("{}{suffix}", short_in(v, decimal)))
        .custom_parser(watch.parser_in(decimal))
}

/// Adds the input for `value`, `width` wide and labelled by `label`; with it, the message for
/// text it refused, if any, for the caller to show under it.
pub fn add_input(
    ui: &mut Ui,
    value: &mut f64,
    (speed, suffix): (f64, &str),
    width: f32,
    label: egui::Id,
) -> (egui::Response, Option<String>) {
    let h = ui.spacing().interact_size.y;
    let watch = Watch::default();
    let decimal = number_input::decimal(ui.ctx());
    let response = ui
        .add_sized([width, h], drag(value, speed, suffix, &watch, decimal))
        .labelled_by(label);
    let refused = watch.refused(ui, &response, *value).map(|text| {
        let kept = format!("{}{suffix}", short_in(*value, decimal));
        number_input::refusal(&text, &kept, decimal)
    });
    (response, refused)
}

/// A number input with a label that screen readers and UI tests can find.
pub fn number(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    speed: f64,
    suffix: &str,
) -> egui::Response {
    // In a wrapping row the pair moves to the next row as one: a nested group does not wrap.
    if ui.layout().main_wrap && !ui.layout().is_vertical() {
        let font = egui::TextStyle::Body.resolve(ui.style());
        let label_w = ui
            .painter()
            .layout_no_wrap(label.to_string(), font, Color32::WHITE)
            .size()
            .x;
        let needed = label_w + ui.spacing().item_spacing.x + INPUT_WIDTH;
        if ui.available_size_before_wrap().x < needed {
            ui.end_row();
        }
    }
    let (response, refused) = ui
        .horizontal(|ui| {
            let l = ui.label(label);
            add_input(ui, value, (speed, suffix), INPUT_WIDTH, l.id)
        })
        .inner;
    tell_edit(ui, &response, || label.to_string(), *value, suffix);
    if let Some(m) = refused {
        error(ui, &format!("{label}: {m}"));
    }
    response
}

/// A section heading that wraps (never a column of letters in a narrow panel); a level-2
/// heading for a screen reader (the tab's title is level 1).
pub fn heading(ui: &mut Ui, text: &str) {
    heading_at(ui, 2, text);
}

/// A heading in the heading font at `level` (2 for a section, 3 within one).
pub fn heading_at(ui: &mut Ui, level: usize, text: &str) {
    let r = ui.add(egui::Label::new(RichText::new(text).heading()).wrap());
    a11y::heading(ui, &r, level);
}

/// A title in bold (a view's or a part's) that is a heading of `level` for a screen reader.
pub fn strong_heading(ui: &mut Ui, level: usize, text: impl Into<String>) {
    let r = ui.add(egui::Label::new(RichText::new(text).strong()).wrap());
    a11y::heading(ui, &r, level);
}

/// Tells the announcer ([`a11y::edited`]) that the input `label` now holds `value` (+ `suffix`)
/// when `response` changed it.
fn tell_edit(
    ui: &Ui,
    response: &egui::Response,
    label: impl FnOnce() -> String,
    value: f64,
    suffix: &str,
) {
    if response.changed() {
        a11y::edited(ui, || {
            let decimal = number_input::decimal(ui.ctx());
            format!("{} {}{suffix}", label(), short_in(value, decimal))
        });
    }
}

/// The width of the widest of `labels` in the body font: a column of labels.
#[must_use]
pub fn label_width(ui: &Ui, labels: &[&str]) -> f32 {
    let font = egui::TextStyle::Body.resolve(ui.style());
    labels
        .iter()
        .map(|l| {
            ui.painter()
                .layout_no_wrap((*l).to_string(), font.clone(), Color32::WHITE)
                .size()
                .x
        })
        .fold(0.0, f32::max)
}

/// A label in a column `label_width` wide, then its input: a row of a two-column form.
pub fn number_row(
    ui: &mut Ui,
    label: &str,
    label_width: f32,
    value: &mut f64,
    speed: f64,
    suffix: &str,
) -> egui::Response {
    let (response, refused) = ui
        .horizontal(|ui| {
            let l = ui.label(label);
            let pad = label_width - l.rect.width();
            if pad > 0.0 {
                ui.add_space(pad);
            }
            add_input(ui, value, (speed, suffix), INPUT_WIDTH, l.id)
        })
        .inner;
    tell_edit(ui, &response, || label.to_string(), *value, suffix);
    if let Some(m) = refused {
        ui.horizontal(|ui| {
            ui.add_space(label_width);
            error(ui, &m);
        });
    }
    response
}

/// Three labelled inputs, e.g. x, y, z of a position: the label on its own line, the three
/// inputs below it sharing the width, so they fit a narrow side panel.
pub fn vec3(ui: &mut Ui, label: &str, names: [&str; 3], v: &mut [f64; 3], speed: f64) -> bool {
    let mut changed = false;
    let mut refused = None;
    ui.label(label);
    ui.horizontal(|ui| {
        let font = egui::TextStyle::Body.resolve(ui.style());
        let names_w: f32 = names
            .iter()
            .map(|n| {
                ui.painter()
                    .layout_no_wrap((*n).to_string(), font.clone(), Color32::WHITE)
                    .size()
                    .x
            })
            .sum();
        let gaps = 6.0 * ui.spacing().item_spacing.x;
        let width = ((ui.available_width() - names_w - gaps) / 3.0).clamp(44.0, INPUT_WIDTH + 10.0);
        for (name, c) in names.iter().zip(v.iter_mut()) {
            let l = ui.label(RichText::new(*name).weak());
            let (response, m) = add_input(ui, c, (speed, ""), width, l.id);
            tell_edit(ui, &response, || format!("{label} {name}"), *c, "");
            changed |= response.changed();
            if refused.is_none() {
                refused = m.map(|m| format!("{name}: {m}"));
            }
        }
    });
    if let Some(m) = refused {
        error(ui, &m);
    }
    changed
}

/// A coloured short text that wraps, e.g. "behind the camera".
pub fn tag(ui: &mut Ui, text: &str, colour: Color32) {
    ui.add(egui::Label::new(RichText::new(text).small().color(colour)).wrap());
}

/// A caption: a formula or a convention under an input or a table.
pub fn caption(ui: &mut Ui, text: &str) {
    ui.add(egui::Label::new(RichText::new(text).small().weak()).wrap());
}
