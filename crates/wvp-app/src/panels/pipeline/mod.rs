//! "Starship pipeline": every matrix and every stage of every vertex, following the inputs live.
//!
//! Three regions — the inputs, the views (what the camera sees) and the tables — arranged by
//! [`Layout`]: three columns when wide, the inputs in a side panel that can be closed when
//! medium, one column (inputs, views, tables) when narrow.

pub mod camera_image;
pub mod editor;
pub mod export;
pub mod labels;
pub mod observer;
pub mod stages;

use egui::{RichText, Ui};
use wvp_core::notes::Topic;
use wvp_core::pipeline::{MatrixInfo, StageKey, StepError, Trace};
use wvp_core::seed::{Comparison, TableKey};
use wvp_core::{Scene, SceneError};

use crate::computed::Computed;
use crate::display::Display;
use crate::layout::{self, Layout};
use crate::page;
use crate::panels::context::PanelCx;
use crate::views3d::OrbitView;
use crate::widgets::{self, error, matrix};

/// The tab's title for a screen reader (the page shows it as its tab).
pub const TITLE: &str = "Starship pipeline: the World-View-Projection example, step by step";

/// The tab's 3D views' state, lent from the app state (it is part of the link).
pub struct Views<'a> {
    /// The observer view of world, camera and frustum.
    pub observer: &'a mut OrbitView,
    /// The journey's stop: 0 object, 1 world, 2 view, 3 clip, 4 NDC.
    pub stop: &'a mut f64,
    /// Whether the camera image shows the part of the screen around the ship.
    pub zoom_to_ship: &'a mut bool,
}

/// What the tab remembers between frames (not part of the link).
#[derive(Debug, Clone, Default)]
pub struct Transient {
    /// Whether the inputs' side panel is closed (medium layout).
    pub inputs_closed: bool,
    /// The camera image's rect in this frame, in points, when it is wholly on screen (for "Save
    /// camera image"); `None` when it is not.
    pub plot_rect: Option<egui::Rect>,
    /// The stop the journey through the spaces is moving to.
    pub journey_target: Option<f64>,
    /// "Save camera image" on its way.
    pub screenshot: export::Screenshot,
}

/// What the panel reads and edits.
pub struct Cx<'a> {
    /// Display settings, notes, editability and the GPU.
    pub panel: PanelCx<'a>,
    /// The scene, edited by the inputs.
    pub scene: &'a mut Scene,
    /// The trace of the scene and its comparison with the slide, brought up to date after the
    /// inputs, so that the frame in which an input changes shows its trace.
    pub computed: &'a mut Computed,
    /// A failed conversion between representations (e.g. quaternion to Euler angles).
    pub conversion_problem: &'a mut Option<String>,
    /// What the panel remembers between frames.
    pub ui_state: &'a mut Transient,
    /// The 3D views' state (orbit, journey stop).
    pub views: Views<'a>,
}

/// The comparisons with the slide, or none when comparing is off; borrows only `computed`.
fn comparisons(display: Display, computed: &Computed) -> &[Comparison] {
    if display.compare {
        &computed.comparisons
    } else {
        &[]
    }
}

/// The whole panel.
pub fn ui(ui: &mut Ui, cx: &mut Cx<'_>) {
    crate::a11y::tab_panel(ui, Some(TITLE));
    let width = ui.available_width();
    match Layout::for_width(width) {
        Layout::Wide => {
            page::splitter::keys(ui, "inputs", page::splitter::Side::Left);
            egui::Panel::left("inputs")
                .frame(crate::layout::side_frame(ui.style()))
                .resizable(true)
                .default_size(layout::inputs_width(width))
                .size_range(240.0..=480.0)
                .show(ui, |ui| {
                    page::splitter::fill(ui);
                    page::scroll_vertical(ui, "inputs_scroll", |ui| {
                        inputs(ui, cx, false);
                    });
                });
            page::splitter::keys(ui, "views", page::splitter::Side::Right);
            egui::Panel::right("views")
                .frame(crate::layout::side_frame(ui.style()))
                .resizable(true)
                .default_size(layout::views_width(width))
                .size_range(300.0..=1000.0)
                .show(ui, |ui| {
                    page::splitter::fill(ui);
                    page::scroll_vertical(ui, "views_scroll", |ui| {
                        views(ui, cx);
                    });
                });
            egui::CentralPanel::default()
                .frame(crate::layout::central_frame(ui.style()))
                .show(ui, |ui| {
                    // Vertical only: a horizontally scrolling area reports last frame's content width
                    // as available, and rows of matrices would never wrap. Wide tables scroll on
                    // their own.
                    page::scroll_vertical(ui, "tables_scroll", |ui| {
                        tables(ui, cx);
                    });
                });
        }
        Layout::Medium => {
            let closed = cx.ui_state.inputs_closed;
            let mut open = !closed;
            page::splitter::keys(ui, "inputs", page::splitter::Side::Left);
            egui::Panel::left("inputs")
                .frame(crate::layout::side_frame(ui.style()))
                .resizable(true)
                .default_size(layout::inputs_width(width))
                .size_range(240.0..=420.0)
                .show_collapsible(ui, &mut open, |ui| {
                    page::splitter::fill(ui);
                    page::scroll_vertical(ui, "inputs_scroll", |ui| {
                        inputs(ui, cx, false);
                    });
                });
            cx.ui_state.inputs_closed = !open;
            egui::CentralPanel::default()
                .frame(crate::layout::central_frame(ui.style()))
                .show(ui, |ui| {
                    let label = if closed {
                        "Show the inputs"
                    } else {
                        "Hide the inputs"
                    };
                    if ui.button(label).clicked() {
                        cx.ui_state.inputs_closed = !closed;
                    }
                    page::scroll_vertical(ui, "centre_scroll", |ui| {
                        views(ui, cx);
                        ui.separator();
                        tables(ui, cx);
                    });
                });
        }
        Layout::Narrow => {
            page::scroll_vertical(ui, "column_scroll", |ui| {
                egui::CollapsingHeader::new(RichText::new("Inputs").heading())
                    .id_salt("inputs_header")
                    .default_open(true)
                    .show(ui, |ui| inputs(ui, cx, true));
                ui.separator();
                views(ui, cx);
                ui.separator();
                tables(ui, cx);
            });
        }
    }
}

fn inputs(ui: &mut Ui, cx: &mut Cx<'_>, compact: bool) {
    edit_inputs(ui, cx, compact);
    cx.computed.update(cx.scene);
    // The edited value and the stage table's new pixels, for a screen reader.
    let computed = &*cx.computed;
    crate::a11y::announce_edit(ui, || match &computed.trace {
        Ok(t) => wvp_core::views::describe::pixels(&computed.vertices, t.screen.pixel_y),
        // The message itself is under the input and in place of what is missing.
        Err(_) => "the stages are missing, the message is under the input".into(),
    });
}

fn edit_inputs(ui: &mut Ui, cx: &mut Cx<'_>, compact: bool) {
    ui.add_enabled_ui(cx.panel.editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Reset to the slide's values").clicked() {
                crate::a11y::edited(ui, || "Every input back to the slide's values".into());
                *cx.scene = Scene::starship();
                *cx.conversion_problem = None;
            }
        });
        let err = cx.computed.trace.as_ref().err();
        if let Some(p) = editor::ui(ui, cx.scene, err, compact) {
            *cx.conversion_problem = Some(p);
        }
        if let Some(p) = cx.conversion_problem.as_ref() {
            error(ui, p);
        }
    });
}

/// A product of matrices, `A · B · … = M`, in rows of whole blocks: a block that does not fit
/// moves to the next row instead of being squeezed or cut.
fn product_row(
    ui: &mut Ui,
    factors: &[&MatrixInfo],
    result: &MatrixInfo,
    precision: crate::format::Digits,
    cmp: &[Comparison],
) {
    let sign_width = 16.0;
    let avail = ui.available_width().max(150.0);
    // Each matrix's numbers are laid out once, for both the row's widths and the drawing.
    let items: Vec<(&MatrixInfo, &str, widgets::Cells)> = factors
        .iter()
        .enumerate()
        .map(|(i, f)| (*f, if i == 0 { "" } else { "·" }))
        .chain(std::iter::once((result, "=")))
        .map(|(m, sign)| (m, sign, widgets::matrix_cells(ui, m, precision)))
        .collect();
    let mut rows: Vec<Vec<(&MatrixInfo, &str, widgets::Cells)>> = vec![Vec::new()];
    let mut used = 0.0;
    for (m, sign, cells) in items {
        // A sign and a block, each followed by the layout's item spacing; 5 % spare covers the
        // labels' rounding.
        let w =
            (widgets::matrix_width(&cells) + sign_width + 2.0 * ui.spacing().item_spacing.x) * 1.05;
        if used + w > avail && rows.last().is_some_and(|r| !r.is_empty()) {
            rows.push(Vec::new());
            used = 0.0;
        }
        used += w;
        if let Some(r) = rows.last_mut() {
            r.push((m, sign, cells));
        }
    }
    for row in rows {
        ui.horizontal_top(|ui| {
            for (m, sign, cells) in &row {
                ui.add_sized(
                    egui::vec2(sign_width, 80.0),
                    egui::Label::new(RichText::new(*sign).heading()),
                );
                widgets::matrix_of(ui, m, cells, cmp);
            }
        });
    }
}

fn tables(ui: &mut Ui, cx: &mut Cx<'_>) {
    let p = cx.panel.display.digits();
    let cmp = comparisons(cx.panel.display, cx.computed);
    let steps = &cx.computed.steps;
    let notes = cx.panel.notes;
    let scene: &Scene = cx.scene;
    // Each step stands on its own inputs, so a bad projection leaves Steps I and II in place.
    page::section(ui, "step 1", |ui| {
        widgets::heading(ui, "Step I · World matrix");
        match &steps.world {
            Ok(w) => {
                let world: Vec<&MatrixInfo> = w.factors.iter().collect();
                product_row(ui, &world, &w.world_from_object, p, cmp);
            }
            Err(e) => missing(ui, "M_W", e, scene),
        }
        widgets::notes_about(ui, notes, Topic::WorldMatrix);
    });
    ui.separator();
    page::section(ui, "step 2", |ui| {
        widgets::heading(ui, "Step II · View matrix");
        match &steps.view {
            Ok(v) => {
                let view: Vec<&MatrixInfo> = v.factors.iter().collect();
                product_row(ui, &view, &v.view_from_world, p, cmp);
            }
            Err(e) => missing(ui, "M_V", e, scene),
        }
    });
    ui.separator();
    page::section(ui, "step 3", |ui| {
        widgets::heading(ui, "Step III · Projection");
        match &steps.projection {
            Ok(m) => matrix(ui, m, p, cmp),
            Err(e) => missing(ui, "M_P", e, scene),
        }
        widgets::notes_about(ui, notes, Topic::Projection);
    });
    ui.separator();
    let t = match &cx.computed.trace {
        Err(e) => {
            page::section(ui, "wvp", |ui| {
                widgets::heading(ui, "Steps I-II-III · World-View-Projection");
                match steps.blocker() {
                    Some(b) => error(
                        ui,
                        &format!(
                            "M_WVP and the vertices' stages are missing: {}",
                            step_in_words(&b, scene)
                        ),
                    ),
                    None => error(
                        ui,
                        &format!(
                            "The scene cannot be traced: {}",
                            labels::in_words(e, Some(scene))
                        ),
                    ),
                }
                ui.add(
                    egui::Label::new(
                        "Change the highlighted input, or reset to the slide's values",
                    )
                    .wrap(),
                );
            });
            return;
        }
        Ok(t) => t,
    };
    let m = &t.matrices;
    page::section(ui, "wvp", |ui| {
        widgets::heading(ui, "Steps I-II-III · World-View-Projection");
        product_row(
            ui,
            &[&m.clip_from_view, &m.view_from_world, &m.world_from_object],
            &m.clip_from_object,
            p,
            cmp,
        );
        widgets::notes_about(ui, notes, Topic::Wvp);
    });
    ui.separator();
    let highlight = observer::SPACES
        .iter()
        .find(|s| (s.stop() - *cx.views.stop).abs() < 0.5)
        .map(|s| s.stage_key());
    let vertices = &cx.computed.vertices;
    let clicked = page::section(ui, "stages", |ui| {
        widgets::heading(ui, "Every vertex through every stage");
        let clicked = stages::ui(ui, t, vertices, p, cmp, highlight);
        stages::pixel_comparison(ui, t, cmp);
        for key in [StageKey::Clip, StageKey::Ndc] {
            widgets::comparison(ui, cmp, TableKey::Stage(key), &format!("{key} values"));
        }
        widgets::notes_about(ui, notes, Topic::Pixels);
        clicked
    })
    .flatten();
    if let Some(key) = clicked
        && let Some(space) = observer::space_of_stage(key)
    {
        cx.ui_state.journey_target = Some(space.stop());
    }
}

/// In place of a matrix that could not be built: which, and why.
/// In place of a matrix that cannot be built: why, with the fields named as the editor labels them.
fn missing(ui: &mut Ui, symbol: &str, e: &SceneError, scene: &Scene) {
    let words = labels::in_words(e, Some(scene));
    error(ui, &format!("{symbol} cannot be built: {words}"));
}

/// A step that depends on a failed one, in the editor's words.
fn step_in_words(e: &StepError, scene: &Scene) -> String {
    let cause = labels::in_words(e.cause(), Some(scene));
    match e {
        StepError::Invalid(_) => cause,
        StepError::Needs { needs, .. } => {
            format!(
                "needs {}, which could not be built: {cause}",
                needs.symbol()
            )
        }
    }
}

/// The 3D views: the observer with the journey through the spaces, and the camera image.
fn views(ui: &mut Ui, cx: &mut Cx<'_>) {
    let t: &Trace = match &cx.computed.trace {
        Ok(t) => t,
        Err(_) => {
            ui.add(egui::Label::new("The views return when the scene can be traced").wrap());
            return;
        }
    };
    page::section(ui, "observer", |ui| {
        widgets::heading(ui, "Observer: world, camera and view volume");
        observer::ui(
            ui,
            t,
            &cx.computed.vertices,
            &mut *cx.views.observer,
            &mut *cx.views.stop,
            &mut cx.ui_state.journey_target,
            cx.panel.gpu.as_deref_mut(),
            cx.panel.editable,
        );
    });
    ui.separator();
    let camera = page::section(ui, "camera image", |ui| {
        widgets::heading(ui, "Camera image: the GPU's drawing and the tables' pixels");
        let plot = camera_image::ui(
            ui,
            t,
            &cx.computed.vertices,
            &mut *cx.views.zoom_to_ship,
            cx.panel.gpu.as_deref_mut(),
        );
        widgets::notes_about(ui, cx.panel.notes, Topic::Screen);
        widgets::caption(
            ui,
            &format!(
                "The GPU gets C_wgpu · M_WVP, where C_wgpu is {}",
                crate::format::localize(&t.gpu.conversion.formula, cx.panel.display.decimal)
            ),
        );
        matrix(ui, &t.gpu.conversion, cx.panel.display.digits(), &[]);
        plot
    });
    // Saved from the painted page, so only when it is wholly in sight.
    let visible = ui.clip_rect();
    cx.ui_state.plot_rect = camera.flatten().filter(|r| visible.contains_rect(*r));
}
