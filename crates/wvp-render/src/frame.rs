//! What one frame of the wireframe shows: plain data, computed each frame from the scene.

/// One frame of a wireframe: the matrix, the object-space geometry and how to draw it.
///
/// Plain data, so an egui paint callback can carry it by value.
#[derive(Clone, Debug, PartialEq)]
pub struct WireframeFrame {
    /// Maps object space to wgpu clip space (z in [0, 1] after the divide), column-major as
    /// glam's `to_cols_array_2d`: `clip_from_object[c]` is column `c`.
    pub clip_from_object: [[f32; 4]; 4],
    /// Vertex positions in object space.
    pub vertices: Vec<[f32; 3]>,
    /// Edges as pairs of indices into [`Self::vertices`]. An edge naming a vertex that does not
    /// exist is skipped rather than handed to the GPU.
    pub edges: Vec<[u32; 2]>,
    /// Colour of the edges: RGBA in [0, 1] with premultiplied alpha, the values written to the
    /// colour target. egui's targets are not sRGB, so `Color32::to_normalized_gamma_f32()` gives
    /// them; an opaque colour is written exactly.
    pub line_color: [f32; 4],
    /// Colour of the vertex markers, as [`Self::line_color`].
    pub vertex_color: [f32; 4],
    /// Side of each vertex's square marker, in physical pixels; 0 (or less) draws no markers.
    pub marker_px: f32,
}

impl WireframeFrame {
    /// The edges whose both ends name existing vertices, flattened into a line-list index buffer.
    #[must_use]
    pub(crate) fn line_indices(&self) -> Vec<u32> {
        let vertex_count = self.vertices.len();
        self.edges
            .iter()
            .filter(|edge| edge.iter().all(|&i| (i as usize) < vertex_count))
            .flatten()
            .copied()
            .collect()
    }
}
