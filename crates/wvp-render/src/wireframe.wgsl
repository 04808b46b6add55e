// Wireframe of an object: edges as a line list, vertices as small screen-space squares.
//
// Conventions (as in the crate docs): column vectors, p_clip = clip_from_object * p_object;
// wgpu clip space, so after the hardware's divide by w: x, y in [-1, 1] with y up, z in [0, 1].
//
// Only WebGL2-safe features: one uniform buffer, vertex attributes, instancing, no storage buffers.

// Mirrors `FrameUniforms` in uniforms.rs; a test checks the two layouts field by field.
struct FrameUniforms {
    clip_from_object: mat4x4<f32>,
    line_color: vec4<f32>,
    vertex_color: vec4<f32>,
    // Size of the viewport in physical pixels: turns a marker size in pixels into NDC.
    viewport_px: vec2<f32>,
    marker_px: f32,
    _padding: f32,
};

@group(0) @binding(0) var<uniform> frame: FrameUniforms;

@vertex
fn vs_line(@location(0) p_object: vec3<f32>) -> @builtin(position) vec4<f32> {
    // The clip-space position goes to the GPU as is. Dividing by w here would be wrong for an
    // edge with one end behind the camera (w < 0 flips it through the centre of the screen);
    // the hardware clips the segment against the frustum in homogeneous space first.
    return frame.clip_from_object * vec4<f32>(p_object, 1.0);
}

@fragment
fn fs_line() -> @location(0) vec4<f32> {
    return frame.line_color;
}

// One instance per vertex; a 4-vertex triangle strip makes its square.
@vertex
fn vs_marker(
    @builtin(vertex_index) corner_index: u32,
    @location(0) p_object: vec3<f32>,
) -> @builtin(position) vec4<f32> {
    let p_clip = frame.clip_from_object * vec4<f32>(p_object, 1.0);
    // Strip order (-1,-1), (1,-1), (-1,1), (1,1).
    let corner = vec2<f32>(f32(corner_index & 1u), f32(corner_index >> 1u)) * 2.0 - 1.0;
    // NDC spans 2 units across the viewport, so half a side of marker_px pixels is
    // marker_px / viewport_px in NDC. Scaling by w keeps that size after the divide.
    // All four corners share the vertex's w, so a vertex behind the camera (w <= 0)
    // gives a square that the clipper drops entirely.
    let offset_ndc = corner * frame.marker_px / frame.viewport_px;
    return vec4<f32>(p_clip.xy + offset_ndc * p_clip.w, p_clip.zw);
}

@fragment
fn fs_marker() -> @location(0) vec4<f32> {
    return frame.vertex_color;
}
