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
//!
//! # Showing a 3D view in egui
//!
//! Render each view into its own [`ViewTarget`] and show its colour texture as an egui image:
//! the view gets its own depth buffer and, if wanted, multisampling, whatever eframe's pass
//! has; it is redrawn only when its [`DrawList`] or size changes; and egui_kittest, which has no
//! depth attachment, renders the same pixels as the app. In the app's `ui`, with
//! `frame.wgpu_render_state()`:
//!
//! ```text
//! // Once per target format (shared), and once per view id:
//! let format = TargetFormat::texture(4).supported(&rs.adapter);     // Rgba8Unorm, Depth24Plus
//! let pipelines = ScenePipelines::new(&rs.device, format);
//! let renderer = SceneRenderer::with_pipelines(&rs.device, &pipelines);
//! let target = ViewTarget::new(&rs.device, format, size_px);
//! let id = rs.renderer.write().register_native_texture(&rs.device, target.color_view(), Nearest);
//! // Each frame, for each view (size_px = the rect's size × pixels_per_point, rounded):
//! if target.resize(&rs.device, size_px) {
//!     rs.renderer.write().update_egui_texture_from_wgpu_texture(&rs.device, target.color_view(), Nearest, id);
//! }
//! if list != last_list || resized { renderer.render(&rs.device, &rs.queue, &list, &target, clear); }
//! ui.put(rect, egui::Image::new(egui::load::SizedTexture::new(id, rect.size())));
//! ```
//!
//! Drawing inside egui's own pass (a paint callback calling [`SceneRenderer::prepare`] and
//! [`SceneRenderer::paint`]) works too, with pipelines for eframe's target format, its depth
//! format (`depth_buffer: 24`, or `None` in egui_kittest) and one sample.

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
