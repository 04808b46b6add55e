//! The scene editor: every input of the starship example. An input that the maths rejects
//! shows the message right under itself (both near and far when they are in the wrong order).

use egui::{RichText, Ui};
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::{DepthRange, Scene, SceneError};

use super::labels::{self, CAMERA, MODEL, NumberInput, PROJECTION, SCREEN, SHIP, VectorInput};
use crate::number_input::{Watch, not_a_number};
use crate::widgets::{caption, error, label_width, number_row, vec3};

/// The scene's error and its message in the editor's words.
struct Problem<'a> {
    error: &'a SceneError,
    words: String,
}

/// Shows the error under the input at `path`, if it concerns it.
fn field_error(ui: &mut Ui, err: Option<&Problem<'_>>, path: &str) {
    if let Some(e) = err
        && e.error.concerns(path)
    {
        error(ui, &e.words);
    }
}

/// The three inputs of a vector, with its error (if any) under them.
fn vector_field(ui: &mut Ui, input: VectorInput<'_>, err: Option<&Problem<'_>>) {
    vec3(ui, input.label, input.components, input.value, input.speed);
    field_error(ui, err, input.path);
}

fn section(ui: &mut Ui, title: &str, open: bool, add: impl FnOnce(&mut Ui)) {
    crate::widgets::collapsing(
        ui,
        ("editor", title),
        RichText::new(title).strong(),
        open,
        add,
    );
}

/// Label and input rows, aligned in two columns; `add` gets the width of the labels' column,
/// the widest of `labels`. (Not an `egui::Grid`: a new grid measures itself in an extra pass
/// of the whole page, and these are in its first frame.)
fn rows(ui: &mut Ui, labels: &[&str], add: impl FnOnce(&mut Ui, f32)) {
    let width = label_width(ui, labels);
    ui.vertical(|ui| {
        ui.spacing_mut().item_spacing = egui::vec2(8.0, 4.0);
        add(ui, width);
    });
}

/// Number rows of [`rows`], each with its error (if any) under the input.
fn number_fields(ui: &mut Ui, inputs: Vec<NumberInput<'_>>, err: Option<&Problem<'_>>) {
    let names: Vec<&str> = inputs.iter().map(|i| i.label).collect();
    rows(ui, &names, |ui, w| {
        for i in inputs {
            number_field(ui, w, i, err);
        }
    });
}

/// A number row of [`rows`], with its error (if any) under the input.
fn number_field(ui: &mut Ui, label_width: f32, input: NumberInput<'_>, err: Option<&Problem<'_>>) {
    number_row(
        ui,
        input.label,
        label_width,
        input.value,
        input.speed,
        input.suffix,
    );
    if let Some(e) = err
        && e.error.concerns(input.path)
    {
        ui.horizontal(|ui| {
            ui.add_space(label_width);
            error(ui, &e.words);
        });
    }
}

/// The editor; returns a message when a conversion between representations failed. With
/// `compact`, only the ship's section starts open (a phone shows the views sooner).
pub fn ui(
    ui: &mut Ui,
    scene: &mut Scene,
    err: Option<&SceneError>,
    compact: bool,
) -> Option<String> {
    let mut problem = None;
    let open = !compact;
    let problem_in_words = err.map(|error| Problem {
        error,
        words: labels::in_words(error, Some(scene)),
    });
    let err = problem_in_words.as_ref();
    section(ui, MODEL.title, false, |ui| {
        for (i, v) in scene.model.vertices.iter_mut().enumerate() {
            vec3(ui, &v.name, ["x", "y", "z"], &mut v.position, 0.05);
            field_error(ui, err, &format!("model.vertices[{i}]"));
        }
        caption(ui, &format!("Edges {}", labels::edge_list(&scene.model)));
        field_error(ui, err, "model.edges");
        if let Some(e) = err
            && e.error.field().as_deref() == Some("model.vertices")
        {
            error(ui, &e.words);
        }
    });

    section(ui, SHIP.title, true, |ui| {
        vector_field(ui, labels::position_input(&mut scene.ship), err);
        ui.horizontal_wrapped(|ui| {
            ui.label("Rotation");
            let euler = matches!(scene.ship.rotation, Rotation::Euler { .. });
            if ui.selectable_label(euler, "Euler angles").clicked() && !euler {
                match scene.ship.rotation.as_euler() {
                    Ok(r) => scene.ship.rotation = r,
                    Err(e) => problem = Some(format!("ship rotation: {e}")),
                }
            }
            if ui.selectable_label(!euler, "Quaternion").clicked() && euler {
                scene.ship.rotation = scene.ship.rotation.as_quaternion();
            }
        });
        let euler = matches!(scene.ship.rotation, Rotation::Euler { .. });
        let inputs = labels::rotation_inputs(&mut scene.ship.rotation);
        if euler {
            number_fields(ui, inputs, err);
            caption(ui, "R = Ry(yaw) · Rx(pitch) · Rz(roll)");
        } else {
            // The quaternion's four numbers are one field: its error once, under them.
            let names: Vec<&str> = inputs.iter().map(|i| i.label).collect();
            rows(ui, &names, |ui, w| {
                for i in inputs {
                    number_row(ui, i.label, w, i.value, i.speed, i.suffix);
                }
            });
            field_error(ui, err, "ship.rotation.quaternion");
            caption(ui, "normalized before use; R = R(q)");
        }
        vector_field(ui, labels::scale_input(&mut scene.ship), err);
    });

    section(ui, CAMERA.title, open, |ui| {
        ui.horizontal_wrapped(|ui| {
            let lid = matches!(scene.camera.view, View::LookInDirection { .. });
            if ui.selectable_label(lid, "Look-in-direction").clicked() && !lid {
                match scene.camera.view.as_look_in_direction() {
                    Ok(v) => scene.camera.view = v,
                    Err(e) => problem = Some(format!("camera: {e}")),
                }
            }
            if ui.selectable_label(!lid, "Look-at").clicked() && lid {
                match scene.camera.view.as_look_at() {
                    Ok(v) => scene.camera.view = v,
                    Err(e) => problem = Some(format!("camera: {e}")),
                }
            }
        });
        let (vectors, angles) = labels::view_inputs(&mut scene.camera.view);
        for v in vectors {
            vector_field(ui, v, err);
        }
        // A look-at view has no angles.
        if !angles.is_empty() {
            number_fields(ui, angles, err);
            caption(ui, "M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)");
        }
        // Errors about the view as a whole (e.g. up parallel to the viewing direction).
        if let Some(e) = err
            && matches!(
                e.error.field().as_deref(),
                Some("camera.view.look_at" | "camera.view.look_in_direction")
            )
        {
            error(ui, &e.words);
        }
    });

    section(ui, PROJECTION.title, open, |ui| {
        ui.horizontal_wrapped(|ui| {
            let persp = matches!(scene.camera.projection, Projection::Perspective { .. });
            if ui.selectable_label(persp, "Perspective").clicked() && !persp {
                scene.camera.projection = scene.camera.projection.as_perspective();
            }
            if ui.selectable_label(!persp, "Parallel").clicked() && persp {
                scene.camera.projection = scene.camera.projection.as_parallel();
            }
        });
        number_fields(
            ui,
            labels::projection_inputs(&mut scene.camera.projection),
            err,
        );
        ui.vertical(|ui| {
            ui.label("Depth");
            ui.radio_value(
                &mut scene.camera.depth,
                DepthRange::NegativeOneToOne,
                "[−1, 1] OpenGL",
            );
            ui.radio_value(
                &mut scene.camera.depth,
                DepthRange::ZeroToOne,
                "[0, 1] Vulkan",
            );
        });
    });

    section(ui, SCREEN.title, open, |ui| {
        let mut refused = None;
        ui.horizontal_wrapped(|ui| {
            for (path, v) in [
                ("screen.width", &mut scene.screen.width),
                ("screen.height", &mut scene.screen.height),
            ] {
                let l = ui.label(labels::label(path));
                let watch = Watch::default();
                let input = egui::DragValue::new(v)
                    .range(0..=16384)
                    .custom_parser(watch.integer_parser());
                let r = ui.add(input).labelled_by(l.id);
                if let Some(text) = watch.refused(ui, &r, f64::from(*v)) {
                    let m = not_a_number(&text, &v.to_string());
                    refused = Some(format!("{}: {m}", labels::label(path)));
                }
            }
        });
        if let Some(m) = refused {
            error(ui, &m);
        }
        field_error(ui, err, "screen");
        ui.vertical(|ui| {
            ui.label("Pixel y");
            ui.radio_value(&mut scene.screen.pixel_y, PixelY::Down, "y down (formula)");
            ui.radio_value(
                &mut scene.screen.pixel_y,
                PixelY::Up,
                "y up (slide's table)",
            );
        });
    });
    problem
}
