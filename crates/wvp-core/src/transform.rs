//! Elementary 4×4 transforms and the world matrix M_W = T · R · S.
//!
//! Column vectors: p' = M · p, translation in the last column.

use glam::{DMat4, DVec3};

use crate::euler::EulerAngles;
use crate::quaternion::Quaternion;

/// T(x, y, z): translation.
#[must_use]
pub fn translation(t: DVec3) -> DMat4 {
    DMat4::from_translation(t)
}

/// S(sx, sy, sz): scaling along the axes.
#[must_use]
pub fn scaling(s: DVec3) -> DMat4 {
    DMat4::from_scale(s)
}

/// Rx(a): rotation of `a` radians about x (y towards z).
#[must_use]
pub fn rotation_x(a: f64) -> DMat4 {
    DMat4::from_rotation_x(a)
}

/// Ry(a): rotation of `a` radians about y (z towards x).
#[must_use]
pub fn rotation_y(a: f64) -> DMat4 {
    DMat4::from_rotation_y(a)
}

/// Rz(a): rotation of `a` radians about z (x towards y).
#[must_use]
pub fn rotation_z(a: f64) -> DMat4 {
    DMat4::from_rotation_z(a)
}

/// The world matrix's factors for a pose given by Euler angles: [T, Ry, Rx, Rz, S].
#[must_use]
pub fn world_factors_euler(position: DVec3, angles: EulerAngles, scale: DVec3) -> [DMat4; 5] {
    [
        translation(position),
        rotation_y(angles.yaw),
        rotation_x(angles.pitch),
        rotation_z(angles.roll),
        scaling(scale),
    ]
}

/// M_W = T(px, py, pz) · Ry(yaw) · Rx(pitch) · Rz(roll) · S(sx, sy, sz).
#[must_use]
pub fn world_matrix_euler(position: DVec3, angles: EulerAngles, scale: DVec3) -> DMat4 {
    let [t, ry, rx, rz, s] = world_factors_euler(position, angles, scale);
    t * ry * rx * rz * s
}

/// M_W = T(px, py, pz) · R(q) · S(sx, sy, sz), for a unit quaternion q.
#[must_use]
pub fn world_matrix_quaternion(position: DVec3, q: Quaternion, scale: DVec3) -> DMat4 {
    translation(position) * q.to_mat4() * scaling(scale)
}
