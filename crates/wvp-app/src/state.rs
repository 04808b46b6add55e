//! The one state of the explorer: what the user chose, in one serializable value.
//!
//! The URL fragment ([`crate::link`]), the page's JavaScript API, scene files and the panels all
//! read and write this value; nothing else holds user choices. Every field has a default, so an
//! old link that lacks a newer field still loads (`#[serde(default)]`), and unknown fields are
//! rejected, so a link with a typo is reported instead of silently ignored.

use serde::{Deserialize, Serialize};
use wvp_core::Scene;

use crate::display::Display;
use crate::panels::euler::{self, gimbal, motion};
use crate::panels::exercises;
use crate::panels::pipeline;
use crate::panels::quaternions::{self, axis_angle, slerp};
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
    /// The exercise: topic, variant, whether the key is shown.
    pub exercises: exercises::State,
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
            gimbal: gimbal::DEFAULT_VIEW,
            glm_rings: true,
            motion: motion::DEFAULT_VIEW,
            axis_angle: axis_angle::DEFAULT_VIEW,
            slerp: slerp::DEFAULT_VIEW,
            slerp_t: 0.5,
        }
    }
}

// The link keeps one flat `views` object (`views.gimbal.yaw_deg=80`), so each tab gets its
// fields lent rather than a struct of its own.
impl Views {
    /// The Starship pipeline tab's views.
    pub fn pipeline(&mut self) -> pipeline::Views<'_> {
        pipeline::Views {
            observer: &mut self.observer,
            stop: &mut self.stop,
            zoom_to_ship: &mut self.zoom_to_ship,
        }
    }

    /// The Euler angles tab's views.
    pub fn euler(&mut self) -> euler::Views<'_> {
        euler::Views {
            gimbal: &mut self.gimbal,
            glm_rings: &mut self.glm_rings,
            motion: &mut self.motion,
        }
    }

    /// The Quaternions tab's views.
    pub fn quaternions(&mut self) -> quaternions::Views<'_> {
        quaternions::Views {
            axis_angle: &mut self.axis_angle,
            slerp: &mut self.slerp,
            slerp_t: &mut self.slerp_t,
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
            exercises: exercises::State::default(),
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
    /// Seeded exercises that check themselves.
    Exercises,
    /// Every seed note.
    Notes,
}

impl Tab {
    /// Every tab with its label, in the tab bar's order.
    pub const ALL: [(Self, &'static str); 5] = [
        (Self::Pipeline, "Starship pipeline"),
        (Self::Quaternions, "Quaternions"),
        (Self::Euler, "Euler angles"),
        (Self::Exercises, "Exercises"),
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
