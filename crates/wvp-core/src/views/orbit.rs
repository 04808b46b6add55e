//! The observer's own camera: it circles a target, looks at it, and never turns upside down.
//!
//! The eye sits at `look + distance · (cos φ · sin θ, sin φ, cos φ · cos θ)` for yaw θ and
//! pitch φ: yaw 0, pitch 0 looks from +z towards −z; positive pitch looks from above. The point
//! looked at is `look = target + pan.x · right + pan.y · up`, the target shifted in the plane
//! facing the eye (zooming towards the pointer shifts it, as map apps do). The matrix it
//! produces is for wgpu (NDC z ∈ [0, 1], y up), built with the core's own
//! [`crate::camera::look_at`] and [`crate::projection::perspective`].

use glam::{DMat4, DVec2, DVec3};

use super::error::{ViewError, finite, finite_vec};
use super::figure::Bounds;
use super::screen::{Ray, ScreenPoint, pixel_ray, project_to_pixels};
use crate::camera::look_at;
use crate::projection::{DepthRange, perspective};

/// Pitch stays within ±89°: at ±90° the view direction would be parallel to up.
pub const PITCH_LIMIT: f64 = 89.0 * std::f64::consts::PI / 180.0;
/// Radians of orbit per pixel of drag.
pub const RADIANS_PER_PIXEL: f64 = 0.008;
/// The near plane at this fraction of the distance, the far plane at its inverse times the
/// distance: everything within 100 distances of the target shows.
pub const NEAR_FRACTION: f64 = 0.01;
/// A fitted camera ([`OrbitCamera::fitted_sphere`] and the others) comes up to this many times
/// closer than its framing distance.
pub const MAX_ZOOM_IN: f64 = 50.0;
/// A fitted camera goes back to this many times its framing distance.
pub const MAX_ZOOM_OUT: f64 = 20.0;

/// An orbiting camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at, world space.
    pub target: DVec3,
    /// Rotation about world y, radians (0: the eye on +z of the target).
    pub yaw: f64,
    /// Elevation, radians, within ±[`PITCH_LIMIT`] (positive: from above).
    pub pitch: f64,
    /// From the target to the eye, world units, within `[min_distance, max_distance]`.
    pub distance: f64,
    /// Vertical field of view, radians.
    pub fov_y: f64,
    /// The closest zoom.
    pub min_distance: f64,
    /// The farthest zoom.
    pub max_distance: f64,
    /// The point looked at, as a shift from `target` along the eye's right and up, world units
    /// (0: the target itself). Orbiting keeps it: the target stays where it is on screen.
    pub pan: DVec2,
}

impl Default for OrbitCamera {
    /// A three-quarter view from above (yaw 35°, pitch 25°) of the origin from 10 units, 45° field
    /// of view.
    fn default() -> Self {
        Self {
            target: DVec3::ZERO,
            yaw: 35f64.to_radians(),
            pitch: 25f64.to_radians(),
            distance: 10.0,
            fov_y: 45f64.to_radians(),
            min_distance: 0.05,
            max_distance: 1e4,
            pan: DVec2::ZERO,
        }
    }
}

/// From the target towards the eye, and the eye's right and up, for yaw and pitch (radians;
/// pitch clamped to ±[`PITCH_LIMIT`], so right and up always exist).
fn basis(yaw: f64, pitch: f64) -> (DVec3, DVec3, DVec3) {
    let pitch = pitch.clamp(-PITCH_LIMIT, PITCH_LIMIT);
    let (sy, cy) = yaw.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let w = DVec3::new(cp * sy, sp, cp * cy);
    let right = DVec3::new(cy, 0.0, -sy);
    (w, right, right.cross(-w))
}

impl OrbitCamera {
    /// The eye, world space.
    #[must_use]
    pub fn eye(&self) -> DVec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.look() + DVec3::new(cp * sy, sp, cp * cy) * self.distance
    }

    /// The point looked at, world space: the target shifted by [`Self::pan`].
    #[must_use]
    pub fn look(&self) -> DVec3 {
        if self.pan == DVec2::ZERO {
            return self.target;
        }
        let (_, right, up) = basis(self.yaw, self.pitch);
        self.target + right * self.pan.x + up * self.pan.y
    }

    /// The eye's right and up, world space, unit length.
    #[must_use]
    pub fn right_up(&self) -> (DVec3, DVec3) {
        let (_, right, up) = basis(self.yaw, self.pitch);
        (right, up)
    }

    /// The near and far distances of its projection.
    #[must_use]
    pub fn near_far(&self) -> (f64, f64) {
        (self.distance * NEAR_FRACTION, self.distance / NEAR_FRACTION)
    }

    /// M_V of the observer: look-at from the eye to [`Self::look`] with world y up.
    ///
    /// # Errors
    /// [`ViewError::NonFinite`] for a non-finite state, [`ViewError::Math`] if look-at fails
    /// (a zero distance).
    pub fn view_from_world(&self) -> Result<DMat4, ViewError> {
        finite_vec("the orbit target", self.target)?;
        finite_vec("the orbit pan", self.pan.extend(0.0))?;
        finite("the orbit yaw", self.yaw)?;
        finite("the orbit pitch", self.pitch)?;
        finite("the orbit distance", self.distance)?;
        let pitch = self.pitch.clamp(-PITCH_LIMIT, PITCH_LIMIT);
        let clamped = Self { pitch, ..*self };
        Ok(look_at(clamped.eye(), clamped.look(), DVec3::Y)?.view_from_world)
    }

    /// wgpu's `clip_from_world` for a viewport of `aspect` = width / height: a perspective with
    /// NDC z ∈ [0, 1] times [`Self::view_from_world`]. Feed it (as f32) to wvp-render.
    ///
    /// # Errors
    /// As [`Self::view_from_world`], and [`ViewError::Math`] for a bad aspect or field of view.
    pub fn clip_from_world(&self, aspect: f64) -> Result<DMat4, ViewError> {
        let (near, far) = self.near_far();
        let proj = perspective(self.fov_y, aspect, near, far, DepthRange::ZeroToOne)?;
        Ok(proj * self.view_from_world()?)
    }

    /// The same for a viewport of `size` pixels.
    ///
    /// # Errors
    /// As [`Self::clip_from_world`], and [`ViewError::EmptyViewport`].
    pub fn clip_from_world_for(&self, size: [u32; 2]) -> Result<DMat4, ViewError> {
        if size[0] == 0 || size[1] == 0 {
            return Err(ViewError::EmptyViewport {
                width: size[0],
                height: size[1],
            });
        }
        self.clip_from_world(f64::from(size[0]) / f64::from(size[1]))
    }

    /// Where `p` lands in a viewport of `size` pixels (see [`super::screen`]).
    ///
    /// # Errors
    /// As [`project_to_pixels`] and [`Self::clip_from_world_for`].
    pub fn project(&self, p: DVec3, size: [u32; 2]) -> Result<ScreenPoint, ViewError> {
        project_to_pixels(self.clip_from_world_for(size)?, p, size)
    }

    /// The ray through pixel position `px` of a viewport of `size` pixels.
    ///
    /// # Errors
    /// As [`pixel_ray`] and [`Self::clip_from_world_for`].
    pub fn ray(&self, px: DVec2, size: [u32; 2]) -> Result<Ray, ViewError> {
        pixel_ray(self.clip_from_world_for(size)?, px, size)
    }

    /// Turns the camera by `d_yaw`, `d_pitch` radians; pitch stops at ±[`PITCH_LIMIT`] rather
    /// than flipping over, yaw wraps. Non-finite steps are ignored.
    pub fn orbit(&mut self, d_yaw: f64, d_pitch: f64) {
        if d_yaw.is_finite() {
            self.yaw = crate::euler::wrap_angle(self.yaw + d_yaw);
        }
        if d_pitch.is_finite() {
            self.pitch = (self.pitch + d_pitch).clamp(-PITCH_LIMIT, PITCH_LIMIT);
        }
    }

    /// A mouse drag of (dx, dy) pixels (y down): dragging right turns the scene to the right,
    /// dragging down tips it towards the viewer (the eye rises).
    pub fn drag(&mut self, dx_px: f64, dy_px: f64) {
        self.orbit(-dx_px * RADIANS_PER_PIXEL, dy_px * RADIANS_PER_PIXEL);
    }

    /// Multiplies the distance by `factor` (< 1 zooms in), within the zoom limits. A factor
    /// that is not finite and positive is ignored.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance * factor).clamp(self.min_distance, self.max_distance);
        }
    }

    /// Multiplies the distance by `factor` (< 1 zooms in), within the zoom limits, towards the
    /// point `ndc` of a viewport of `aspect` = width / height (NDC: x right, y up, both in
    /// [−1, 1], the centre 0): the point of the plane through [`Self::look`] facing the eye
    /// that lies under `ndc` stays under it, so the zoom goes towards the pointer. The pan
    /// moves by what the distance really changed, so at a zoom limit nothing moves.
    ///
    /// The centre is a plain [`Self::zoom`]. A factor that is not finite and positive is
    /// ignored; a point that is not finite, or a bad aspect, zooms towards the centre.
    pub fn zoom_towards(&mut self, factor: f64, ndc: DVec2, aspect: f64) {
        let before = self.distance;
        self.zoom(factor);
        if !(ndc.is_finite() && aspect.is_finite() && aspect > 0.0) {
            return;
        }
        // The point under `ndc` on the plane through the look point lies
        // d · tan(fov/2) · (aspect · x, y) from it along right and up; with the look point
        // shifted by (d − d') times that, the point is the same at the new distance d'.
        let half = (self.fov_y / 2.0).tan();
        let pan = self.pan + (before - self.distance) * half * DVec2::new(aspect * ndc.x, ndc.y);
        if pan.is_finite() {
            self.pan = pan;
        }
    }

    /// [`Self::zoom_towards`] the point `at` of a viewport of `size`, both in the same units
    /// (pixels or points; x right, y down from the top-left corner, as
    /// [`super::screen::project_to_pixels`] gives). An empty or non-finite size zooms towards
    /// the centre.
    pub fn zoom_at(&mut self, factor: f64, at: DVec2, size: DVec2) {
        let ndc = DVec2::new(at.x / size.x * 2.0 - 1.0, 1.0 - at.y / size.y * 2.0);
        self.zoom_towards(factor, ndc, size.x / size.y);
    }

    /// This camera taken as a framing, zoomed in `zoom` times (within its limits) and with the
    /// look point shifted by `pan` times its distance along right and up: a view keeps its
    /// zoom and pan relative to a framing that follows its subject. A zoom that is not finite
    /// and positive, or a non-finite pan, is left out. [`Self::relative_to`] undoes it.
    #[must_use]
    pub fn framed(&self, zoom: f64, pan: DVec2) -> Self {
        let mut cam = *self;
        cam.zoom(1.0 / zoom);
        let shifted = self.pan + pan * self.distance;
        if shifted.is_finite() {
            cam.pan = shifted;
        }
        cam
    }

    /// The zoom and the pan of this camera relative to `framing` (see [`Self::framed`]):
    /// `framing.framed(zoom, pan)` is this camera when both share target, angles and limits.
    #[must_use]
    pub fn relative_to(&self, framing: &Self) -> (f64, DVec2) {
        (
            framing.distance / self.distance,
            (self.pan - framing.pan) / framing.distance,
        )
    }

    /// This camera's direction and field of view, aimed at `target` from `distance`, the
    /// look point on the target (no pan), with the zoom limits of a fitted camera
    /// ([`MAX_ZOOM_IN`], [`MAX_ZOOM_OUT`]): the framing the `fitted_*` functions end with.
    #[must_use]
    pub fn framing(&self, target: DVec3, distance: f64) -> Self {
        Self {
            target,
            distance,
            min_distance: distance / MAX_ZOOM_IN,
            max_distance: distance * MAX_ZOOM_OUT,
            pan: DVec2::ZERO,
            ..*self
        }
    }

    /// This camera's direction and field of view, aimed at the centre of `bounds` from just far
    /// enough that the sphere through its corners fits the narrower of the two fields of view
    /// of a viewport of `aspect`; see [`Self::fitted_sphere`].
    #[must_use]
    pub fn fitted(&self, bounds: Bounds, aspect: f64) -> Self {
        self.fitted_sphere(bounds.centre(), bounds.radius(), aspect)
    }

    /// [`Self::fitted`] to the finite points given, with the sphere about their box's centre
    /// that just holds them (tighter than the box's corners): "reset view" for a figure.
    /// Without finite points the camera stays as it is.
    #[must_use]
    pub fn fitted_to(&self, points: impl IntoIterator<Item = DVec3> + Clone, aspect: f64) -> Self {
        let Some(bounds) = Bounds::of(points.clone()) else {
            return *self;
        };
        let centre = bounds.centre();
        let radius = points
            .into_iter()
            .filter(|p| p.is_finite())
            .map(|p| (p - centre).length())
            .fold(0.0_f64, f64::max);
        self.fitted_sphere(centre, radius, aspect)
    }

    /// Aimed at the centre of the box around `spheres` (centre, radius) from just far enough
    /// that, seen from this camera's direction, each sphere lies inside both fields of view of
    /// a viewport of `aspect` (5% farther, to spare): for a subject that turns inside known
    /// spheres, such as two bodies side by side in a wide view, which one sphere around both
    /// would frame with room to spare above and below. The zoom limits become those of
    /// [`Self::framing`]; yaw, pitch and field of view are kept, the pan is cleared.
    ///
    /// Spheres with a non-finite centre or radius are left out; without any, or with a bad
    /// aspect, the camera stays as it is.
    #[must_use]
    pub fn fitted_spheres(&self, spheres: &[(DVec3, f64)], aspect: f64) -> Self {
        let spheres: Vec<(DVec3, f64)> = spheres
            .iter()
            .copied()
            .filter(|(c, r)| c.is_finite() && r.is_finite())
            .map(|(c, r)| (c, r.abs()))
            .collect();
        let Some(bounds) = Bounds::of(spheres.iter().flat_map(|&(c, r)| [c - r, c + r])) else {
            return *self;
        };
        if !(aspect.is_finite() && aspect > 0.0 && self.yaw.is_finite() && self.pitch.is_finite()) {
            return *self;
        }
        let target = bounds.centre();
        // From the target towards the eye, and the eye's right and up.
        let (w, right, up) = basis(self.yaw, self.pitch);
        let half_y = self.fov_y / 2.0;
        let half_x = (aspect * half_y.tan()).atan();
        let mut distance = 0.0_f64;
        for &(c, r) in &spheres {
            let c = c - target;
            // A sphere x off the axis, `depth` in front of the eye, is inside a half-angle h
            // when |x| · cos h + r ≤ depth · sin h; its depth is d − c · w.
            for (x, h) in [(c.dot(right), half_x), (c.dot(up), half_y)] {
                distance = distance.max(c.dot(w) + (x.abs() * h.cos() + r) / h.sin());
            }
        }
        let distance = 1.05 * distance.max(1e-6);
        if !(distance.is_finite() && distance > 0.0) {
            return *self;
        }
        self.framing(target, distance)
    }

    /// Aimed at `centre` from just far enough that the sphere of `radius` fits the narrower of
    /// the two fields of view of a viewport of `aspect` (with 5% to spare); the zoom limits
    /// become those of [`Self::framing`]. Yaw, pitch and field of view are kept, the pan is
    /// cleared.
    ///
    /// A non-finite centre or radius, or a bad aspect, leaves the camera as it is.
    #[must_use]
    pub fn fitted_sphere(&self, centre: DVec3, radius: f64, aspect: f64) -> Self {
        if !(radius.is_finite() && centre.is_finite() && aspect.is_finite() && aspect > 0.0) {
            return *self;
        }
        let radius = radius.max(1e-6);
        let half_y = self.fov_y / 2.0;
        let half_x = (aspect * half_y.tan()).atan();
        let distance = 1.05 * radius / half_y.min(half_x).sin();
        if !(distance.is_finite() && distance > 0.0) {
            return *self;
        }
        self.framing(centre, distance)
    }
}
