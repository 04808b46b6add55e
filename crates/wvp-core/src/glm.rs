//! What GLM's quaternion API really computes, reproduced in f64.
//!
//! GLM stores a quaternion as (x, y, z, w) = (b, c, d, a); its `glm::quat(w, x, y, z)`
//! constructor takes the scalar first, as the slides say. The functions here mirror GLM's
//! source (`gtc/quaternion.inl`, `ext/quaternion_transform.inl`), so tests can compare them with
//! the real library and the UI can show the difference from the course's convention.

use glam::DVec3;

use crate::error::MathError;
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

/// `glm::angleAxis(angle, axis)`: the axis must already be unit length in GLM; here it is normalized.
///
/// # Errors
/// [`MathError::ZeroAxis`] for a zero axis.
pub fn angle_axis(angle: f64, axis: DVec3) -> Result<Quaternion, MathError> {
    Quaternion::from_axis_angle(axis, angle)
}

/// `glm::rotate(q, angle, axis)`: GLM returns q · angleAxis(angle, axis), a rotation about the
/// object's own (local) axis, the slides' q = q · Δq.
///
/// # Errors
/// [`MathError::ZeroAxis`] for a zero axis.
pub fn rotate(q: Quaternion, angle: f64, axis: DVec3) -> Result<Quaternion, MathError> {
    Ok(q * angle_axis(angle, axis)?)
}
