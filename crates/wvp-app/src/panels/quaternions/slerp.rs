//! Slerp versus the component-wise lerp of two rotation matrices, side by side and animated:
//! the slerped frame stays a rotation (a cube of unit axes), the lerped one shrinks and shears
//! (its box flattens, its volume is the determinant).

use egui::{Id, RichText, Ui};
use wvp_core::glam::DVec3;
use wvp_core::views::arcs::{Blend, Interpolation};
use wvp_core::views::{Body, Figure, Role};
use wvp_core::{EulerAngles, Quaternion};

use crate::format::{Digits, num, quaternion};
use crate::theme;
use crate::views3d::{self, Gpu, OrbitView, Scene3d};
use crate::widgets;

/// Where both views look from at first (and after "Reset view").
pub const DEFAULT_VIEW: OrbitView = OrbitView::from(30.0, 25.0);
/// The frames' axes are this long; the boxes reach half of it from the centre to a face.
const LENGTH: f64 = 1.0;
/// Steps of the axis tips' paths.
const SEGMENTS: usize = 48;
/// How far t moves in a second while playing (there and back in 5 s).
const SPEED: f64 = 0.4;

/// What the animation remembers between frames (not part of the link).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Transient {
    /// Whether t is moving.
    pub playing: bool,
    /// Whether t is moving back towards 0.
    pub backwards: bool,
}

/// The accessible names of the two views.
pub const VIEW_NAMES: [&str; 2] = ["Slerp view", "Matrix lerp view"];

/// The interpolation between two orientations given as course Euler angles in degrees.
///
/// # Errors
/// The core's error for non-finite angles.
pub fn interpolation(
    from_deg: [f64; 3],
    to_deg: [f64; 3],
) -> Result<Interpolation, wvp_core::views::ViewError> {
    let q = |d: [f64; 3]| -> Result<Quaternion, wvp_core::MathError> {
        let e = EulerAngles::from_degrees(d[0], d[1], d[2]).check_finite()?;
        Ok(e.to_quaternion())
    };
    Interpolation::new(q(from_deg)?, q(to_deg)?)
}

/// Moves t while playing, back and forth between 0 and 1.
fn animate(ui: &Ui, t: &mut f64, state: &mut Transient) {
    if !state.playing {
        return;
    }
    let dt = f64::from(ui.input(|i| i.stable_dt)).clamp(0.0, 0.1);
    let step = SPEED * dt * if state.backwards { -1.0 } else { 1.0 };
    let next = if t.is_finite() { *t + step } else { 0.0 };
    if next >= 1.0 {
        *t = 1.0;
        state.backwards = true;
    } else if next <= 0.0 {
        *t = 0.0;
        state.backwards = false;
    } else {
        *t = next;
    }
    ui.ctx().request_repaint();
}

/// The primitives and labels of `figure` that belong to one side: the end frames, and the
/// chosen interpolation's frame, box and paths.
fn side(figure: &Figure, body: Body) -> Figure {
    let keep = |role: Role| match role {
        Role::BodyAxis(b, _) => matches!(b, Body::From | Body::To) || b == body,
        Role::AxisPath(b, _) | Role::BodyEdge(b) => b == body,
        _ => false,
    };
    Figure {
        primitives: figure
            .primitives
            .iter()
            .filter(|p| keep(p.role))
            .cloned()
            .collect(),
        labels: figure
            .labels
            .iter()
            .filter(|l| keep(l.role))
            .cloned()
            .collect(),
    }
}

/// The inputs (start and end orientations), t with play/pause, the two views and their numbers.
#[allow(clippy::too_many_arguments)] // one section of the panel
pub fn ui(
    ui: &mut Ui,
    from_deg: &mut [f64; 3],
    to_deg: &mut [f64; 3],
    orbit: &mut OrbitView,
    slerp_t: &mut f64,
    t: &mut Transient,
    mut gpu: Option<&mut Gpu>,
    p: Digits,
    editable: bool,
) {
    let pal = theme::of(ui);
    if editable {
        animate(ui, &mut *slerp_t, t);
    } else {
        t.playing = false;
    }
    ui.add_enabled_ui(editable, |ui| {
        ends(ui, from_deg, to_deg);
        ui.horizontal_wrapped(|ui| {
            let l = ui.label("t");
            let r = ui
                .add(
                    // No steps: a stepped slider rounds the moving t, which reads as an edit.
                    egui::Slider::new(&mut *slerp_t, 0.0..=1.0).show_value(false),
                )
                .labelled_by(l.id);
            if r.changed() {
                t.playing = false;
            }
            ui.label(RichText::new(num(*slerp_t, p.with(3))).monospace());
            let label = if t.playing { "Pause" } else { "Play" };
            if ui
                .button(label)
                .on_hover_text("t runs from 0 to 1 and back")
                .clicked()
            {
                t.playing = !t.playing;
            }
        });
    });
    let interp = match interpolation(*from_deg, *to_deg) {
        Ok(i) => i,
        Err(e) => {
            t.playing = false;
            widgets::error(ui, &e.to_string());
            return;
        }
    };
    let tt = *slerp_t;
    let (blend, mut figure) = match (interp.at(tt), interp.figure(tt, LENGTH, SEGMENTS)) {
        (Ok(b), Ok(f)) => (b, f),
        (Err(e), _) | (_, Err(e)) => {
            widgets::error(ui, &e.to_string());
            return;
        }
    };
    figure.primitives.extend(blend.boxes(LENGTH / 2.0));
    let avail = ui.available_width();
    let gap = ui.spacing().item_spacing.x * 2.0;
    let beside = avail >= 2.0 * 300.0 + gap;
    let width = if beside { (avail - gap) / 2.0 } else { avail }.clamp(160.0, 620.0);
    let size = egui::vec2(width, (width * 0.75).clamp(200.0, 460.0));
    let aspect = f64::from(size.x / size.y);
    // Every frame and path stays within the sphere of the axes' length.
    let cam = orbit.camera_around(DVec3::ZERO, LENGTH, aspect);
    let clip = match cam.clip_from_world(aspect) {
        Ok(m) => m,
        Err(e) => {
            widgets::error(ui, &format!("The views' camera is degenerate: {e}"));
            return;
        }
    };
    let mut one = |ui: &mut Ui, k: usize| {
        ui.vertical(|ui| {
            ui.set_width(width);
            let body = [Body::Slerp, Body::MatrixLerp][k];
            let title = [
                "Slerp: R(q(t)), always a rotation",
                "Matrix lerp: (1 − t) · R₀ + t · R₁",
            ][k];
            widgets::strong_heading(ui, 3, title);
            let shown = views3d::show(
                ui,
                gpu.as_deref_mut(),
                Id::unique(("slerp view", k)),
                size,
                &Scene3d {
                    figure: &side(&figure, body),
                    clip_from_world: clip,
                },
                editable.then_some((&mut *orbit, DEFAULT_VIEW)),
            );
            shown
                .response
                .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, VIEW_NAMES[k]));
            crate::a11y::image(ui, &shown.response, VIEW_NAMES[k], || {
                let words = wvp_core::views::describe::words(p.decimal);
                if k == 0 {
                    wvp_core::views::describe::slerp(&blend, &words)
                } else {
                    wvp_core::views::describe::matrix_lerp(&blend, &words)
                }
            });
            if k == 0 {
                slerp_numbers(ui, &blend, p);
            } else {
                lerp_numbers(ui, &blend, p);
            }
        });
    };
    if beside {
        ui.horizontal_top(|ui| {
            one(ui, 0);
            one(ui, 1);
        });
    } else {
        one(ui, 0);
        one(ui, 1);
    }
    ui.add_enabled_ui(editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            views3d::reset_button(
                ui,
                true,
                &mut *orbit,
                DEFAULT_VIEW,
                "Or press 0 with a view focused; drag or arrow keys turn both, Ctrl + wheel, pinch \
                 or +/− zoom",
            );
            widgets::tag(ui, "faint: the frames at t = 0 and t = 1", pal.weak);
            widgets::tag(ui, "slerp's box", pal.ok);
            widgets::tag(ui, "the lerp's box", pal.warn);
        });
    });
    widgets::caption(
        ui,
        "Each box is spanned by its frame's three axes, so its volume is the determinant: a \
         rotation keeps the unit cube, the lerped matrix flattens it",
    );
}

/// The start and end orientations as a small table of Euler angles: a row per end, a column
/// per angle; each input is named by its row and column ("Start q₀ yaw").
fn ends(ui: &mut Ui, from_deg: &mut [f64; 3], to_deg: &mut [f64; 3]) {
    let width = ((ui.available_width() - 110.0) / 3.0).clamp(44.0, widgets::INPUT_WIDTH);
    let mut refused = None;
    egui::Grid::new("slerp_ends")
        .spacing([6.0, 4.0])
        .show(ui, |ui| {
            ui.label("");
            let columns =
                ["yaw", "pitch", "roll"].map(|name| ui.label(RichText::new(name).weak()).id);
            ui.end_row();
            for (name, angles) in [("Start q₀", from_deg), ("End q₁", to_deg)] {
                let row = ui.label(name).id;
                for (value, column) in angles.iter_mut().zip(columns) {
                    let (input, m) = widgets::add_input(ui, value, (1.0, "°"), width, row);
                    input.labelled_by(column);
                    if refused.is_none() {
                        refused = m.map(|m| format!("{name}: {m}"));
                    }
                }
                ui.end_row();
            }
        });
    if let Some(m) = refused {
        widgets::error(ui, &m);
    }
}

fn slerp_numbers(ui: &mut Ui, b: &Blend, p: Digits) {
    let pal = theme::of(ui);
    ui.add(
        egui::Label::new(RichText::new(format!("q(t) = {}", quaternion(b.slerp, p))).monospace())
            .wrap(),
    );
    ui.add(
        egui::Label::new(
            RichText::new(format!(
                "|q(t)| = {}, det R = {}",
                num(b.slerp.norm(), p),
                num(b.slerp_matrix.determinant(), p)
            ))
            .color(pal.ok),
        )
        .wrap(),
    );
}

fn lerp_numbers(ui: &mut Ui, b: &Blend, p: Digits) {
    let pal = theme::of(ui);
    let [x, y, z] = b.lerp_axis_lengths;
    let colour = if (b.lerp_determinant - 1.0).abs() < 0.5 * 10f64.powi(-(p.decimals as i32)) {
        pal.ok
    } else {
        pal.warn
    };
    ui.add(
        egui::Label::new(
            RichText::new(format!("det = {}", num(b.lerp_determinant, p)))
                .strong()
                .color(colour),
        )
        .wrap(),
    );
    ui.add(
        egui::Label::new(format!(
            "axis lengths {}",
            [x, y, z].map(|v| num(v, p)).join(p.list_separator())
        ))
        .wrap(),
    );
    ui.add(
        egui::Label::new(format!(
            "largest |cos| between two axes {} (0 when perpendicular)",
            num(b.lerp_skew, p)
        ))
        .wrap(),
    );
}
