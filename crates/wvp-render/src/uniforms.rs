//! The uniform block shared by every entry point of `wireframe.wgsl`.

use bytemuck::{Pod, Zeroable};

use crate::WireframeFrame;

/// The shader's `FrameUniforms`, byte for byte (112 bytes, 16-byte aligned as WGSL's uniform
/// address space requires); a test checks each field's offset against naga's layout of the WGSL.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FrameUniforms {
    /// Object space to wgpu clip space, column-major (see the crate docs).
    pub clip_from_object: [[f32; 4]; 4],
    /// RGBA of the edges, premultiplied, as written to the target.
    pub line_color: [f32; 4],
    /// RGBA of the vertex markers, premultiplied, as written to the target.
    pub vertex_color: [f32; 4],
    /// Viewport width and height in physical pixels, at least 1 each.
    pub viewport_px: [f32; 2],
    /// Side of a vertex marker in physical pixels.
    pub marker_px: f32,
    /// Rounds the struct up to a multiple of 16 bytes, as WGSL does implicitly.
    pub _padding: f32,
}

impl FrameUniforms {
    /// The uniforms for `frame` drawn into a viewport of `viewport_px` physical pixels.
    ///
    /// A zero-sized viewport is clamped to 1 pixel so that the shader never divides by zero.
    #[must_use]
    pub fn new(frame: &WireframeFrame, viewport_px: [f32; 2]) -> Self {
        Self {
            clip_from_object: frame.clip_from_object,
            line_color: frame.line_color,
            vertex_color: frame.vertex_color,
            viewport_px: viewport_px.map(|v| v.max(1.0)),
            marker_px: frame.marker_px.max(0.0),
            _padding: 0.0,
        }
    }
}
