//! Geometry of the 3D views, as data: what to draw, never how it looks.
//!
//! Every view is a [`Figure`]: a list of [`Primitive`]s (line segments, points or triangles in
//! world coordinates, f64) and [`Label`]s (text anchored at a point). Each primitive carries a
//! [`Role`] that names what it is (a world axis, a frustum edge, a vertex behind the camera, the
//! inner gimbal ring…); the app maps roles to its theme's colours and widths, and wvp-render
//! draws the result. The core computes every point; the app computes none.
//!
//! | module | figure |
//! |---|---|
//! | [`observer`] | world axes, ground grid, ship with its axes, camera with its axes and view volume, rays, flagged vertices |
//! | [`camera_image`] | what the camera sees, drawn through the trace's `gpu.clip_from_object`, and where Step V's pixels fall on it |
//! | [`morph`] | any figure carried through the spaces object → world → view → clip → NDC, continuously |
//! | [`orbit`] | the observer's own camera: orbit, zoom, fit, wgpu `clip_from_world` |
//! | [`screen`] | projection to pixels (wgpu's rasterization convention), rays through pixels, picking |
//! | [`gimbal`] | three nested rings for an Euler order, gimbal lock and the angle that survives it |
//! | [`motion`] | world- versus local-space increments on two copies of a body |
//! | [`arcs`] | the axis-angle picture of a quaternion; slerp versus matrix lerp |
//! | [`describe`] | each view above in words, for screen readers |
//!
//! ## Conventions
//!
//! | what | convention |
//! |---|---|
//! | coordinates | world space, right-handed, y up, f64 (the morph's output is in the chosen space) |
//! | [`Kind::Lines`] | a line list: points 2k and 2k + 1 form segment k |
//! | [`Kind::Triangles`] | a triangle list: points 3k, 3k + 1, 3k + 2 |
//! | [`Kind::Points`] | one marker per point |
//! | angles | radians |
//!
//! Nothing here panics: non-finite or degenerate input gives a [`ViewError`], and points that a
//! step cannot map (the divide by w ≤ 0) are flagged, not moved.

pub mod arcs;
pub mod camera_image;
pub mod describe;
mod error;
mod figure;
pub mod gimbal;
pub mod morph;
pub mod motion;
pub mod observer;
pub mod orbit;
mod role;
pub mod screen;
mod shapes;

pub use error::ViewError;
pub use figure::{Bounds, Figure, Kind, Label, Primitive};
pub use role::{Axis, Body, EulerOrder, FrustumEdges, RingLevel, Role, VertexFlag};
pub use shapes::{arrow, frame_axes, model_edges, nice_step, world_axes};
