//! Gimbal rings: three nested rings for an Euler order, and the lock where two of them meet.
//!
//! Each ring turns about an axis of the ring around it, which is what a product of three
//! elementary rotations is.
//!
//! For the course's R = Ry(yaw) · Rx(pitch) · Rz(roll) the outer ring turns about the world's
//! y by yaw, the middle ring about the outer ring's x by pitch, and the inner ring (holding the
//! object) about the middle ring's z by roll. Ring k's frame is the product of the first k + 1
//! factors; it turns about its own axis e_k, which the frame around it already carries:
//! a_k = F_(k−1) · e_k. Each ring is drawn as the circle perpendicular to a_k.
//!
//! At pitch = ±90° the roll axis Ry(yaw)·Rx(±90°)·z = ∓y is parallel to the yaw axis y, the yaw
//! and roll rings lie in one plane, and one degree of freedom is lost: only a combination of
//! yaw and roll is determined. From Rx(±90°) · Rz(roll) = Ry(∓roll) · Rx(±90°):
//!
//! ```text
//! Ry(yaw) · Rx(+90°) · Rz(roll) = Ry(yaw − roll) · Rx(+90°)
//! Ry(yaw) · Rx(−90°) · Rz(roll) = Ry(yaw + roll) · Rx(−90°)
//! ```
//!
//! GLM's `quat(vec3(pitch, yaw, roll))` is Rz(roll) · Ry(yaw) · Rx(pitch) ([`EulerOrder::GlmVec3`]):
//! its rings turn about z, y, x, it locks at yaw = ±90°, and there roll ∓ pitch survives.

use glam::{DMat3, DMat4, DVec3};

use super::error::{ViewError, finite, finite_vec};
use super::figure::{Figure, Primitive};
use super::role::{Axis, Body, EulerOrder, RingLevel, Role};
use super::shapes::circle;
use crate::euler::{EulerAngles, wrap_angle};

/// Radii of the outer, middle and inner rings as fractions of the gimbal's radius.
pub const RING_RADII: [f64; 3] = [1.0, 0.8, 0.6];
/// Points per ring when the caller has no preference.
pub const DEFAULT_SEGMENTS: usize = 96;

fn rotation(axis: Axis, angle: f64) -> DMat3 {
    match axis {
        Axis::X => DMat3::from_rotation_x(angle),
        Axis::Y => DMat3::from_rotation_y(angle),
        Axis::Z => DMat3::from_rotation_z(angle),
    }
}

/// A basis (u, v) of the plane perpendicular to `axis` with u × v = axis, so that angles
/// around the ring grow in the rotation's own (right-handed) direction.
fn plane_basis(axis: Axis) -> (DVec3, DVec3) {
    match axis {
        Axis::X => (DVec3::Y, DVec3::Z),
        Axis::Y => (DVec3::Z, DVec3::X),
        Axis::Z => (DVec3::X, DVec3::Y),
    }
}

impl EulerOrder {
    /// Both orders.
    pub const ALL: [Self; 2] = [Self::Course, Self::GlmVec3];

    /// The axes of the outer, middle and inner rings.
    #[must_use]
    pub fn axes(self) -> [Axis; 3] {
        match self {
            Self::Course => [Axis::Y, Axis::X, Axis::Z],
            Self::GlmVec3 => [Axis::Z, Axis::Y, Axis::X],
        }
    }

    /// The names of the outer, middle and inner rings' angles.
    #[must_use]
    pub fn angle_names(self) -> [&'static str; 3] {
        match self {
            Self::Course => ["yaw", "pitch", "roll"],
            Self::GlmVec3 => ["roll", "yaw", "pitch"],
        }
    }

    /// The product as a formula, e.g. "Ry(yaw) · Rx(pitch) · Rz(roll)".
    #[must_use]
    pub fn formula(self) -> &'static str {
        match self {
            Self::Course => "Ry(yaw) · Rx(pitch) · Rz(roll)",
            Self::GlmVec3 => "Rz(roll) · Ry(yaw) · Rx(pitch)",
        }
    }

    /// The angles of the outer, middle and inner rings.
    #[must_use]
    pub fn ring_angles(self, e: EulerAngles) -> [f64; 3] {
        match self {
            Self::Course => [e.yaw, e.pitch, e.roll],
            Self::GlmVec3 => [e.roll, e.yaw, e.pitch],
        }
    }

    /// The Euler angles whose rings have these angles (the inverse of [`Self::ring_angles`]).
    #[must_use]
    pub fn from_ring_angles(self, [outer, middle, inner]: [f64; 3]) -> EulerAngles {
        match self {
            Self::Course => EulerAngles::new(outer, middle, inner),
            Self::GlmVec3 => EulerAngles::new(middle, inner, outer),
        }
    }

    /// R for these angles: the product of the three ring rotations, outer first.
    #[must_use]
    pub fn matrix(self, e: EulerAngles) -> DMat3 {
        let axes = self.axes();
        let angles = self.ring_angles(e);
        rotation(axes[0], angles[0]) * rotation(axes[1], angles[1]) * rotation(axes[2], angles[2])
    }
}

/// One ring of a gimbal.
#[derive(Debug, Clone, PartialEq)]
pub struct Ring {
    /// Which ring.
    pub level: RingLevel,
    /// The axis it turns about, in its parent's frame (x, y or z).
    pub local_axis: Axis,
    /// Its angle, radians.
    pub angle: f64,
    /// The axis it turns about, world space, unit length: a_k = F_(k−1) · e_k.
    pub axis: DVec3,
    /// Its frame F_k (world from ring): the product of the rotations up to and including its own.
    pub frame: DMat3,
    /// Its radius.
    pub radius: f64,
    /// Points of the circle, counter-clockwise about `axis` (right-handed); the first is the
    /// ring's mark, which turns with its angle.
    pub points: Vec<DVec3>,
    /// Where the mark is at angle 0, as a unit vector from the centre (F_(k−1) · u_k).
    pub rest: DVec3,
}

impl Ring {
    /// The signed angle, about the ring's axis, from the rest direction to the direction of
    /// `p − centre` projected onto the ring's plane (the ring's mark gives the ring's angle,
    /// wrapped to (−π, π]); `None` for a point on the axis.
    #[must_use]
    pub fn angle_of(&self, centre: DVec3, p: DVec3) -> Option<f64> {
        let d = p - centre;
        let in_plane = d - self.axis * d.dot(self.axis);
        let len = in_plane.length();
        if len.is_nan() || len <= 1e-12 * d.length().max(f64::MIN_POSITIVE) {
            return None;
        }
        Some(
            self.rest
                .cross(in_plane)
                .dot(self.axis)
                .atan2(self.rest.dot(in_plane)),
        )
    }
}

/// How close a gimbal is to losing a degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalLock {
    /// The angle between the lines of the outer and inner rings' axes, in [0, π/2]: π/2 − |pitch|
    /// for the course's order with |pitch| ≤ 90°, 0 at the lock (the rings are coplanar).
    pub axis_angle: f64,
    /// Whether `axis_angle` is within the tolerance asked for.
    pub locked: bool,
    /// The middle angle of the nearer lock: +π/2 or −π/2 (+π/2 when the middle angle is 0).
    pub lock_at: f64,
    /// σ = ±1 in R_outer(θ0) · R_middle(lock) · R_inner(θ2) = R_outer(θ0 + σ·θ2) · R_middle(lock).
    pub sign: f64,
    /// θ0 + σ·θ2, wrapped to (−π, π]: the combined angle still determined at the lock (yaw − roll
    /// at pitch = +90° and yaw + roll at −90° for the course's order).
    pub combined: f64,
}

/// Three nested rings for one Euler order.
#[derive(Debug, Clone, PartialEq)]
pub struct Gimbal {
    /// The order of the rotations.
    pub order: EulerOrder,
    /// The input angles.
    pub angles: EulerAngles,
    /// The centre of the rings.
    pub centre: DVec3,
    /// The outer ring's radius.
    pub radius: f64,
    /// Outer, middle, inner.
    pub rings: [Ring; 3],
    /// The lock measure.
    pub lock: GimbalLock,
    /// The object's rotation: the inner ring's frame, the order's matrix of the angles.
    pub rotation: DMat3,
}

/// The rings of `order` for `angles`, centred at `centre`, the outer one of `radius`, with
/// `segments` points each (at least 3), flagged as locked when the yaw and roll axes (for the
/// course; the outer and inner axes in general) are within `lock_tolerance` radians of
/// parallel.
///
/// # Errors
/// [`ViewError::NonFinite`] for non-finite input, [`ViewError::NotPositive`] for a radius ≤ 0
/// or a negative tolerance.
pub fn gimbal(
    order: EulerOrder,
    angles: EulerAngles,
    centre: DVec3,
    radius: f64,
    segments: usize,
    lock_tolerance: f64,
) -> Result<Gimbal, ViewError> {
    angles.check_finite()?;
    finite_vec("the gimbal centre", centre)?;
    finite("the gimbal radius", radius)?;
    finite("the lock tolerance", lock_tolerance)?;
    if radius <= 0.0 {
        return Err(ViewError::NotPositive {
            what: "the gimbal radius",
            value: radius,
        });
    }
    if lock_tolerance < 0.0 {
        return Err(ViewError::NotPositive {
            what: "the lock tolerance",
            value: lock_tolerance,
        });
    }
    let segments = segments.max(3);
    let axes = order.axes();
    let theta = order.ring_angles(angles);
    let mut parent = DMat3::IDENTITY;
    let rings: [Ring; 3] = std::array::from_fn(|k| {
        let frame = parent * rotation(axes[k], theta[k]);
        let axis = (parent * axes[k].unit()).normalize();
        let (u, _) = plane_basis(axes[k]);
        let rest = (parent * u).normalize();
        let r = radius * RING_RADII[k];
        let ring = Ring {
            level: RingLevel::ALL[k],
            local_axis: axes[k],
            angle: theta[k],
            axis,
            frame,
            radius: r,
            points: circle(centre, axis, (frame * u).normalize(), r, segments),
            rest,
        };
        parent = frame;
        ring
    });

    let (a0, a2) = (rings[0].axis, rings[2].axis);
    let axis_angle = a0.cross(a2).length().atan2(a0.dot(a2).abs());
    let lock_at = if theta[1].sin() >= 0.0 {
        std::f64::consts::FRAC_PI_2
    } else {
        -std::f64::consts::FRAC_PI_2
    };
    // Exactly ±1: the middle rotation by ±90° takes the inner axis onto ± the outer one.
    let sign = axes[0]
        .unit()
        .dot(rotation(axes[1], lock_at) * axes[2].unit())
        .signum();
    let lock = GimbalLock {
        axis_angle,
        locked: axis_angle <= lock_tolerance,
        lock_at,
        sign,
        combined: wrap_angle(theta[0] + sign * theta[2]),
    };
    Ok(Gimbal {
        order,
        angles,
        centre,
        radius,
        rotation: rings[2].frame,
        rings,
        lock,
    })
}

impl Gimbal {
    /// The ring at `level`.
    #[must_use]
    pub fn ring(&self, level: RingLevel) -> &Ring {
        &self.rings[level.index()]
    }

    /// The angles after turning the ring at `level` by `delta` radians (right-handed about its
    /// axis): only that ring's angle changes, by exactly `delta`.
    #[must_use]
    pub fn turned(&self, level: RingLevel, delta: f64) -> EulerAngles {
        let mut theta = self.order.ring_angles(self.angles);
        if delta.is_finite() {
            theta[level.index()] += delta;
        }
        self.order.from_ring_angles(theta)
    }

    /// The signed angle about the ring's axis from `from` to `to` (two world points, e.g. where
    /// the pointer's rays meet the ring's plane at the start and end of a drag), in (−π, π].
    ///
    /// # Errors
    /// [`ViewError::NonFinite`], or [`ViewError::ZeroVector`] when a point lies on the axis.
    pub fn drag_angle(&self, level: RingLevel, from: DVec3, to: DVec3) -> Result<f64, ViewError> {
        finite_vec("the drag start", from)?;
        finite_vec("the drag end", to)?;
        let ring = self.ring(level);
        let start = ring
            .angle_of(self.centre, from)
            .ok_or(ViewError::ZeroVector {
                what: "the drag start, seen from the ring's axis,",
            })?;
        let end = ring
            .angle_of(self.centre, to)
            .ok_or(ViewError::ZeroVector {
                what: "the drag end, seen from the ring's axis,",
            })?;
        Ok(wrap_angle(end - start))
    }

    /// The angles after dragging the ring at `level` from world point `from` to `to`.
    ///
    /// # Errors
    /// As [`Self::drag_angle`].
    pub fn dragged(
        &self,
        level: RingLevel,
        from: DVec3,
        to: DVec3,
    ) -> Result<EulerAngles, ViewError> {
        Ok(self.turned(level, self.drag_angle(level, from, to)?))
    }

    /// The model held by the inner ring ([`Role::BodyEdge`] of [`Body::Gimbal`]): its vertices
    /// scaled so that the farthest lies `size` from its origin, turned by [`Self::rotation`] and
    /// placed at the centre. Edges naming a missing vertex are skipped.
    #[must_use]
    pub fn body(&self, vertices: &[DVec3], edges: &[[usize; 2]], size: f64) -> Primitive {
        let scale = super::shapes::model_scale(vertices, size);
        let world_from_object = DMat4::from_translation(self.centre)
            * DMat4::from_mat3(self.rotation)
            * DMat4::from_scale(DVec3::splat(scale));
        super::shapes::model_edges(
            Role::BodyEdge(Body::Gimbal(self.order)),
            vertices,
            edges,
            world_from_object,
        )
    }

    /// The figure: each ring ([`Role::Ring`], its `locked` set on the outer and inner rings when
    /// locked), its axle ([`Role::RingAxle`]), its mark ([`Role::RingMark`], labelled with the
    /// angle's name), and the held object's axes ([`Role::BodyAxis`] of
    /// [`Body::Gimbal`]), half the outer radius long.
    #[must_use]
    pub fn figure(&self) -> Figure {
        let mut figure = Figure::default();
        let names = self.order.angle_names();
        for ring in &self.rings {
            let level = ring.level;
            let order = self.order;
            figure.push(Primitive::closed_loop(
                Role::Ring {
                    order,
                    level,
                    locked: self.lock.locked && level != RingLevel::Middle,
                },
                &ring.points,
            ));
            let reach = ring.axis * ring.radius * 1.15;
            figure.push(Primitive::lines(
                Role::RingAxle { order, level },
                vec![self.centre - reach, self.centre + reach],
            ));
            if let Some(&mark) = ring.points.first() {
                let role = Role::RingMark { order, level };
                figure.push(Primitive::points(role, vec![mark]));
                figure.label(role, names[level.index()], mark);
            }
        }
        let columns = [
            self.rotation.x_axis,
            self.rotation.y_axis,
            self.rotation.z_axis,
        ];
        let body = Body::Gimbal(self.order);
        figure.primitives.extend(super::shapes::frame_axes(
            |a| Role::BodyAxis(body, a),
            self.centre,
            columns,
            self.radius * 0.5,
        ));
        figure
    }
}
