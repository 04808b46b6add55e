//! The camera view: what the camera sees, drawn on the GPU by `wvp-render` inside an egui paint
//! callback, from the very `clip_from_object` the tables show.
//!
//! Follows egui's `custom3d_wgpu` demo: the GPU resources (one [`WireframeRenderer`]) live in
//! egui-wgpu's `callback_resources`, registered once by [`init`]; each frame's callback carries
//! plain data only (the [`WireframeFrame`] and its rect).
//!
//! The renderer's pipelines must match egui's render pass: the app asks eframe for a depth buffer
//! of [`DEPTH_BUFFER_BITS`] and no stencil (`NativeOptions { depth_buffer:
//! camera_view::DEPTH_BUFFER_BITS, .. }`, likewise `WebOptions`) and keeps multisampling off;
//! egui_kittest's pass has no depth attachment, so tests register with
//! [`init_for_depth_format`]`(render_state, None)`.

use std::sync::atomic::{AtomicBool, Ordering};

// The app has no wgpu dependency of its own: egui-wgpu's re-export is the very same crate.
use egui_wgpu::wgpu;
use wvp_render::{WireframeFrame, WireframeRenderer};

/// Depth bits to request from eframe (`depth_buffer`); with `stencil_buffer: 0` eframe then
/// creates a `Depth24Plus` attachment, which [`init`] builds the pipelines for.
pub const DEPTH_BUFFER_BITS: u8 = 0;

/// Whether [`init`] has registered the renderer. egui's `Ui` cannot see the wgpu render state,
/// so this is how [`camera_view_ui`] knows to show a message instead of an empty rectangle.
static RENDERER_REGISTERED: AtomicBool = AtomicBool::new(false);

/// Registers the wireframe renderer with egui-wgpu for eframe's render pass, whose depth
/// attachment comes from [`DEPTH_BUFFER_BITS`]; call once, with the creation context's
/// `cc.wgpu_render_state`.
pub fn init(render_state: &egui_wgpu::RenderState) {
    // eframe derives its depth attachment from the same bits (stencil 0 on the web).
    init_for_depth_format(
        render_state,
        egui_wgpu::depth_format_from_bits(DEPTH_BUFFER_BITS, 0),
    );
}

/// Like [`init`], for a render pass with the depth attachment `depth_format`: `None` for
/// egui_kittest's wgpu renderer, whose pass has none. A pipeline built for another depth format
/// than the pass's is a wgpu validation error, so this must match exactly.
pub fn init_for_depth_format(
    render_state: &egui_wgpu::RenderState,
    depth_format: Option<wgpu::TextureFormat>,
) {
    let renderer = WireframeRenderer::new(
        &render_state.device,
        render_state.target_format,
        depth_format,
    );
    // A second call replaces the first renderer; nothing else holds it.
    let _previous = render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
    RENDERER_REGISTERED.store(true, Ordering::Relaxed);
}

/// Shows `frame` in a rect of `screen_aspect` (width / height, the scene's screen) that fills the
/// available width, on the same dark background as the screen plot.
///
/// Without [`init`] (no wgpu render state, e.g. eframe's glow backend) it shows a message in the
/// rect instead.
pub fn camera_view_ui(ui: &mut egui::Ui, frame: WireframeFrame, screen_aspect: f32) {
    let aspect = if screen_aspect.is_finite() && screen_aspect > 0.0 {
        screen_aspect
    } else {
        16.0 / 9.0
    };
    let width = ui.available_width();
    // In an unbounded layout the available width is infinite; a fixed width keeps the rect finite.
    let width = if width.is_finite() && width > 0.0 {
        width
    } else {
        480.0
    };
    let (rect, _response) =
        ui.allocate_exact_size(egui::vec2(width, width / aspect), egui::Sense::hover());
    ui.painter()
        .rect_filled(rect, 0.0, crate::theme::of(ui).plot_bg);

    if !RENDERER_REGISTERED.load(Ordering::Relaxed) {
        ui.put(
            rect,
            egui::Label::new("The camera view needs eframe's wgpu renderer"),
        );
        return;
    }
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        WireframeCallback { frame, rect },
    ));
}

/// One frame's paint callback: plain data, the GPU resources stay in `callback_resources`.
struct WireframeCallback {
    frame: WireframeFrame,
    rect: egui::Rect,
}

impl egui_wgpu::CallbackTrait for WireframeCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen_descriptor: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(renderer) = callback_resources.get_mut::<WireframeRenderer>() else {
            return Vec::new();
        };
        // egui sets the paint viewport from the callback's rect rounded to physical pixels and
        // clamped to the screen; compute it the same way here, where the uniforms are written.
        let viewport = egui::PaintCallbackInfo {
            viewport: self.rect,
            clip_rect: self.rect,
            pixels_per_point: screen_descriptor.pixels_per_point,
            screen_size_px: screen_descriptor.size_in_pixels,
        }
        .viewport_in_pixels();
        renderer.prepare(
            device,
            queue,
            &self.frame,
            [viewport.width_px as f32, viewport.height_px as f32],
        );
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = callback_resources.get::<WireframeRenderer>() {
            renderer.paint(render_pass);
        }
    }
}
