//! The scene editor: every input of the starship example. An input that the maths rejects
//! shows the message right under itself (both near and far when they are in the wrong order).

use egui::{RichText, Ui};
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::{DepthRange, Scene, SceneError};

use super::labels::{self, CAMERA, MODEL, PROJECTION, SCREEN, SHIP};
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

/// Three inputs of the vector at `path`, labelled as [`labels::FIELDS`] has it.
fn vec3_field(ui: &mut Ui, path: &'static str, v: &mut [f64; 3], speed: f64) {
    match labels::field_at(path) {
        Some(f) => vec3(ui, f.label, f.components, v, speed),
        None => vec3(ui, path, ["x", "y", "z"], v, speed),
    };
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

/// A projection input: the field's path in the scene (its label is in [`labels::FIELDS`]),
/// value, drag speed and suffix.
type ProjectionField<'a> = (&'static str, &'a mut f64, f64, &'static str);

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

/// A number row of [`rows`], with its error (if any) under the input.
fn number_field(
    ui: &mut Ui,
    label_width: f32,
    (label, value, speed, suffix): (&str, &mut f64, f64, &str),
    err: Option<&Problem<'_>>,
    path: &str,
) {
    number_row(ui, label, label_width, value, speed, suffix);
    if let Some(e) = err
        && e.error.concerns(path)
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
        let edges: Vec<String> = scene
            .model
            .edges
            .iter()
            .map(|[a, b]| format!("{a}{b}"))
            .collect();
        caption(ui, &format!("Edges {}", edges.join(", ")));
        field_error(ui, err, "model.edges");
        if let Some(e) = err
            && e.error.field().as_deref() == Some("model.vertices")
        {
            error(ui, &e.words);
        }
    });

    section(ui, SHIP.title, true, |ui| {
        vec3_field(ui, "ship.position", &mut scene.ship.position, 0.1);
        field_error(ui, err, "ship.position");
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
        match &mut scene.ship.rotation {
            Rotation::Euler {
                yaw_deg,
                pitch_deg,
                roll_deg,
            } => {
                let paths = [
                    "ship.rotation.euler.yaw_deg",
                    "ship.rotation.euler.pitch_deg",
                    "ship.rotation.euler.roll_deg",
                ];
                rows(ui, &paths.map(labels::label), |ui, w| {
                    for (path, v) in paths.into_iter().zip([yaw_deg, pitch_deg, roll_deg]) {
                        number_field(ui, w, (labels::label(path), v, 1.0, "°"), err, path);
                    }
                });
                caption(ui, "R = Ry(yaw) · Rx(pitch) · Rz(roll)");
            }
            Rotation::Quaternion(q) => {
                rows(ui, &["a", "b (i)", "c (j)", "d (k)"], |ui, w| {
                    for (label, v) in [
                        ("a", &mut q.a),
                        ("b (i)", &mut q.b),
                        ("c (j)", &mut q.c),
                        ("d (k)", &mut q.d),
                    ] {
                        number_row(ui, label, w, v, 0.01, "");
                    }
                });
                field_error(ui, err, "ship.rotation.quaternion");
                caption(ui, "normalized before use; R = R(q)");
            }
        }
        vec3_field(ui, "ship.scale", &mut scene.ship.scale, 0.05);
        field_error(ui, err, "ship.scale");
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
        match &mut scene.camera.view {
            View::LookInDirection {
                position,
                yaw_deg,
                pitch_deg,
                roll_deg,
            } => {
                vec3_field(ui, "camera.view.look_in_direction.position", position, 0.1);
                field_error(ui, err, "camera.view.look_in_direction.position");
                let paths = [
                    "camera.view.look_in_direction.yaw_deg",
                    "camera.view.look_in_direction.pitch_deg",
                    "camera.view.look_in_direction.roll_deg",
                ];
                rows(ui, &paths.map(labels::label), |ui, w| {
                    for (path, v) in paths.into_iter().zip([yaw_deg, pitch_deg, roll_deg]) {
                        number_field(ui, w, (labels::label(path), v, 1.0, "°"), err, path);
                    }
                });
                caption(ui, "M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)");
            }
            View::LookAt { eye, target, up } => {
                for (path, v, speed) in [
                    ("camera.view.look_at.eye", eye, 0.1),
                    ("camera.view.look_at.target", target, 0.1),
                    ("camera.view.look_at.up", up, 0.05),
                ] {
                    vec3_field(ui, path, v, speed);
                    field_error(ui, err, path);
                }
            }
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
        let fields: Vec<ProjectionField<'_>> = match &mut scene.camera.projection {
            Projection::Perspective {
                fov_y_deg,
                aspect,
                near,
                far,
            } => vec![
                (
                    "camera.projection.perspective.fov_y_deg",
                    fov_y_deg,
                    0.5,
                    "°",
                ),
                ("camera.projection.perspective.aspect", aspect, 0.01, ""),
                ("camera.projection.perspective.near", near, 0.01, ""),
                ("camera.projection.perspective.far", far, 0.1, ""),
            ],
            Projection::Parallel {
                half_height,
                aspect,
                near,
                far,
            } => vec![
                (
                    "camera.projection.parallel.half_height",
                    half_height,
                    0.05,
                    "",
                ),
                ("camera.projection.parallel.aspect", aspect, 0.01, ""),
                ("camera.projection.parallel.near", near, 0.01, ""),
                ("camera.projection.parallel.far", far, 0.1, ""),
            ],
        };
        let names: Vec<&str> = fields.iter().map(|f| labels::label(f.0)).collect();
        rows(ui, &names, |ui, w| {
            for (path, v, speed, suffix) in fields {
                number_field(ui, w, (labels::label(path), v, speed, suffix), err, path);
            }
        });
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
