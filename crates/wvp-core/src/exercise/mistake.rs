//! The named mistakes the marking recognises, each with a stable id and a sentence.

use serde::{Deserialize, Serialize};

/// A mistake recognised by computing what it would give and comparing the answer with that,
/// within the part's tolerance. [`Mistake::id`] is stable (it is what STACK calls an answer
/// note); serialized as its id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mistake {
    /// Rows and columns swapped: the matrix for row vectors, or translation in the bottom row.
    Transposed,
    /// Factors multiplied in the reverse order, or Δq · q and q · Δq swapped.
    ReversedOrder,
    /// An angle in degrees given to sin, cos or tan as if it were radians.
    DegreesForRadians,
    /// The whole angle θ where the half angle θ/2 belongs.
    FullAngle,
    /// The Euler rotations composed in another order than Ry(yaw) · Rx(pitch) · Rz(roll).
    EulerOrder,
    /// The perspective divide skipped: NDC taken as the clip coordinates' x, y, z.
    NoDivide,
    /// The depth range [0, 1] where [−1, 1] was asked, or the reverse.
    DepthRange,
    /// Pixel y not flipped, or flipped twice.
    PixelY,
    /// The screen scaled by S_w and S_h where S_w − 1 and S_h − 1 belong.
    PixelCentres,
}

impl Mistake {
    /// Every mistake.
    pub const ALL: [Self; 9] = [
        Self::Transposed,
        Self::ReversedOrder,
        Self::DegreesForRadians,
        Self::FullAngle,
        Self::EulerOrder,
        Self::NoDivide,
        Self::DepthRange,
        Self::PixelY,
        Self::PixelCentres,
    ];

    /// The stable id: "transposed", "reversed_order", …
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::Transposed => "transposed",
            Self::ReversedOrder => "reversed_order",
            Self::DegreesForRadians => "degrees_for_radians",
            Self::FullAngle => "full_angle",
            Self::EulerOrder => "euler_order",
            Self::NoDivide => "no_divide",
            Self::DepthRange => "depth_range",
            Self::PixelY => "pixel_y",
            Self::PixelCentres => "pixel_centres",
        }
    }

    /// The mistake with this id, if any.
    #[must_use]
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.id() == id)
    }

    /// One sentence that explains the mistake to the student.
    #[must_use]
    pub fn sentence(self) -> &'static str {
        match self {
            Self::Transposed => {
                "This is the transpose: with column vectors (p' = M · p) the translation goes in the last column and R(q) has 2bc − 2ad in row 1, column 2."
            }
            Self::ReversedOrder => {
                "The factors are in the reverse order: the product does not commute, and with column vectors the rightmost factor acts first (a world-space step is Δq · q, a local one q · Δq)."
            }
            Self::DegreesForRadians => {
                "The angle went into sin, cos or tan in degrees while the function expects radians: convert with θ · π / 180 first."
            }
            Self::FullAngle => {
                "The whole angle θ was used where the half angle belongs: q = cos(θ/2) + sin(θ/2) · n, and the projection uses tan(fovy / 2)."
            }
            Self::EulerOrder => {
                "The rotations are composed in another order: the course uses R = Ry(yaw) · Rx(pitch) · Rz(roll), q = qy · qx · qz, roll acting first."
            }
            Self::NoDivide => {
                "The perspective divide is missing: normalized coordinates are (x_C, y_C, z_C) / w_C."
            }
            Self::DepthRange => {
                "This uses the other depth range: [−1, 1] (OpenGL) maps near to −1, [0, 1] (Vulkan, WebGPU) maps near to 0."
            }
            Self::PixelY => {
                "Pixel y is flipped the wrong way: with row 0 at the top, y_s = (S_h − 1)/2 · (1 − y_n)."
            }
            Self::PixelCentres => {
                "The screen was scaled by S_w and S_h: pixel centres lie on integers from 0 to S_w − 1, so the factor is (S_w − 1)/2."
            }
        }
    }
}
