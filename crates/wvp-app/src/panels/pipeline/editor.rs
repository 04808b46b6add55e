//! The scene editor: every input of the starship example. An input that the maths rejects
//! shows the message right under itself (both near and far when they are in the wrong order).

use egui::{RichText, Ui};
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::{DepthRange, Scene, SceneError};

use crate::widgets::{caption, error, label_width, number_row, vec3};

/// Shows the error under the input at `path`, if it concerns it.
fn field_error(ui: &mut Ui, err: Option<&SceneError>, path: &str) {
    if let Some(e) = err
        && error_concerns(e, path)
    {
        error(ui, &e.to_string());
    }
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

/// A projection input: label, value, drag speed, suffix and the field's key in the scene.
type ProjectionField<'a> = (&'static str, &'a mut f64, f64, &'static str, &'static str);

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
    err: Option<&SceneError>,
    path: &str,
) {
    number_row(ui, label, label_width, value, speed, suffix);
    if let Some(e) = err
        && error_concerns(e, path)
    {
        ui.horizontal(|ui| {
            ui.add_space(label_width);
            error(ui, &e.to_string());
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
    section(ui, "Model (local coordinates)", false, |ui| {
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
            && e.field().as_deref() == Some("model.vertices")
        {
            error(ui, &e.to_string());
        }
    });

    section(ui, "Ship (world matrix)", true, |ui| {
        vec3(
            ui,
            "Position",
            ["px", "py", "pz"],
            &mut scene.ship.position,
            0.1,
        );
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
                rows(ui, &["Yaw", "Pitch", "Roll"], |ui, w| {
                    for (label, v, key) in [
                        ("Yaw", yaw_deg, "yaw_deg"),
                        ("Pitch", pitch_deg, "pitch_deg"),
                        ("Roll", roll_deg, "roll_deg"),
                    ] {
                        let path = format!("ship.rotation.euler.{key}");
                        number_field(ui, w, (label, v, 1.0, "°"), err, &path);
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
        vec3(ui, "Scale", ["sx", "sy", "sz"], &mut scene.ship.scale, 0.05);
        field_error(ui, err, "ship.scale");
    });

    section(ui, "Camera (view matrix)", open, |ui| {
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
                let base = "camera.view.look_in_direction";
                vec3(ui, "Position", ["cx", "cy", "cz"], position, 0.1);
                field_error(ui, err, &format!("{base}.position"));
                let labels = ["Alpha (yaw)", "Beta (pitch)", "Rho (roll)"];
                rows(ui, &labels, |ui, w| {
                    for (label, v, key) in [
                        (labels[0], yaw_deg, "yaw_deg"),
                        (labels[1], pitch_deg, "pitch_deg"),
                        (labels[2], roll_deg, "roll_deg"),
                    ] {
                        let path = format!("{base}.{key}");
                        number_field(ui, w, (label, v, 1.0, "°"), err, &path);
                    }
                });
                caption(ui, "M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)");
            }
            View::LookAt { eye, target, up } => {
                let base = "camera.view.look_at";
                vec3(ui, "Eye", ["x", "y", "z"], eye, 0.1);
                field_error(ui, err, &format!("{base}.eye"));
                vec3(ui, "Target", ["x", "y", "z"], target, 0.1);
                field_error(ui, err, &format!("{base}.target"));
                vec3(ui, "Up", ["x", "y", "z"], up, 0.05);
                field_error(ui, err, &format!("{base}.up"));
            }
        }
        // Errors about the view as a whole (e.g. up parallel to the viewing direction).
        if let Some(e) = err
            && matches!(
                e.field().as_deref(),
                Some("camera.view.look_at" | "camera.view.look_in_direction")
            )
        {
            error(ui, &e.to_string());
        }
    });

    section(ui, "Projection", open, |ui| {
        ui.horizontal_wrapped(|ui| {
            let persp = matches!(scene.camera.projection, Projection::Perspective { .. });
            if ui.selectable_label(persp, "Perspective").clicked() && !persp {
                scene.camera.projection = scene.camera.projection.as_perspective();
            }
            if ui.selectable_label(!persp, "Parallel").clicked() && persp {
                scene.camera.projection = scene.camera.projection.as_parallel();
            }
        });
        let (kind, fields): (&str, Vec<ProjectionField<'_>>) = match &mut scene.camera.projection {
            Projection::Perspective {
                fov_y_deg,
                aspect,
                near,
                far,
            } => (
                "perspective",
                vec![
                    ("FovY", fov_y_deg, 0.5, "°", "fov_y_deg"),
                    ("Aspect", aspect, 0.01, "", "aspect"),
                    ("Near", near, 0.01, "", "near"),
                    ("Far", far, 0.1, "", "far"),
                ],
            ),
            Projection::Parallel {
                half_height,
                aspect,
                near,
                far,
            } => (
                "parallel",
                vec![
                    ("Half height", half_height, 0.05, "", "half_height"),
                    ("Aspect", aspect, 0.01, "", "aspect"),
                    ("Near", near, 0.01, "", "near"),
                    ("Far", far, 0.1, "", "far"),
                ],
            ),
        };
        let labels: Vec<&str> = fields.iter().map(|f| f.0).collect();
        rows(ui, &labels, |ui, w| {
            for (label, v, speed, suffix, key) in fields {
                let path = format!("camera.projection.{kind}.{key}");
                number_field(ui, w, (label, v, speed, suffix), err, &path);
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

    section(ui, "Screen", open, |ui| {
        ui.horizontal_wrapped(|ui| {
            let l = ui.label("Width");
            ui.add(egui::DragValue::new(&mut scene.screen.width).range(0..=16384))
                .labelled_by(l.id);
            let l = ui.label("Height");
            ui.add(egui::DragValue::new(&mut scene.screen.height).range(0..=16384))
                .labelled_by(l.id);
        });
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

/// Whether an error concerns the field at `path` (the near/far pair is shown on both fields).
#[must_use]
pub fn error_concerns(e: &SceneError, path: &str) -> bool {
    let Some(field) = e.field() else {
        return false;
    };
    let under = |f: &str, p: &str| {
        f == p
            || f.strip_prefix(p)
                .is_some_and(|rest| rest.starts_with(['[', '.']))
    };
    if under(&field, path) {
        return true;
    }
    let near_far = matches!(
        e,
        SceneError::Invalid {
            error: wvp_core::MathError::NearNotLessThanFar { .. },
            ..
        }
    );
    near_far && field.ends_with(".near") && path == format!("{}.far", &field[..field.len() - 5])
}
