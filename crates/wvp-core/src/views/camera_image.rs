//! The camera's own image, as the GPU draws it, and where the tables' Step V pixels fall on it.
//!
//! The GPU draws the model in object space through the trace's `gpu.clip_from_object`
//! (C_wgpu · M_WVP), so every vertex lands where the tables say. The two pixel conventions
//! differ only in scale: Step V puts pixel centres on the integers 0 … S − 1
//! (x_s = (S_w − 1)/2 · (1 + x_n)), the rasterizer maps x_n ∈ [−1, 1] onto [0, W] of an image W
//! pixels wide (x = W/2 · (1 + x_n)), so x = x_s · W / (S_w − 1), and the same for y.

use glam::{DMat4, DVec2, DVec3};

use super::{Figure, Primitive, Role, VertexFlag};
use crate::pipeline::Trace;
use crate::scene::Screen;

/// What the camera sees: the model in object space and the matrix that takes it to wgpu's clip
/// space.
#[derive(Debug, Clone, PartialEq)]
pub struct CameraImage {
    /// The model's edges ([`Role::ShipEdge`]) and vertices ([`Role::Vertex`], with the trace's
    /// flags, labelled), in object space.
    pub figure: Figure,
    /// The trace's `gpu.clip_from_object`: draw `figure` with it.
    pub clip_from_object: DMat4,
    /// The screen of Step V, whose aspect the image should keep.
    pub screen: Screen,
}

/// The camera image of a trace.
#[must_use]
pub fn camera_image(trace: &Trace) -> CameraImage {
    let object: Vec<DVec3> = trace.vertices.iter().map(|v| v.object).collect();
    let mut figure = Figure::default();
    figure.push(super::model_edges(
        Role::ShipEdge,
        &object,
        &trace.edges,
        DMat4::IDENTITY,
    ));
    for (i, (v, p)) in trace.vertices.iter().zip(&object).enumerate() {
        let role = Role::Vertex {
            vertex: i,
            flag: VertexFlag::of(v),
        };
        figure.push(Primitive::points(role, vec![*p]));
        figure.label(role, v.name.clone(), *p);
    }
    CameraImage {
        figure,
        clip_from_object: trace.gpu.clip_from_object,
        screen: trace.screen,
    }
}

/// A Step V pixel position (y down, as `VertexTrace::pixel`) on an image of `image` = [width,
/// height] pixels showing the whole screen, in the rasterizer's coordinates (pixel centres at
/// + 0.5, y down): x = x_s · W / (S_w − 1), y = y_s · H / (S_h − 1).
#[must_use]
pub fn image_from_step_v(pixel: DVec2, screen: Screen, image: [f64; 2]) -> DVec2 {
    let span = |s: u32| (f64::from(s) - 1.0).max(1.0);
    DVec2::new(
        pixel.x * image[0] / span(screen.width),
        pixel.y * image[1] / span(screen.height),
    )
}
