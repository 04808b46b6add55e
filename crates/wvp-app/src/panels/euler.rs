//! "Euler angles": the course's Ry·Rx·Rz, its quaternion, GLM's constructor, extraction with
//! both solutions and gimbal lock, and world- versus local-space increments.

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};
use wvp_core::euler::{EulerExtraction, ZyxExtraction, extract_course_order, extract_slide_zyx};
use wvp_core::glam::DVec3;
use wvp_core::incremental::{self, Space};
use wvp_core::notes::{SeedNote, Topic};
use wvp_core::{EulerAngles, Quaternion, glm};

use crate::format::{num, quaternion};
use crate::state::Display;
use crate::theme;
use crate::widgets::{self, grid, number};

/// The panel's inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct State {
    /// Yaw, pitch, roll in degrees.
    pub angles_deg: [f64; 3],
    /// The orientation that the increments act on.
    pub orientation: Quaternion,
    /// The angles [`Self::orientation`] started from: when the angles change, it starts again.
    pub started_from: [f64; 3],
    /// Δq's axis: 0 = x, 1 = y, 2 = z.
    pub delta_axis: usize,
    /// Δq's angle, degrees.
    pub delta_deg: f64,
    /// The last increment's problem, if any.
    #[serde(skip)]
    pub problem: Option<String>,
}

impl Default for State {
    fn default() -> Self {
        Self {
            angles_deg: [120.0, 45.0, 30.0],
            orientation: EulerAngles::from_degrees(120.0, 45.0, 30.0).to_quaternion(),
            started_from: [120.0, 45.0, 30.0],
            delta_axis: 1,
            delta_deg: 6.0,
            problem: None,
        }
    }
}

fn degs(a: EulerAngles, p: usize) -> String {
    let [y, x, z] = a.to_degrees();
    format!(
        "yaw {}°, pitch {}°, roll {}°",
        num(y, p),
        num(x, p),
        num(z, p)
    )
}

fn m3(m: wvp_core::glam::DMat3) -> Vec<Vec<f64>> {
    (0..3)
        .map(|r| (0..3).map(|c| m.col(c)[r]).collect())
        .collect()
}

/// Shows the panel.
pub fn ui(ui: &mut Ui, s: &mut State, display: Display, notes: &[SeedNote], editable: bool) {
    let p = display.decimals.max(2);
    crate::page::scroll_vertical(ui, "euler", |ui| {
        ui.add(
            egui::Label::new(
                RichText::new("Euler angles: R = Ry(yaw) · Rx(pitch) · Rz(roll)").heading(),
            )
            .wrap(),
        );
        let [y, x, z] = &mut s.angles_deg;
        ui.add_enabled_ui(editable, |ui| {
            ui.horizontal_wrapped(|ui| {
                number(ui, "Yaw", y, 1.0, "°");
                number(ui, "Pitch", x, 1.0, "°");
                number(ui, "Roll", z, 1.0, "°");
                if ui.button("Gimbal lock: pitch 90°").clicked() {
                    *x = 90.0;
                }
            });
        });
        let e = EulerAngles::from_degrees(s.angles_deg[0], s.angles_deg[1], s.angles_deg[2]);
        if let Err(err) = e.check_finite() {
            widgets::error(ui, &err.to_string());
            return;
        }
        let q = e.to_quaternion();
        ui.horizontal_wrapped(|ui| {
            ui.vertical(|ui| {
                ui.label(RichText::new("R").strong());
                grid(ui, "euler_r", &m3(e.to_mat3()), p, &[]);
            });
            ui.add_space(16.0);
            egui::Grid::new("euler_q").striped(true).show(ui, |ui| {
                ui.label("q = qy · qx · qz");
                ui.label(
                    RichText::new(quaternion(q, p + 2))
                        .monospace()
                        .color(theme::of(ui).ok),
                );
                ui.end_row();
                ui.label("slide's expanded formula");
                let printed = e.to_quaternion_as_printed();
                ui.label(
                    RichText::new(format!(
                        "{} (norm {})",
                        quaternion(printed, p + 2),
                        num(printed.norm(), p + 2)
                    ))
                    .monospace()
                    .color(theme::of(ui).warn),
                );
                ui.end_row();
                ui.label("glm::quat(vec3(pitch, yaw, roll))");
                let g = glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll);
                ui.label(
                    RichText::new(format!("{} = qz · qy · qx", quaternion(g, p + 2))).monospace(),
                );
                ui.end_row();
            });
        });
        for topic in [Topic::Euler, Topic::Glm] {
            for n in notes.iter().filter(|n| n.topic == topic) {
                widgets::note(ui, n);
            }
        }

        ui.separator();
        ui.heading("Angles back from the matrix");
        match extract_course_order(e.to_mat3()) {
            Ok(EulerExtraction::Regular { first, second }) => {
                ui.label(format!("Course order, solution 1: {}", degs(first, p)));
                ui.label(format!("Course order, solution 2: {}", degs(second, p)));
            }
            Ok(EulerExtraction::GimbalLock { angles, combined }) => {
                ui.colored_label(theme::of(ui).warn, format!(
                    "Gimbal lock: pitch = ±90°, only yaw {} roll = {}° is determined. With roll set to 0: {}",
                    if angles.pitch > 0.0 { "−" } else { "+" },
                    num(combined.to_degrees(), p),
                    degs(angles, p)
                ));
            }
            Err(err) => widgets::error(ui, &err.to_string()),
        }
        match extract_slide_zyx(e.to_mat3()) {
            Ok(r) => {
                let (a, lock) = match r {
                    ZyxExtraction::Regular { first, .. } => (first, false),
                    ZyxExtraction::GimbalLock { angles } => (angles, true),
                };
                ui.label(format!(
                    "Slide's algorithm (for Rz(φ)·Ry(θ)·Rx(ψ)){}: ψ = {}°, θ = {}°, φ = {}°",
                    if lock { ", lock branch" } else { "" },
                    num(a.psi.to_degrees(), p),
                    num(a.theta.to_degrees(), p),
                    num(a.phi.to_degrees(), p)
                ));
            }
            Err(err) => widgets::error(ui, &err.to_string()),
        }

        ui.separator();
        ui.add(
            egui::Label::new(
                RichText::new("World space q' = Δq · q, local space q' = q · Δq").heading(),
            )
            .wrap(),
        );
        ui.add(
            egui::Label::new(
                "The orientation below starts from the angles above and then moves by Δq only",
            )
            .wrap(),
        );
        // A change of the input, bit for bit (not a numerical comparison).
        if s.started_from.map(f64::to_bits) != s.angles_deg.map(f64::to_bits) {
            // New angles above: the orientation starts again from them.
            s.started_from = s.angles_deg;
            s.orientation = e.to_quaternion();
            s.problem = None;
        }
        ui.add_enabled_ui(editable, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label("Δq axis");
                ui.radio_value(&mut s.delta_axis, 0, "x");
                ui.radio_value(&mut s.delta_axis, 1, "y");
                ui.radio_value(&mut s.delta_axis, 2, "z");
                number(ui, "Δ angle", &mut s.delta_deg, 0.5, "°");
            });
        });
        let axis = [DVec3::X, DVec3::Y, DVec3::Z][s.delta_axis.min(2)];
        match incremental::delta(axis, s.delta_deg.to_radians()) {
            Err(err) => widgets::error(ui, &err.to_string()),
            Ok(dq) => {
                ui.label(RichText::new(format!("Δq = {}", quaternion(dq, 4))).monospace());
                ui.add_enabled_ui(editable, |ui| {
                    ui.horizontal_wrapped(|ui| {
                        for (label, space) in [
                            ("Apply in world space", Space::World),
                            ("Apply in local space", Space::Local),
                        ] {
                            if ui.button(label).clicked() {
                                match incremental::apply(s.orientation, dq, space) {
                                    Ok(q) => {
                                        s.orientation = q;
                                        s.problem = None;
                                    }
                                    Err(err) => s.problem = Some(err.to_string()),
                                }
                            }
                        }
                        if ui.button("Start again from the angles above").clicked() {
                            s.orientation = e.to_quaternion();
                            s.problem = None;
                        }
                    })
                });
                let q = s.orientation;
                ui.label(RichText::new(format!("q = {}", quaternion(q, p + 2))).monospace());
                if let Ok(x) = extract_course_order(q.to_mat3()) {
                    ui.label(format!("as Euler angles: {}", degs(x.primary(), p)));
                }
                let preview = |space| {
                    incremental::apply(q, dq, space)
                        .map_or_else(|e| e.to_string(), |r| quaternion(r, p + 2))
                };
                ui.label(format!("next world step: {}", preview(Space::World)));
                ui.label(format!("next local step: {}", preview(Space::Local)));
            }
        }
        if let Some(pr) = &s.problem {
            widgets::error(ui, pr);
        }
    });
}
