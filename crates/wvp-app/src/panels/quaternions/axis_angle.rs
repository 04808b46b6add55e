//! The axis-angle picture of a rotation: the axis n as an arrow, the vector v, its image
//! q · v · q* and the arc v's tip sweeps on the way, with the world's axes to read them against.

use egui::{Id, Ui};
use wvp_core::Quaternion;
use wvp_core::glam::DVec3;
use wvp_core::views::arcs::axis_angle;
use wvp_core::views::world_axes;

use crate::theme;
use crate::views3d::{self, Gpu, OrbitView, Scene3d};
use crate::widgets;

/// Where the view looks from at first (and after "Reset view").
pub const DEFAULT_VIEW: OrbitView = OrbitView::from(35.0, 25.0);
/// The accessible name of the view.
pub const VIEW_NAME: &str = "Axis-angle picture of q · v · q*";
/// Points on the arc.
const SEGMENTS: usize = 64;

/// The view of `q` turning `v`, `width` points wide at most; its caption's angle written with
/// the separator of `digits`.
#[expect(clippy::too_many_arguments, reason = "the view's inputs, each its own")]
pub fn ui(
    ui: &mut Ui,
    q: Quaternion,
    v: DVec3,
    orbit: &mut OrbitView,
    gpu: Option<&mut Gpu>,
    width: f32,
    editable: bool,
    digits: crate::format::Digits,
) {
    let pal = theme::of(ui);
    let picture = match axis_angle(q, v, SEGMENTS) {
        Ok(p) => p,
        Err(e) => {
            widgets::error(ui, &format!("The picture cannot be drawn: {e}"));
            return;
        }
    };
    // Long enough to stand out beyond v and its image.
    let reach = v.length().max(1.0);
    let mut figure = picture.figure(1.3 * reach);
    // Shorter than v's reach, so that the x label and v's do not overlap at (1, 0, 0).
    figure.extend(world_axes(DVec3::ZERO, 0.6 * reach));
    let width = width.clamp(160.0, 620.0);
    let size = egui::vec2(width, (width * 0.7).clamp(200.0, 440.0));
    let aspect = f64::from(size.x / size.y);
    let points: Vec<DVec3> = figure
        .primitives
        .iter()
        .flat_map(|p| p.points.iter().copied())
        .collect();
    let cam = orbit.camera(&points, aspect);
    match cam.clip_from_world(aspect) {
        Ok(clip) => {
            let shown = views3d::show(
                ui,
                gpu,
                Id::unique("axis-angle view"),
                size,
                &Scene3d {
                    figure: &figure,
                    clip_from_world: clip,
                },
                editable.then_some((&mut *orbit, DEFAULT_VIEW)),
            );
            shown
                .response
                .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, VIEW_NAME));
            crate::a11y::image(ui, &shown.response, VIEW_NAME, || {
                let words = wvp_core::views::describe::words(digits.decimal);
                wvp_core::views::describe::axis_angle(&picture, &words)
            });
        }
        Err(e) => widgets::error(ui, &format!("The view's camera is degenerate: {e}")),
    }
    ui.add_enabled_ui(editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            views3d::reset_button(ui, true, &mut *orbit, DEFAULT_VIEW, views3d::RESET_HINT);
            widgets::tag(ui, "axis n", pal.note);
            widgets::tag(ui, "v", pal.text);
            widgets::tag(ui, "q·v·q* and the arc to it", pal.vertex);
        });
    });
    let angle = crate::format::num(picture.angle.to_degrees(), digits.with(1));
    widgets::caption(
        ui,
        &format!(
            "v turns by θ = {angle}° about n, on the circle around n through v; the part of v \
             along n stays"
        ),
    );
}
