//! The exercise topics, with their stable ids and titles.

use serde::{Deserialize, Serialize};

/// What an exercise asks for. [`Topic::id`] is part of URLs, the CLI's JSON and SCORM
/// suspend data: it never changes. Serialized as its id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Topic {
    /// Sum, both products, conjugate, norm and inverse of two quaternions.
    QuaternionAlgebra,
    /// The unit quaternion of a rotation by θ about an axis.
    AxisAngle,
    /// The rotation matrix R(q) of a unit quaternion.
    QuaternionToMatrix,
    /// Rotating a vector by q · v · q*.
    RotateVector,
    /// Course-order Euler angles to q = qy · qx · qz.
    EulerToQuaternion,
    /// Which orientations lock the gimbal, and which axes then coincide.
    GimbalLock,
    /// A step in world space (Δq · q) and in local space (q · Δq).
    WorldLocal,
    /// Step I: T, Ry, Rx, Rz, S and M_W.
    WorldMatrix,
    /// Step II: the look-in-direction view matrix M_V and its factors.
    ViewMatrix,
    /// Step III: the projection matrix M_P, perspective or parallel.
    Projection,
    /// One vertex through world, view, clip, NDC and pixel coordinates.
    VertexPipeline,
    /// Which planes of the view volume a vertex is outside of.
    ClipPlanes,
}

impl Topic {
    /// Every topic, in the order of the course.
    pub const ALL: [Self; 12] = [
        Self::QuaternionAlgebra,
        Self::AxisAngle,
        Self::QuaternionToMatrix,
        Self::RotateVector,
        Self::EulerToQuaternion,
        Self::GimbalLock,
        Self::WorldLocal,
        Self::WorldMatrix,
        Self::ViewMatrix,
        Self::Projection,
        Self::VertexPipeline,
        Self::ClipPlanes,
    ];

    /// The stable snake_case id: "quaternion_algebra", "world_matrix", …
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::QuaternionAlgebra => "quaternion_algebra",
            Self::AxisAngle => "axis_angle",
            Self::QuaternionToMatrix => "quaternion_to_matrix",
            Self::RotateVector => "rotate_vector",
            Self::EulerToQuaternion => "euler_to_quaternion",
            Self::GimbalLock => "gimbal_lock",
            Self::WorldLocal => "world_local",
            Self::WorldMatrix => "world_matrix",
            Self::ViewMatrix => "view_matrix",
            Self::Projection => "projection",
            Self::VertexPipeline => "vertex_pipeline",
            Self::ClipPlanes => "clip_planes",
        }
    }

    /// The topic with this id, if any.
    #[must_use]
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.id() == id)
    }

    /// The title, as a tab or a sheet shows it: "Step I · World matrix".
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Self::QuaternionAlgebra => "Quaternion algebra",
            Self::AxisAngle => "Axis and angle to quaternion",
            Self::QuaternionToMatrix => "Quaternion to rotation matrix",
            Self::RotateVector => "Rotating a vector by q · v · q*",
            Self::EulerToQuaternion => "Euler angles to quaternion",
            Self::GimbalLock => "Gimbal lock",
            Self::WorldLocal => "World and local steps",
            Self::WorldMatrix => "Step I · World matrix",
            Self::ViewMatrix => "Step II · View matrix",
            Self::Projection => "Step III · Projection matrix",
            Self::VertexPipeline => "Steps I–V · One vertex to its pixel",
            Self::ClipPlanes => "Clipping · Planes a vertex is outside of",
        }
    }

    /// A small number mixed into the seed, so that one seed gives unrelated variants of two
    /// topics.
    pub(super) fn salt(self) -> u64 {
        // The position in ALL, spread over the word.
        (self as u64 + 1).wrapping_mul(0xA076_1D64_78BD_642F)
    }
}
