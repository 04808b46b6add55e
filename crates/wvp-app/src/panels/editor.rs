//! The scene editor: every input of the starship example.

use egui::{RichText, Ui};
use wvp_core::scene::{PixelY, Projection, Rotation, View};
use wvp_core::{DepthRange, Scene, SceneError};

use crate::widgets::{error, number, vec3};

/// Shows the error under the group its field belongs to.
fn field_error(ui: &mut Ui, err: Option<&SceneError>, prefix: &str) {
    if let Some(e) = err
        && e.field().is_some_and(|f| f.starts_with(prefix))
    {
        error(ui, &e.to_string());
    }
}

/// The editor; returns a message when a conversion between representations failed.
pub fn ui(ui: &mut Ui, scene: &mut Scene, err: Option<&SceneError>) -> Option<String> {
    let mut problem = None;
    egui::CollapsingHeader::new(RichText::new("Model (local coordinates)").heading())
        .id_salt("model_editor")
        .show(ui, |ui| {
            for v in &mut scene.model.vertices {
                vec3(ui, &v.name, ["x", "y", "z"], &mut v.position, 0.05);
            }
            let edges: Vec<String> = scene
                .model
                .edges
                .iter()
                .map(|[a, b]| format!("{a}{b}"))
                .collect();
            ui.label(
                RichText::new(format!("Edges {}", edges.join(", ")))
                    .small()
                    .weak(),
            );
        });
    field_error(ui, err, "model");
    ui.separator();
    ui.heading("Ship");
    vec3(
        ui,
        "Position",
        ["px", "py", "pz"],
        &mut scene.ship.position,
        0.1,
    );
    ui.horizontal(|ui| {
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
            number(ui, "Yaw", yaw_deg, 1.0, "°");
            number(ui, "Pitch", pitch_deg, 1.0, "°");
            number(ui, "Roll", roll_deg, 1.0, "°");
            ui.label(
                RichText::new("R = Ry(yaw) · Rx(pitch) · Rz(roll)")
                    .small()
                    .weak(),
            );
        }
        Rotation::Quaternion(q) => {
            number(ui, "a", &mut q.a, 0.01, "");
            number(ui, "b (i)", &mut q.b, 0.01, "");
            number(ui, "c (j)", &mut q.c, 0.01, "");
            number(ui, "d (k)", &mut q.d, 0.01, "");
            ui.label(
                RichText::new("normalized before use; R = R(q)")
                    .small()
                    .weak(),
            );
        }
    }
    vec3(ui, "Scale", ["sx", "sy", "sz"], &mut scene.ship.scale, 0.05);
    field_error(ui, err, "ship");

    ui.separator();
    ui.heading("Camera");
    ui.horizontal(|ui| {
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
            vec3(ui, "Position", ["cx", "cy", "cz"], position, 0.1);
            number(ui, "Alpha (yaw)", yaw_deg, 1.0, "°");
            number(ui, "Beta (pitch)", pitch_deg, 1.0, "°");
            number(ui, "Rho (roll)", roll_deg, 1.0, "°");
            ui.label(
                RichText::new("M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)")
                    .small()
                    .weak(),
            );
        }
        View::LookAt { eye, target, up } => {
            vec3(ui, "Eye", ["x", "y", "z"], eye, 0.1);
            vec3(ui, "Target", ["x", "y", "z"], target, 0.1);
            vec3(ui, "Up", ["x", "y", "z"], up, 0.05);
        }
    }
    field_error(ui, err, "camera.view");

    ui.separator();
    ui.heading("Projection");
    ui.horizontal(|ui| {
        let persp = matches!(scene.camera.projection, Projection::Perspective { .. });
        if ui.selectable_label(persp, "Perspective").clicked() && !persp {
            scene.camera.projection = scene.camera.projection.as_perspective();
        }
        if ui.selectable_label(!persp, "Parallel").clicked() && persp {
            scene.camera.projection = scene.camera.projection.as_parallel();
        }
    });
    match &mut scene.camera.projection {
        Projection::Perspective {
            fov_y_deg,
            aspect,
            near,
            far,
        } => {
            number(ui, "FovY", fov_y_deg, 0.5, "°");
            number(ui, "Aspect", aspect, 0.01, "");
            number(ui, "Near", near, 0.01, "");
            number(ui, "Far", far, 0.1, "");
        }
        Projection::Parallel {
            half_height,
            aspect,
            near,
            far,
        } => {
            number(ui, "Half height", half_height, 0.05, "");
            number(ui, "Aspect", aspect, 0.01, "");
            number(ui, "Near", near, 0.01, "");
            number(ui, "Far", far, 0.1, "");
        }
    }
    ui.horizontal(|ui| {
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
    field_error(ui, err, "camera.projection");

    ui.separator();
    ui.heading("Screen");
    ui.horizontal(|ui| {
        let l = ui.label("Width");
        ui.add(egui::DragValue::new(&mut scene.screen.width).range(0..=16384))
            .labelled_by(l.id);
        let l = ui.label("Height");
        ui.add(egui::DragValue::new(&mut scene.screen.height).range(0..=16384))
            .labelled_by(l.id);
    });
    ui.horizontal(|ui| {
        ui.label("Pixel y");
        ui.radio_value(&mut scene.screen.pixel_y, PixelY::Down, "y down (formula)");
        ui.radio_value(
            &mut scene.screen.pixel_y,
            PixelY::Up,
            "y up (slide's table)",
        );
    });
    field_error(ui, err, "screen");
    problem
}
