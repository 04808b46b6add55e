//! The observer view: the world, the ship, the camera and its view volume seen from outside,
//! orbitable; and the pipeline as a journey through the spaces object → world → view → clip →
//! NDC, with the scene carried continuously from one to the next.

use egui::{RichText, Ui};
use wvp_core::pipeline::{StageKey, Trace, VertexTrace};
use wvp_core::views::morph::{Journey, PipelineSpace};
use wvp_core::views::observer::observer;
use wvp_core::views::orbit::OrbitCamera;
use wvp_core::views::{Figure, Role, describe, screen};

use crate::theme;
use crate::views3d::{self, Gpu, OrbitView, Scene3d};
use crate::widgets;

/// The spaces of the journey, in order.
pub const SPACES: [PipelineSpace; 5] = [
    PipelineSpace::Object,
    PipelineSpace::World,
    PipelineSpace::View,
    PipelineSpace::Clip,
    PipelineSpace::Ndc,
];

/// The view's accessible name (its description follows the scene).
pub const VIEW_NAME: &str = "Observer view";

/// How fast the journey moves to a chosen stop, in stops per second.
const SPEED: f64 = 1.6;

/// What a student sees in each space, in words.
fn description(space: PipelineSpace) -> &'static str {
    match space {
        PipelineSpace::Object => {
            "Object space: the ship as modelled, at the origin, nose along −z; the world is drawn \
             through M_W⁻¹"
        }
        PipelineSpace::World => {
            "World space: M_W has placed and turned the ship; the camera and its view volume are \
             where the view matrix says"
        }
        PipelineSpace::View => {
            "View space: M_V has moved everything so the camera sits at the origin looking down −z"
        }
        PipelineSpace::Clip => {
            "Clip space (x, y, z of M_P · p_V, w left out): the view volume is no longer a \
             pyramid; a point is inside when −w ≤ x, y ≤ w and the depth test holds"
        }
        PipelineSpace::Ndc => {
            "Normalized coordinates: after the divide by w the view volume is the cube of the \
             depth convention; vertices behind the camera (w ≤ 0) stay where they were, in red"
        }
    }
}

/// The key of the stage table's row for a stop, and back.
#[must_use]
pub fn space_of_stage(key: StageKey) -> Option<PipelineSpace> {
    Some(match key {
        StageKey::Object | StageKey::Local => PipelineSpace::Object,
        StageKey::World => PipelineSpace::World,
        StageKey::View => PipelineSpace::View,
        StageKey::Clip => PipelineSpace::Clip,
        StageKey::Ndc | StageKey::Pixel | StageKey::PixelYUp => PipelineSpace::Ndc,
    })
}

/// Moves the journey towards `target`, if one is set; asks for the next frame until there.
pub fn animate(ui: &Ui, stop: &mut f64, target: &mut Option<f64>) {
    let Some(to) = *target else { return };
    let dt = f64::from(ui.input(|i| i.stable_dt)).clamp(0.0, 0.1);
    let step = SPEED * dt;
    if (to - *stop).abs() <= step {
        *stop = to;
        *target = None;
    } else {
        *stop += step.copysign(to - *stop);
        ui.ctx().request_repaint();
    }
}

fn flags_text(v: &VertexTrace) -> String {
    if v.behind_camera {
        return format!(
            "{}: behind the camera (w ≤ 0), no normalized coordinates",
            v.name
        );
    }
    let planes: Vec<&str> = v.outside.iter().map(|p| p.name()).collect();
    if planes.is_empty() {
        format!("{}: inside the view volume", v.name)
    } else {
        format!("{}: outside the {} plane(s)", v.name, planes.join(", "))
    }
}

/// The journey control: a button per space and a slider between them.
fn journey_control(ui: &mut Ui, stop: &mut f64, target: &mut Option<f64>, editable: bool) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Space");
        let here = PipelineSpace::nearest(*stop);
        for space in SPACES {
            let on = here == space && (*stop - space.stop()).abs() < 1e-9;
            if ui
                .add_enabled(editable, egui::Button::selectable(on, space.label()))
                .on_hover_text(description(space))
                .clicked()
            {
                *target = Some(space.stop());
            }
        }
    });
    ui.horizontal(|ui| {
        let l = ui.label("Journey");
        let r = ui
            .add_enabled(
                editable,
                // No step_by: a rounded value would count as a change and stop the animation.
                egui::Slider::new(stop, 0.0..=4.0).show_value(false),
            )
            .labelled_by(l.id);
        if r.changed() {
            *target = None;
        }
        let (from, to, t) = PipelineSpace::segment(*stop).unwrap_or((
            PipelineSpace::World,
            PipelineSpace::World,
            0.0,
        ));
        let text = if t < 1e-9 {
            from.label().to_string()
        } else if t > 1.0 - 1e-9 {
            to.label().to_string()
        } else {
            format!("{} → {} {:.0} %", from.label(), to.label(), t * 100.0)
        };
        ui.label(RichText::new(text).monospace());
    });
}

/// The observer's camera for `orbit`, framing the subject of `figure` (the journey's figure at
/// its stop) in a view of `aspect`: the ship and the view volume, not the grid that reaches far
/// out, nor the camera's body, which the divide by w stretches towards infinity in NDC.
#[must_use]
pub fn camera(orbit: &OrbitView, figure: &Figure, aspect: f64) -> OrbitCamera {
    let subject: Vec<_> = figure
        .primitives
        .iter()
        .filter(|p| {
            matches!(
                p.role,
                Role::ShipEdge | Role::Vertex { .. } | Role::FrustumEdges(_)
            )
        })
        .flat_map(|p| p.points.iter().copied())
        .filter(|p| p.is_finite())
        .collect();
    orbit.camera(&subject, aspect)
}

/// The whole observer section.
#[allow(clippy::too_many_arguments)] // one section of the panel; the tab's Cx holds them
pub fn ui(
    ui: &mut Ui,
    t: &Trace,
    vertices: &[VertexTrace],
    orbit: &mut OrbitView,
    stop: &mut f64,
    target: &mut Option<f64>,
    gpu: Option<&mut Gpu>,
    editable: bool,
) {
    animate(ui, stop, target);
    journey_control(ui, stop, target, editable);
    let space = PipelineSpace::nearest(*stop);
    widgets::caption(ui, description(space));
    let scene = match observer(t) {
        Ok(s) => s,
        Err(e) => {
            widgets::error(ui, &format!("The observer view cannot be drawn: {e}"));
            return;
        }
    };
    let figure = match Journey::new(t).figure(&scene.figure, *stop) {
        Ok(f) => f,
        Err(e) => {
            widgets::error(
                ui,
                &format!("This stop of the journey cannot be drawn: {e}"),
            );
            return;
        }
    };
    let width = ui.available_width().max(200.0);
    let height = (width * 0.75).clamp(180.0, 720.0);
    let aspect = f64::from(width / height);
    let cam = camera(orbit, &figure, aspect);
    let clip = match cam.clip_from_world(aspect) {
        Ok(m) => m,
        Err(e) => {
            widgets::error(ui, &format!("The observer's camera is degenerate: {e}"));
            return;
        }
    };
    let shown = views3d::show(
        ui,
        gpu,
        ui.scope_id().with("observer"),
        egui::vec2(width, height),
        &Scene3d {
            figure: &figure,
            clip_from_world: clip,
        },
        editable.then_some((&mut *orbit, OrbitView::default())),
    );
    crate::a11y::image(ui, &shown.response, VIEW_NAME, || {
        let words = describe::words(crate::number_input::decimal(ui.ctx()));
        describe::observer(&scene, vertices, space, &words)
    });
    // Hover a vertex: its flags, with the planes named.
    if let Some(px) = views3d::pointer_px(ui, &shown)
        && let Some(pick) = screen::pick(&figure, clip, shown.size_px, px, 14.0, |p| {
            matches!(p.role, Role::Vertex { .. })
        })
        && let Some(Role::Vertex { vertex, .. }) =
            figure.primitives.get(pick.primitive).map(|p| p.role)
        && let Some(v) = vertices.get(vertex)
    {
        shown.response.clone().on_hover_text(flags_text(v).as_str());
    }
    let p = theme::of(ui);
    ui.horizontal_wrapped(|ui| {
        views3d::reset_button(
            ui,
            editable,
            orbit,
            OrbitView::default(),
            views3d::RESET_HINT,
        );
        widgets::tag(ui, "inside", p.ok);
        widgets::tag(ui, "outside", p.warn);
        widgets::tag(ui, "behind the camera", p.error);
        widgets::tag(ui, "view volume", p.accent);
        for (name, colour) in ["x", "y", "z"].iter().zip(p.axes) {
            widgets::tag(ui, &format!("{name} axis"), colour);
        }
    });
}
