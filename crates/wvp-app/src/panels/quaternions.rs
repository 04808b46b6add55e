//! "Quaternions": the algebra, axis-angle rotations, and R(q) next to the slide's printed matrix.

use egui::{RichText, Ui};
use wvp_core::Quaternion;
use wvp_core::glam::DVec3;
use wvp_core::notes::{SeedNote, Topic};
use wvp_core::quaternion::Basis;

use crate::format::{num, quaternion, tuple};
use crate::theme;
use crate::widgets::{self, grid, number, vec3};

/// The panel's inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// First operand.
    pub q1: Quaternion,
    /// Second operand.
    pub q2: Quaternion,
    /// Scalar for the product with a scalar.
    pub scalar: f64,
    /// Exponent for q1^α.
    pub alpha: f64,
    /// Axis for the axis-angle builder.
    pub axis: [f64; 3],
    /// Angle for the axis-angle builder, degrees.
    pub angle_deg: f64,
}

impl Default for State {
    fn default() -> Self {
        Self {
            q1: Quaternion::new(0.707, 0.612, 0.354, 0.0),
            q2: Quaternion::new(0.966, -0.259, 0.0, 0.0),
            scalar: 2.0,
            alpha: 0.5,
            axis: [30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0],
            angle_deg: 90.0,
        }
    }
}

fn quat_input(ui: &mut Ui, label: &str, q: &mut Quaternion) {
    ui.horizontal(|ui| {
        ui.label(RichText::new(label).strong());
        for (name, v) in [
            ("a", &mut q.a),
            ("b", &mut q.b),
            ("c", &mut q.c),
            ("d", &mut q.d),
        ] {
            let l = ui.label(RichText::new(format!("{label} {name}")).weak());
            ui.add(egui::DragValue::new(v).speed(0.01).max_decimals(6))
                .labelled_by(l.id);
        }
    });
}

fn row(ui: &mut Ui, label: &str, value: String) {
    ui.label(label);
    ui.label(RichText::new(value).monospace());
    ui.end_row();
}

fn q_text(r: Result<Quaternion, wvp_core::MathError>, p: usize) -> String {
    match r {
        Ok(q) => quaternion(q, p),
        Err(e) => format!("Error: {e}"),
    }
}

/// Shows the panel.
pub fn ui(ui: &mut Ui, s: &mut State, precision: usize, notes: &[SeedNote]) {
    let p = precision.max(3);
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.heading("Quaternion algebra");
        ui.label("q = a + ib + jc + kd, with i² = j² = k² = ijk = −1");
        quat_input(ui, "q1", &mut s.q1);
        quat_input(ui, "q2", &mut s.q2);
        ui.horizontal(|ui| {
            number(ui, "Scalar s", &mut s.scalar, 0.1, "");
            number(ui, "Exponent α", &mut s.alpha, 0.05, "");
        });
        let (q1, q2) = (s.q1, s.q2);
        egui::Grid::new("algebra").striped(true).show(ui, |ui| {
            row(ui, "q1 + q2", q_text(Ok(q1 + q2), p));
            row(ui, "s · q1", q_text(Ok(q1.scale(s.scalar)), p));
            row(ui, "q1 · q2", q_text(Ok(q1 * q2), p));
            row(ui, "q2 · q1 (not commutative)", q_text(Ok(q2 * q1), p));
            row(ui, "‖q1‖", num(q1.norm(), p));
            row(ui, "phase θ of q1", q1.phase().map_or_else(|e| format!("Error: {e}"), |t| format!("{} rad = {}°", num(t, p), num(t.to_degrees(), p))));
            row(ui, "q1^α", q_text(q1.powf(s.alpha), p));
            row(ui, "conjugate q1*", q_text(Ok(q1.conjugate()), p));
            row(ui, "inverse q1⁻¹", q_text(q1.try_inverse(), p));
            row(ui, "normalize(q1)", q_text(q1.try_normalize(), p));
            row(ui, "dot(q1, q2)", num(q1.dot(q2), p));
        });
        notes_for(ui, notes, Topic::Algebra);

        ui.separator();
        ui.heading("Products of the basis");
        egui::Grid::new("basis").striped(true).show(ui, |ui| {
            ui.label("·");
            for b in Basis::ALL {
                ui.label(RichText::new(b.symbol()).strong());
            }
            ui.end_row();
            for a in Basis::ALL {
                ui.label(RichText::new(a.symbol()).strong());
                for b in Basis::ALL {
                    let (sign, c) = a.product(b);
                    ui.label(RichText::new(format!("{}{}", if sign < 0 { "−" } else { "" }, c.symbol())).monospace());
                }
                ui.end_row();
            }
        });

        ui.separator();
        ui.heading("Rotation from axis and angle");
        vec3(ui, "Axis", ["x", "y", "z"], &mut s.axis, 0.01);
        number(ui, "Angle", &mut s.angle_deg, 1.0, "°");
        ui.horizontal(|ui| {
            if ui.button("90° about (cos 30°, sin 30°, 0)").clicked() {
                s.axis = [30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0];
                s.angle_deg = 90.0;
            }
            if ui.button("30° about B − A = (−3, 0, 0)").clicked() {
                s.axis = [-3.0, 0.0, 0.0];
                s.angle_deg = 30.0;
            }
            if ui.button("Δq: 6° about y").clicked() {
                s.axis = [0.0, 1.0, 0.0];
                s.angle_deg = 6.0;
            }
        });
        match Quaternion::from_axis_angle(DVec3::from_array(s.axis), s.angle_deg.to_radians()) {
            Err(e) => widgets::error(ui, &e.to_string()),
            Ok(q) => {
                ui.label(RichText::new(format!("q = cos(θ/2) + sin(θ/2)(ix + jy + kz) = {}", quaternion(q, p))).monospace());
                let rows = |m: wvp_core::glam::DMat3| -> Vec<Vec<f64>> { (0..3).map(|r| (0..3).map(|c| m.col(c)[r]).collect()).collect() };
                ui.horizontal_top(|ui| {
                    ui.vertical(|ui| {
                        ui.label(RichText::new("R(q), column vectors (correct)").strong().color(theme::OK));
                        grid(ui, "rq", &rows(q.to_mat3()), p);
                        ui.label(format!("R(q)·x = {}", tuple(&q.rotate(DVec3::X).to_array(), p)));
                    });
                    ui.add_space(20.0);
                    ui.vertical(|ui| {
                        ui.label(RichText::new("R(q) as the slide prints it").strong().color(theme::WARN));
                        grid(ui, "rq_printed", &rows(q.to_mat3_as_printed()), p);
                        ui.label(format!("R(q)·x = {}", tuple(&q.rotate_as_printed(DVec3::X).to_array(), p)));
                    });
                });
                let (q1n, q2n) = (s.q1.try_normalize(), s.q2.try_normalize());
                if let (Ok(a), Ok(b)) = (q1n, q2n) {
                    let diff = a.composition_error(b);
                    ui.label(format!("M1·M2 ⇔ q1·q2: largest difference between R(q1·q2) and R(q1)·R(q2) for the normalized q1, q2 above: {}", num(diff, 12)));
                }
            }
        }
        notes_for(ui, notes, Topic::QuaternionMatrix);
    });
}

fn notes_for(ui: &mut Ui, notes: &[SeedNote], topic: Topic) {
    for n in notes.iter().filter(|n| n.topic == topic) {
        widgets::note(ui, n);
    }
}
