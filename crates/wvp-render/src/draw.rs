//! What a 3D view draws: plain data, rebuilt from the core's figures each time they change.

use bytemuck::{Pod, Zeroable};
use wvp_core::views::{Figure, Kind, Primitive};

/// One line segment: an instance of the line pipeline.
///
/// Colours are RGBA8 with premultiplied alpha, the bytes written to the target as they are
/// (egui's `Color32::to_array()`); egui's targets and textures are not sRGB, so that is what
/// shows.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct LineInstance {
    /// First end, world space.
    pub a: [f32; 3],
    /// Second end, world space.
    pub b: [f32; 3],
    /// Colour at `a`.
    pub color_a: [u8; 4],
    /// Colour at `b`; the colour runs linearly from `a` to `b`.
    pub color_b: [u8; 4],
    /// Width in physical pixels (anti-aliased; widths under a pixel fade).
    pub width_px: f32,
}

/// One round marker: an instance of the point pipeline.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct PointInstance {
    /// Centre, world space.
    pub position: [f32; 3],
    /// Premultiplied RGBA8, as [`LineInstance::color_a`].
    pub color: [u8; 4],
    /// Diameter in physical pixels.
    pub size_px: f32,
}

/// One vertex of a filled triangle.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct ColorVertex {
    /// World space.
    pub position: [f32; 3],
    /// Premultiplied RGBA8; triangles with any alpha below 255 are drawn after everything
    /// else and write no depth, so what lies behind them shows through.
    pub color: [u8; 4],
}

/// How to draw a primitive of a figure: the app's theme decides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Premultiplied RGBA8.
    pub color: [u8; 4],
    /// Line width, or marker diameter, in physical pixels; unused for triangles.
    pub size_px: f32,
}

/// Everything one view draws, with the matrix to draw it with.
///
/// Build it with [`DrawList::add_figure`] (or the single-item methods), hand it to
/// `SceneRenderer::prepare`. Non-finite points are dropped when they are added, so the GPU only
/// ever sees finite coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawList {
    /// World to wgpu clip space (after the divide: x, y in [−1, 1] with y up, z in [0, 1]),
    /// column-major as glam's `to_cols_array_2d`: `clip_from_world[c]` is column `c`. A
    /// non-finite matrix draws nothing.
    pub clip_from_world: [[f32; 4]; 4],
    /// Line segments.
    pub lines: Vec<LineInstance>,
    /// Round markers.
    pub points: Vec<PointInstance>,
    /// A triangle list: vertices 3k, 3k + 1, 3k + 2 make a triangle.
    pub triangles: Vec<ColorVertex>,
}

fn finite3(p: [f32; 3]) -> bool {
    p.iter().all(|c| c.is_finite())
}

fn to_f32(p: wvp_core::glam::DVec3) -> [f32; 3] {
    p.as_vec3().to_array()
}

impl DrawList {
    /// An empty list drawn with `clip_from_world` (column-major).
    #[must_use]
    pub fn new(clip_from_world: [[f32; 4]; 4]) -> Self {
        Self {
            clip_from_world,
            ..Self::default()
        }
    }

    /// An empty list for a core matrix (f64, column vectors), converted to f32.
    #[must_use]
    pub fn from_matrix(clip_from_world: wvp_core::glam::DMat4) -> Self {
        Self::new(clip_from_world.as_mat4().to_cols_array_2d())
    }

    /// Empties the lists and keeps their allocations, for the next frame.
    pub fn clear(&mut self) {
        self.lines.clear();
        self.points.clear();
        self.triangles.clear();
    }

    /// Whether there is nothing to draw.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty() && self.points.is_empty() && self.triangles.is_empty()
    }

    /// Adds the segment a–b in one colour.
    pub fn line(&mut self, a: [f32; 3], b: [f32; 3], color: [u8; 4], width_px: f32) {
        if finite3(a) && finite3(b) && width_px.is_finite() {
            self.lines.push(LineInstance {
                a,
                b,
                color_a: color,
                color_b: color,
                width_px,
            });
        }
    }

    /// Adds a marker.
    pub fn point(&mut self, position: [f32; 3], color: [u8; 4], size_px: f32) {
        if finite3(position) && size_px.is_finite() {
            self.points.push(PointInstance {
                position,
                color,
                size_px,
            });
        }
    }

    /// Adds a triangle in one colour.
    pub fn triangle(&mut self, corners: [[f32; 3]; 3], color: [u8; 4]) {
        if corners.iter().all(|c| finite3(*c)) {
            self.triangles
                .extend(corners.map(|position| ColorVertex { position, color }));
        }
    }

    /// Adds one primitive of a core figure in `style`: its segments, markers or triangles.
    pub fn add_primitive(&mut self, primitive: &Primitive, style: Style) {
        match primitive.kind {
            Kind::Lines => {
                for [a, b] in primitive.segments() {
                    self.line(to_f32(a), to_f32(b), style.color, style.size_px);
                }
            }
            Kind::Points => {
                for p in &primitive.points {
                    self.point(to_f32(*p), style.color, style.size_px);
                }
            }
            Kind::Triangles => {
                for t in primitive.points.chunks_exact(3) {
                    self.triangle([t[0], t[1], t[2]].map(to_f32), style.color);
                }
            }
        }
    }

    /// Adds every primitive of `figure` for which `style` gives a style (`None` hides it). The
    /// core's roles say what each primitive is; the closure is the app's theme.
    pub fn add_figure(&mut self, figure: &Figure, style: impl Fn(&Primitive) -> Option<Style>) {
        for primitive in &figure.primitives {
            if let Some(s) = style(primitive) {
                self.add_primitive(primitive, s);
            }
        }
    }
}
