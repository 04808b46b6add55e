//! World versus local space, in motion: two copies of the ship from the same start (the Euler
//! angles shown above), one stepped by Δq in world space (q ← Δq · q) and one in local space
//! (q ← q · Δq), each with its own axes and the axis it turns about, and the world's axes.

use std::time::Duration;

use egui::{Id, RichText, Ui};
use wvp_core::glam::DVec3;
use wvp_core::incremental::Space;
use wvp_core::views::motion::{MotionPair, MotionState};
use wvp_core::views::world_axes;
use wvp_core::{EulerAngles, Quaternion};

use super::state::State;
use crate::format::{Digits, num, quaternion, tuple};
use crate::theme;
use crate::views3d::{self, Gpu, OrbitView, Scene3d, Ship};
use crate::widgets::{self, number};

/// Where the view looks from at first (and after "Reset view").
pub const DEFAULT_VIEW: OrbitView = OrbitView::from(10.0, 20.0);
/// The copies' distance apart and size, world units.
const SEPARATION: f64 = 3.2;
const SIZE: f64 = 1.0;
/// How far from its centre a copy can reach whichever way it turns: its axis arrow, 1.4 sizes,
/// and room for the arrow's label.
const REACH: f64 = 1.6 * SIZE;
/// The world's axes, between the copies.
const WORLD_AXES: f64 = 0.8 * SIZE;
/// Steps per second while playing.
const STEPS_PER_SECOND: f64 = 10.0;

/// What the view remembers between frames (not part of the link).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Transient {
    /// Whether the steps are playing.
    pub playing: bool,
    /// The input time of the last frame while playing, seconds.
    pub last_time: Option<f64>,
    /// Time played since the last step, seconds.
    pub clock: f64,
}

/// The accessible name of the view.
pub const VIEW_NAME: &str = "World and local steps";

/// Δq's axis for the choice x (0), y (1) or z (2).
fn axis(choice: usize) -> DVec3 {
    [DVec3::X, DVec3::Y, DVec3::Z][choice.min(2)]
}

/// Both copies as the state has them, starting from `start`.
fn pair(s: &State, start: Quaternion) -> Result<MotionPair, wvp_core::views::ViewError> {
    let mut pair = MotionPair::new(start, axis(s.delta_axis), s.delta_deg.to_radians())?;
    pair.world = s.world;
    pair.local = s.local;
    pair.steps = s.steps;
    Ok(pair)
}

fn store(s: &mut State, pair: &MotionPair) {
    s.world = pair.world;
    s.local = pair.local;
    s.steps = pair.steps;
}

/// Steps `pair` as often as the time played since the last frame asks; schedules the next
/// frame for the next step, so nothing repaints in between.
fn play(ui: &Ui, t: &mut Transient, pair: &mut MotionPair) -> Result<bool, String> {
    let now = ui.input(|i| i.time);
    let period = 1.0 / STEPS_PER_SECOND;
    // A long pause (a hidden tab) does not burst into many steps at once.
    let dt = t.last_time.map_or(0.0, |last| (now - last).clamp(0.0, 0.5));
    t.last_time = Some(now);
    t.clock += dt;
    let mut stepped = false;
    // A step due within a microsecond is due now: the remainder of 0.3 − 3 · 0.1 is not zero
    // in floating point, and waiting for it would be a frame of its own.
    while t.clock >= period - 1e-6 {
        pair.step().map_err(|e| e.to_string())?;
        t.clock -= period;
        stepped = true;
    }
    ui.ctx()
        .request_repaint_after(Duration::from_secs_f64((period - t.clock).max(0.0)));
    Ok(stepped)
}

/// The section: Δq, the buttons, the view and each copy's q and Euler angles.
#[allow(clippy::too_many_arguments)] // one section of the panel; the Cx of the tab holds them
pub fn ui(
    ui: &mut Ui,
    s: &mut State,
    start: EulerAngles,
    orbit: &mut OrbitView,
    t: &mut Transient,
    gpu: Option<&mut Gpu>,
    ship: Option<Ship<'_>>,
    p: Digits,
    editable: bool,
) {
    let pal = theme::of(ui);
    let q0 = start.to_quaternion();
    ui.add_enabled_ui(editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label("Δq axis");
            ui.radio_value(&mut s.delta_axis, 0, "x");
            ui.radio_value(&mut s.delta_axis, 1, "y");
            ui.radio_value(&mut s.delta_axis, 2, "z");
            number(ui, "Δ angle", &mut s.delta_deg, 0.5, "°");
        });
    });
    let mut pair = match pair(s, q0) {
        Ok(pair) => pair,
        Err(err) => {
            t.playing = false;
            widgets::error(ui, &format!("Δq cannot be built: {err}"));
            return;
        }
    };
    ui.label(RichText::new(format!("Δq = {}", quaternion(pair.delta, 4))).monospace());
    ui.add_enabled_ui(editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Step").clicked() {
                match pair.step() {
                    Ok(()) => s.problem = None,
                    Err(err) => s.problem = Some(err.to_string()),
                }
            }
            let label = if t.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                t.playing = !t.playing;
                t.last_time = None;
                t.clock = 0.0;
            }
            if ui.button("Start again from the angles above").clicked() {
                pair.reset();
                s.problem = None;
            }
        });
    });
    if t.playing && editable {
        if let Err(err) = play(ui, t, &mut pair) {
            s.problem = Some(err);
            t.playing = false;
        }
    } else {
        t.playing = false;
    }
    store(s, &pair);

    let mut figure = match ship {
        Some(ship) => pair.figure(ship.vertices, ship.edges, SEPARATION, SIZE),
        None => pair.figure(&[], &[], SEPARATION, SIZE),
    };
    figure.extend(world_axes(DVec3::ZERO, WORLD_AXES));
    let width = ui.available_width().clamp(160.0, 1000.0);
    let size = egui::vec2(width, (width * 0.5).clamp(220.0, 460.0));
    let aspect = f64::from(size.x / size.y);
    // The spheres each copy stays in whatever its orientation, and the world's axes between
    // them: the camera holds still while they turn.
    let [left, right] = MotionPair::centres(SEPARATION);
    let framed = [(left, REACH), (right, REACH), (DVec3::ZERO, WORLD_AXES)];
    let cam = orbit.camera_around_spheres(&framed, aspect);
    match cam.clip_from_world(aspect) {
        Ok(clip) => {
            let shown = views3d::show(
                ui,
                gpu,
                Id::unique("motion view"),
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
                let words = wvp_core::views::describe::words(p.decimal);
                wvp_core::views::describe::motion(&pair, &words)
            });
        }
        Err(err) => widgets::error(ui, &format!("The view's camera is degenerate: {err}")),
    }
    ui.add_enabled_ui(editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            views3d::reset_button(ui, true, &mut *orbit, DEFAULT_VIEW, views3d::RESET_HINT);
            widgets::tag(ui, "world space, left", pal.ok);
            widgets::tag(ui, "local space, right", pal.warn);
            widgets::tag(ui, "arrows: the axis each turns about", pal.text);
        });
    });
    ui.label(format!(
        "{} step{} of Δq",
        pair.steps,
        if pair.steps == 1 { "" } else { "s" }
    ));
    let states = pair.states();
    let avail = ui.available_width();
    let beside = avail >= 2.0 * 380.0;
    let block_width = if beside { avail / 2.0 - 8.0 } else { avail };
    let blocks = |ui: &mut Ui| {
        for st in &states {
            ui.vertical(|ui| {
                ui.set_width(block_width);
                state_block(ui, st, p);
            });
        }
    };
    if beside {
        ui.horizontal_top(|ui| blocks(ui));
    } else {
        blocks(ui);
    }
    if let Some(pr) = &s.problem {
        widgets::error(ui, pr);
    }
}

fn state_block(ui: &mut Ui, st: &MotionState, p: Digits) {
    let pal = theme::of(ui);
    let (title, colour) = match st.space {
        Space::World => ("World space: q ← Δq · q", pal.ok),
        Space::Local => ("Local space: q ← q · Δq", pal.warn),
    };
    ui.label(RichText::new(title).strong().color(colour));
    ui.add(
        egui::Label::new(RichText::new(format!("q = {}", quaternion(st.q, p.more(2)))).monospace())
            .wrap(),
    );
    match &st.euler {
        Ok(x) => {
            let [y, pi, r] = x.primary().to_degrees();
            ui.add(
                egui::Label::new(format!(
                    "yaw {}°, pitch {}°, roll {}°",
                    num(y, p),
                    num(pi, p),
                    num(r, p)
                ))
                .wrap(),
            );
        }
        Err(err) => widgets::error(ui, &err.to_string()),
    }
    widgets::caption(
        ui,
        &format!(
            "turns about {} (world coordinates)",
            tuple(&st.rotation_axis.to_array(), p)
        ),
    );
}
