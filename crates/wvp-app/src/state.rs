//! The one state of the explorer: what the user chose, in one serializable value.
//!
//! The URL fragment ([`crate::link`]), the page's JavaScript API, scene files and the panels all
//! read and write this value; nothing else holds user choices. Every field has a default, so an
//! old link that lacks a newer field still loads (`#[serde(default)]`), and unknown fields are
//! rejected, so a link with a typo is reported instead of silently ignored.

use serde::{Deserialize, Serialize};
use wvp_core::Scene;

use crate::panels::{euler, quaternions};
use crate::views3d::OrbitView;

/// Everything the user can set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AppState {
    /// The panel shown.
    pub tab: Tab,
    /// The starship example being edited.
    pub scene: Scene,
    /// How things are shown.
    pub display: Display,
    /// The quaternion panel's inputs.
    pub quaternions: quaternions::State,
    /// The Euler-angle panel's inputs.
    pub euler: euler::State,
    /// Where the 3D views look from, and the journey's stop.
    pub views: Views,
}

/// The 3D views' state: part of the link, so a teacher can share a viewpoint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Views {
    /// The observer view of world, camera and frustum.
    pub observer: OrbitView,
    /// The journey through the spaces: 0 object, 1 world, 2 view, 3 clip, 4 NDC; in between,
    /// on the way from one to the next.
    pub stop: f64,
    /// Whether the camera image shows the part of the screen around the ship (else the whole
    /// screen).
    pub zoom_to_ship: bool,
    /// The gimbal rings (both ring sets look from here, so they compare directly).
    pub gimbal: OrbitView,
    /// Whether GLM's ring set is shown beside the course's.
    pub glm_rings: bool,
    /// The two copies stepped in world and in local space.
    pub motion: OrbitView,
    /// The axis-angle picture of q · v · q*.
    pub axis_angle: OrbitView,
    /// Slerp and matrix lerp (both views look from here).
    pub slerp: OrbitView,
    /// The interpolation parameter t ∈ [0, 1] of slerp and matrix lerp.
    pub slerp_t: f64,
}

impl Default for Views {
    fn default() -> Self {
        Self {
            observer: OrbitView::default(),
            stop: 1.0,
            zoom_to_ship: true,
            gimbal: crate::panels::gimbal::DEFAULT_VIEW,
            glm_rings: true,
            motion: crate::panels::motion::DEFAULT_VIEW,
            axis_angle: crate::panels::axis_angle::DEFAULT_VIEW,
            slerp: crate::panels::slerp::DEFAULT_VIEW,
            slerp_t: 0.5,
        }
    }
}

impl Default for AppState {
    fn default() -> Self {
        Self {
            tab: Tab::default(),
            scene: Scene::starship(),
            display: Display::default(),
            quaternions: quaternions::State::default(),
            euler: euler::State::default(),
            views: Views::default(),
        }
    }
}

/// The explorer's panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Tab {
    /// The starship example, every matrix and stage.
    #[default]
    Pipeline,
    /// Quaternion algebra and R(q).
    Quaternions,
    /// Euler angles, extraction, gimbal lock, world/local increments.
    Euler,
    /// Every seed note.
    Notes,
}

impl Tab {
    /// Every tab with its label, in the tab bar's order.
    pub const ALL: [(Self, &'static str); 4] = [
        (Self::Pipeline, "Starship pipeline"),
        (Self::Quaternions, "Quaternions"),
        (Self::Euler, "Euler angles"),
        (Self::Notes, "Seed notes"),
    ];

    /// The tab's label.
    #[must_use]
    pub fn label(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(t, _)| *t == self)
            .map_or("", |(_, l)| l)
    }
}

/// How things are shown; none of it changes a number.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Display {
    /// Decimals shown (the slides show 2).
    pub decimals: usize,
    /// Whether matrices and tables are compared with the slide's printed values.
    pub compare: bool,
    /// Light, dark, or whatever the system prefers.
    pub theme: ThemeChoice,
    /// Text and widget size, 1 = 100 % (for projectors).
    pub scale: f32,
    /// No tab bar and no menus: one panel, for a small embed (`ui=compact` in a link).
    pub compact: bool,
    /// Inputs shown but not editable: a fixed illustration (`ui=readonly` in a link).
    pub readonly: bool,
}

impl Default for Display {
    fn default() -> Self {
        Self {
            decimals: 2,
            compare: true,
            theme: ThemeChoice::System,
            scale: 1.0,
            compact: false,
            readonly: false,
        }
    }
}

impl Display {
    /// The smallest and largest [`Self::scale`].
    pub const SCALE_RANGE: std::ops::RangeInclusive<f32> = 0.5..=3.0;
    /// The largest [`Self::decimals`].
    pub const MAX_DECIMALS: usize = 8;

    /// The same settings with every value inside its range: a link or a script may ask for
    /// anything.
    #[must_use]
    pub fn clamped(self) -> Self {
        let scale = if self.scale.is_finite() {
            self.scale
                .clamp(*Self::SCALE_RANGE.start(), *Self::SCALE_RANGE.end())
        } else {
            1.0
        };
        Self {
            decimals: self.decimals.min(Self::MAX_DECIMALS),
            scale,
            ..self
        }
    }
}

/// Which colours the page uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThemeChoice {
    /// Follow the system's (or browser's) light/dark preference.
    #[default]
    System,
    /// Dark text on a light background.
    Light,
    /// Light text on a dark background.
    Dark,
}
