//! "Starship pipeline": every matrix and every stage of every vertex, following the inputs live.

use egui::{RichText, Ui};
use wvp_core::notes::{SeedNote, Topic};
use wvp_core::pipeline::{MatrixInfo, Trace};
use wvp_core::scene::PixelY;
use wvp_core::seed::{self, Comparison};
use wvp_core::{Scene, SceneError};

use crate::format::{num, tuple};
use crate::theme;
use crate::widgets::{self, error, matrix, matrix_with, tag};

/// What the panel shows besides the scene itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Settings {
    /// Decimals shown (the slides show 2).
    pub precision: usize,
    /// Whether to compare with the slide's printed values.
    pub compare: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            precision: 2,
            compare: true,
        }
    }
}

/// The seed's tables apply when the scene is the starship (either pixel-y convention).
fn is_seed_scene(scene: &Scene) -> bool {
    let mut s = scene.clone();
    s.screen.pixel_y = PixelY::Down;
    s == Scene::starship()
}

fn comparison_line(ui: &mut Ui, cmp: &[Comparison], key: &str) {
    let cells: Vec<&Comparison> = cmp.iter().filter(|c| c.table == key).collect();
    if cells.is_empty() {
        return;
    }
    let bad: Vec<&&Comparison> = cells.iter().filter(|c| !c.matches).collect();
    if bad.is_empty() {
        tag(
            ui,
            &format!("matches the slide ({} values)", cells.len()),
            theme::OK,
        );
    } else {
        let list: Vec<String> = bad
            .iter()
            .take(4)
            .map(|c| {
                format!(
                    "[{},{}] slide {} vs {}",
                    c.row + 1,
                    c.col + 1,
                    c.printed,
                    c.computed.map_or("—".into(), |v| num(v, 4))
                )
            })
            .collect();
        tag(
            ui,
            &format!(
                "{} of {} differ from the slide: {}",
                bad.len(),
                cells.len(),
                list.join("; ")
            ),
            theme::WARN,
        );
    }
}

fn block(ui: &mut Ui, m: &MatrixInfo, s: Settings, cmp: &[Comparison], context: &str) {
    matrix_with(ui, m, s.precision, context, |ui| {
        if s.compare {
            comparison_line(ui, cmp, m.key);
        }
    });
}

fn product_row(
    ui: &mut Ui,
    factors: &[MatrixInfo],
    result: &MatrixInfo,
    s: Settings,
    cmp: &[Comparison],
) {
    // Rows are filled greedily with blocks of known width: a matrix moves to the next line
    // whole instead of being squeezed or cut.
    let sign_width = 18.0;
    let avail = ui.available_width().max(200.0);
    let items: Vec<(&MatrixInfo, &str)> = factors
        .iter()
        .enumerate()
        .map(|(i, f)| (f, if i == 0 { "" } else { "·" }))
        .chain(std::iter::once((result, "=")))
        .collect();
    let mut rows: Vec<Vec<(&MatrixInfo, &str)>> = vec![Vec::new()];
    let mut used = 0.0;
    for (m, sign) in items {
        // Each item is a sign and a block, each followed by the layout's item spacing; 5 % spare
        // covers the labels' rounding.
        let w = (widgets::matrix_width(ui, m, s.precision)
            + sign_width
            + 2.0 * ui.spacing().item_spacing.x)
            * 1.05;
        if used + w > avail && rows.last().is_some_and(|r| !r.is_empty()) {
            rows.push(Vec::new());
            used = 0.0;
        }
        used += w;
        if let Some(r) = rows.last_mut() {
            r.push((m, sign));
        }
    }
    for row in rows {
        ui.horizontal_top(|ui| {
            for (m, sign) in row {
                ui.add_sized(
                    egui::vec2(sign_width, 80.0),
                    egui::Label::new(RichText::new(sign).heading()),
                );
                block(ui, m, s, cmp, result.key);
            }
        });
    }
}

fn notes_about(ui: &mut Ui, notes: &[SeedNote], topic: Topic) {
    for n in notes.iter().filter(|n| n.topic == topic) {
        widgets::note(ui, n);
    }
}

/// The stage table: a row per stage, a column per vertex.
fn stage_table(ui: &mut Ui, t: &Trace, s: Settings) {
    let p = s.precision;
    egui::ScrollArea::horizontal()
        .id_salt("stages")
        .show(ui, |ui| {
            egui::Grid::new("stage_table")
                .striped(true)
                .spacing([14.0, 4.0])
                .show(ui, |ui| {
                    ui.label(RichText::new("Step").strong());
                    ui.label(RichText::new("Stage").strong());
                    for v in &t.vertices() {
                        ui.label(RichText::new(&v.name).strong());
                    }
                    ui.end_row();
                    for st in &t.stages {
                        ui.label(st.step);
                        ui.label(st.name)
                            .on_hover_text(format!("{}\n{}", st.formula, st.convention));
                        for v in &t.vertices() {
                            let text = match st.key {
                                "object" => tuple(&v.object.to_array(), p),
                                "local" => tuple(&v.local.to_array(), p),
                                "world" => tuple(&v.world.to_array(), p),
                                "view" => tuple(&v.view.to_array(), p),
                                "clip" => tuple(&v.clip.to_array(), p),
                                "ndc" => match &v.ndc {
                                    Ok(n) => tuple(&n.to_array(), p),
                                    Err(_) => "—".into(),
                                },
                                "pixel" => {
                                    v.pixel.map_or("—".into(), |q| tuple(&q.to_array(), p))
                                }
                                "pixel_y_up" => {
                                    v.pixel_y_up.map_or("—".into(), |q| tuple(&q.to_array(), p))
                                }
                                _ => String::new(),
                            };
                            let selected = matches!(
                                (st.key, t.screen.pixel_y),
                                ("pixel", PixelY::Down) | ("pixel_y_up", PixelY::Up)
                            );
                            let rt = RichText::new(text).monospace();
                            ui.label(if selected {
                                rt.strong().color(theme::VERTEX)
                            } else {
                                rt
                            });
                        }
                        ui.end_row();
                    }
                    ui.label("Step V");
                    ui.label("Closest pixel");
                    for v in &t.vertices() {
                        let text = v
                            .pixel_rounded(t.screen.pixel_y)
                            .map_or("—".into(), |q| format!("({}, {})", q[0], q[1]));
                        ui.label(RichText::new(text).monospace().strong());
                    }
                    ui.end_row();
                    ui.label("");
                    ui.label("Flags");
                    for v in &t.vertices() {
                        ui.vertical(|ui| {
                            if v.inside {
                                tag(ui, "inside", theme::OK);
                            }
                            if !v.outside.is_empty() {
                                let planes: Vec<&str> =
                                    v.outside.iter().map(|pl| pl.name()).collect();
                                tag(ui, &format!("outside: {}", planes.join(", ")), theme::WARN);
                            }
                            if v.behind_camera {
                                tag(ui, "behind the camera", theme::WARN);
                            }
                            if let Some(e) = v.error() {
                                tag(ui, &e.to_string(), theme::ERROR);
                            }
                        });
                    }
                    ui.end_row();
                });
        });
    let formula = t
        .stages
        .iter()
        .find(|st| {
            st.key
                == if t.screen.pixel_y == PixelY::Down {
                    "pixel"
                } else {
                    "pixel_y_up"
                }
        })
        .map(|st| st.formula)
        .unwrap_or_default();
    ui.label(
        RichText::new(format!("Highlighted: {formula}"))
            .small()
            .weak(),
    );
}

/// The whole panel: editor on the left, results in the centre.
pub fn ui(
    ui: &mut Ui,
    scene: &mut Scene,
    settings: &mut Settings,
    trace: &Result<Trace, SceneError>,
    notes: &[SeedNote],
    conversion_problem: &mut Option<String>,
) {
    egui::Panel::left("scene_editor")
        .resizable(true)
        .default_size(300.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.horizontal(|ui| {
                    if ui.button("Reset to the slide's values").clicked() {
                        *scene = Scene::starship();
                        *conversion_problem = None;
                    }
                });
                ui.horizontal(|ui| {
                    let l = ui.label("Decimals");
                    ui.add(egui::Slider::new(&mut settings.precision, 0..=8))
                        .labelled_by(l.id);
                });
                ui.checkbox(&mut settings.compare, "Compare with the slide");
                ui.separator();
                if let Some(p) = super::editor::ui(ui, scene, trace.as_ref().err()) {
                    *conversion_problem = Some(p);
                }
                if let Some(p) = conversion_problem.as_ref() {
                    error(ui, p);
                }
            });
        });
    egui::Panel::right("views")
        .resizable(true)
        .default_size(380.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("views_scroll")
                .show(ui, |ui| match trace {
                    Ok(t) => views(ui, t, *settings, notes),
                    Err(_) => {
                        ui.label("The views return when the scene can be traced.");
                    }
                });
        });
    egui::CentralPanel::default().show(ui, |ui| {
        // Vertical only: a horizontally scrolling area reports last frame's content width as
        // available, and the rows of matrices would never wrap. Wide tables scroll on their own.
        egui::ScrollArea::vertical().show(ui, |ui| match trace {
            Err(e) => {
                error(ui, &format!("The scene cannot be traced: {e}"));
                ui.label("Change the highlighted input, or reset to the slide's values.");
            }
            Ok(t) => results(ui, t, *settings, notes),
        });
    });
}

fn results(ui: &mut Ui, t: &Trace, s: Settings, notes: &[SeedNote]) {
    let seed_scene = is_seed_scene(&t.scene);
    let cmp = if s.compare && seed_scene {
        seed::compare(t, t.screen.pixel_y)
    } else {
        Vec::new()
    };
    if s.compare && !seed_scene {
        ui.label(
            RichText::new(
                "The inputs differ from the slide's, so its printed values no longer apply.",
            )
            .weak(),
        );
    }
    let m = &t.matrices;
    ui.heading("Step I · World matrix");
    product_row(ui, &m.world_factors, &m.world_from_object, s, &cmp);
    notes_about(ui, notes, Topic::WorldMatrix);
    ui.separator();
    ui.heading("Step II · View matrix");
    product_row(ui, &m.view_factors, &m.view_from_world, s, &cmp);
    ui.separator();
    ui.heading("Step III · Projection");
    block(ui, &m.clip_from_view, s, &cmp, "projection");
    notes_about(ui, notes, Topic::Projection);
    ui.separator();
    ui.heading("Steps I-II-III · World-View-Projection");
    product_row(
        ui,
        &[
            m.clip_from_view.clone(),
            m.view_from_world.clone(),
            m.world_from_object.clone(),
        ],
        &m.clip_from_object,
        s,
        &cmp,
    );
    notes_about(ui, notes, Topic::Wvp);
    ui.separator();
    ui.heading("Every vertex through every stage");
    stage_table(ui, t, s);
    if s.compare {
        for key in ["clip", "ndc", "pixel_y_up_rounded"] {
            ui.horizontal(|ui| {
                ui.label(RichText::new(key).small().monospace());
                comparison_line(ui, &cmp, key);
            });
        }
    }
    notes_about(ui, notes, Topic::Pixels);
}

/// The screen plot and the GPU's camera view, beside the tables so both follow every edit.
fn views(ui: &mut Ui, t: &Trace, s: Settings, notes: &[SeedNote]) {
    ui.heading("Screen plot");
    super::screen_plot::ui(ui, t);
    notes_about(ui, notes, Topic::Screen);
    ui.separator();
    ui.heading("Camera view (wgpu)");
    let aspect = t.screen.width as f32 / t.screen.height.max(1) as f32;
    crate::camera_view::camera_view_ui(ui, crate::camera_frame(t), aspect);
    ui.label(
        RichText::new(format!(
            "The GPU gets C_wgpu · M_WVP, where C_wgpu is {}",
            t.gpu.conversion.formula
        ))
        .small()
        .weak(),
    );
    matrix(ui, &t.gpu.conversion, s.precision, "gpu");
}
