//! Incremental rotation: the orientation q is updated by a small rotation Δq.
//!
//! World space: q' = Δq · q (Δq's axis is a world axis). Local space: q' = q · Δq (Δq's axis is
//! the object's own, as modelled). With column vectors R(q') = R(Δq)·R(q) and R(q)·R(Δq): the
//! factor on the left acts last, in world coordinates.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::error::MathError;
use crate::quaternion::Quaternion;

/// Which axes Δq's axis refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Space {
    /// The world's axes: q' = Δq · q.
    #[default]
    World,
    /// The object's own axes: q' = q · Δq.
    Local,
}

/// Applies Δq to q in the given space, and renormalizes so that many small steps do not drift.
///
/// # Errors
/// [`MathError::ZeroQuaternionNormalize`] if the product is zero (only for a zero input).
pub fn apply(q: Quaternion, delta: Quaternion, space: Space) -> Result<Quaternion, MathError> {
    let p = match space {
        Space::World => delta * q,
        Space::Local => q * delta,
    };
    p.try_normalize()
}

/// Δq for `angle` radians about `axis`, e.g. the slides' 6° about y: 0.9986 + 0.0523j.
///
/// # Errors
/// [`MathError::ZeroAxis`] for a zero axis.
pub fn delta(axis: DVec3, angle: f64) -> Result<Quaternion, MathError> {
    Quaternion::from_axis_angle(axis, angle)
}
