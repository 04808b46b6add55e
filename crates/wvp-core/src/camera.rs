//! View matrices: look-in-direction and look-at, right-handed, camera looking down −z.

use glam::{DMat4, DVec3, DVec4};

use crate::error::{MathError, finite};
use crate::quaternion::norm3;
use crate::transform::{rotation_x, rotation_y, rotation_z, translation};

/// The factors of a look-in-direction view matrix, M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c).
///
/// The camera's own world matrix is T(c)·Ry(α)·Rx(β)·Rz(ρ); the view matrix is its inverse, so
/// the factors come inverted and in the opposite order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LookInDirection {
    /// Rz(−ρ).
    pub roll: DMat4,
    /// Rx(−β).
    pub pitch: DMat4,
    /// Ry(−α).
    pub yaw: DMat4,
    /// T(−c).
    pub translation: DMat4,
    /// The product.
    pub view_from_world: DMat4,
}

/// Builds the look-in-direction view matrix from the camera position and yaw α, pitch β, roll ρ
/// (radians).
///
/// # Errors
/// [`MathError::NonFinite`] for NaN or infinite input, [`MathError::Overflow`] when the rotated
/// camera position is beyond f64 (a component near f64::MAX turned by 45°).
pub fn look_in_direction(
    position: DVec3,
    yaw: f64,
    pitch: f64,
    roll: f64,
) -> Result<LookInDirection, MathError> {
    finite("camera x", position.x)?;
    finite("camera y", position.y)?;
    finite("camera z", position.z)?;
    finite("camera yaw", yaw)?;
    finite("camera pitch", pitch)?;
    finite("camera roll", roll)?;
    let f = LookInDirection {
        roll: rotation_z(-roll),
        pitch: rotation_x(-pitch),
        yaw: rotation_y(-yaw),
        translation: translation(-position),
        view_from_world: DMat4::IDENTITY,
    };
    let view_from_world = f.roll * f.pitch * f.yaw * f.translation;
    if !view_from_world.is_finite() {
        return Err(MathError::Overflow {
            step: "M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c)",
        });
    }
    Ok(LookInDirection {
        view_from_world,
        ..f
    })
}

/// v / |v| for |v| = `len` > 0, divided by the largest component first so that v / len stays
/// finite when len is subnormal, and is not 0 when len overflows to ∞ although every component
/// is finite (|(f64::MAX, f64::MAX, 0)| = √2 · f64::MAX).
fn unit(v: DVec3, len: f64) -> DVec3 {
    if len >= 1e-300 && len.is_finite() {
        return v / len;
    }
    if len.is_infinite() {
        let s = v / v.abs().max_element();
        return s / s.length();
    }
    let m = v.abs().max_element();
    (v / m) / (len / m)
}

/// The factors of a look-at view matrix, M_V = R_c · T(−c), with R_c's rows u, v, w.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LookAt {
    /// The camera's x axis in world space: u = normalize(up × w).
    pub u: DVec3,
    /// The camera's y axis: v = w × u.
    pub v: DVec3,
    /// The camera's z axis, pointing back from the target: w = normalize(c − a).
    pub w: DVec3,
    /// R_c, whose rows are u, v, w.
    pub rotation: DMat4,
    /// T(−c).
    pub translation: DMat4,
    /// The product.
    pub view_from_world: DMat4,
}

/// Builds the look-at view matrix for a camera at `eye` aiming at `target`, with `up` giving the
/// roll.
///
/// # Errors
/// [`MathError::EyeEqualsTarget`], [`MathError::UpParallelToView`] (also for a zero up vector),
/// [`MathError::NonFinite`], [`MathError::Overflow`] when R_c · (−eye) is beyond f64.
/// Any finite eye, target and non-zero up work: the direction and the lengths are computed
/// without overflow or underflow (eye = 1e308, target = −1e308; up = 1e-310; up = (f64::MAX,
/// f64::MAX, f64::MAX), whose length is beyond f64). [`MathError::UpParallelToView`] means just
/// that: up is zero or parallel to eye − target.
pub fn look_at(eye: DVec3, target: DVec3, up: DVec3) -> Result<LookAt, MathError> {
    for (what, v) in [("eye", eye), ("target", target), ("up", up)] {
        for c in v.to_array() {
            finite(what, c)?;
        }
    }
    // Halved first so that eye − target cannot overflow (1e308 − (−1e308)); only the direction
    // of `back` is used, and the lengths go through scaled norms for the same reason.
    let back = eye * 0.5 - target * 0.5;
    let len = norm3(back);
    // |eye − target| ≤ 1e-12 · (1 + |eye|), with both sides halved.
    if len <= 0.5e-12 + 1e-12 * norm3(eye * 0.5) {
        return Err(MathError::EyeEqualsTarget);
    }
    let w = unit(back, len);
    let up_len = norm3(up);
    if up_len == 0.0 {
        return Err(MathError::UpParallelToView);
    }
    let side = unit(up, up_len).cross(w);
    let slen = side.length();
    if slen <= 1e-9 {
        return Err(MathError::UpParallelToView);
    }
    let u = side / slen;
    let v = w.cross(u);
    let rotation = DMat4::from_cols(
        DVec4::new(u.x, v.x, w.x, 0.0),
        DVec4::new(u.y, v.y, w.y, 0.0),
        DVec4::new(u.z, v.z, w.z, 0.0),
        DVec4::W,
    );
    let translation = translation(-eye);
    let view_from_world = rotation * translation;
    if !view_from_world.is_finite() {
        return Err(MathError::Overflow {
            step: "M_V = R_c · T(−c)",
        });
    }
    Ok(LookAt {
        u,
        v,
        w,
        rotation,
        translation,
        view_from_world,
    })
}
