//! Steps IV and V: the perspective divide and the pixel a normalized point lands on.

use glam::{DVec2, DVec3, DVec4};

use crate::error::{MathError, finite};
use crate::scene::PixelY;

/// Step IV: the perspective divide (x_C, y_C, z_C) / w_C.
///
/// # Errors
/// [`MathError::NonFinite`] for a NaN or infinite coordinate (a NaN w is not "behind the
/// camera": it is no number at all), [`MathError::NonPositiveW`] when w_C ≤ 0 (the vertex is
/// behind the camera or on its plane), [`MathError::NdcOverflow`] when w_C > 0 is so small
/// that a quotient overflows (x_C = 1, w_C = 1e-310).
pub fn perspective_divide(p_clip: DVec4) -> Result<DVec3, MathError> {
    for v in p_clip.to_array() {
        finite("clip coordinate", v)?;
    }
    divide(p_clip)
}

/// The divide for a finite clip point.
#[inline]
pub(super) fn divide(p_clip: DVec4) -> Result<DVec3, MathError> {
    if p_clip.w <= 0.0 {
        return Err(MathError::NonPositiveW { w: p_clip.w });
    }
    let n = p_clip.truncate() / p_clip.w;
    if n.is_finite() {
        Ok(n)
    } else {
        Err(MathError::NdcOverflow { w: p_clip.w })
    }
}

/// (S_w − 1)/2 and (S_h − 1)/2.
pub(super) fn half_screen(width: u32, height: u32) -> (f64, f64) {
    (
        (f64::from(width) - 1.0) / 2.0,
        (f64::from(height) - 1.0) / 2.0,
    )
}

#[inline(always)]
pub(super) fn step_v(ndc: DVec3, hw: f64, hh: f64, y_sign: f64) -> DVec2 {
    // 1 + (−1 · y_n) is 1 − y_n to the bit; a sign instead of a branch keeps the per-vertex
    // loop straight.
    DVec2::new(hw * (1.0 + ndc.x), hh * (1.0 + y_sign * ndc.y))
}

/// −1 for y down (1 − y_n), +1 for y up (1 + y_n).
pub(super) fn y_sign(y: PixelY) -> f64 {
    match y {
        PixelY::Down => -1.0,
        PixelY::Up => 1.0,
    }
}

/// Step V: normalized x_n, y_n to pixel coordinates on an S_w × S_h screen.
///
/// x_s = (S_w − 1)/2 · (1 + x_n); y_s = (S_h − 1)/2 · (1 − y_n) for [`PixelY::Down`] (the
/// formula), (1 + y_n) for [`PixelY::Up`] (the slide's table). Pixel centres sit on integers,
/// x_n = −1 on column 0 and x_n = +1 on column S_w − 1. The formula as it stands: for |x_n|
/// beyond about 1.8e308 / (S_w − 1) the result is ±∞, which [`trace()`](super::trace())
/// reports as no pixel.
#[must_use]
pub fn pixel_from_ndc(ndc: DVec3, width: u32, height: u32, y: PixelY) -> DVec2 {
    let (hw, hh) = half_screen(width, height);
    step_v(ndc, hw, hh, y_sign(y))
}

/// The closest integers, where they fit an `i64`.
pub(super) fn round_pixel(p: DVec2) -> Option<[i64; 2]> {
    // 2⁶³: every rounded value in [−2⁶³, 2⁶³) converts exactly.
    const LIMIT: f64 = 9_223_372_036_854_775_808.0;
    let r = p.round();
    let fits = |v: f64| (-LIMIT..LIMIT).contains(&v);
    (fits(r.x) && fits(r.y)).then_some([r.x as i64, r.y as i64])
}
