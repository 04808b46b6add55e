//! Every colour of the explorer, in one place.

use egui::Color32;

/// Edges of the wireframe, on the plot and in the 3D view.
pub const EDGE: Color32 = Color32::from_rgb(0x4f, 0xc3, 0xf7);
/// Vertex markers.
pub const VERTEX: Color32 = Color32::from_rgb(0xff, 0xb7, 0x4d);
/// The screen frame of the plot.
pub const FRAME: Color32 = Color32::from_gray(140);
/// Plot grid lines.
pub const GRID: Color32 = Color32::from_gray(60);
/// Plot and camera-view background.
pub const BACKGROUND: Color32 = Color32::from_rgb(0x12, 0x16, 0x1c);
/// Errors.
pub const ERROR: Color32 = Color32::from_rgb(0xff, 0x6b, 0x6b);
/// Warnings and flags (outside the frustum, behind the camera).
pub const WARN: Color32 = Color32::from_rgb(0xff, 0xc8, 0x57);
/// Agreement with the slide.
pub const OK: Color32 = Color32::from_rgb(0x81, 0xc7, 0x84);
/// Seed notes.
pub const NOTE: Color32 = Color32::from_rgb(0xb3, 0x9d, 0xdb);

/// The edge colour as linear RGBA for wgpu.
#[must_use]
pub fn rgba(c: Color32) -> [f32; 4] {
    let [r, g, b, a] = c.to_normalized_gamma_f32();
    [r, g, b, a]
}
