//! wgpu renderers for the explorer's 3D views; knows nothing of egui.
//!
//! Two renderers, both fed matrices that the maths core computed, so the picture and the
//! numbers cannot disagree:
//!
//! - [`SceneRenderer`] draws any [`DrawList`]: anti-aliased lines of any width (quads expanded
//!   on screen, clipped at the near plane before the divide), round markers, filled triangles
//!   with per-vertex colour and alpha, depth-tested, into any target. [`DrawList::add_figure`]
//!   turns a core [`wvp_core::views::Figure`] into a list, with the app's colour for each role.
//!   [`ViewTarget`] is a view's own colour + depth (+ multisampled) texture, to show as an egui
//!   image.
//! - [`WireframeRenderer`] draws an object's edges as 1-pixel lines and its vertices as squares
//!   from a `clip_from_object` matrix: the camera view of the starship.
//!
//! Both record their draws through `prepare(device, queue, …, viewport)` then `paint(pass)`, so
//! the same code runs inside an egui paint callback and offscreen; tests render offscreen
//! through the same calls ([`offscreen`]).
//!
//! # Conventions
//!
//! | what | convention |
//! | --- | --- |
//! | vectors | column vectors, `p_clip = clip_from_world * p_world` |
//! | matrices | `[[f32; 4]; 4]`, column-major: `m[c]` is column `c`, as glam's `to_cols_array_2d` |
//! | clip space | wgpu's: after the divide by w, x and y in [-1, 1] with y up, z in [0, 1] |
//! | framebuffer | y down, pixel `(0, 0)` at the top left, pixel centres at `+0.5` |
//! | colours | premultiplied RGBA, written as given (egui's targets and textures are not sRGB) |
//!
//! An OpenGL-style projection (z in [-1, 1]) must be converted before it reaches this crate; the
//! core shows that conversion as a step of its own.
//!
//! Only features of `wgpu::Limits::downlevel_webgl2_defaults()` are used (one uniform buffer,
//! vertex and instance attributes, no storage buffers, WGSL that translates to GLSL ES 3.00),
//! so the web build's WebGL2 fallback draws the same picture.

mod buffer;
mod draw;
mod frame;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
mod renderer;
mod scene_renderer;
mod target;
mod uniforms;

pub use draw::{ColorVertex, DrawList, LineInstance, PointInstance, Style};
pub use frame::WireframeFrame;
#[cfg(not(target_arch = "wasm32"))]
pub use offscreen::{Headless, RenderError, RgbaImage, render_offscreen, render_scene_offscreen};
pub use renderer::{RenderTarget, WireframeRenderer};
pub use scene_renderer::{SCENE_WGSL, ScenePipelines, SceneRenderer};
pub use target::{TargetFormat, ViewTarget};
pub use uniforms::{FrameUniforms, SceneUniforms, camera_of};

/// The WGSL source of the wireframe shader (entry points `vs_line`, `fs_line`, `vs_marker`,
/// `fs_marker`), exposed so that tests can validate it without a GPU.
pub const WIREFRAME_WGSL: &str = include_str!("wireframe.wgsl");
