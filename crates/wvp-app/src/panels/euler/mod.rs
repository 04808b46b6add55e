//! "Euler angles": the course's Ry·Rx·Rz as gimbal rings beside GLM's order, its quaternion,
//! GLM's constructor, extraction with both solutions and gimbal lock, and world- versus
//! local-space increments on two copies of the ship.

use egui::{RichText, Ui};
use wvp_core::euler::{EulerExtraction, ZyxExtraction, extract_course_order, extract_slide_zyx};
use wvp_core::glam::DVec3;
use wvp_core::notes::Topic;
use wvp_core::views::{EulerOrder, describe};
use wvp_core::{EulerAngles, glm};

pub mod gimbal;
pub mod motion;
pub mod state;

pub use state::State;

use crate::computed::Computed;
use crate::format::{Digits, num, quaternion};
use crate::panels::context::PanelCx;
use crate::theme;
use crate::views3d::{OrbitView, Ship};
use crate::widgets::{self, grid, number};

/// The tab's 3D views' state, lent from the app state (it is part of the link).
pub struct Views<'a> {
    /// The gimbal rings (both ring sets look from here, so they compare directly).
    pub gimbal: &'a mut OrbitView,
    /// Whether GLM's ring set is shown beside the course's.
    pub glm_rings: &'a mut bool,
    /// The two copies stepped in world and in local space.
    pub motion: &'a mut OrbitView,
}

/// What the tab remembers between frames (not part of the link).
#[derive(Debug, Clone, Default)]
pub struct Transient {
    /// An angle on its way to a gimbal lock, and the ring being dragged.
    pub gimbal: gimbal::Transient,
    /// Whether the world and local steps are playing.
    pub motion: motion::Transient,
}

/// What the panel reads and edits.
pub struct Cx<'a> {
    /// Display settings, notes, editability and the GPU.
    pub panel: PanelCx<'a>,
    /// The panel's inputs.
    pub state: &'a mut State,
    /// The 3D views' state (orbits, ring sets).
    pub views: Views<'a>,
    /// What the tab remembers between frames.
    pub ui_state: &'a mut Transient,
    /// The scene's trace: the ship the views hold is its model.
    pub computed: &'a Computed,
}

fn degs(a: EulerAngles, p: Digits) -> String {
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
pub fn ui(ui: &mut Ui, cx: &mut Cx<'_>) {
    let p = cx.panel.display.digits().at_least(2);
    let editable = cx.panel.editable;
    let vertices: Vec<DVec3> = cx.computed.vertices.iter().map(|v| v.object).collect();
    let ship = cx.computed.trace.as_ref().ok().map(|t| Ship {
        vertices: &vertices,
        edges: &t.edges,
    });
    let s = &mut *cx.state;
    let t = &mut cx.ui_state.gimbal;
    crate::a11y::tab_panel(ui, None);
    gimbal::animate(ui, &mut s.angles_deg, t);
    crate::page::scroll_vertical(ui, "euler", |ui| {
        widgets::heading_at(ui, 1, "Euler angles: R = Ry(yaw) · Rx(pitch) · Rz(roll)");
        let [y, x, z] = &mut s.angles_deg;
        ui.add_enabled_ui(editable, |ui| {
            ui.horizontal_wrapped(|ui| {
                let typed = number(ui, "Yaw", y, 1.0, "°").changed()
                    | number(ui, "Pitch", x, 1.0, "°").changed()
                    | number(ui, "Roll", z, 1.0, "°").changed();
                if typed {
                    t.target = None;
                }
                gimbal::lock_button(ui, "Animate pitch to 90°", 1, t);
                if *cx.views.glm_rings {
                    gimbal::lock_button(ui, "Animate yaw to 90° (GLM's lock)", 0, t);
                }
            });
        });
        let e = EulerAngles::from_degrees(s.angles_deg[0], s.angles_deg[1], s.angles_deg[2]);
        if let Err(err) = e.check_finite() {
            widgets::error(ui, &err.to_string());
            return;
        }
        widgets::caption(
            ui,
            "Each ring turns about an axis of the ring around it and carries the rings inside. \
             Drag a ring to turn it; drag beside the rings to turn the view",
        );
        crate::page::section(ui, "rings", |ui| {
            gimbal::ui(
                ui,
                &mut s.angles_deg,
                &mut *cx.views.gimbal,
                &mut *cx.views.glm_rings,
                t,
                cx.panel.gpu.as_deref_mut(),
                ship,
                p,
                editable,
            );
        });
        // A ring drag or the lock animation may have moved the angles this frame.
        let e = EulerAngles::from_degrees(s.angles_deg[0], s.angles_deg[1], s.angles_deg[2]);
        // An edited angle, with the rings' state in words, for a screen reader.
        crate::a11y::announce_edit(ui, || {
            let words = describe::words(crate::number_input::decimal(ui.ctx()));
            match gimbal::rings(EulerOrder::Course, e) {
                Ok(g) => describe::gimbal(&g, &words),
                Err(err) => err.to_string(),
            }
        });
        ui.separator();
        crate::page::section(ui, "numbers", |ui| numbers(ui, e, p, cx.panel.notes));

        ui.separator();
        // A change of the input, bit for bit (not a numerical comparison).
        if s.started_from.map(f64::to_bits) != s.angles_deg.map(f64::to_bits) {
            // New angles above: both copies start again from them.
            s.started_from = s.angles_deg;
            s.world = e.to_quaternion();
            s.local = s.world;
            s.steps = 0;
            s.problem = None;
        }
        // Off screen, playing waits (nothing asks for frames for it).
        crate::page::section(ui, "motion", |ui| {
            widgets::heading(ui, "World space q' = Δq · q, local space q' = q · Δq");
            ui.add(
                egui::Label::new(
                    "Two copies of the ship start from the angles above; each step turns the \
                     world-space copy by Δq about a fixed world axis and the local-space copy \
                     about its own axis",
                )
                .wrap(),
            );
            motion::ui(
                ui,
                s,
                e,
                &mut *cx.views.motion,
                &mut cx.ui_state.motion,
                cx.panel.gpu.as_deref_mut(),
                ship,
                p,
                editable,
            );
        });
    });
}

/// R, q and GLM's quaternion; the angles back from the matrix.
fn numbers(ui: &mut Ui, e: EulerAngles, p: Digits, notes: &crate::notes::Notes) {
    let q = e.to_quaternion();
    let pal = theme::of(ui);
    let printed = e.to_quaternion_as_printed();
    let g = glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll);
    let rows = [
        ("q = qy · qx · qz", quaternion(q, p.more(2)), Some(pal.ok)),
        (
            "slide's expanded formula",
            format!(
                "{} (norm {})",
                quaternion(printed, p.more(2)),
                num(printed.norm(), p.more(2))
            ),
            Some(pal.warn),
        ),
        (
            "glm::quat(vec3(pitch, yaw, roll))",
            format!("{} = qz · qy · qx", quaternion(g, p.more(2))),
            None,
        ),
    ];
    let value = |text: &str, colour: Option<egui::Color32>| {
        let t = RichText::new(text).monospace();
        egui::Label::new(match colour {
            Some(c) => t.color(c),
            None => t,
        })
    };
    // The grid of names and values needs about 640 points, R beside it 180 more; narrower, R
    // goes above it, and on a phone each value goes under its name.
    let avail = ui.available_width();
    let r = |ui: &mut Ui| {
        ui.vertical(|ui| {
            ui.label(RichText::new("R").strong());
            grid(ui, "R", &m3(e.to_mat3()), p, &[]);
        });
    };
    let table = |ui: &mut Ui| {
        egui::Grid::new("euler_q").striped(true).show(ui, |ui| {
            for (name, text, colour) in &rows {
                ui.label(*name);
                // A grid squeezes a wrapping label to a column of letters.
                ui.add(value(text, *colour).extend());
                ui.end_row();
            }
        });
    };
    if avail >= 820.0 {
        ui.horizontal_top(|ui| {
            r(ui);
            ui.add_space(16.0);
            table(ui);
        });
    } else if avail >= 640.0 {
        r(ui);
        table(ui);
    } else {
        r(ui);
        for (name, text, colour) in &rows {
            ui.label(*name);
            ui.add(value(text, *colour).wrap());
        }
    }
    for topic in [Topic::Euler, Topic::Glm] {
        widgets::notes_about(ui, notes, topic);
    }

    ui.separator();
    widgets::heading(ui, "Angles back from the matrix");
    for line in extraction_lines(e, p) {
        match line {
            Extracted::Line(text) => {
                ui.label(text);
            }
            Extracted::Lock(text) => {
                let r = ui.colored_label(theme::of(ui).warn, text);
                crate::a11y::live(ui, &r, egui::accesskit::Live::Polite);
            }
            Extracted::Error(text) => widgets::error(ui, &text),
        }
    }
}

/// One line of "Angles back from the matrix", as the panel and the text view show it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Extracted {
    /// A result.
    Line(String),
    /// The gimbal-lock result of the course order (a warning and a live region on the panel).
    Lock(String),
    /// An extraction the core refused, in its words.
    Error(String),
}

/// The angles the core extracts back from `e`'s matrix: the course order's two solutions (or its
/// lock), then the slide's ZYX algorithm, with `p` decimals.
#[must_use]
pub fn extraction_lines(e: EulerAngles, p: Digits) -> Vec<Extracted> {
    let mut lines = Vec::with_capacity(3);
    match extract_course_order(e.to_mat3()) {
        Ok(EulerExtraction::Regular { first, second }) => {
            lines.push(Extracted::Line(format!(
                "Course order, solution 1: {}",
                degs(first, p)
            )));
            lines.push(Extracted::Line(format!(
                "Course order, solution 2: {}",
                degs(second, p)
            )));
        }
        Ok(EulerExtraction::GimbalLock { angles, combined }) => {
            lines.push(Extracted::Lock(format!(
                "Gimbal lock: pitch = ±90°, only yaw {} roll = {}° is determined. With roll set \
                 to 0: {}",
                if angles.pitch > 0.0 { "−" } else { "+" },
                num(combined.to_degrees(), p),
                degs(angles, p)
            )));
        }
        Err(err) => lines.push(Extracted::Error(err.to_string())),
    }
    match extract_slide_zyx(e.to_mat3()) {
        Ok(r) => {
            let (a, lock) = match r {
                ZyxExtraction::Regular { first, .. } => (first, false),
                ZyxExtraction::GimbalLock { angles } => (angles, true),
            };
            lines.push(Extracted::Line(format!(
                "Slide's algorithm (for Rz(φ)·Ry(θ)·Rx(ψ)){}: ψ = {}°, θ = {}°, φ = {}°",
                if lock { ", lock branch" } else { "" },
                num(a.psi.to_degrees(), p),
                num(a.theta.to_degrees(), p),
                num(a.phi.to_degrees(), p)
            )));
        }
        Err(err) => lines.push(Extracted::Error(err.to_string())),
    }
    lines
}
