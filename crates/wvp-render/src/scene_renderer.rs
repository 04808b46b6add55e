//! The general renderer of the 3D views: anti-aliased lines of any width, round markers and
//! filled (optionally translucent) triangles, depth-tested, from a [`DrawList`].

use std::mem::offset_of;

use crate::buffer::GrowableBuffer;
use crate::draw::{ColorVertex, DrawList, LineInstance, PointInstance};
use crate::target::{TargetFormat, ViewTarget};
use crate::uniforms::{SceneUniforms, uniform_layouts};

/// The WGSL source of the scene shader (entry points `vs_line`, `fs_line_core`,
/// `fs_line_fringe`, `vs_point`, `fs_point_core`, `fs_point_fringe`, `vs_triangle`,
/// `fs_triangle`), exposed so that tests can validate it without a GPU.
pub const SCENE_WGSL: &str = include_str!("scene.wgsl");

/// Corners of a line's or a marker's quad: a triangle strip of two triangles.
const QUAD_CORNERS: u32 = 4;

/// The render pipelines for one [`TargetFormat`]: built once, shared by every view drawn into
/// targets of that format through [`SceneRenderer::with_pipelines`]. wgpu's handles are
/// reference-counted, so a clone shares the GPU objects and costs a few reference counts.
#[derive(Clone, Debug)]
pub struct ScenePipelines {
    format: TargetFormat,
    bind_group_layout: wgpu::BindGroupLayout,
    line_cores: wgpu::RenderPipeline,
    line_fringes: wgpu::RenderPipeline,
    point_cores: wgpu::RenderPipeline,
    point_fringes: wgpu::RenderPipeline,
    opaque_triangles: wgpu::RenderPipeline,
    translucent_triangles: wgpu::RenderPipeline,
}

struct Factory<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    shader: &'a wgpu::ShaderModule,
    format: TargetFormat,
}

impl Factory<'_> {
    fn create(
        &self,
        label: &str,
        entry: (&str, &str),
        buffer: wgpu::VertexBufferLayout<'_>,
        topology: wgpu::PrimitiveTopology,
        depth_write: bool,
    ) -> wgpu::RenderPipeline {
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(entry.0),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[Some(buffer)],
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    // Quads face the screen, and a triangle of the frustum must show from
                    // inside and outside alike.
                    cull_mode: None,
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: self.format.depth.map(|format| wgpu::DepthStencilState {
                    format,
                    depth_write_enabled: Some(depth_write),
                    // LessEqual: a marker drawn after the lines that end at its vertex wins.
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: self.format.sample_count.max(1),
                    ..wgpu::MultisampleState::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(entry.1),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: self.format.color,
                        // egui's colours are premultiplied; opaque ones are written as they are.
                        blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}

fn attribute(
    format: wgpu::VertexFormat,
    offset: usize,
    shader_location: u32,
) -> wgpu::VertexAttribute {
    wgpu::VertexAttribute {
        format,
        offset: offset as wgpu::BufferAddress,
        shader_location,
    }
}

fn stride<T>() -> wgpu::BufferAddress {
    size_of::<T>() as wgpu::BufferAddress
}

impl ScenePipelines {
    /// Compiles the shader and builds the pipelines for targets of `format`.
    #[must_use]
    pub fn new(device: &wgpu::Device, format: TargetFormat) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("wvp-render scene"),
            source: wgpu::ShaderSource::Wgsl(SCENE_WGSL.into()),
        });
        let (bind_group_layout, layout) =
            uniform_layouts(device, "wvp-render scene", stride::<SceneUniforms>());
        let factory = Factory {
            device,
            layout: &layout,
            shader: &shader,
            format,
        };

        use wgpu::VertexFormat::{Float32, Float32x3, Unorm8x4};
        let line_attributes = [
            attribute(Float32x3, offset_of!(LineInstance, a), 0),
            attribute(Float32x3, offset_of!(LineInstance, b), 1),
            attribute(Unorm8x4, offset_of!(LineInstance, color_a), 2),
            attribute(Unorm8x4, offset_of!(LineInstance, color_b), 3),
            attribute(Float32, offset_of!(LineInstance, width_px), 4),
        ];
        let point_attributes = [
            attribute(Float32x3, offset_of!(PointInstance, position), 0),
            attribute(Unorm8x4, offset_of!(PointInstance, color), 1),
            attribute(Float32, offset_of!(PointInstance, size_px), 2),
        ];
        let triangle_attributes = [
            attribute(Float32x3, offset_of!(ColorVertex, position), 0),
            attribute(Unorm8x4, offset_of!(ColorVertex, color), 1),
        ];
        let instances = |array_stride, attributes| wgpu::VertexBufferLayout {
            array_stride,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes,
        };
        let triangles = wgpu::VertexBufferLayout {
            array_stride: stride::<ColorVertex>(),
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &triangle_attributes,
        };
        let strip = wgpu::PrimitiveTopology::TriangleStrip;
        let list = wgpu::PrimitiveTopology::TriangleList;
        let lines = || instances(stride::<LineInstance>(), &line_attributes);
        let points = || instances(stride::<PointInstance>(), &point_attributes);
        Self {
            format,
            line_cores: factory.create(
                "wvp-render line cores",
                ("vs_line", "fs_line_core"),
                lines(),
                strip,
                true,
            ),
            line_fringes: factory.create(
                "wvp-render line fringes",
                ("vs_line", "fs_line_fringe"),
                lines(),
                strip,
                false,
            ),
            point_cores: factory.create(
                "wvp-render point cores",
                ("vs_point", "fs_point_core"),
                points(),
                strip,
                true,
            ),
            point_fringes: factory.create(
                "wvp-render point fringes",
                ("vs_point", "fs_point_fringe"),
                points(),
                strip,
                false,
            ),
            opaque_triangles: factory.create(
                "wvp-render opaque triangles",
                ("vs_triangle", "fs_triangle"),
                triangles.clone(),
                list,
                true,
            ),
            // Drawn last, tested against the depth of everything else but writing none, so
            // that a face in front tints what is behind it and hides nothing.
            translucent_triangles: factory.create(
                "wvp-render translucent triangles",
                ("vs_triangle", "fs_triangle"),
                triangles,
                list,
                false,
            ),
            bind_group_layout,
        }
    }

    /// The formats these pipelines draw into.
    #[must_use]
    pub fn format(&self) -> TargetFormat {
        self.format
    }
}

/// Sizes of the last prepared frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Counts {
    lines: u32,
    points: u32,
    opaque_vertices: u32,
    translucent_vertices: u32,
}

/// Draws a [`DrawList`]: one instance per view.
///
/// Each instance owns its uniform and vertex buffers, so several views on one page (observer,
/// gimbal, quaternion…) each keep their own instance (keyed by the view's id, e.g. in a
/// `HashMap<egui::Id, SceneRenderer>`), sharing one [`ScenePipelines`] per target format. Each frame: [`Self::prepare`] uploads, [`Self::paint`]
/// records the draws into a pass on a target of the pipelines' format. [`Self::encode`] and
/// [`Self::render`] do both into a [`ViewTarget`].
///
/// Draw order: opaque triangles; the fully covered pixels of lines, then of markers (writing
/// depth); the anti-aliased edge pixels of lines, then of markers (blended, not writing depth);
/// translucent triangles (blended, not writing depth). Everything is depth-tested when the
/// format has depth. A marker's depth is that of the front of a sphere of its own radius, so
/// the lines ending at its point do not cut into it.
pub struct SceneRenderer {
    pipelines: ScenePipelines,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    lines: GrowableBuffer,
    points: GrowableBuffer,
    triangles: GrowableBuffer,
    /// The triangles re-ordered, opaque first; kept to reuse its allocation.
    scratch: Vec<ColorVertex>,
    counts: Counts,
}

impl SceneRenderer {
    /// A renderer with pipelines of its own for `format`.
    #[must_use]
    pub fn new(device: &wgpu::Device, format: TargetFormat) -> Self {
        Self::with_pipelines(device, &ScenePipelines::new(device, format))
    }

    /// A renderer that shares `pipelines` (compiled once per format) with other views.
    #[must_use]
    pub fn with_pipelines(device: &wgpu::Device, pipelines: &ScenePipelines) -> Self {
        let pipelines = pipelines.clone();
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("wvp-render scene uniforms"),
            size: stride::<SceneUniforms>(),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("wvp-render scene"),
            layout: &pipelines.bind_group_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let vertex = wgpu::BufferUsages::VERTEX;
        Self {
            pipelines,
            uniforms,
            bind_group,
            lines: GrowableBuffer::new(device, "wvp-render lines", vertex),
            points: GrowableBuffer::new(device, "wvp-render points", vertex),
            triangles: GrowableBuffer::new(device, "wvp-render triangles", vertex),
            scratch: Vec::new(),
            counts: Counts::default(),
        }
    }

    /// The pipelines (and so the target format) this renderer draws with.
    #[must_use]
    pub fn pipelines(&self) -> &ScenePipelines {
        &self.pipelines
    }

    /// Uploads `list` for the next [`Self::paint`] into a viewport of `viewport_px` physical
    /// pixels (width, height), growing the GPU buffers when the list outgrew them. A list with
    /// a non-finite matrix draws nothing.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        list: &DrawList,
        viewport_px: [f32; 2],
    ) {
        let uniforms = SceneUniforms::new(list.clip_from_world, viewport_px);
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
        if !list.clip_from_world.iter().flatten().all(|v| v.is_finite()) {
            self.counts = Counts::default();
            return;
        }

        self.scratch.clear();
        let opaque = |t: &&[ColorVertex]| t.iter().all(|v| v.color[3] == u8::MAX);
        let triangles = || list.triangles.chunks_exact(3);
        self.scratch
            .extend(triangles().filter(opaque).flatten().copied());
        let opaque_vertices = self.scratch.len();
        self.scratch
            .extend(triangles().filter(|t| !opaque(t)).flatten().copied());

        self.lines
            .write(device, queue, bytemuck::cast_slice(&list.lines));
        self.points
            .write(device, queue, bytemuck::cast_slice(&list.points));
        self.triangles
            .write(device, queue, bytemuck::cast_slice(&self.scratch));
        let count = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        self.counts = Counts {
            lines: count(list.lines.len()),
            points: count(list.points.len()),
            opaque_vertices: count(opaque_vertices),
            translucent_vertices: count(self.scratch.len() - opaque_vertices),
        };
    }

    /// Records the draws of the last prepared list into `pass`, whose attachments have the
    /// pipelines' formats. The pass's viewport is the view's viewport.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        let c = self.counts;
        let p = &self.pipelines;
        pass.set_bind_group(0, &self.bind_group, &[]);
        let triangle_bytes =
            u64::from(c.opaque_vertices + c.translucent_vertices) * stride::<ColorVertex>();
        if c.opaque_vertices > 0 {
            pass.set_pipeline(&p.opaque_triangles);
            pass.set_vertex_buffer(0, self.triangles.slice(triangle_bytes));
            pass.draw(0..c.opaque_vertices, 0..1);
        }
        let line_bytes = u64::from(c.lines) * stride::<LineInstance>();
        let point_bytes = u64::from(c.points) * stride::<PointInstance>();
        for (lines, points) in [
            (&p.line_cores, &p.point_cores),
            (&p.line_fringes, &p.point_fringes),
        ] {
            if c.lines > 0 {
                pass.set_pipeline(lines);
                pass.set_vertex_buffer(0, self.lines.slice(line_bytes));
                pass.draw(0..QUAD_CORNERS, 0..c.lines);
            }
            if c.points > 0 {
                pass.set_pipeline(points);
                pass.set_vertex_buffer(0, self.points.slice(point_bytes));
                pass.draw(0..QUAD_CORNERS, 0..c.points);
            }
        }
        if c.translucent_vertices > 0 {
            pass.set_pipeline(&p.translucent_triangles);
            pass.set_vertex_buffer(0, self.triangles.slice(triangle_bytes));
            let start = c.opaque_vertices;
            pass.draw(start..start + c.translucent_vertices, 0..1);
        }
    }

    /// Prepares `list` for `target`'s size and records a pass that clears the target to `clear`
    /// (premultiplied RGBA in [0, 1]) and draws it, into `encoder`: e.g. egui-wgpu's encoder in
    /// a callback's `prepare`, so the image is ready before egui's own pass samples it.
    ///
    /// `target` must have the pipelines' format.
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        list: &DrawList,
        target: &ViewTarget,
        clear: [f32; 4],
    ) {
        let [w, h] = target.size();
        self.prepare(device, queue, list, [w as f32, h as f32]);
        let mut pass = target.begin_pass(encoder, clear);
        self.paint(&mut pass);
    }

    /// [`Self::encode`] with an encoder of its own, submitted to `queue`.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        list: &DrawList,
        target: &ViewTarget,
        clear: [f32; 4],
    ) -> wgpu::SubmissionIndex {
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("wvp-render view"),
        });
        self.encode(device, queue, &mut encoder, list, target, clear);
        queue.submit([encoder.finish()])
    }
}
