//! The wireframe renderer: GPU resources created once, refilled from a [`WireframeFrame`] each
//! frame, drawn into whatever render pass the caller has open.

use crate::buffer::GrowableBuffer;
use crate::target::cleared_depth;
use crate::uniforms::uniform_layouts;
use crate::{FrameUniforms, WIREFRAME_WGSL, WireframeFrame};

/// Vertices of one marker: a triangle strip of two triangles.
const MARKER_CORNERS: u32 = 4;

/// Draws a [`WireframeFrame`]: its edges as 1-pixel lines and its vertices as square markers.
///
/// Create it once per colour/depth format, then each frame call [`Self::prepare`] (uploads) and,
/// inside a render pass on a target of those formats, [`Self::paint`]. [`Self::render`] does both
/// into a texture view, for offscreen use.
///
/// The wireframe neither tests nor writes depth: a wireframe shows hidden edges too, as the
/// tables list every vertex. The depth format only has to match the render pass's attachment.
/// The pipelines are single-sampled.
pub struct WireframeRenderer {
    line_pipeline: wgpu::RenderPipeline,
    marker_pipeline: wgpu::RenderPipeline,
    uniform_buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    positions: GrowableBuffer,
    indices: GrowableBuffer,
    vertex_count: u32,
    index_count: u32,
    draw_markers: bool,
}

/// Where [`WireframeRenderer::render`] draws: a colour view (and a depth view if the renderer
/// was created with a depth format), cleared first.
pub struct RenderTarget<'a> {
    /// The colour attachment, of the renderer's colour format; the viewport is its whole size.
    pub color: &'a wgpu::TextureView,
    /// The depth attachment, of the renderer's depth format; `None` if it has none.
    pub depth: Option<&'a wgpu::TextureView>,
    /// The colour the target is cleared to, RGBA in [0, 1].
    pub clear: [f32; 4],
}

impl WireframeRenderer {
    /// Creates the pipelines and buffers for targets of `color_format` and, if the render pass
    /// has a depth attachment, `depth_format` (egui with `depth_buffer: 24` uses
    /// `wgpu::TextureFormat::Depth24Plus`).
    #[must_use]
    pub fn new(
        device: &wgpu::Device,
        color_format: wgpu::TextureFormat,
        depth_format: Option<wgpu::TextureFormat>,
    ) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("wvp-render wireframe"),
            source: wgpu::ShaderSource::Wgsl(WIREFRAME_WGSL.into()),
        });

        let (bind_group_layout, pipeline_layout) =
            uniform_layouts(device, "wvp-render wireframe", uniform_size());

        let uniform_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("wvp-render wireframe uniforms"),
            size: uniform_size(),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("wvp-render wireframe"),
            layout: &bind_group_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform_buffer.as_entire_binding(),
            }],
        });

        let pipelines = PipelineFactory {
            device,
            layout: &pipeline_layout,
            shader: &shader,
            color_format,
            depth_format,
        };
        let line_pipeline = pipelines.create(
            "wvp-render edges",
            ("vs_line", wgpu::VertexStepMode::Vertex),
            "fs_line",
            wgpu::PrimitiveTopology::LineList,
        );
        // One instance per vertex: the same position buffer, stepped per instance.
        let marker_pipeline = pipelines.create(
            "wvp-render vertex markers",
            ("vs_marker", wgpu::VertexStepMode::Instance),
            "fs_marker",
            wgpu::PrimitiveTopology::TriangleStrip,
        );

        Self {
            line_pipeline,
            marker_pipeline,
            uniform_buffer,
            bind_group,
            positions: GrowableBuffer::new(
                device,
                "wvp-render vertex positions",
                wgpu::BufferUsages::VERTEX,
            ),
            indices: GrowableBuffer::new(
                device,
                "wvp-render edge indices",
                wgpu::BufferUsages::INDEX,
            ),
            vertex_count: 0,
            index_count: 0,
            draw_markers: false,
        }
    }

    /// Uploads `frame` for the next [`Self::paint`], into a viewport of `viewport_px` physical
    /// pixels (width, height), growing the GPU buffers if the frame has more geometry than before.
    ///
    /// The viewport size only sets the markers' size; the lines need none.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        frame: &WireframeFrame,
        viewport_px: [f32; 2],
    ) {
        let uniforms = FrameUniforms::new(frame, viewport_px);
        queue.write_buffer(&self.uniform_buffer, 0, bytemuck::bytes_of(&uniforms));

        self.positions
            .write(device, queue, bytemuck::cast_slice(&frame.vertices));
        let indices = frame.line_indices();
        self.indices
            .write(device, queue, bytemuck::cast_slice(&indices));

        self.vertex_count = u32::try_from(frame.vertices.len()).unwrap_or(u32::MAX);
        self.index_count = u32::try_from(indices.len()).unwrap_or(u32::MAX);
        self.draw_markers = uniforms.marker_px > 0.0;
    }

    /// Records the draws of the last prepared frame into `pass`, whose attachments have the
    /// formats given to [`Self::new`]. The pass's viewport is the picture's viewport.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        if self.vertex_count == 0 {
            return;
        }
        let positions = self
            .positions
            .slice(wgpu::BufferAddress::from(self.vertex_count) * vertex_stride());
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_vertex_buffer(0, positions);

        if self.index_count > 0 {
            let index_bytes = wgpu::BufferAddress::from(self.index_count) * size_of::<u32>() as u64;
            pass.set_pipeline(&self.line_pipeline);
            pass.set_index_buffer(self.indices.slice(index_bytes), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.index_count, 0, 0..1);
        }
        // After the edges, so that each marker covers the ends of the lines it joins.
        if self.draw_markers {
            pass.set_pipeline(&self.marker_pipeline);
            pass.draw(0..MARKER_CORNERS, 0..self.vertex_count);
        }
    }

    /// Prepares `frame` and draws it into `target` in a render pass of its own, submitted to
    /// `queue`: the offscreen twin of an egui paint callback, going through the same
    /// [`Self::prepare`] and [`Self::paint`].
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        frame: &WireframeFrame,
        target: &RenderTarget<'_>,
    ) -> wgpu::SubmissionIndex {
        let texture = target.color.texture();
        self.prepare(
            device,
            queue,
            frame,
            [texture.width() as f32, texture.height() as f32],
        );

        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("wvp-render wireframe"),
        });
        {
            let [r, g, b, a] = target.clear.map(f64::from);
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("wvp-render wireframe"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target.color,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: target.depth.map(cleared_depth),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            self.paint(&mut pass);
        }
        queue.submit([encoder.finish()])
    }
}

/// What the two pipelines share; they differ in entry points, step mode and topology.
struct PipelineFactory<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    shader: &'a wgpu::ShaderModule,
    color_format: wgpu::TextureFormat,
    depth_format: Option<wgpu::TextureFormat>,
}

impl PipelineFactory<'_> {
    fn create(
        &self,
        label: &str,
        (vertex_entry, step_mode): (&str, wgpu::VertexStepMode),
        fragment_entry: &str,
        topology: wgpu::PrimitiveTopology,
    ) -> wgpu::RenderPipeline {
        let attributes = wgpu::vertex_attr_array![0 => Float32x3];
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(vertex_entry),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[Some(wgpu::VertexBufferLayout {
                        array_stride: vertex_stride(),
                        step_mode,
                        attributes: &attributes,
                    })],
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    // Markers are drawn from both sides: a vertex's square must not vanish
                    // because the projection mirrored it.
                    cull_mode: None,
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: self.depth_format.map(|format| wgpu::DepthStencilState {
                    format,
                    depth_write_enabled: Some(false),
                    depth_compare: Some(wgpu::CompareFunction::Always),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(fragment_entry),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: self.color_format,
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

fn uniform_size() -> wgpu::BufferAddress {
    size_of::<FrameUniforms>() as wgpu::BufferAddress
}

fn vertex_stride() -> wgpu::BufferAddress {
    size_of::<[f32; 3]>() as wgpu::BufferAddress
}
