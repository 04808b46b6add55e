//! # wvp-core: the course's mathematics as data
//!
//! Quaternions, Euler angles, gimbal lock, world- and local-space rotation, GLM's quaternion API,
//! and the complete World-View-Projection pipeline of the slides' starship example, computed in
//! f64 on glam's `DMat4`/`DVec3`.
//!
//! ## Conventions
//!
//! | what | convention |
//! |---|---|
//! | vectors | column vectors: p' = M · p; composite M = A · B applies B first |
//! | storage | glam's column-major; [`pipeline::rows`] gives the rows as the slides print them |
//! | handedness | right-handed; the camera looks down −z with y up |
//! | Euler angles | R = Ry(yaw) · Rx(pitch) · Rz(roll) (roll acts first) |
//! | quaternions | a + ib + jc + kd, scalar first; glam/GLM store (x, y, z, w) = (b, c, d, a) |
//! | NDC depth | [`projection::DepthRange`]: [−1, 1] (OpenGL, the seed) or [0, 1] (Vulkan, wgpu) |
//! | pixels | Step V, pixel centres on integers; y down (the formula) or y up (the slide's table) |
//! | angles | radians in code, degrees in scene files and the UI |
//!
//! Nothing here panics on user input: degenerate input returns a typed [`MathError`] or
//! [`SceneError`] that names the field, and finite input never comes back as a silent ∞ or NaN.
//! Where a finite result exists it is computed (norms are scaled as `hypot` scales them, the
//! projection's entries are arranged so that no intermediate overflows); where none exists the
//! error says so, naming the step and the inputs that drive it beyond f64
//! (`M_WVP overflows: ship.position[2] = 1e308 with camera.projection.perspective.aspect = 1e-7`).
//! A trace holds finite numbers only: a stage without a finite value is `None` or an `Err`.
//! Functions that return a bare number, vector or matrix, such as [`Quaternion::dot`],
//! [`Quaternion::hamilton`] or [`pipeline::pixel_from_ndc`], evaluate their formula in IEEE
//! arithmetic, and their documentation says where that can overflow.
//!
//! The slides are the specification but not always right: [`notes`] lists every disagreement
//! found, with evidence computed here.

pub use glam;

pub mod camera;
pub mod error;
pub mod euler;
pub mod exercise;
pub mod export;
pub mod format;
pub mod glm;
pub mod incremental;
pub mod notes;
pub mod pipeline;
pub mod projection;
pub mod quaternion;
pub mod scene;
pub mod seed;
pub mod steps;
pub mod transform;
pub mod views;

pub use error::{InputValue, MathError, SceneError};
pub use euler::EulerAngles;
pub use pipeline::{
    MatrixKey, Plane, Planes, ProjectedVertex, StageKey, Trace, VertexTrace, trace, trace_owned,
    trace_partial,
};
pub use projection::DepthRange;
pub use quaternion::Quaternion;
pub use scene::{PixelY, Scene};
