//! What GLM's quaternion API really computes, reproduced in f64.
//!
//! GLM stores a quaternion as (x, y, z, w) = (b, c, d, a); its `glm::quat(w, x, y, z)`
//! constructor takes the scalar first, as the slides say. The functions here mirror GLM's
//! source (`gtc/quaternion.inl`, `ext/quaternion_transform.inl`), so tests can compare them with
//! the real library and the UI can show the difference from the course's convention.

use glam::DVec3;

use crate::error::{MathError, finite};
use crate::quaternion::Quaternion;

/// `glm::quat(glm::vec3(pitch, yaw, roll))`: angles about x, y and z, in radians.
///
/// GLM computes, with half-angle cosines c and sines s of the vector's x, y, z:
/// w = cx·cy·cz + sx·sy·sz, x = sx·cy·cz − cx·sy·sz, y = cx·sy·cz + sx·cy·sz,
/// z = cx·cy·sz − sx·sy·cz. That is qz(roll) · qy(yaw) · qx(pitch), the matrix
/// Rz(roll)·Ry(yaw)·Rx(pitch): pitch acts first, not roll as in the course's Ry·Rx·Rz.
/// The two agree when at most one angle is non-zero, which is why the slide builds each base
/// quaternion with this constructor and multiplies them itself.
#[must_use]
pub fn quat_from_euler_vec3(pitch: f64, yaw: f64, roll: f64) -> Quaternion {
    let (sx, cx) = (pitch / 2.0).sin_cos();
    let (sy, cy) = (yaw / 2.0).sin_cos();
    let (sz, cz) = (roll / 2.0).sin_cos();
    Quaternion::new(
        cx * cy * cz + sx * sy * sz,
        sx * cy * cz - cx * sy * sz,
        cx * sy * cz + sx * cy * sz,
        cx * cy * sz - sx * sy * cz,
    )
}

/// `glm::angleAxis(angle, axis)` exactly as GLM 0.9.9.8 computes it
/// (`ext/quaternion_trigonometric.inl`): q = (cos(angle/2), axis · sin(angle/2)).
///
/// GLM never normalizes here: its documentation asks for a unit axis, and a non-unit one gives
/// a non-unit quaternion (|axis| = 1.0005 gives ‖q‖ > 1). The zero axis gives cos(angle/2),
/// which is finite, so it is returned as GLM returns it. The course's
/// [`Quaternion::from_axis_angle`] normalizes instead.
///
/// # Errors
/// [`MathError::NonFinite`] for NaN or infinite input (the result is always finite otherwise).
pub fn angle_axis(angle: f64, axis: DVec3) -> Result<Quaternion, MathError> {
    check_axis_angle(angle, axis)?;
    let (s, c) = ((angle * 0.5).sin(), (angle * 0.5).cos());
    Ok(Quaternion::from_scalar_vector(c, axis * s))
}

/// `glm::rotate(q, angle, axis)` exactly as GLM 0.9.9.8 computes it
/// (`ext/quaternion_transform.inl`): q · (cos(angle/2), axis' · sin(angle/2)), a rotation about
/// the object's own (local) axis, the slides' q = q · Δq.
///
/// GLM re-normalizes the axis only when |length(axis) − 1| > 0.001, and then by multiplying
/// with 1/length: an axis of length 1.0005 or 0.9995 is used as it is (so the result is not a
/// unit quaternion), one of length 1.002 is normalized. length(axis) is √(x² + y² + z²) without
/// scaling, as in GLM: beyond about 1.3e154 it is ∞, 1/length is 0 and GLM's axis becomes zero,
/// so GLM returns q · cos(angle/2), which is no rotation of q and not a unit quaternion; this
/// returns an error there instead.
///
/// # Errors
/// Where GLM's result is NaN, ∞ or not a rotation, a typed error instead:
/// [`MathError::ZeroAxis`] for the zero axis (GLM computes 0 · (1/0) = NaN),
/// [`MathError::Overflow`] when length(axis) overflows (beyond about 1.3e154) or underflows to 0
/// (1/length overflows for a tiny non-zero axis), [`MathError::NonFinite`] for NaN or infinite
/// input.
pub fn rotate(q: Quaternion, angle: f64, axis: DVec3) -> Result<Quaternion, MathError> {
    q.check_finite()?;
    check_axis_angle(angle, axis)?;
    if axis == DVec3::ZERO {
        return Err(MathError::ZeroAxis);
    }
    // GLM's glm::length: sqrt(dot), dot = x·x + y·y + z·z in that order.
    let len = (axis.x * axis.x + axis.y * axis.y + axis.z * axis.z).sqrt();
    if len.is_infinite() {
        return Err(MathError::Overflow {
            step: "glm::rotate: length(axis) = √(x² + y² + z²), so GLM's axis times 1 / length is zero",
        });
    }
    let mut v = axis;
    if (len - 1.0).abs() > 0.001 {
        let one_over_len = 1.0 / len;
        v = DVec3::new(v.x * one_over_len, v.y * one_over_len, v.z * one_over_len);
    }
    if !v.is_finite() {
        return Err(MathError::Overflow {
            step: "glm::rotate: the axis times 1 / length(axis)",
        });
    }
    let sin = (angle * 0.5).sin();
    let dq = Quaternion::new((angle * 0.5).cos(), v.x * sin, v.y * sin, v.z * sin);
    let r = q * dq;
    if r.to_array().iter().all(|c| c.is_finite()) {
        Ok(r)
    } else {
        Err(MathError::Overflow {
            step: "glm::rotate: q · angleAxis(angle, axis)",
        })
    }
}

fn check_axis_angle(angle: f64, axis: DVec3) -> Result<(), MathError> {
    finite("angle", angle)?;
    finite("axis x", axis.x)?;
    finite("axis y", axis.y)?;
    finite("axis z", axis.z)?;
    Ok(())
}
