//! A wgpu wireframe renderer for the explorer's 3D views.
//!
//! It draws an object's edges (a line list) and optional vertex markers from a `clip_from_object`
//! matrix that the maths core computed: the GPU is fed the very matrix the tables show, so the
//! picture and the numbers cannot disagree. It knows nothing of egui; the app's glue calls
//! [`WireframeRenderer::prepare`] and [`WireframeRenderer::paint`] from a paint callback, and
//! tests render offscreen through the same two functions ([`WireframeRenderer::render`]).
//!
//! # Conventions
//!
//! | what | convention |
//! | --- | --- |
//! | vectors | column vectors, `p_clip = clip_from_object * p_object` |
//! | matrices | `[[f32; 4]; 4]`, column-major: `m[c]` is column `c`, as glam's `to_cols_array_2d` |
//! | clip space | wgpu's: after the divide by w, x and y in [-1, 1] with y up, z in [0, 1] |
//! | framebuffer | y down, pixel `(0, 0)` at the top left, pixel centres at `+0.5` |
//!
//! An OpenGL-style projection (z in [-1, 1]) must be converted before it reaches this crate; the
//! core shows that conversion as a step of its own.
//!
//! The shader divides nothing by w: clip-space positions go to the GPU as they are and the
//! hardware clips each segment against the frustum, which is what keeps an edge with one end
//! behind the camera correct.
//!
//! Only features of `wgpu::Limits::downlevel_webgl2_defaults()` are used (one uniform buffer,
//! vertex attributes, instancing, 1-pixel lines), so the web build's WebGL2 fallback draws the
//! same picture.

mod buffer;
mod frame;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
mod renderer;
mod uniforms;

pub use frame::WireframeFrame;
#[cfg(not(target_arch = "wasm32"))]
pub use offscreen::{RenderError, RgbaImage, render_offscreen};
pub use renderer::{RenderTarget, WireframeRenderer};
pub use uniforms::FrameUniforms;

/// The WGSL source of the wireframe shader (entry points `vs_line`, `fs_line`, `vs_marker`,
/// `fs_marker`), exposed so that tests can validate it without a GPU.
pub const WIREFRAME_WGSL: &str = include_str!("wireframe.wgsl");
