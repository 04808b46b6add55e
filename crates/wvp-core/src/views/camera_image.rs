//! The camera's own image, as the GPU draws it, and where the tables' Step V pixels fall on it.
//!
//! The GPU draws the model in object space through the trace's `gpu.clip_from_object`
//! (C_wgpu · M_WVP), so every vertex lands where the tables say. The two pixel conventions
//! differ only in scale: Step V puts pixel centres on the integers 0 … S − 1
//! (x_s = (S_w − 1)/2 · (1 + x_n)), the rasterizer maps x_n ∈ [−1, 1] onto [0, W] of an image W
//! pixels wide (x = W/2 · (1 + x_n)), so x = x_s · W / (S_w − 1), and the same for y.

use glam::{DMat4, DVec2, DVec3};

use super::figure::{Figure, Primitive};
use super::role::{Role, VertexFlag};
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
    let object: Vec<DVec3> = trace.vertices().iter().map(|v| v.object).collect();
    let mut figure = Figure::default();
    figure.push(super::shapes::model_edges(
        Role::ShipEdge,
        &object,
        &trace.edges,
        DMat4::IDENTITY,
    ));
    for (i, (v, p)) in trace.vertices().iter().zip(&object).enumerate() {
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

/// A rectangle of the screen in Step V pixel coordinates (pixel centres on integers, y down):
/// the part of the screen a zoomed camera image shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// The top-left corner, (x_s, y_s).
    pub min: DVec2,
    /// The bottom-right corner.
    pub max: DVec2,
}

impl Region {
    /// The whole screen: from pixel (0, 0) to pixel (S_w − 1, S_h − 1).
    #[must_use]
    pub fn whole(screen: Screen) -> Self {
        let span = |s: u32| (f64::from(s) - 1.0).max(1.0);
        Self {
            min: DVec2::ZERO,
            max: DVec2::new(span(screen.width), span(screen.height)),
        }
    }

    /// A region around `pixels` with the screen's aspect, padded by `padding` times its size
    /// on each side, and never smaller than `min_px` pixels across; the whole screen when
    /// there are no finite pixels. It may reach past the screen's edges (for a vertex off
    /// screen, or near an edge).
    #[must_use]
    pub fn around(pixels: &[DVec2], screen: Screen, padding: f64, min_px: f64) -> Self {
        let whole = Self::whole(screen);
        let finite: Vec<DVec2> = pixels.iter().copied().filter(|p| p.is_finite()).collect();
        let Some(first) = finite.first() else {
            return whole;
        };
        let (lo, hi) = finite
            .iter()
            .fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let centre = (lo + hi) / 2.0;
        let aspect = whole.max.x / whole.max.y;
        let pad = 1.0 + 2.0 * padding.max(0.0);
        let mut w = ((hi.x - lo.x) * pad).max(min_px);
        let mut h = ((hi.y - lo.y) * pad).max(min_px / aspect);
        // Keep the screen's aspect, so the image is not stretched.
        if w / h > aspect {
            h = w / aspect;
        } else {
            w = h * aspect;
        }
        let half = DVec2::new(w, h) / 2.0;
        Self {
            min: centre - half,
            max: centre + half,
        }
    }

    /// Width and height in pixels.
    #[must_use]
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }
}

/// The matrix that, applied after `gpu.clip_from_object`, makes the GPU draw `region` over the
/// whole image: in normalized coordinates x'_n = (x_n − c_x) / h_x with c the region's centre
/// and h its half size (likewise for y), written for clip coordinates (x' = (x − c_x·w) / h_x).
///
/// # Errors
/// [`super::ViewError::NotPositive`] for a region without area, and
/// [`super::ViewError::NonFinite`] for non-finite corners.
pub fn zoom(region: Region, screen: Screen) -> Result<DMat4, super::error::ViewError> {
    for v in [region.min.x, region.min.y, region.max.x, region.max.y] {
        super::error::finite("camera image region", v)?;
    }
    let whole = Region::whole(screen);
    // Step V: x_n = 2 x_s / (S_w − 1) − 1, y_n = 1 − 2 y_s / (S_h − 1).
    let ndc = |p: DVec2| DVec2::new(2.0 * p.x / whole.max.x - 1.0, 1.0 - 2.0 * p.y / whole.max.y);
    let (a, b) = (ndc(region.min), ndc(region.max));
    let centre = (a + b) / 2.0;
    let half = ((b - a) / 2.0).abs();
    for (what, v) in [
        ("camera image region width", half.x),
        ("camera image region height", half.y),
    ] {
        if v <= 0.0 {
            return Err(super::error::ViewError::NotPositive { what, value: v });
        }
    }
    Ok(DMat4::from_cols(
        glam::DVec4::new(1.0 / half.x, 0.0, 0.0, 0.0),
        glam::DVec4::new(0.0, 1.0 / half.y, 0.0, 0.0),
        glam::DVec4::new(0.0, 0.0, 1.0, 0.0),
        glam::DVec4::new(-centre.x / half.x, -centre.y / half.y, 0.0, 1.0),
    ))
}

/// Where a Step V pixel (y down) falls on an image of `image` = [width, height] pixels that
/// shows `region` (drawn with [`zoom`]), in the rasterizer's coordinates: the region's corners
/// map to the image's corners.
#[must_use]
pub fn image_from_step_v_in(pixel: DVec2, region: Region, image: [f64; 2]) -> DVec2 {
    let size = region.size();
    DVec2::new(
        (pixel.x - region.min.x) / size.x * image[0],
        (pixel.y - region.min.y) / size.y * image[1],
    )
}

#[cfg(test)]
mod zoom_tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::scene::PixelY;
    use glam::DVec4;

    fn screen() -> Screen {
        Screen {
            width: 960,
            height: 540,
            pixel_y: PixelY::Down,
        }
    }

    /// Where the GPU puts a clip-space point on an image (pixel centres at +0.5, y down).
    fn raster(clip: DVec4, image: [f64; 2]) -> DVec2 {
        let n = clip.truncate() / clip.w;
        DVec2::new((n.x + 1.0) / 2.0 * image[0], (1.0 - n.y) / 2.0 * image[1])
    }

    #[test]
    fn the_whole_screen_needs_no_zoom() {
        let z = zoom(Region::whole(screen()), screen()).unwrap();
        assert!(z.abs_diff_eq(DMat4::IDENTITY, 1e-15), "{z}");
        let p = DVec2::new(343.16, 274.55);
        let image = [1200.0, 675.0];
        let a = image_from_step_v_in(p, Region::whole(screen()), image);
        let b = image_from_step_v(p, screen(), image);
        assert!((a - b).length() < 1e-12);
    }

    #[test]
    fn the_gpu_and_the_overlay_agree_on_a_zoomed_region() {
        let t = crate::trace(&crate::Scene::starship()).unwrap();
        let pixels: Vec<DVec2> = t.vertices().iter().filter_map(|v| v.pixel).collect();
        let region = Region::around(&pixels, screen(), 0.25, 40.0);
        let size = region.size();
        assert!(
            (size.x / size.y - 959.0 / 539.0).abs() < 1e-12,
            "keeps the aspect"
        );
        for p in &pixels {
            assert!(
                p.x > region.min.x
                    && p.x < region.max.x
                    && p.y > region.min.y
                    && p.y < region.max.y
            );
        }
        let z = zoom(region, screen()).unwrap();
        let image = [800.0, 450.0];
        for v in t.vertices() {
            let clip = z * t.gpu.clip_from_object * v.object.extend(1.0);
            let gpu = raster(clip, image);
            let overlay = image_from_step_v_in(v.pixel.unwrap(), region, image);
            assert!(
                (gpu - overlay).length() < 1e-9,
                "{}: {gpu} vs {overlay}",
                v.name
            );
        }
    }

    #[test]
    fn degenerate_regions_are_errors_not_panics() {
        let r = Region {
            min: DVec2::new(10.0, 10.0),
            max: DVec2::new(10.0, 20.0),
        };
        assert!(zoom(r, screen()).is_err());
        let r = Region {
            min: DVec2::new(f64::NAN, 0.0),
            max: DVec2::new(10.0, 20.0),
        };
        assert!(zoom(r, screen()).is_err());
        assert_eq!(
            Region::around(&[], screen(), 0.2, 10.0),
            Region::whole(screen())
        );
    }
}
