//! The uniform blocks of the two shaders (`wireframe.wgsl`, `scene.wgsl`), and the layouts that
//! bind each as the one bind group of its pipeline.

use bytemuck::{Pod, Zeroable};

use crate::frame::WireframeFrame;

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

/// The uniform block of `scene.wgsl`, byte for byte (96 bytes, 16-byte aligned); a test checks
/// each field's offset against naga's layout of the WGSL.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct SceneUniforms {
    /// World to wgpu clip space, column-major (see the crate docs).
    pub clip_from_world: [[f32; 4]; 4],
    /// The camera, homogeneous, from [`camera_of`]: markers take their depth from the side of a
    /// sphere of their own radius that faces it.
    pub eye: [f32; 4],
    /// Viewport width and height in physical pixels, at least 1 each.
    pub viewport_px: [f32; 2],
    /// Rounds the struct up to a multiple of 16 bytes, as WGSL does implicitly.
    pub _padding: [f32; 2],
}

impl SceneUniforms {
    /// The uniforms for `clip_from_world` in a viewport of `viewport_px` physical pixels.
    ///
    /// A viewport side under 1 pixel (or NaN) becomes 1, so the shader never divides by zero.
    #[must_use]
    pub fn new(clip_from_world: [[f32; 4]; 4], viewport_px: [f32; 2]) -> Self {
        Self {
            clip_from_world,
            eye: camera_of(clip_from_world),
            viewport_px: viewport_px.map(|v| if v >= 1.0 { v } else { 1.0 }),
            _padding: [0.0; 2],
        }
    }
}

fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// The camera of a clip matrix, homogeneous: the world point whose clip x, y and w are 0,
/// scaled to (eye, 1) for a perspective; for a parallel projection (where that point is at
/// infinity) the unit direction towards the viewer, with 0 as its fourth component (the one
/// along which clip z decreases). Zero when the matrix has no such point (degenerate, NaN).
#[must_use]
pub fn camera_of(clip_from_world: [[f32; 4]; 4]) -> [f32; 4] {
    let m = clip_from_world.map(|c| c.map(f64::from));
    let row = |r: usize| [m[0][r], m[1][r], m[2][r], m[3][r]];
    let (x, y, w) = (row(0), row(1), row(3));
    // The null vector of the rows x, y, w: the 4D cross product of the three.
    let minor = |skip: usize| {
        let pick = |v: [f64; 4]| {
            let mut out = [0.0; 3];
            let mut k = 0;
            for (i, value) in v.into_iter().enumerate() {
                if i != skip {
                    out[k] = value;
                    k += 1;
                }
            }
            out
        };
        det3(pick(x), pick(y), pick(w))
    };
    let e = [minor(0), -minor(1), minor(2), -minor(3)];
    let xyz = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
    if !(e.iter().all(|v| v.is_finite()) && (xyz > 0.0 || e[3] != 0.0)) {
        return [0.0; 4];
    }
    if e[3].abs() > 1e-9 * xyz {
        let eye = [e[0] / e[3], e[1] / e[3], e[2] / e[3], 1.0];
        return eye.map(|v| v as f32);
    }
    let z = row(2);
    let dir = [e[0] / xyz, e[1] / xyz, e[2] / xyz];
    let dz = z[0] * dir[0] + z[1] * dir[1] + z[2] * dir[2];
    let sign = if dz > 0.0 { -1.0 } else { 1.0 };
    [dir[0] * sign, dir[1] * sign, dir[2] * sign, 0.0].map(|v| v as f32)
}

/// The layouts of a pipeline whose one bind group is a uniform buffer of `size` bytes at
/// binding 0, read by the vertex and the fragment stage: both renderers' shape.
pub(crate) fn uniform_layouts(
    device: &wgpu::Device,
    label: &str,
    size: wgpu::BufferAddress,
) -> (wgpu::BindGroupLayout, wgpu::PipelineLayout) {
    let bind_group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(size),
            },
            count: None,
        }],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(&bind_group_layout)],
        immediate_size: 0,
    });
    (bind_group_layout, pipeline_layout)
}
