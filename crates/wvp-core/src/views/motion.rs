//! World- versus local-space increments, side by side on two copies of one body.
//!
//! Two copies of one body start from the same orientation; each step turns one by Δq in world
//! space (q ← Δq · q, about a fixed world axis) and the other by Δq in local space
//! (q ← q · Δq, about the body's own axis), through [`crate::incremental::apply`].
//!
//! The local copy turns, in world terms, about R(q) · axis; that axis moves with the body, but
//! not during its own step: R(q · Δq) · axis = R(q) · R(Δq) · axis = R(q) · axis.

use glam::{DMat4, DVec3};

use super::error::{ViewError, finite, finite_vec};
use super::figure::Figure;
use super::role::{Axis, Body, Role};
use super::shapes::arrow;
use crate::euler::{EulerAngles, EulerExtraction, extract_course_order};
use crate::incremental::{self, Space};
use crate::quaternion::Quaternion;

/// One copy's state after some steps.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionState {
    /// World or local.
    pub space: Space,
    /// Its orientation, unit.
    pub q: Quaternion,
    /// The axis it turns about, world space, unit: fixed for world steps, R(q) · axis for local.
    pub rotation_axis: DVec3,
    /// Its course-order Euler angles, both solutions or the lock branch; an error only if R(q)
    /// were not a rotation.
    pub euler: Result<EulerExtraction, crate::error::MathError>,
}

/// Two copies of a body stepped in world and in local space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionPair {
    /// The shared start orientation, unit.
    pub start: Quaternion,
    /// Δq's axis (unit, in world coordinates for the world copy and the body's own for the
    /// local copy).
    pub axis: DVec3,
    /// Δq's angle, radians.
    pub angle: f64,
    /// Δq = cos(angle/2) + sin(angle/2) · axis.
    pub delta: Quaternion,
    /// The world copy's orientation.
    pub world: Quaternion,
    /// The local copy's orientation.
    pub local: Quaternion,
    /// Steps taken since the start.
    pub steps: u32,
}

impl MotionPair {
    /// Both copies at `start` (normalized), with Δq of `angle` radians about `axis`.
    ///
    /// # Errors
    /// [`ViewError::Math`] for a zero start quaternion or axis, [`ViewError::NonFinite`].
    pub fn new(start: Quaternion, axis: DVec3, angle: f64) -> Result<Self, ViewError> {
        finite_vec("Δq's axis", axis)?;
        finite("Δq's angle", angle)?;
        let start = start.try_normalize()?;
        let delta = incremental::delta(axis, angle)?;
        Ok(Self {
            start,
            axis: axis.normalize(),
            angle,
            delta,
            world: start,
            local: start,
            steps: 0,
        })
    }

    /// The slides' example: Δq = 6° about y (0.9986 + 0.0523j) applied to the starship's
    /// orientation (yaw 120°, pitch 45°, roll 0°).
    #[must_use]
    pub fn slides() -> Self {
        let start = EulerAngles::from_degrees(120.0, 45.0, 0.0).to_quaternion();
        let delta = Quaternion::new(3f64.to_radians().cos(), 0.0, 3f64.to_radians().sin(), 0.0);
        Self {
            start,
            axis: DVec3::Y,
            angle: 6f64.to_radians(),
            delta,
            world: start,
            local: start,
            steps: 0,
        }
    }

    /// One step: world ← Δq · world, local ← local · Δq.
    ///
    /// # Errors
    /// [`ViewError::Math`] only if a product were zero (never for unit input).
    pub fn step(&mut self) -> Result<(), ViewError> {
        self.world = incremental::apply(self.world, self.delta, Space::World)?;
        self.local = incremental::apply(self.local, self.delta, Space::Local)?;
        self.steps = self.steps.saturating_add(1);
        Ok(())
    }

    /// Back to the start.
    pub fn reset(&mut self) {
        self.world = self.start;
        self.local = self.start;
        self.steps = 0;
    }

    /// The world copy's rotation axis: Δq's axis, fixed in the world.
    #[must_use]
    pub fn world_axis(&self) -> DVec3 {
        self.axis
    }

    /// The local copy's rotation axis in world space: R(q) · axis, carried by the body.
    #[must_use]
    pub fn local_axis(&self) -> DVec3 {
        self.local.rotate(self.axis)
    }

    /// Both copies' states: world first.
    #[must_use]
    pub fn states(&self) -> [MotionState; 2] {
        let state = |space, q: Quaternion, axis| MotionState {
            space,
            q,
            rotation_axis: axis,
            euler: extract_course_order(q.to_mat3()),
        };
        [
            state(Space::World, self.world, self.world_axis()),
            state(Space::Local, self.local, self.local_axis()),
        ]
    }

    /// Where [`Self::figure`] puts the copies `separation` apart: world first, at ∓`separation`/2
    /// on the world x axis.
    #[must_use]
    pub fn centres(separation: f64) -> [DVec3; 2] {
        [
            DVec3::X * (-separation / 2.0),
            DVec3::X * (separation / 2.0),
        ]
    }

    /// The figure: for each copy, centred at ∓`separation`/2 on the world x axis, its axes
    /// ([`Role::BodyAxis`], `size` long), its model's edges ([`Role::BodyEdge`], the model's
    /// vertices scaled by `size / (largest vertex distance)`), and its rotation axis as an
    /// arrow through its centre ([`Role::RotationAxis`], 1.4 × `size` each way), labelled
    /// "world" and "local" at the arrow tips.
    #[must_use]
    pub fn figure(
        &self,
        vertices: &[DVec3],
        edges: &[[usize; 2]],
        separation: f64,
        size: f64,
    ) -> Figure {
        let mut figure = Figure::default();
        let model_size = vertices
            .iter()
            .map(|v| v.length())
            .filter(|l| l.is_finite())
            .fold(0.0_f64, f64::max);
        let scale = if model_size > 0.0 {
            size / model_size
        } else {
            1.0
        };
        let copies = [
            (Body::WorldStepped, self.world, self.world_axis(), "world"),
            (Body::LocalStepped, self.local, self.local_axis(), "local"),
        ];
        let centres = Self::centres(separation);
        for ((body, q, axis, name), centre) in copies.into_iter().zip(centres) {
            let r = q.to_mat3();
            figure.primitives.extend(super::shapes::frame_axes(
                |a: Axis| Role::BodyAxis(body, a),
                centre,
                [r.x_axis, r.y_axis, r.z_axis],
                size,
            ));
            let world_from_object = DMat4::from_translation(centre)
                * q.to_mat4()
                * DMat4::from_scale(DVec3::splat(scale));
            figure.push(super::shapes::model_edges(
                Role::BodyEdge(body),
                vertices,
                edges,
                world_from_object,
            ));
            let reach = axis * size * 1.4;
            figure.primitives.extend(arrow(
                Role::RotationAxis(body),
                centre - reach,
                centre + reach,
                size * 0.25,
            ));
            figure.label(Role::RotationAxis(body), name, centre + reach);
        }
        figure
    }
}
