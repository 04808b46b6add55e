//! "Quaternions": the algebra, axis-angle rotations drawn in 3D, the sandwich product q·v·q*
//! beside R(q)·v, R(q) next to the slide's printed matrix, and slerp against matrix lerp.

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};
use wvp_core::Quaternion;
use wvp_core::glam::{DMat3, DVec3};
use wvp_core::notes::Topic;
use wvp_core::quaternion::Basis;
use wvp_core::steps;

pub mod axis_angle;
pub mod slerp;

use crate::format::{Digits, num, quaternion, tuple};
use crate::layout::Layout;
use crate::panels::context::PanelCx;
use crate::theme;
use crate::views3d::OrbitView;
use crate::widgets::{self, caption, grid, number, vec3};

/// The panel's inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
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
    /// The vector the rotation is applied to.
    pub vector: [f64; 3],
    /// The start of the interpolation, as course Euler angles (yaw, pitch, roll), degrees.
    pub slerp_from_deg: [f64; 3],
    /// Its end, likewise.
    pub slerp_to_deg: [f64; 3],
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
            vector: [1.0, 0.0, 0.0],
            // 151° apart: halfway, the lerped matrix keeps only cos²(75.5°) ≈ 6 % of the volume.
            slerp_from_deg: [0.0, 0.0, 0.0],
            slerp_to_deg: [150.0, 30.0, 0.0],
        }
    }
}

fn quat_input(ui: &mut Ui, label: &str, q: &mut Quaternion) {
    // Each field says whose part it is ("q1 a"), so the row needs no label of its own (that read
    // "q1 q1 a"). A labelled input is a row of its own, which a wrapping row cannot break: on a
    // phone the four go in two rows of two.
    let per_row = if ui.available_width() >= 500.0 { 4 } else { 2 };
    let mut fields = [
        ("a", &mut q.a),
        ("b", &mut q.b),
        ("c", &mut q.c),
        ("d", &mut q.d),
    ];
    for chunk in fields.chunks_mut(per_row) {
        ui.horizontal(|ui| {
            for (name, v) in chunk.iter_mut() {
                number(ui, &format!("{label} {name}"), v, 0.01, "");
            }
        });
    }
}

fn row(ui: &mut Ui, label: &str, value: String) {
    ui.label(label);
    ui.add(egui::Label::new(RichText::new(value).monospace()).extend());
    ui.end_row();
}

/// A table that scrolls sideways on a narrow screen instead of squeezing its cells.
fn table(ui: &mut Ui, id: &str, add: impl FnOnce(&mut Ui)) {
    crate::page::scroll_horizontal(ui, ("table", id), |ui| {
        egui::Grid::new(id).striped(true).show(ui, add);
    });
}

/// The cell of a result: its value, or a pointer to its message, which is kept for under the
/// table (a cell does not wrap, so a long message would be cut off at the panel's edge).
fn cell(r: Result<String, wvp_core::MathError>, label: &str, errors: &mut Vec<String>) -> String {
    r.unwrap_or_else(|e| {
        errors.push(format!("{label}: {e}"));
        "undefined (see below)".into()
    })
}

fn q_text(
    r: Result<Quaternion, wvp_core::MathError>,
    p: Digits,
) -> Result<String, wvp_core::MathError> {
    r.map(|q| quaternion(q, p))
}

fn m3(m: DMat3) -> Vec<Vec<f64>> {
    (0..3)
        .map(|r| (0..3).map(|c| m.col(c)[r]).collect())
        .collect()
}

/// The tab's 3D views' state, lent from the app state (it is part of the link).
pub struct Views<'a> {
    /// The axis-angle picture of q · v · q*.
    pub axis_angle: &'a mut OrbitView,
    /// Slerp and matrix lerp (both views look from here).
    pub slerp: &'a mut OrbitView,
    /// The interpolation parameter t ∈ [0, 1] of slerp and matrix lerp.
    pub slerp_t: &'a mut f64,
}

/// What the tab remembers between frames (not part of the link): whether slerp and matrix
/// lerp are playing.
pub type Transient = slerp::Transient;

/// What the panel reads and edits.
pub struct Cx<'a> {
    /// Display settings, notes, editability and the GPU.
    pub panel: PanelCx<'a>,
    /// The panel's inputs.
    pub state: &'a mut State,
    /// The 3D views' state (orbits, t).
    pub views: Views<'a>,
    /// What the tab remembers between frames.
    pub ui_state: &'a mut Transient,
}

/// The tab's title for a screen reader (the page shows it as its tab).
pub const TITLE: &str = "Quaternions: algebra, rotations and slerp";

/// Shows the panel: the algebra beside the rotations in 3D when there is room, else one column.
pub fn ui(ui: &mut Ui, cx: &mut Cx<'_>) {
    crate::a11y::tab_panel(ui, Some(TITLE));
    // Last frame's edit, if it waited: its value is what the page shows (the products and
    // the picture say the rest).
    crate::a11y::announce_edit(ui, String::new);
    let p = cx.panel.display.digits().at_least(3);
    let width = ui.available_width();
    match Layout::for_width(width) {
        Layout::Narrow => {
            crate::page::scroll_vertical(ui, "quaternions", |ui| {
                algebra(ui, cx, p);
                ui.separator();
                rotations(ui, cx, p);
            });
        }
        Layout::Medium | Layout::Wide => {
            let side = crate::page::splitter::Side::Left;
            crate::page::splitter::keys(ui, "quaternion_algebra", side);
            egui::Panel::left("quaternion_algebra")
                .frame(crate::layout::side_frame(ui.style()))
                .resizable(true)
                .default_size((width * 0.38).clamp(400.0, 560.0))
                .size_range(300.0..=720.0)
                .show(ui, |ui| {
                    crate::page::splitter::fill(ui);
                    crate::page::scroll_vertical(ui, "algebra_scroll", |ui| algebra(ui, cx, p));
                });
            egui::CentralPanel::default()
                .frame(crate::layout::central_frame(ui.style()))
                .show(ui, |ui| {
                    crate::page::scroll_vertical(ui, "rotations_scroll", |ui| rotations(ui, cx, p));
                });
        }
    }
}

/// The algebra of two quaternions and the products of the basis.
fn algebra(ui: &mut Ui, cx: &mut Cx<'_>, p: Digits) {
    let (s, notes, editable) = (&mut *cx.state, cx.panel.notes, cx.panel.editable);
    widgets::heading(ui, "Quaternion algebra");
    ui.label("q = a + ib + jc + kd, with i² = j² = k² = ijk = −1");
    ui.add_enabled_ui(editable, |ui| {
        quat_input(ui, "q1", &mut s.q1);
        quat_input(ui, "q2", &mut s.q2);
        ui.horizontal_wrapped(|ui| {
            number(ui, "Scalar s", &mut s.scalar, 0.1, "");
            number(ui, "Exponent α", &mut s.alpha, 0.05, "");
        });
    });
    let (q1, q2) = (s.q1, s.q2);
    let mut errors = Vec::new();
    table(ui, "algebra", |ui| {
        let mut row = |ui: &mut Ui, label: &str, r| row(ui, label, cell(r, label, &mut errors));
        row(ui, "q1 + q2", q_text(Ok(q1 + q2), p));
        row(ui, "s · q1", q_text(Ok(q1.scale(s.scalar)), p));
        row(ui, "q1 · q2", q_text(Ok(q1 * q2), p));
        row(ui, "q2 · q1 (not commutative)", q_text(Ok(q2 * q1), p));
        row(ui, "‖q1‖", Ok(num(q1.norm(), p)));
        row(
            ui,
            "phase θ of q1",
            q1.phase()
                .map(|t| format!("{} rad = {}°", num(t, p), num(t.to_degrees(), p))),
        );
        row(ui, "q1^α", q_text(q1.powf(s.alpha), p));
        row(ui, "conjugate q1*", q_text(Ok(q1.conjugate()), p));
        row(ui, "inverse q1⁻¹", q_text(q1.try_inverse(), p));
        row(ui, "normalize(q1)", q_text(q1.try_normalize(), p));
        row(ui, "dot(q1, q2)", Ok(num(q1.dot(q2), p)));
    });
    for e in &errors {
        widgets::error(ui, e);
    }
    widgets::notes_about(ui, notes, Topic::Algebra);

    ui.separator();
    widgets::heading(ui, "Products of the basis");
    table(ui, "basis", |ui| {
        ui.label("·");
        for b in Basis::ALL {
            ui.label(RichText::new(b.symbol()).strong());
        }
        ui.end_row();
        for a in Basis::ALL {
            ui.label(RichText::new(a.symbol()).strong());
            for b in Basis::ALL {
                let (sign, c) = a.product(b);
                let sign = if sign < 0 { "−" } else { "" };
                ui.label(RichText::new(format!("{sign}{}", c.symbol())).monospace());
            }
            ui.end_row();
        }
    });
}

/// A rotation from axis and angle, drawn and computed, and slerp against matrix lerp.
fn rotations(ui: &mut Ui, cx: &mut Cx<'_>, p: Digits) {
    let (s, notes, editable) = (&mut *cx.state, cx.panel.notes, cx.panel.editable);
    widgets::heading(ui, "Rotation from axis and angle");
    ui.add_enabled_ui(editable, |ui| {
        vec3(ui, "Axis", ["x", "y", "z"], &mut s.axis, 0.01);
        number(ui, "Angle", &mut s.angle_deg, 1.0, "°");
        vec3(ui, "Vector v", ["vx", "vy", "vz"], &mut s.vector, 0.05);
        ui.horizontal_wrapped(|ui| {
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
    });
    match steps::axis_angle(DVec3::from_array(s.axis), s.angle_deg.to_radians()) {
        Err(e) => widgets::error(ui, &e.to_string()),
        Ok(aa) => {
            let v = DVec3::from_array(s.vector);
            let avail = ui.available_width();
            let mut view = |ui: &mut Ui, width: f32| {
                axis_angle::ui(
                    ui,
                    aa.q,
                    v,
                    &mut *cx.views.axis_angle,
                    cx.panel.gpu.as_deref_mut(),
                    width,
                    editable,
                    p,
                );
            };
            // The picture beside the numbers when both fit, else above them.
            if avail >= 1000.0 {
                ui.horizontal_top(|ui| {
                    let width = (avail * 0.45).min(620.0);
                    ui.vertical(|ui| {
                        ui.set_width(width);
                        view(ui, width);
                    });
                    ui.vertical(|ui| axis_angle(ui, &aa, v, p));
                });
            } else {
                view(ui, avail);
                axis_angle(ui, &aa, v, p);
            }
        }
    }
    widgets::notes_about(ui, notes, Topic::QuaternionMatrix);
    let (q1n, q2n) = (s.q1.try_normalize(), s.q2.try_normalize());
    if let (Ok(a), Ok(b)) = (q1n, q2n) {
        let diff = a.composition_error(b);
        ui.add(
            egui::Label::new(format!(
                "M1·M2 ⇔ q1·q2: the largest difference between R(q1·q2) and R(q1)·R(q2) \
                 for the normalized q1, q2 above is {}",
                num(diff, p.with(12))
            ))
            .wrap(),
        );
    }

    ui.separator();
    let views = &mut cx.views;
    let slerp_state = &mut *cx.ui_state;
    let gpu = cx.panel.gpu.as_deref_mut();
    // Off screen, the animation waits (nothing asks for frames for it).
    crate::page::section(ui, "slerp", |ui| {
        widgets::heading(ui, "Slerp versus matrix lerp");
        ui.add(
            egui::Label::new(
                "Between two orientations, slerp turns at a steady rate and stays a rotation; \
                 averaging the two matrices entry by entry does not",
            )
            .wrap(),
        );
        slerp::ui(
            ui,
            &mut s.slerp_from_deg,
            &mut s.slerp_to_deg,
            &mut *views.slerp,
            &mut *views.slerp_t,
            slerp_state,
            gpu,
            p,
            editable,
        );
    });
}

fn axis_angle(ui: &mut Ui, aa: &steps::AxisAngle, v: DVec3, p: Digits) {
    let pal = theme::of(ui);
    if aa.normalized() {
        caption(
            ui,
            &format!(
                "The axis {} has length {}: the formula needs a unit vector, so it is divided by \
                 its length, v = {}",
                tuple(&aa.axis.to_array(), p),
                num(aa.length, p),
                tuple(&aa.unit_axis.to_array(), p)
            ),
        );
    }
    let q = aa.q;
    ui.add(
        egui::Label::new(
            RichText::new(format!(
                "q = cos(θ/2) + sin(θ/2)(ix + jy + kz) = {} + {}·({}) = {}",
                num(aa.cos_half, p),
                num(aa.sin_half, p),
                tuple(&aa.unit_axis.to_array(), p),
                quaternion(q, p)
            ))
            .monospace(),
        )
        .wrap(),
    );
    match steps::sandwich(q, v) {
        Err(e) => widgets::error(ui, &e.to_string()),
        Ok(sw) => {
            table(ui, "sandwich", |ui| {
                row(ui, "p = 0 + v", quaternion(sw.p, p));
                row(ui, "q · p", quaternion(sw.qp, p));
                row(ui, "q*", quaternion(sw.q_conjugate, p));
                row(ui, "q · p · q*", quaternion(sw.qpq, p));
                row(ui, "v' (vector part)", tuple(&sw.rotated.to_array(), p));
                row(ui, "R(q) · v", tuple(&sw.by_matrix.to_array(), p));
            });
            widgets::tag(
                ui,
                &format!(
                    "q·v·q* and R(q)·v agree to {}",
                    num(sw.difference(), p.with(15))
                ),
                pal.ok,
            );
        }
    }
    let correct = |ui: &mut Ui| {
        ui.vertical(|ui| {
            ui.label(
                RichText::new("R(q), column vectors (correct)")
                    .strong()
                    .color(pal.ok),
            );
            grid(
                ui,
                "R(q), column vectors (correct)",
                &m3(q.to_mat3()),
                p,
                &[],
            );
        });
    };
    let printed = |ui: &mut Ui| {
        ui.vertical(|ui| {
            ui.label(
                RichText::new("R(q) as the slide prints it")
                    .strong()
                    .color(pal.warn),
            );
            grid(
                ui,
                "R(q) as the slide prints it",
                &m3(q.to_mat3_as_printed()),
                p,
                &[],
            );
            ui.add(
                egui::Label::new(format!(
                    "as printed · v = {}",
                    tuple(&q.rotate_as_printed(v).to_array(), p)
                ))
                .wrap(),
            );
        });
    };
    // Side by side only where both fit: a wrapping row does not wrap blocks, it overflows.
    if ui.available_width() >= 500.0 {
        ui.horizontal_top(|ui| {
            correct(ui);
            ui.add_space(16.0);
            printed(ui);
        });
    } else {
        correct(ui);
        printed(ui);
    }
}
