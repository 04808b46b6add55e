//! A view's orbit (direction, zoom and pan relative to its framing) and the input that turns it.

use egui::{Rect, Response, Ui, Vec2};
use serde::{Deserialize, Serialize};
use wvp_core::glam::{DVec2, DVec3};
use wvp_core::views::orbit::{MAX_ZOOM_IN, MAX_ZOOM_OUT, OrbitCamera};

/// The user's orbit around a view's subject: the direction looked from, a zoom and a pan
/// relative to the framing that fits the subject ("Reset view" returns to the defaults). The
/// framing itself follows what the view shows, so the journey through the spaces stays in the
/// picture; zoom and pan are kept in framing distances, so they keep their sense along it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OrbitView {
    /// About the world's y axis, degrees.
    pub yaw_deg: f64,
    /// Up from the ground plane, degrees (kept within ±89°).
    pub pitch_deg: f64,
    /// 1 frames the subject; larger is closer.
    pub zoom: f64,
    /// Where the view looks, shifted from the framed subject's centre along the view's right
    /// and up, in framing distances ([0, 0]: the subject centred). Zooming towards the pointer
    /// sets it; the keys' zoom and the orbit keep it.
    pub pan: [f64; 2],
}

impl Default for OrbitView {
    fn default() -> Self {
        Self::from(35.0, 25.0)
    }
}

impl OrbitView {
    /// The framing, looking from `yaw_deg`, `pitch_deg`.
    #[must_use]
    pub const fn from(yaw_deg: f64, pitch_deg: f64) -> Self {
        Self {
            yaw_deg,
            pitch_deg,
            zoom: 1.0,
            pan: [0.0, 0.0],
        }
    }

    /// The core's camera from this view's direction, not yet framing anything.
    fn base(&self) -> OrbitCamera {
        OrbitCamera {
            yaw: self.yaw_deg.to_radians(),
            pitch: self.pitch_deg.to_radians(),
            ..OrbitCamera::default()
        }
    }

    /// `framing` with this view's zoom and pan.
    fn apply(&self, framing: &OrbitCamera) -> OrbitCamera {
        framing.framed(self.zoom, DVec2::from_array(self.pan))
    }

    /// The core's orbit camera for this view, framing `points` in a viewport of `aspect`.
    #[must_use]
    pub fn camera(&self, points: &[DVec3], aspect: f64) -> OrbitCamera {
        self.apply(&self.base().fitted_to(points.iter().copied(), aspect))
    }

    /// The core's orbit camera for this view, framing the sphere of `radius` about `centre`:
    /// for a subject that turns inside a known sphere (rings, stepped copies, interpolated
    /// frames), so that the camera stays still while the subject moves.
    #[must_use]
    pub fn camera_around(&self, centre: DVec3, radius: f64, aspect: f64) -> OrbitCamera {
        self.apply(&self.base().fitted_sphere(centre, radius, aspect))
    }

    /// The core's orbit camera for this view, framing `spheres` (centre, radius) as seen from
    /// the view's direction: for subjects that turn inside known spheres side by side (two
    /// copies in a wide view), which one sphere around all would frame with room to spare.
    #[must_use]
    pub fn camera_around_spheres(&self, spheres: &[(DVec3, f64)], aspect: f64) -> OrbitCamera {
        self.apply(&self.base().fitted_spheres(spheres, aspect))
    }

    /// Zooms in `factor` times (< 1 zooms out) towards `at`, a point of the view's rect of
    /// `size` (from its top-left corner; both in points), or towards the view's centre
    /// without one: the point of the scene under `at` stays under it
    /// ([`OrbitCamera::zoom_at`]). Worked on a framing of distance 1, which gives the same
    /// relative zoom and pan as the real framing (its limits are proportional).
    pub fn zoom_towards(&mut self, factor: f64, at: Option<Vec2>, size: Vec2) {
        let unit = self.base().framing(DVec3::ZERO, 1.0);
        let mut cam = self.apply(&unit);
        // Larger is closer here; the camera's factor multiplies its distance.
        let factor = 1.0 / factor;
        match at {
            Some(at) => cam.zoom_at(
                factor,
                DVec2::new(f64::from(at.x), f64::from(at.y)),
                DVec2::new(f64::from(size.x), f64::from(size.y)),
            ),
            None => cam.zoom(factor),
        }
        let (zoom, pan) = cam.relative_to(&unit);
        self.zoom = zoom;
        self.pan = pan.to_array();
    }

    /// Applies the pointer, touch and keys to the orbit; returns whether it changed.
    ///
    /// - A mouse drag orbits; one finger on a touch screen does not (it scrolls the page), two
    ///   fingers orbit (their mean movement) and pinch to zoom.
    /// - The wheel zooms only a focused view; unfocused, Ctrl + wheel (egui's zoom gesture, as
    ///   a trackpad pinch) zooms and a plain wheel is left to the page (the caller shows
    ///   [`super::ZOOM_HINT`]). The wheel and the pinch zoom towards the pointer (the
    ///   fingers' centre): what is under it stays under it.
    /// - With the focus: arrows orbit, + (or =) and − zoom towards the view's centre, 0 or
    ///   Home reset. The arrow keys are kept from egui's own arrow-key focus navigation while
    ///   the view has the focus.
    pub(super) fn interact(&mut self, ui: &Ui, response: &Response, defaults: Self) -> Interaction {
        let before = *self;
        let mut wheel_left = false;
        // The core's orbit camera turns by a fixed angle per pixel; do the same here on the
        // stored angles, so the framing can follow the subject.
        let per_point = wvp_core::views::orbit::RADIANS_PER_PIXEL.to_degrees();
        let touches = ui.input(egui::InputState::any_touches);
        if response.dragged() && !touches {
            let d = response.drag_delta();
            self.yaw_deg -= f64::from(d.x) * per_point;
            self.pitch_deg += f64::from(d.y) * per_point;
        }
        let focused = response.has_focus();
        if response.contains_pointer() || focused {
            let multi = ui
                .input(egui::InputState::multi_touch)
                .filter(|_| response.contains_pointer());
            if let Some(touch) = multi {
                let d = touch.translation_delta;
                self.yaw_deg -= f64::from(d.x) * per_point;
                self.pitch_deg += f64::from(d.y) * per_point;
            }
            let zoom = ui.input(egui::InputState::zoom_delta);
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            let mut factor = f64::from(zoom);
            // A finger's swipe reaches egui as wheel steps (see `page::TouchGate`): it scrolls
            // the page, never zooms.
            if focused && !touches {
                factor *= (f64::from(scroll) / 200.0).exp();
                if scroll != 0.0 {
                    // The view used it: no scroll area around it scrolls too.
                    ui.ctx().input_mut(|i| i.smooth_scroll_delta.y = 0.0);
                }
            } else if scroll != 0.0 && response.contains_pointer() && !touches {
                wheel_left = true;
            }
            if (factor - 1.0).abs() > 1e-6 {
                let pivot = pivot(ui, response.rect, multi.map(|t| t.center_pos));
                self.zoom_towards(factor, pivot, response.rect.size());
            }
        }
        if focused {
            ui.memory_mut(|m| {
                m.set_focus_lock_filter(
                    response.id,
                    egui::EventFilter {
                        horizontal_arrows: true,
                        vertical_arrows: true,
                        tab: false,
                        escape: false,
                    },
                );
            });
            ui.input(|i| {
                // Ctrl with + and − is the page's text size (egui's zoom keys), not the view's.
                if i.modifiers.command || i.modifiers.alt {
                    return;
                }
                let step = KEY_STEP_DEG;
                if i.key_pressed(egui::Key::ArrowLeft) {
                    self.yaw_deg += step;
                }
                if i.key_pressed(egui::Key::ArrowRight) {
                    self.yaw_deg -= step;
                }
                if i.key_pressed(egui::Key::ArrowUp) {
                    self.pitch_deg += step;
                }
                if i.key_pressed(egui::Key::ArrowDown) {
                    self.pitch_deg -= step;
                }
                // "+" arrives as Key::Plus (the web's "+", Shift+= on most layouts, the keypad)
                // or as Key::Equals (the same key without Shift). Towards the centre: the pan
                // stays.
                if i.key_pressed(egui::Key::Plus) || i.key_pressed(egui::Key::Equals) {
                    self.zoom *= KEY_ZOOM;
                }
                if i.key_pressed(egui::Key::Minus) {
                    self.zoom /= KEY_ZOOM;
                }
                if i.key_pressed(egui::Key::Num0) || i.key_pressed(egui::Key::Home) {
                    *self = defaults;
                }
            });
        }
        self.pitch_deg = self.pitch_deg.clamp(-89.0, 89.0);
        self.yaw_deg = self.yaw_deg.rem_euclid(360.0);
        self.zoom = if self.zoom.is_finite() {
            self.zoom.clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end())
        } else {
            1.0
        };
        if !self.pan.iter().all(|p| p.is_finite()) {
            self.pan = [0.0, 0.0];
        }
        Interaction {
            changed: *self != before,
            wheel_left,
        }
    }
}

/// Where a zoom goes, from the top-left corner of the view's `rect`: the fingers' centre of a
/// pinch, else the pointer; `None` (the centre) when that is not over the view.
fn pivot(ui: &Ui, rect: Rect, fingers: Option<egui::Pos2>) -> Option<Vec2> {
    fingers
        .or_else(|| ui.input(|i| i.pointer.hover_pos()))
        .filter(|p| rect.contains(*p))
        .map(|p| p - rect.min)
}

/// What the pointer and the keys did to a view this frame.
pub(super) struct Interaction {
    /// The orbit changed.
    pub changed: bool,
    /// A plain wheel passed over the unfocused view and was left to the page.
    pub wheel_left: bool,
}

/// How far one arrow key press turns a view, degrees.
pub const KEY_STEP_DEG: f64 = 5.0;

/// How much one press of + or − zooms a view.
pub const KEY_ZOOM: f64 = 1.2;

/// The zoom a view keeps within: from a twentieth of the framing to fifty times closer, the
/// limits of the core's framing.
pub const ZOOM_RANGE: std::ops::RangeInclusive<f64> = (1.0 / MAX_ZOOM_OUT)..=MAX_ZOOM_IN;
