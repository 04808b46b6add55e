//! The per-vertex part of the trace: M_WVP · p_L and Steps IV and V for every vertex.
//!
//! Bounds computed once per model keep a big model on its fast path.

use glam::{DMat4, DVec2, DVec3, DVec4};

use super::failure::Step;
use super::screen::{half_screen, round_pixel, step_v, y_sign};
use crate::scene::{NamedVertex, Projection, Scene};

/// What [`trace`](super::trace()) keeps of each vertex, in 16 bytes: its pixel in the screen's convention
/// (`scene.screen.pixel_y`), which is what drawing a big model needs. Every other stage and the
/// flags (inside, outside which planes, behind the camera) are computed on demand, for the
/// vertices shown, by [`Trace::vertex_at`](super::Trace::vertex_at), from the same matrices and with the same
/// arithmetic, so the numbers agree to the bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProjectedVertex {
    /// Step V, or NaN where there is none (w ≤ 0, or an NDC or pixel coordinate beyond f64).
    pub(super) pixel: DVec2,
}

impl ProjectedVertex {
    /// Step V in the screen's convention; `None` without normalized coordinates (w ≤ 0, or w
    /// so small that x/w, y/w or z/w overflows) or where the pixel itself would be beyond f64.
    #[must_use]
    pub fn pixel(&self) -> Option<DVec2> {
        self.pixel.is_finite().then_some(self.pixel)
    }

    /// The closest integer pixel, where the pixel exists and its rounded value fits an `i64`.
    #[must_use]
    pub fn pixel_rounded(&self) -> Option<[i64; 2]> {
        self.pixel().and_then(round_pixel)
    }
}

/// The per-vertex part of [`trace()`](super::trace()): what a big model costs per vertex.
pub(super) struct Projector {
    world_from_object: DMat4,
    view_from_object: DMat4,
    clip_from_object: DMat4,
    perspective: bool,
    hw: f64,
    hh: f64,
    y_sign: f64,
}

/// |z| ≤ w · Z_SAFE guarantees a finite z/w, with a margin of 16 for rounding.
const Z_SAFE: f64 = f64::MAX / 16.0;

/// The largest |coordinate| for which no partial sum of M · (x, y, z, 1) can leave f64: each
/// row's Σ|m|·limit + |translation| stays below a quarter of f64::MAX, which leaves room for the
/// rounding of the sums and of this bound.
fn coordinate_limit(m: &DMat4) -> f64 {
    let t = m.transpose();
    [t.x_axis, t.y_axis, t.z_axis, t.w_axis]
        .iter()
        .map(|row| (f64::MAX / 4.0 - row.w.abs()) / (row.x.abs() + row.y.abs() + row.z.abs()))
        .fold(f64::INFINITY, f64::min)
}

impl Projector {
    pub(super) fn new(
        world_from_object: DMat4,
        view_from_object: DMat4,
        clip_from_object: DMat4,
        scene: &Scene,
    ) -> Self {
        let (hw, hh) = half_screen(scene.screen.width, scene.screen.height);
        Self {
            world_from_object,
            view_from_object,
            clip_from_object,
            perspective: matches!(scene.camera.projection, Projection::Perspective { .. }),
            hw,
            hh,
            y_sign: y_sign(scene.screen.pixel_y),
        }
    }

    /// Behind the camera or on its plane, from p_L and p_C. For a perspective w_C = −z_V to the
    /// bit (M_P's last row is (0, 0, −1, 0), so M_WVP's last row is −(M_V · M_W)'s third row,
    /// and both dot products round alike), so w_C ≤ 0 is z_V ≥ 0; a parallel projection has
    /// w_C = 1 and needs z_V > 0.
    pub(super) fn behind(&self, p_local: DVec4, p_clip: DVec4) -> bool {
        if self.perspective {
            p_clip.w <= 0.0
        } else {
            (self.view_from_object * p_local).z > 0.0
        }
    }

    /// Steps IV and V of a finite clip point: the per-vertex cost of a big model. The result is
    /// the pixel [`perspective_divide`](super::perspective_divide) and
    /// [`pixel_from_ndc`](super::pixel_from_ndc) give, or NaN where they give none.
    #[inline(always)]
    fn pixel(&self, p_clip: DVec4) -> ProjectedVertex {
        let w = p_clip.w;
        let none = if w > 0.0 { 0.0 } else { f64::NAN };
        let p = step_v(
            DVec3::new(p_clip.x / w, p_clip.y / w, 0.0),
            self.hw,
            self.hh,
            self.y_sign,
        );
        // NaN where there is no pixel; adding +0 changes nothing, as no pixel coordinate is −0
        // (1 ± n is never −0). x_s and y_s are not finite when x_n or y_n is not, or when the
        // pixel itself overflows.
        ProjectedVertex {
            pixel: DVec2::new(p.x + none, p.y + none),
        }
    }

    /// Whether z/w might not be finite. Step V needs x_n and y_n only, but z_n must exist:
    /// |z| ≤ w · f64::MAX/16 makes |z/w| ≤ f64::MAX/16 with room for rounding, so only a vertex
    /// all but on the camera's plane needs the divide.
    fn z_suspect(p_clip: DVec4) -> bool {
        (p_clip.w > 0.0) & (p_clip.z.abs() > p_clip.w * Z_SAFE)
    }

    /// [`Projector::pixel`], with the exact z/w test.
    fn pixel_exact(&self, p_clip: DVec4) -> ProjectedVertex {
        if Self::z_suspect(p_clip) && !(p_clip.z / p_clip.w).is_finite() {
            ProjectedVertex { pixel: DVec2::NAN }
        } else {
            self.pixel(p_clip)
        }
    }

    /// Projects every vertex.
    ///
    /// The loop computes x_C, y_C and w_C of M_WVP · p_L and the pixel, in straight-line code,
    /// and gathers two numbers that settle afterwards whether that was enough: the sum of every
    /// |coordinate|, which bounds each of them (NaN or ∞ for NaN or ∞ input, or for a sum beyond
    /// f64), and the smallest w_C > 0. While the sum stays within [`coordinate_limit`] of all
    /// three matrices, no p_W, p_V or p_C can overflow; and then z_C is bounded too, so z_C/w_C
    /// is finite for every vertex when that bound over the smallest w_C is. Otherwise the model
    /// goes through the exact path, which computes and checks p_W, p_V and p_C and z_C/w_C and
    /// returns the first failure.
    pub(super) fn project(
        &self,
        vertices: &[NamedVertex],
    ) -> Result<Vec<ProjectedVertex>, (usize, Step)> {
        let limit = coordinate_limit(&self.world_from_object)
            .min(coordinate_limit(&self.view_from_object))
            .min(coordinate_limit(&self.clip_from_object));
        let local = |v: &NamedVertex| DVec4::new(v.position[0], v.position[1], v.position[2], 1.0);
        let (mut total, mut w_min) = (0.0_f64, f64::INFINITY);
        let fast: Vec<ProjectedVertex> = vertices
            .iter()
            .map(|v| {
                let [x, y, z] = v.position;
                total += x.abs() + y.abs() + z.abs();
                let p_clip = self.clip_from_object * local(v);
                let w = if p_clip.w > 0.0 {
                    p_clip.w
                } else {
                    f64::INFINITY
                };
                w_min = if w < w_min { w } else { w_min };
                self.pixel(p_clip)
            })
            .collect();
        // |z_C| ≤ Σ|m_z|·total + |t_z| for every vertex.
        let z_row = self.clip_from_object.row(2);
        let z_bound = (z_row.x.abs() + z_row.y.abs() + z_row.z.abs()) * total + z_row.w.abs();
        let within = total <= limit;
        if within && z_bound <= w_min * Z_SAFE {
            return Ok(fast);
        }
        vertices
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let p_local = local(v);
                if !within {
                    self.check(p_local).map_err(|step| (i, step))?;
                }
                Ok(self.pixel_exact(self.clip_from_object * p_local))
            })
            .collect()
    }

    /// The first of p_W, p_V, p_C that is not finite, exactly.
    pub(super) fn check(&self, p_local: DVec4) -> Result<(), Step> {
        if !(self.world_from_object * p_local).is_finite() {
            return Err(Step::World);
        }
        if !(self.view_from_object * p_local).is_finite() {
            return Err(Step::View);
        }
        if !(self.clip_from_object * p_local).is_finite() {
            return Err(Step::Clip);
        }
        Ok(())
    }
}
