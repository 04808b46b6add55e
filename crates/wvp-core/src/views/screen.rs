//! From world space to the pixels of a viewport, as wgpu rasterizes them, and back.
//!
//! The matrices here are wgpu clip matrices: after the divide by w, x and y in [−1, 1] with y
//! up and z in [0, 1] (the orbit camera's [`super::orbit::OrbitCamera::clip_from_world`]). The
//! pixel coordinates are the framebuffer's: x right, y down, (0, 0) the top-left corner of the
//! top-left pixel, so the centre of pixel (i, j) is (i + 0.5, j + 0.5) and a W × H viewport
//! spans [0, W] × [0, H]:
//!
//! ```text
//! x_px = (x_n + 1) / 2 · W        y_px = (1 − y_n) / 2 · H
//! ```
//!
//! This differs from the slides' Step V (pixel centres on integers, (S − 1)/2 scale) on purpose:
//! it is where the GPU puts a point, so hover labels and tests can find it in an image.

use glam::{DMat4, DVec2, DVec3, DVec4};

use super::error::{ViewError, finite_vec, inverse};
use super::figure::{Figure, Kind};

/// A point on screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScreenPoint {
    /// Framebuffer coordinates in pixels (pixel centres at + 0.5, y down).
    pub px: DVec2,
    /// Depth after the divide, z_n ∈ [0, 1] inside the view volume.
    pub depth: f64,
}

fn check_viewport(size: [u32; 2]) -> Result<DVec2, ViewError> {
    if size[0] == 0 || size[1] == 0 {
        return Err(ViewError::EmptyViewport {
            width: size[0],
            height: size[1],
        });
    }
    Ok(DVec2::new(f64::from(size[0]), f64::from(size[1])))
}

fn to_pixels(h: DVec4, size: DVec2) -> ScreenPoint {
    let n = h.truncate() / h.w;
    ScreenPoint {
        px: DVec2::new((n.x + 1.0) / 2.0 * size.x, (1.0 - n.y) / 2.0 * size.y),
        depth: n.z,
    }
}

/// Where `p_world` lands in a viewport of `size` = [width, height] pixels.
///
/// # Errors
/// [`ViewError::BehindCamera`] when w ≤ 0 (or NaN), [`ViewError::NonFinite`] for a non-finite
/// point or result, [`ViewError::EmptyViewport`].
pub fn project_to_pixels(
    clip_from_world: DMat4,
    p_world: DVec3,
    size: [u32; 2],
) -> Result<ScreenPoint, ViewError> {
    let size = check_viewport(size)?;
    finite_vec("the point", p_world)?;
    let h = clip_from_world * p_world.extend(1.0);
    if h.w.is_nan() || h.w <= 0.0 {
        return Err(ViewError::BehindCamera { w: h.w });
    }
    let s = to_pixels(h, size);
    finite_vec("the projected point", s.px.extend(s.depth))?;
    Ok(s)
}

/// The visible part of the segment a–b on screen: clipped against the near plane (z ≥ 0 in
/// wgpu's clip space) before the divide, as the renderer clips its lines; `None` when the whole
/// segment is in front of the near plane or anything is non-finite.
#[must_use]
pub fn segment_to_pixels(
    clip_from_world: DMat4,
    a: DVec3,
    b: DVec3,
    size: [u32; 2],
) -> Option<[ScreenPoint; 2]> {
    let size = check_viewport(size).ok()?;
    let (ha, hb) = (
        clip_from_world * a.extend(1.0),
        clip_from_world * b.extend(1.0),
    );
    let (da, db) = (ha.z, hb.z);
    let [ha, hb] = match (da >= 0.0, db >= 0.0) {
        (true, true) => [ha, hb],
        (false, false) => return None,
        (true, false) => [ha, ha + (hb - ha) * (da / (da - db))],
        (false, true) => [hb + (ha - hb) * (db / (db - da)), hb],
    };
    if !(ha.w > 0.0 && hb.w > 0.0) {
        return None;
    }
    let (pa, pb) = (to_pixels(ha, size), to_pixels(hb, size));
    (pa.px.is_finite() && pb.px.is_finite()).then_some([pa, pb])
}

/// A ray in world space: the points `origin + t · direction` for t ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Where it starts (on the near plane).
    pub origin: DVec3,
    /// Its unit direction.
    pub direction: DVec3,
}

impl Ray {
    /// Where the ray meets the plane through `point` with normal `normal`; `None` when it is
    /// parallel to the plane or meets it behind its origin.
    #[must_use]
    pub fn hit_plane(&self, point: DVec3, normal: DVec3) -> Option<DVec3> {
        let denom = self.direction.dot(normal);
        if denom.is_nan() || denom.abs() <= 1e-12 * normal.length() {
            return None;
        }
        let t = (point - self.origin).dot(normal) / denom;
        (t >= 0.0 && t.is_finite()).then(|| self.origin + self.direction * t)
    }
}

/// The ray through the pixel position `px` (framebuffer coordinates, as [`project_to_pixels`]
/// returns), from the near plane to the far plane.
///
/// # Errors
/// [`ViewError::Singular`] for a matrix without inverse, [`ViewError::NonFinite`],
/// [`ViewError::EmptyViewport`].
pub fn pixel_ray(clip_from_world: DMat4, px: DVec2, size: [u32; 2]) -> Result<Ray, ViewError> {
    let size = check_viewport(size)?;
    finite_vec("the pixel", px.extend(0.0))?;
    let world_from_clip = inverse(
        clip_from_world,
        "the observer's clip_from_world",
        "no ray goes through the pixel",
    )?;
    let n = DVec2::new(px.x / size.x * 2.0 - 1.0, 1.0 - px.y / size.y * 2.0);
    let unproject = |z: f64| {
        let h = world_from_clip * DVec4::new(n.x, n.y, z, 1.0);
        h.truncate() / h.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    let direction = (far - near).normalize_or_zero();
    finite_vec("the ray", near)?;
    if direction == DVec3::ZERO || !direction.is_finite() {
        return Err(ViewError::ZeroVector { what: "the ray" });
    }
    Ok(Ray {
        origin: near,
        direction,
    })
}

/// The primitive nearest to a pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pick {
    /// Index into `Figure::primitives`.
    pub primitive: usize,
    /// Distance on screen in pixels (0 inside a triangle).
    pub distance_px: f64,
    /// Depth of the nearest point (z_n ∈ [0, 1]), to prefer what is in front on ties.
    pub depth: f64,
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> (f64, f64) {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p - (a + ab * t)).length(), t)
}

fn inside_triangle(p: DVec2, [a, b, c]: [DVec2; 3]) -> bool {
    let cross = |u: DVec2, v: DVec2| u.perp_dot(v);
    let (d1, d2, d3) = (
        cross(b - a, p - a),
        cross(c - b, p - b),
        cross(a - c, p - c),
    );
    let has_neg = d1 < 0.0 || d2 < 0.0 || d3 < 0.0;
    let has_pos = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
    !(has_neg && has_pos)
}

/// The primitive of `figure` nearest to `cursor_px` on screen, if one is within `max_px`
/// pixels: for hover (a vertex's planes) and for grabbing a ring. Markers and segments count by
/// their distance, triangles by being under the cursor (distance 0); among equal distances the
/// one in front wins. `keep` filters the candidates (e.g. only rings).
#[must_use]
pub fn pick(
    figure: &Figure,
    clip_from_world: DMat4,
    size: [u32; 2],
    cursor_px: DVec2,
    max_px: f64,
    keep: impl Fn(&super::figure::Primitive) -> bool,
) -> Option<Pick> {
    let mut best: Option<Pick> = None;
    let mut consider = |candidate: Pick| {
        if candidate.distance_px > max_px || !candidate.distance_px.is_finite() {
            return;
        }
        let better = best.is_none_or(|b| {
            candidate.distance_px < b.distance_px - 1e-9
                || (candidate.distance_px <= b.distance_px + 1e-9 && candidate.depth < b.depth)
        });
        if better {
            best = Some(candidate);
        }
    };
    for (index, prim) in figure.primitives.iter().enumerate() {
        if !keep(prim) {
            continue;
        }
        match prim.kind {
            Kind::Points => {
                for &p in &prim.points {
                    if let Ok(s) = project_to_pixels(clip_from_world, p, size) {
                        consider(Pick {
                            primitive: index,
                            distance_px: (s.px - cursor_px).length(),
                            depth: s.depth,
                        });
                    }
                }
            }
            Kind::Lines => {
                for [a, b] in prim.segments() {
                    if let Some([sa, sb]) = segment_to_pixels(clip_from_world, a, b, size) {
                        let (d, t) = distance_to_segment(cursor_px, sa.px, sb.px);
                        consider(Pick {
                            primitive: index,
                            distance_px: d,
                            depth: sa.depth + (sb.depth - sa.depth) * t,
                        });
                    }
                }
            }
            Kind::Triangles => {
                for tri in prim.points.chunks_exact(3) {
                    let projected: Option<Vec<ScreenPoint>> = tri
                        .iter()
                        .map(|&p| project_to_pixels(clip_from_world, p, size).ok())
                        .collect();
                    if let Some(s) = projected
                        && inside_triangle(cursor_px, [s[0].px, s[1].px, s[2].px])
                    {
                        consider(Pick {
                            primitive: index,
                            distance_px: 0.0,
                            depth: (s[0].depth + s[1].depth + s[2].depth) / 3.0,
                        });
                    }
                }
            }
        }
    }
    best
}
