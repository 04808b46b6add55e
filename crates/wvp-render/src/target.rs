//! A view's own render target: a colour texture to show (e.g. as an egui image), with its own
//! depth buffer and optional multisampling, recreated when the view's size changes.

/// The formats a pipeline is built for and a target is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TargetFormat {
    /// The colour attachment's format.
    pub color: wgpu::TextureFormat,
    /// The depth attachment's format; `None` for a pass without one (no depth test).
    pub depth: Option<wgpu::TextureFormat>,
    /// Samples per pixel: 1, or 4 for multisampling (WebGL2 and every wgpu backend offer 4 for
    /// these formats; check with [`TargetFormat::supported`]).
    pub sample_count: u32,
}

impl TargetFormat {
    /// What a [`ViewTarget`] shown through egui needs: `Rgba8Unorm` (egui-wgpu's
    /// `register_native_texture` wants exactly that, and samples it as gamma-encoded, as these
    /// pipelines write it), `Depth24Plus`, and `sample_count` samples.
    #[must_use]
    pub fn texture(sample_count: u32) -> Self {
        Self {
            color: wgpu::TextureFormat::Rgba8Unorm,
            depth: Some(wgpu::TextureFormat::Depth24Plus),
            sample_count,
        }
    }

    /// This format with the sample count lowered to the largest one the adapter supports
    /// for both attachments, among `sample_count`, 4, 2, 1.
    #[must_use]
    pub fn supported(self, adapter: &wgpu::Adapter) -> Self {
        let ok = |format: wgpu::TextureFormat, n: u32| {
            adapter
                .get_texture_format_features(format)
                .flags
                .sample_count_supported(n)
        };
        let sample_count = [self.sample_count, 4, 2, 1]
            .into_iter()
            .filter(|&n| n <= self.sample_count.max(1))
            .find(|&n| n == 1 || (ok(self.color, n) && self.depth.is_none_or(|d| ok(d, n))))
            .unwrap_or(1);
        Self {
            sample_count,
            ..self
        }
    }
}

/// The textures one view renders into.
///
/// [`Self::color_view`] is the finished, single-sampled image (a `TEXTURE_BINDING` and
/// `COPY_SRC` texture, so it can be shown or read back); with multisampling the pass draws into
/// a hidden multisampled texture and resolves into it. The depth buffer is cleared every pass
/// and never stored.
pub struct ViewTarget {
    format: TargetFormat,
    size: [u32; 2],
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    multisampled: Option<wgpu::TextureView>,
    depth: Option<wgpu::TextureView>,
    generation: u64,
}

fn texture(
    device: &wgpu::Device,
    label: &str,
    size: [u32; 2],
    format: wgpu::TextureFormat,
    sample_count: u32,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

impl ViewTarget {
    /// Textures of `format` and `size` = [width, height] physical pixels, each side clamped to
    /// 1..=`max_texture_dimension_2d` of the device.
    #[must_use]
    pub fn new(device: &wgpu::Device, format: TargetFormat, size: [u32; 2]) -> Self {
        let size = clamp_size(device, size);
        let samples = format.sample_count.max(1);
        let color = texture(
            device,
            "wvp-render view colour",
            size,
            format.color,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let multisampled = (samples > 1).then(|| {
            texture(
                device,
                "wvp-render view colour (multisampled)",
                size,
                format.color,
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let depth = format.depth.map(|depth| {
            texture(
                device,
                "wvp-render view depth",
                size,
                depth,
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&wgpu::TextureViewDescriptor::default())
        });
        Self {
            format: TargetFormat {
                sample_count: samples,
                ..format
            },
            size,
            color_view: color.create_view(&wgpu::TextureViewDescriptor::default()),
            color,
            multisampled,
            depth,
            generation: 0,
        }
    }

    /// Recreates the textures if `size` (clamped as in [`Self::new`]) differs from the current
    /// one; returns whether it did, in which case a texture registered elsewhere (egui) must be
    /// registered again with the new [`Self::color_view`].
    pub fn resize(&mut self, device: &wgpu::Device, size: [u32; 2]) -> bool {
        if clamp_size(device, size) == self.size {
            return false;
        }
        let generation = self.generation.wrapping_add(1);
        *self = Self::new(device, self.format, size);
        self.generation = generation;
        true
    }

    /// The formats.
    #[must_use]
    pub fn format(&self) -> TargetFormat {
        self.format
    }

    /// [width, height] in physical pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// Counts the recreations by [`Self::resize`], to tell when to re-register the texture.
    #[must_use]
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The finished image's texture.
    #[must_use]
    pub fn color_texture(&self) -> &wgpu::Texture {
        &self.color
    }

    /// The finished image, single-sampled: what egui shows.
    #[must_use]
    pub fn color_view(&self) -> &wgpu::TextureView {
        &self.color_view
    }

    /// Begins a render pass on this target, cleared to `clear` (RGBA in [0, 1], premultiplied)
    /// and to depth 1.
    pub fn begin_pass<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        clear: [f32; 4],
    ) -> wgpu::RenderPass<'e> {
        let [r, g, b, a] = clear.map(f64::from);
        let (view, resolve_target, store) = match &self.multisampled {
            Some(ms) => (ms, Some(&self.color_view), wgpu::StoreOp::Discard),
            None => (&self.color_view, None, wgpu::StoreOp::Store),
        };
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("wvp-render view"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store,
                },
            })],
            depth_stencil_attachment: self.depth.as_ref().map(cleared_depth),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }
}

/// A depth attachment cleared to the far plane (1.0) and not kept after the pass: the renderers
/// test depth within one pass only.
pub(crate) fn cleared_depth(
    view: &wgpu::TextureView,
) -> wgpu::RenderPassDepthStencilAttachment<'_> {
    wgpu::RenderPassDepthStencilAttachment {
        view,
        depth_ops: Some(wgpu::Operations {
            load: wgpu::LoadOp::Clear(1.0),
            store: wgpu::StoreOp::Discard,
        }),
        stencil_ops: None,
    }
}

fn clamp_size(device: &wgpu::Device, size: [u32; 2]) -> [u32; 2] {
    let max = device.limits().max_texture_dimension_2d.max(1);
    size.map(|s| s.clamp(1, max))
}
