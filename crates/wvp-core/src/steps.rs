//! Worked steps of the slides' quaternion formulas, each intermediate value kept so the page
//! can show how the result comes about.
//!
//! - [`axis_angle`]: q = cos(θ/2) + sin(θ/2)(ix + jy + kz), with the normalization of an axis
//!   that is not of unit length shown instead of done silently.
//! - [`sandwich`]: v' = q · v · q*, with v as the pure quaternion 0 + ix + jy + kz, next to
//!   R(q) · v.

use glam::DVec3;

use crate::error::{MathError, finite};
use crate::quaternion::Quaternion;

/// The steps of building a rotation quaternion from an axis and an angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngle {
    /// The axis as given.
    pub axis: DVec3,
    /// Its length |v|.
    pub length: f64,
    /// v / |v|: the unit axis the formula needs.
    pub unit_axis: DVec3,
    /// The angle θ, radians.
    pub angle: f64,
    /// cos(θ/2).
    pub cos_half: f64,
    /// sin(θ/2).
    pub sin_half: f64,
    /// The quaternion.
    pub q: Quaternion,
}

impl AxisAngle {
    /// Whether the axis had to be normalized (its length is not 1 within 1e-12).
    #[must_use]
    pub fn normalized(&self) -> bool {
        (self.length - 1.0).abs() > 1e-12
    }
}

/// q for a rotation of `angle` radians about `axis`, step by step.
///
/// # Errors
/// [`MathError::NonFinite`] for NaN or infinite input, [`MathError::ZeroAxis`] for an axis of
/// length zero (no direction).
pub fn axis_angle(axis: DVec3, angle: f64) -> Result<AxisAngle, MathError> {
    for c in axis.to_array() {
        finite("axis", c)?;
    }
    finite("angle", angle)?;
    // Scale first so that the length neither overflows (1e200) nor underflows (1e-200).
    let big = axis.abs().max_element();
    if big == 0.0 {
        return Err(MathError::ZeroAxis);
    }
    let scaled = axis / big;
    let length = big * scaled.length();
    let unit_axis = scaled / scaled.length();
    let (sin_half, cos_half) = (angle / 2.0).sin_cos();
    Ok(AxisAngle {
        axis,
        length,
        unit_axis,
        angle,
        cos_half,
        sin_half,
        q: Quaternion::from_scalar_vector(cos_half, unit_axis * sin_half),
    })
}

/// The steps of rotating a vector by a quaternion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sandwich {
    /// q as given.
    pub given: Quaternion,
    /// ‖q‖.
    pub norm: f64,
    /// q / ‖q‖: only a unit quaternion is a rotation.
    pub q: Quaternion,
    /// The vector v.
    pub v: DVec3,
    /// v as the pure quaternion p = 0 + ix + jy + kz.
    pub p: Quaternion,
    /// q · p.
    pub qp: Quaternion,
    /// q*.
    pub q_conjugate: Quaternion,
    /// (q · p) · q*: a pure quaternion again (its scalar part is 0 up to rounding).
    pub qpq: Quaternion,
    /// The rotated vector: the vector part of q · p · q*.
    pub rotated: DVec3,
    /// R(q) · v, the same rotation by the matrix.
    pub by_matrix: DVec3,
}

impl Sandwich {
    /// Whether q had to be normalized (its norm is not 1 within 1e-12).
    #[must_use]
    pub fn normalized(&self) -> bool {
        (self.norm - 1.0).abs() > 1e-12
    }

    /// The largest difference between the sandwich product and the matrix product.
    #[must_use]
    pub fn difference(&self) -> f64 {
        (self.rotated - self.by_matrix).abs().max_element()
    }
}

/// v' = q · v · q*, step by step, for q normalized first.
///
/// # Errors
/// [`MathError::NonFinite`] for NaN or infinite input; the errors of
/// [`Quaternion::try_normalize`] for a zero q.
pub fn sandwich(q: Quaternion, v: DVec3) -> Result<Sandwich, MathError> {
    let given = q.check_finite()?;
    for c in v.to_array() {
        finite("vector", c)?;
    }
    let unit = given.try_normalize()?;
    let p = Quaternion::from_scalar_vector(0.0, v);
    let qp = unit * p;
    let q_conjugate = unit.conjugate();
    let qpq = qp * q_conjugate;
    Ok(Sandwich {
        given,
        norm: given.norm(),
        q: unit,
        v,
        p,
        qp,
        q_conjugate,
        qpq,
        rotated: qpq.vector(),
        by_matrix: unit.to_mat3() * v,
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    #[test]
    fn the_slides_box_diagonal_axis_is_normalized_visibly() {
        // 30° about B − A = (−3, 0, 0): v = (−1, 0, 0), q = 0.966 − 0.259i.
        let s = axis_angle(DVec3::new(-3.0, 0.0, 0.0), 30f64.to_radians()).unwrap();
        assert!(s.normalized());
        assert!((s.length - 3.0).abs() < 1e-15);
        assert!((s.unit_axis - DVec3::NEG_X).length() < 1e-15);
        assert!((s.q.a - 0.966).abs() < 5e-4 && (s.q.b + 0.259).abs() < 5e-4);
        assert!(s.q.c.abs() < 1e-15 && s.q.d.abs() < 1e-15);
    }

    #[test]
    fn huge_and_tiny_axes_keep_their_direction() {
        for scale in [1e-300, 1e300] {
            let s = axis_angle(DVec3::new(3.0, 4.0, 0.0) * scale, 1.0).unwrap();
            assert!(
                (s.unit_axis - DVec3::new(0.6, 0.8, 0.0)).length() < 1e-15,
                "{scale}"
            );
            assert!((s.length / scale - 5.0).abs() < 1e-12);
        }
        assert_eq!(axis_angle(DVec3::ZERO, 1.0), Err(MathError::ZeroAxis));
        assert!(axis_angle(DVec3::new(f64::NAN, 0.0, 1.0), 1.0).is_err());
    }

    #[test]
    fn the_sandwich_equals_the_matrix_and_is_pure() {
        let q = Quaternion::new(0.707, 0.612, 0.354, 0.0); // the slides' 90° about 30° in xy
        let s = sandwich(q, DVec3::new(1.0, 2.0, 3.0)).unwrap();
        assert!(s.normalized(), "0.707, 0.612, 0.354 is not exactly unit");
        assert!(s.qpq.a.abs() < 1e-15, "q·p·q* is a pure quaternion");
        assert!(s.difference() < 1e-14);
        // p's scalar is zero and its vector is v.
        for (got, want) in s.p.to_array().iter().zip([0.0, 1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-300, "{:?}", s.p);
        }
        // 90° about z turns x into y.
        let z90 = Quaternion::from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
        let s = sandwich(z90, DVec3::X).unwrap();
        assert!((s.rotated - DVec3::Y).length() < 1e-15);
        assert!(sandwich(Quaternion::new(0.0, 0.0, 0.0, 0.0), DVec3::X).is_err());
    }
}
