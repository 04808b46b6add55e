//! Quaternions in 3D: the axis-angle picture of a rotation, and slerp against matrix lerp.
//!
//! The matrix lerp is the component-wise lerp of two rotation matrices.
//!
//! A unit q = cos(θ/2) + sin(θ/2) · n turns v about n by θ: v = v_∥ + v_⊥ goes to
//! v_∥ + cos θ · v_⊥ + sin θ · (n × v_⊥) = q · v · q*. The arc is that formula for the angles
//! τ · θ, τ ∈ [0, 1]. Here θ = 2 · atan2(|(b, c, d)|, a) ∈ [0, 2π] and n = (b, c, d) / |(b, c, d)|:
//! the picture of q itself, so q and −q (one rotation) sweep the two arcs that both end at
//! q · v · q*.
//!
//! Lerping the matrices, (1 − t) · R₀ + t · R₁, is not a rotation in general: its columns
//! shrink and stop being perpendicular, and its determinant drops below 1 (to 0 halfway
//! between two frames 180° apart). Slerp stays on the unit sphere: |q| = 1, det R = 1.

use glam::{DMat3, DVec3};

use super::error::{ViewError, finite, finite_vec};
use super::figure::{Figure, Primitive};
use super::role::{Axis, Body, Role};
use super::shapes::arrow;
use crate::quaternion::Quaternion;

/// The axis-angle picture of a rotation applied to one vector.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisAngle {
    /// The quaternion, normalized.
    pub q: Quaternion,
    /// Its unit axis n, `None` for the identity (θ = 0 or 2π: no axis).
    pub axis: Option<DVec3>,
    /// Its angle θ = 2 · atan2(|(b, c, d)|, a) ∈ [0, 2π], radians.
    pub angle: f64,
    /// The vector v.
    pub v: DVec3,
    /// Its image q · v · q*.
    pub image: DVec3,
    /// The arc's centre on the axis, v_∥ = (v · n) n (the origin without an axis).
    pub centre: DVec3,
    /// The arc from v to the image, `segments + 1` points, first v and last the image.
    pub arc: Vec<DVec3>,
}

/// The picture of `q` (normalized first) turning `v`, the arc sampled at `segments` steps.
///
/// # Errors
/// [`ViewError::Math`] for the zero quaternion, [`ViewError::NonFinite`].
pub fn axis_angle(q: Quaternion, v: DVec3, segments: usize) -> Result<AxisAngle, ViewError> {
    finite_vec("the vector v", v)?;
    let q = q.try_normalize()?;
    let segments = segments.max(1);
    let vector = q.vector();
    let s = vector.length();
    let angle = 2.0 * s.atan2(q.a);
    let image = q.rotate(v);
    let axis = (s > 1e-15).then(|| vector / s);
    let (centre, arc) = match axis {
        Some(n) => {
            let centre = n * v.dot(n);
            let perp = v - centre;
            let side = n.cross(perp);
            let arc = (0..=segments)
                .map(|i| {
                    let a = angle * i as f64 / segments as f64;
                    centre + perp * a.cos() + side * a.sin()
                })
                .collect();
            (centre, arc)
        }
        None => (DVec3::ZERO, vec![v; segments + 1]),
    };
    Ok(AxisAngle {
        q,
        axis,
        angle,
        v,
        image,
        centre,
        arc,
    })
}

impl AxisAngle {
    /// The figure: the axis as an arrow through the origin, `axis_length` each way
    /// ([`Role::QuaternionAxis`], labelled "n"), v and its image as arrows from the origin
    /// ([`Role::Vector`], [`Role::RotatedVector`], labelled "v" and "q·v·q*"), the arc
    /// ([`Role::RotationArc`]) and its two spokes from the centre ([`Role::ArcSpoke`]).
    #[must_use]
    pub fn figure(&self, axis_length: f64) -> Figure {
        let mut figure = Figure::default();
        let head = 0.08 * axis_length;
        if let Some(n) = self.axis {
            figure.primitives.extend(arrow(
                Role::QuaternionAxis,
                -n * axis_length,
                n * axis_length,
                head,
            ));
            figure.label(Role::QuaternionAxis, "n", n * axis_length);
        }
        figure
            .primitives
            .extend(arrow(Role::Vector, DVec3::ZERO, self.v, head));
        figure.label(Role::Vector, "v", self.v);
        figure
            .primitives
            .extend(arrow(Role::RotatedVector, DVec3::ZERO, self.image, head));
        figure.label(Role::RotatedVector, "q·v·q*", self.image);
        figure.push(Primitive::polyline(Role::RotationArc, &self.arc));
        figure.push(Primitive::lines(
            Role::ArcSpoke,
            vec![self.centre, self.v, self.centre, self.image],
        ));
        figure
    }
}

/// Spherical linear interpolation from `from` to `to` (both normalized first) along the shorter
/// arc (`to` is negated when q₀ · q₁ < 0: q and −q are one rotation). t = 0 gives `from`, t = 1
/// gives `to` or −`to`; t outside [0, 1] extrapolates.
///
/// # Errors
/// [`ViewError::Math`] for a zero quaternion, [`ViewError::NonFinite`] for a non-finite t.
pub fn slerp(from: Quaternion, to: Quaternion, t: f64) -> Result<Quaternion, ViewError> {
    finite("t", t)?;
    let a = from.try_normalize()?;
    let mut b = to.try_normalize()?;
    let mut dot = a.dot(b);
    if dot < 0.0 {
        b = -b;
        dot = -dot;
    }
    // Nearly equal: sin θ → 0 loses precision; the chord is the arc there.
    if dot > 1.0 - 1e-12 {
        return Ok(a.scale(1.0 - t).sum(b.scale(t)).try_normalize()?);
    }
    let theta = dot.min(1.0).acos();
    let s = theta.sin();
    let q = a
        .scale(((1.0 - t) * theta).sin() / s)
        .sum(b.scale((t * theta).sin() / s));
    Ok(q.try_normalize()?)
}

/// The component-wise lerp (1 − t) · a + t · b of two matrices.
#[must_use]
pub fn matrix_lerp(a: DMat3, b: DMat3, t: f64) -> DMat3 {
    a * (1.0 - t) + b * t
}

/// One moment of the comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blend {
    /// The parameter.
    pub t: f64,
    /// The slerped quaternion (unit).
    pub slerp: Quaternion,
    /// Its rotation matrix.
    pub slerp_matrix: DMat3,
    /// (1 − t) · R(q₀) + t · R(q₁).
    pub lerp_matrix: DMat3,
    /// det of the lerped matrix: 1 only at the ends (or for equal frames).
    pub lerp_determinant: f64,
    /// Lengths of the lerped matrix's columns (its axes): 1 for a rotation.
    pub lerp_axis_lengths: [f64; 3],
    /// The largest |cos| of the angle between two of its columns: 0 for a rotation.
    pub lerp_skew: f64,
}

impl Blend {
    /// The boxes that the two interpolated frames span about the origin, `half` from the centre
    /// to each face along each column ([`spanned_box`]): [`Role::BodyEdge`] of [`Body::Slerp`]
    /// (a cube, volume (2·half)³) and of [`Body::MatrixLerp`] (volume (2·half)³ · det).
    #[must_use]
    pub fn boxes(&self, half: f64) -> [Primitive; 2] {
        let columns = |m: DMat3| [m.x_axis, m.y_axis, m.z_axis];
        [
            spanned_box(
                Role::BodyEdge(Body::Slerp),
                DVec3::ZERO,
                columns(self.slerp_matrix),
                half,
            ),
            spanned_box(
                Role::BodyEdge(Body::MatrixLerp),
                DVec3::ZERO,
                columns(self.lerp_matrix),
                half,
            ),
        ]
    }
}

/// The twelve edges (a line list) of the box centre + Σ sᵢ · half · cᵢ, sᵢ ∈ [−1, 1], that the
/// three `columns` span: a cube for a rotation's columns, a flattened, sheared box for a matrix
/// that is not one. Its volume is (2 · half)³ · |det[c₀ c₁ c₂]|, so it shows the determinant.
#[must_use]
pub fn spanned_box(role: Role, centre: DVec3, columns: [DVec3; 3], half: f64) -> Primitive {
    let corner = |bits: usize| {
        (0..3).fold(centre, |p, i| {
            let sign = if bits & (1 << i) == 0 { -1.0 } else { 1.0 };
            p + columns[i] * (sign * half)
        })
    };
    let mut points = Vec::with_capacity(24);
    // Each edge joins two corners that differ in one sign.
    for bits in 0..8 {
        for i in 0..3 {
            if bits & (1 << i) == 0 {
                points.push(corner(bits));
                points.push(corner(bits | (1 << i)));
            }
        }
    }
    Primitive::lines(role, points)
}

/// Slerp against matrix lerp between two orientations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interpolation {
    /// The start, unit.
    pub from: Quaternion,
    /// The end, unit.
    pub to: Quaternion,
}

impl Interpolation {
    /// From `from` to `to`, both normalized.
    ///
    /// # Errors
    /// [`ViewError::Math`] for a zero quaternion (or a non-finite one).
    pub fn new(from: Quaternion, to: Quaternion) -> Result<Self, ViewError> {
        Ok(Self {
            from: from.try_normalize()?,
            to: to.try_normalize()?,
        })
    }

    /// Both interpolations at `t`.
    ///
    /// # Errors
    /// [`ViewError::NonFinite`] for a non-finite t.
    pub fn at(&self, t: f64) -> Result<Blend, ViewError> {
        let slerp = slerp(self.from, self.to, t)?;
        let lerp = matrix_lerp(self.from.to_mat3(), self.to.to_mat3(), t);
        let cols = [lerp.x_axis, lerp.y_axis, lerp.z_axis];
        let lengths = cols.map(DVec3::length);
        let cos = |i: usize, j: usize| {
            let d = lengths[i] * lengths[j];
            if d > 0.0 {
                (cols[i].dot(cols[j]) / d).abs()
            } else {
                1.0
            }
        };
        Ok(Blend {
            t,
            slerp,
            slerp_matrix: slerp.to_mat3(),
            lerp_matrix: lerp,
            lerp_determinant: lerp.determinant(),
            lerp_axis_lengths: lengths,
            lerp_skew: cos(0, 1).max(cos(0, 2)).max(cos(1, 2)),
        })
    }

    /// The figure at `t`: the start and end frames ([`Body::From`], [`Body::To`]), the slerped
    /// frame ([`Body::Slerp`]) and the lerped matrix's columns ([`Body::MatrixLerp`]) as
    /// [`Role::BodyAxis`], `length` long, from the origin; and the paths of every axis tip for
    /// t ∈ [0, 1] in `segments` steps ([`Role::AxisPath`]): arcs for slerp, straight lines for
    /// the lerp. The x axes of the start and end frames are labelled "t = 0" and "t = 1".
    ///
    /// # Errors
    /// As [`Self::at`].
    pub fn figure(&self, t: f64, length: f64, segments: usize) -> Result<Figure, ViewError> {
        let blend = self.at(t)?;
        let mut figure = Figure::default();
        let columns = |m: DMat3| [m.x_axis, m.y_axis, m.z_axis];
        let frames = [
            (Body::From, columns(self.from.to_mat3())),
            (Body::To, columns(self.to.to_mat3())),
            (Body::Slerp, columns(blend.slerp_matrix)),
            (Body::MatrixLerp, columns(blend.lerp_matrix)),
        ];
        for (body, cols) in frames {
            figure.primitives.extend(super::shapes::frame_axes(
                |a| Role::BodyAxis(body, a),
                DVec3::ZERO,
                cols,
                length,
            ));
        }
        for (body, cols, text) in [
            (Body::From, frames[0].1, "t = 0"),
            (Body::To, frames[1].1, "t = 1"),
        ] {
            figure.label(Role::BodyAxis(body, Axis::X), text, cols[0] * length);
        }
        let segments = segments.max(1);
        let samples: Vec<Blend> = (0..=segments)
            .map(|i| self.at(i as f64 / segments as f64))
            .collect::<Result<_, _>>()?;
        for axis in Axis::ALL {
            let i = axis.index();
            let slerp_path: Vec<DVec3> = samples
                .iter()
                .map(|b| b.slerp_matrix.col(i) * length)
                .collect();
            figure.push(Primitive::polyline(
                Role::AxisPath(Body::Slerp, axis),
                &slerp_path,
            ));
            let lerp_path: Vec<DVec3> = samples
                .iter()
                .map(|b| b.lerp_matrix.col(i) * length)
                .collect();
            figure.push(Primitive::polyline(
                Role::AxisPath(Body::MatrixLerp, axis),
                &lerp_path,
            ));
        }
        Ok(figure)
    }
}
