//! Rendering a [`WireframeFrame`] or a [`DrawList`] into memory, without a window: for tests,
//! benches and the CLI.
//!
//! Any adapter will do, software ones included (Mesa's lavapipe through Vulkan, llvmpipe through
//! EGL); `WGPU_BACKEND` (e.g. `vulkan`, `gl`) picks the backend, all of them if unset. The device
//! gets `wgpu::Limits::downlevel_webgl2_defaults()`, so a test here also proves the renderer fits
//! the web build's WebGL2 fallback.
//!
//! Native only: it blocks on wgpu's futures, which a browser's main thread cannot do, and a
//! browser's WebGL2 adapter needs a canvas anyway.

use std::sync::mpsc;

use crate::{
    DrawList, RenderTarget, SceneRenderer, TargetFormat, ViewTarget, WireframeFrame,
    WireframeRenderer,
};

/// The colour format of the offscreen target: bytes come back as RGBA, no sRGB conversion.
const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The depth format eframe uses for `depth_buffer: 24`, so that offscreen renders go through the
/// same pipeline configuration as the app.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
const BYTES_PER_PIXEL: u32 = 4;

/// Why an offscreen render failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter on any of the requested backends.
    #[error(
        "no wgpu adapter found: install Mesa's software drivers (Debian: apt-get install \
         mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri); \
         backends tried: {backends:?} (WGPU_BACKEND, all if unset)"
    )]
    NoAdapter {
        /// The backends the instance was created with.
        backends: wgpu::Backends,
        /// wgpu's reason.
        #[source]
        source: wgpu::RequestAdapterError,
    },
    /// `WGPU_BACKEND` names no backend that wgpu knows.
    #[error(
        "WGPU_BACKEND={0:?} names no wgpu backend: use vulkan, gl, metal or dx12 \
         (comma-separated), or unset it"
    )]
    UnknownBackend(String),
    /// The adapter refused a device with WebGL2-level limits.
    #[error("the wgpu adapter refused a device: {0}")]
    RequestDevice(#[from] wgpu::RequestDeviceError),
    /// The image would be empty or larger than the adapter's textures can be.
    #[error("cannot render {width}x{height} pixels: each side must be in 1..={max}")]
    InvalidSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// The adapter's `max_texture_dimension_2d`.
        max: u32,
    },
    /// wgpu reported a validation or out-of-memory error while rendering.
    #[error("wgpu error while rendering: {0}")]
    Gpu(#[from] wgpu::Error),
    /// Waiting for the GPU failed.
    #[error("waiting for the GPU failed: {0}")]
    Poll(#[from] wgpu::PollError),
    /// The read-back buffer could not be mapped.
    #[error("reading the image back failed: {0}")]
    Map(#[from] wgpu::BufferAsyncError),
    /// The read-back buffer was mapped but its range could not be read.
    #[error("reading the image back failed: {0}")]
    MapRange(#[from] wgpu::MapRangeError),
    /// wgpu dropped the mapping callback without calling it.
    #[error("reading the image back failed: wgpu dropped the mapping callback")]
    MapCallbackDropped,
}

/// An image read back from the GPU: tightly packed RGBA8, rows top to bottom.
#[derive(Clone, Debug)]
pub struct RgbaImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 4` bytes; pixel `(x, y)` starts at `(y * width + x) * 4`, y down.
    pub pixels: Vec<u8>,
    /// The adapter that drew it, for test diagnostics (name, backend, driver).
    pub adapter: wgpu::AdapterInfo,
}

impl RgbaImage {
    /// The RGBA bytes of pixel `(x, y)`, `(0, 0)` at the top left.
    ///
    /// # Panics
    ///
    /// If `x >= width` or `y >= height`; see [`Self::get_pixel`] for the checked twin.
    #[must_use]
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        match self.get_pixel(x, y) {
            Some(rgba) => rgba,
            None => panic!(
                "pixel ({x}, {y}) is outside the {}x{} image",
                self.width, self.height
            ),
        }
    }

    /// The RGBA bytes of pixel `(x, y)`, or `None` outside the image.
    #[must_use]
    pub fn get_pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let start = (y as usize * self.width as usize + x as usize) * BYTES_PER_PIXEL as usize;
        let bytes = self.pixels.get(start..start + BYTES_PER_PIXEL as usize)?;
        bytes.try_into().ok()
    }
}

/// Renders `frame` into a `width` x `height` image cleared to `clear` (RGBA in [0, 1]), on any
/// adapter the environment offers.
///
/// Creates an instance, adapter and device each call: simple and isolated, meant for tests and
/// one-off images rather than animation.
///
/// # Errors
///
/// [`RenderError::NoAdapter`] (with what to install) when no adapter is found,
/// [`RenderError::InvalidSize`] for an empty or too large image, and the other variants when the
/// GPU work or the read-back fails.
pub fn render_offscreen(
    width: u32,
    height: u32,
    frame: &WireframeFrame,
    clear: [f32; 4],
) -> Result<RgbaImage, RenderError> {
    pollster::block_on(async {
        let gpu = Headless::new_async().await?;
        gpu.check_size(width, height)?;
        let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let color = create_texture(
            &gpu.device,
            size,
            COLOR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = create_texture(
            &gpu.device,
            size,
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let color_view = color.create_view(&wgpu::TextureViewDescriptor::default());
        let depth_view = depth.create_view(&wgpu::TextureViewDescriptor::default());

        let mut renderer = WireframeRenderer::new(&gpu.device, COLOR_FORMAT, Some(DEPTH_FORMAT));
        let _ = renderer.render(
            &gpu.device,
            &gpu.queue,
            frame,
            &RenderTarget {
                color: &color_view,
                depth: Some(&depth_view),
                clear,
            },
        );
        if let Some(error) = scope.pop().await {
            return Err(error.into());
        }
        gpu.read_back_async(&color).await
    })
}

/// Renders a [`DrawList`] into a `width` x `height` [`ViewTarget`] of
/// [`TargetFormat::texture`]`(sample_count)` (lowered to what the adapter supports), cleared to
/// `clear`, through [`SceneRenderer::render`]: the path an app takes to show a view as a
/// texture.
///
/// # Errors
///
/// As [`render_offscreen`].
pub fn render_scene_offscreen(
    width: u32,
    height: u32,
    list: &DrawList,
    clear: [f32; 4],
    sample_count: u32,
) -> Result<RgbaImage, RenderError> {
    let gpu = Headless::new()?;
    let format = TargetFormat::texture(sample_count).supported(&gpu.adapter);
    let mut renderer = SceneRenderer::new(&gpu.device, format);
    gpu.render_scene(&mut renderer, [width, height], list, clear)
}

/// A device of its own on the adapter the environment offers, for rendering several images
/// (benches, tests) without creating a device for each.
pub struct Headless {
    /// Kept alive as long as the device, as wgpu's examples do.
    _instance: wgpu::Instance,
    /// The adapter.
    pub adapter: wgpu::Adapter,
    /// A device with WebGL2's limits (except the texture size).
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

impl Headless {
    /// Requests the adapter and a device with `wgpu::Limits::downlevel_webgl2_defaults()`.
    ///
    /// # Errors
    ///
    /// [`RenderError::NoAdapter`], [`RenderError::UnknownBackend`], [`RenderError::RequestDevice`].
    pub fn new() -> Result<Self, RenderError> {
        pollster::block_on(Self::new_async())
    }

    async fn new_async() -> Result<Self, RenderError> {
        let (instance, adapter) = request_adapter().await?;
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("wvp-render offscreen"),
                required_features: wgpu::Features::empty(),
                // WebGL2's limits, except the texture size, which is the image's to choose.
                required_limits: wgpu::Limits::downlevel_webgl2_defaults()
                    .using_resolution(adapter.limits()),
                ..wgpu::DeviceDescriptor::default()
            })
            .await?;
        Ok(Self {
            _instance: instance,
            adapter,
            device,
            queue,
        })
    }

    fn check_size(&self, width: u32, height: u32) -> Result<(), RenderError> {
        let max = self.device.limits().max_texture_dimension_2d;
        if !(1..=max).contains(&width) || !(1..=max).contains(&height) {
            return Err(RenderError::InvalidSize { width, height, max });
        }
        Ok(())
    }

    /// Renders `list` with `renderer` into a new [`ViewTarget`] of the renderer's format and
    /// `size`, and reads it back.
    ///
    /// # Errors
    ///
    /// [`RenderError::InvalidSize`], [`RenderError::Gpu`] for a validation error, and the
    /// read-back's errors.
    pub fn render_scene(
        &self,
        renderer: &mut SceneRenderer,
        size: [u32; 2],
        list: &DrawList,
        clear: [f32; 4],
    ) -> Result<RgbaImage, RenderError> {
        self.check_size(size[0], size[1])?;
        pollster::block_on(async {
            // Without a scope a validation error would panic inside wgpu instead of becoming an
            // Err.
            let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
            let target = ViewTarget::new(&self.device, renderer.pipelines().format(), size);
            let _ = renderer.render(&self.device, &self.queue, list, &target, clear);
            if let Some(error) = scope.pop().await {
                return Err(error.into());
            }
            self.read_back_async(target.color_texture()).await
        })
    }

    /// Copies an `Rgba8Unorm` texture (with `COPY_SRC`) into memory.
    ///
    /// # Errors
    ///
    /// [`RenderError::Gpu`], [`RenderError::Poll`], [`RenderError::Map`],
    /// [`RenderError::MapRange`], [`RenderError::MapCallbackDropped`].
    pub fn read_back(&self, texture: &wgpu::Texture) -> Result<RgbaImage, RenderError> {
        pollster::block_on(self.read_back_async(texture))
    }

    async fn read_back_async(&self, texture: &wgpu::Texture) -> Result<RgbaImage, RenderError> {
        let device = &self.device;
        let (width, height) = (texture.width(), texture.height());
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        // Buffer rows must be 256-byte aligned; the padding is dropped when unpacking.
        let row_bytes = width * BYTES_PER_PIXEL;
        let padded_row_bytes = row_bytes.next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("wvp-render readback"),
            size: u64::from(padded_row_bytes) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("wvp-render readback"),
        });
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row_bytes),
                    rows_per_image: Some(height),
                },
            },
            texture.size(),
        );
        self.queue.submit([encoder.finish()]);
        if let Some(error) = scope.pop().await {
            return Err(error.into());
        }

        let (sender, receiver) = mpsc::channel();
        readback.map_async(wgpu::MapMode::Read, .., move |result| {
            // The receiver outlives the poll below; a failed send only means it gave up.
            let _ = sender.send(result);
        });
        device.poll(wgpu::PollType::wait_indefinitely())?;
        receiver
            .recv()
            .map_err(|_| RenderError::MapCallbackDropped)??;

        let pixels = {
            let mapped = readback.get_mapped_range(..)?;
            mapped
                .chunks_exact(padded_row_bytes as usize)
                .flat_map(|row| &row[..row_bytes as usize])
                .copied()
                .collect()
        };
        readback.unmap();

        Ok(RgbaImage {
            width,
            height,
            pixels,
            adapter: self.adapter.get_info(),
        })
    }
}

/// What [`render_offscreen`] would draw with: the adapter the environment offers.
///
/// # Errors
///
/// [`RenderError::NoAdapter`] when there is none.
pub fn adapter_info() -> Result<wgpu::AdapterInfo, RenderError> {
    pollster::block_on(async {
        let (_instance, adapter) = request_adapter().await?;
        Ok(adapter.get_info())
    })
}

async fn request_adapter() -> Result<(wgpu::Instance, wgpu::Adapter), RenderError> {
    // An empty WGPU_BACKEND counts as unset; a misspelt one must not end in advice to install
    // drivers.
    let backends = match std::env::var("WGPU_BACKEND") {
        Ok(list) if !list.trim().is_empty() => {
            let backends = wgpu::Backends::from_comma_list(&list);
            if backends.is_empty() {
                return Err(RenderError::UnknownBackend(list));
            }
            backends
        }
        _ => wgpu::Backends::all(),
    };
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
            ..wgpu::RequestAdapterOptions::default()
        })
        .await
        .map_err(|source| RenderError::NoAdapter { backends, source })?;
    Ok((instance, adapter))
}

fn create_texture(
    device: &wgpu::Device,
    size: wgpu::Extent3d,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("wvp-render offscreen"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}
