//! The stage table: every vertex through every stage, laid out as the slides lay out their
//! "Points", "Clipping Coordinates" and "Pixel Coordinates" tables — one column per vertex, one
//! row per coordinate — so four vertices fit in about 500 points.

use egui::{Color32, RichText, Role, Ui};
use wvp_core::pipeline::{StageKey, Trace, VertexTrace};
use wvp_core::scene::PixelY;
use wvp_core::seed::{Comparison, TableKey};

use crate::a11y;
use crate::format::num;
use crate::page;
use crate::theme;
use crate::widgets::{self, Mark, marks, tag};

/// The comparison key of the seed table a stage row is printed in, if any.
fn seed_table(stage: StageKey) -> Option<TableKey> {
    match stage {
        StageKey::Clip | StageKey::Ndc => Some(TableKey::Stage(stage)),
        _ => None,
    }
}

/// The stage's components of one vertex; `None` where it has no value (NDC and pixels for a
/// vertex behind the camera).
fn components(v: &VertexTrace, stage: StageKey) -> Option<Vec<f64>> {
    wvp_core::export::stage_values(v, stage).ok()
}

const COMPONENTS: [&str; 4] = ["x", "y", "z", "w"];

const CLOSEST: &str = "Step V · Closest pixel";

/// The stage table's accessible name and description.
pub const TABLE_NAME: &str = "Every vertex through every stage";
const TABLE_DESCRIPTION: &str = "One column per vertex, one row per coordinate of each stage, then the closest pixels and \
     the flags";

/// What the table shows; returns the key of a stage the user clicked, if any.
pub fn ui(
    ui: &mut Ui,
    t: &Trace,
    vertices: &[VertexTrace],
    precision: crate::format::Digits,
    cmp: &[Comparison],
    highlight: Option<StageKey>,
) -> Option<StageKey> {
    let p = theme::of(ui);
    let selected_pixels = match t.screen.pixel_y {
        PixelY::Down => StageKey::Pixel,
        PixelY::Up => StageKey::PixelYUp,
    };
    let mono = egui::TextStyle::Monospace.resolve(ui.style());
    // Measured in the colour most cells are painted in (egui caches a galley by its colour
    // too), so painting them lays out only the few in the selected pixels' colour again; out of
    // sight, by their glyphs' advances, since nothing is painted.
    let mut widths = widgets::unseen(ui).then(|| widgets::MonoWidths::new(mono.clone()));
    let value_width = vertices
        .iter()
        .flat_map(|v| {
            t.stages
                .iter()
                .filter_map(|s| components(v, s.key))
                .flatten()
        })
        .map(|x| {
            let text = num(x, precision);
            match widths.as_mut() {
                None => {
                    ui.painter()
                        .layout_no_wrap(text, mono.clone(), p.text)
                        .size()
                        .x
                }
                Some(widths) => widths.of(ui, &text),
            }
        })
        .fold(44.0_f32, f32::max)
        + 6.0;
    let label_width = (ui.available_width() * 0.3).clamp(110.0, 190.0);

    // Row colours: stages alternate, the stage the 3D view shows is highlighted.
    let mut row_colours: Vec<Option<Color32>> = vec![None];
    for (i, s) in t.stages.iter().enumerate() {
        let n = wvp_core::export::stage_len(s.key);
        let colour = if highlight == Some(s.key) {
            Some(p.highlight_bg)
        } else if i % 2 == 1 {
            Some(p.faint)
        } else {
            None
        };
        row_colours.extend(std::iter::repeat_n(colour, n));
    }
    let mut clicked = None;
    page::scroll_horizontal(ui, "stages_scroll", |ui| {
        egui::Grid::new("stage_table")
            .num_columns(2 + vertices.len())
            .spacing([8.0, 2.0])
            .min_col_width(value_width)
            .with_row_color(move |row, _| row_colours.get(row).copied().flatten())
            .show(ui, |ui| {
                // The same grid as a table with headers, for a screen reader.
                let mut cells = a11y::TableRows::new(ui);
                let r = ui.label(RichText::new("Stage").strong());
                cells.push(&r, Role::ColumnHeader, || None);
                let r = ui.label("");
                cells.push(&r, Role::ColumnHeader, || Some("Coordinate".into()));
                for v in vertices {
                    let r = ui.label(RichText::new(&v.name).strong());
                    cells.push(&r, Role::ColumnHeader, || None);
                }
                ui.end_row();
                cells.end_row();
                for st in &t.stages {
                    let n = wvp_core::export::stage_len(st.key);
                    let table = seed_table(st.key);
                    let m = table.map(|k| marks(cmp, k, n, vertices.len()));
                    for (c, comp) in COMPONENTS.iter().take(n).enumerate() {
                        if c == 0 {
                            let text = RichText::new(format!("{} · {}", st.step, st.name));
                            let text = if st.key == selected_pixels {
                                text.strong().color(p.vertex)
                            } else {
                                text
                            };
                            let header = ui.allocate_ui(egui::vec2(label_width, 0.0), |ui| {
                                ui.set_width(label_width);
                                ui.add(egui::Label::new(text).wrap().sense(egui::Sense::click()))
                            });
                            // Named by the label it holds.
                            cells.push(&header.response, Role::RowHeader, || None);
                            let r = header.inner.on_hover_text(
                                format!(
                                    "{}\n{}",
                                    crate::format::localize(st.formula, precision.decimal),
                                    st.convention
                                )
                                .as_str(),
                            );
                            if r.clicked() {
                                clicked = Some(st.key);
                            }
                        } else {
                            let r = ui.label("");
                            cells.push(&r, Role::RowHeader, || {
                                Some(continued(&format!("{} · {}", st.step, st.name)))
                            });
                        }
                        let r = ui.label(RichText::new(*comp).monospace().weak());
                        cells.push(&r, Role::RowHeader, || None);
                        for (vi, v) in vertices.iter().enumerate() {
                            let mark = m
                                .as_ref()
                                .and_then(|m| m.get(c).and_then(|r| r.get(vi)))
                                .copied()
                                .unwrap_or_default();
                            let text = components(v, st.key)
                                .and_then(|x| x.get(c).copied())
                                .map_or_else(|| "—".to_string(), |x| num(x, precision));
                            let r =
                                value_cell(ui, &text, value_width, mark, st.key == selected_pixels);
                            cells.push(&r, Role::Cell, || Some(text.clone()));
                        }
                        ui.end_row();
                        cells.end_row();
                    }
                }
                // The slide's last table: the closest integer pixel.
                let m = marks(cmp, TableKey::ClosestPixel, 2, vertices.len());
                for (c, comp) in ["x", "y"].iter().enumerate() {
                    let r = if c == 0 {
                        ui.label(RichText::new(CLOSEST).strong())
                    } else {
                        ui.label("")
                    };
                    cells.push(&r, Role::RowHeader, || {
                        Some(if c == 0 {
                            CLOSEST.into()
                        } else {
                            continued(CLOSEST)
                        })
                    });
                    let r = ui.label(RichText::new(*comp).monospace().weak());
                    cells.push(&r, Role::RowHeader, || None);
                    for (vi, v) in vertices.iter().enumerate() {
                        let text = v
                            .pixel_rounded(t.screen.pixel_y)
                            .map_or_else(|| "—".to_string(), |q| q[c].to_string());
                        let mark = m[c].get(vi).copied().unwrap_or_default();
                        let r = value_cell(ui, &text, value_width, mark, true);
                        cells.push(&r, Role::Cell, || Some(text.clone()));
                    }
                    ui.end_row();
                    cells.end_row();
                }
                let r = ui.label("Flags");
                cells.push(&r, Role::RowHeader, || None);
                let r = ui.label("");
                cells.push(&r, Role::RowHeader, || Some(continued("Flags")));
                for v in vertices {
                    let r = ui.vertical(|ui| {
                        ui.set_max_width(value_width.max(90.0));
                        flags(ui, v);
                    });
                    cells.push(&r.response, Role::Cell, || Some(flags_in_words(v)));
                }
                ui.end_row();
                cells.end_row();
                cells.finish(ui, TABLE_NAME, Some(TABLE_DESCRIPTION));
            });
    });
    // The pixels of each vertex as a text the tests and screen readers can find.
    ui.horizontal_wrapped(|ui| {
        for v in vertices {
            if let Some(q) = v.pixel_rounded(t.screen.pixel_y) {
                ui.label(RichText::new(format!("{} ({}, {})", v.name, q[0], q[1])).monospace());
            }
        }
    });
    clicked
}

fn value_cell(ui: &mut Ui, text: &str, width: f32, mark: Mark, strong: bool) -> egui::Response {
    let p = theme::of(ui);
    let h = ui.text_style_height(&egui::TextStyle::Monospace);
    let (rect, response) = ui.allocate_exact_size(egui::vec2(width, h), egui::Sense::hover());
    if widgets::unseen(ui) {
        // Out of sight: the cell's place and its text (for a screen reader) are all it needs.
        return response;
    }
    if mark == Mark::Differs {
        ui.painter().rect_filled(rect, 2.0, p.diff_bg);
    }
    let colour = if strong { p.vertex } else { p.text };
    ui.painter().text(
        rect.right_center() - egui::vec2(3.0, 0.0),
        egui::Align2::RIGHT_CENTER,
        text,
        egui::TextStyle::Monospace.resolve(ui.style()),
        colour,
    );
    response
}

/// The row header of a stage's second, third… row, which the page leaves empty: the stage's
/// name, marked as not the first (a search by name finds the stage once).
fn continued(stage: &str) -> String {
    format!("{stage} (continued)")
}

/// A vertex's flags as [`flags`] shows them, in one text (a table cell's for a screen reader).
fn flags_in_words(v: &VertexTrace) -> String {
    let mut words = Vec::new();
    if v.inside {
        words.push("inside".to_string());
    }
    if !v.outside.is_empty() {
        let planes: Vec<&str> = v.outside.iter().map(|pl| pl.name()).collect();
        words.push(format!("outside: {}", planes.join(", ")));
    }
    if v.behind_camera {
        words.push("behind the camera".into());
    }
    if let Err(e) = &v.ndc {
        words.push(e.to_string());
    }
    words.join("; ")
}

/// A vertex's flags, in the colours the 3D views use for them.
pub fn flags(ui: &mut Ui, v: &VertexTrace) {
    let p = theme::of(ui);
    if v.inside {
        tag(ui, "inside", p.ok);
    }
    if !v.outside.is_empty() {
        let planes: Vec<&str> = v.outside.iter().map(|pl| pl.name()).collect();
        tag(ui, &format!("outside: {}", planes.join(", ")), p.warn);
    }
    if v.behind_camera {
        tag(ui, "behind the camera", p.error);
    }
    if let Err(e) = &v.ndc {
        tag(ui, &e.to_string(), p.error);
    }
}

/// The comparison of the pixel rows with the slide's table, in words.
pub fn pixel_comparison(ui: &mut Ui, t: &Trace, cmp: &[Comparison]) {
    let cells: Vec<&Comparison> = cmp
        .iter()
        .filter(|c| c.table == TableKey::ClosestPixel)
        .collect();
    if cells.is_empty() {
        return;
    }
    let p = theme::of(ui);
    let differ_y = cells.iter().filter(|c| !c.matches && c.row == 1).count();
    let differ_x = cells.iter().filter(|c| !c.matches && c.row == 0).count();
    let n = cells.len() / 2;
    let convention = match t.screen.pixel_y {
        PixelY::Down => "y down, as the formula",
        PixelY::Up => "y up, as the slide's table",
    };
    let text = if differ_x == 0 && differ_y == 0 {
        format!("Closest pixels ({convention}) vs the slide's table: all {n} vertices match")
    } else if differ_x == 0 && t.screen.pixel_y == PixelY::Down {
        format!(
            "Closest pixel y ({convention}) vs the slide's table: {differ_y} of {n} differ, \
             because the table uses y up; see the note below"
        )
    } else {
        format!(
            "Closest pixels ({convention}) vs the slide's table: x differs for {differ_x} and y for \
             {differ_y} of {n} vertices (marked)"
        )
    };
    let colour = if differ_x == 0 && differ_y == 0 {
        p.ok
    } else {
        p.warn
    };
    widgets::tag(ui, &text, colour);
}
