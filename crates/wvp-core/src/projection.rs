//! Projection matrices in both depth conventions.
//!
//! | convention | NDC z range | near maps to | used by |
//! |---|---|---|---|
//! | [`DepthRange::NegativeOneToOne`] | [−1, 1] | −1 | OpenGL, GLM by default, the slides' example |
//! | [`DepthRange::ZeroToOne`] | [0, 1] | 0 | Vulkan, WebGPU/wgpu, Direct3D, GLM with `GLM_FORCE_DEPTH_ZERO_TO_ONE` |
//!
//! In both, NDC y points up and x right; the camera looks down −z (right-handed view space).
//! The slides' Vulkan convention also flips y; the worked example does not, and neither does
//! this module.

use glam::{DMat4, DVec4};
use serde::{Deserialize, Serialize};

use crate::error::{MathError, finite};

/// The NDC depth range a projection maps near and far to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DepthRange {
    /// z in [−1, 1]: OpenGL, GLM's default, the slides' worked example.
    #[default]
    NegativeOneToOne,
    /// z in [0, 1]: Vulkan, WebGPU, `GLM_FORCE_DEPTH_ZERO_TO_ONE`.
    ZeroToOne,
}

impl DepthRange {
    /// The NDC z of the near plane.
    #[must_use]
    pub fn near_z(self) -> f64 {
        match self {
            Self::NegativeOneToOne => -1.0,
            Self::ZeroToOne => 0.0,
        }
    }

    /// A short label, e.g. "z ∈ [−1, 1] (OpenGL)".
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::NegativeOneToOne => "z ∈ [−1, 1] (OpenGL)",
            Self::ZeroToOne => "z ∈ [0, 1] (Vulkan, WebGPU)",
        }
    }
}

fn check_near_far(near: f64, far: f64) -> Result<(), MathError> {
    finite("near", near)?;
    finite("far", far)?;
    if near <= 0.0 {
        return Err(MathError::NearNotPositive { near });
    }
    if near >= far {
        return Err(MathError::NearNotLessThanFar { near, far });
    }
    Ok(())
}

fn check_aspect(aspect: f64) -> Result<(), MathError> {
    finite("aspect", aspect)?;
    if aspect <= 0.0 {
        return Err(MathError::AspectNotPositive { aspect });
    }
    Ok(())
}

/// 1 / (a · b) for positive a, b, without the overflow or underflow of the product when the
/// quotient itself is representable (a = 1e-310 with b = 1e10 gives 1e300).
fn recip_product(a: f64, b: f64) -> f64 {
    let p = a * b;
    if p.is_finite() && p >= f64::MIN_POSITIVE {
        1.0 / p
    } else {
        // Divide by the larger first: 1/max cannot overflow unless max itself is subnormal,
        // and then both are, and so is the product: the quotient really is beyond f64.
        1.0 / a.max(b) / a.min(b)
    }
}

/// The z row of M_P. The usual forms (GLM's, so ordinary inputs give GLM's bits) are used
/// where their intermediates stay normal f64 numbers; otherwise they are rearranged so that no
/// intermediate leaves f64 when the entries do not: with d = n − f, (f + n)/d = f/d + n/d and
/// 2fn/d = 2 · n · (f/d). near = 1e154 with far = 1.0000000000000002e154 (2fn = 2e308
/// overflows) or near = 1e-200, far = 1e-150 (fn underflows to 0) get their true entries.
fn depth_row(near: f64, far: f64, depth: DepthRange, perspective: bool) -> (f64, f64) {
    let d = near - far;
    let normal = |v: f64| v.is_finite() && v.abs() >= f64::MIN_POSITIVE;
    let sum = |plain: f64| {
        if normal(plain) {
            plain / d
        } else {
            far / d + near / d
        }
    };
    match (perspective, depth) {
        (true, DepthRange::NegativeOneToOne) => {
            let p = 2.0 * far * near;
            let zw = if normal(p) {
                p / d
            } else {
                2.0 * near * (far / d)
            };
            (sum(far + near), zw)
        }
        (true, DepthRange::ZeroToOne) => {
            let p = far * near;
            let zw = if normal(p) { p / d } else { near * (far / d) };
            (far / d, zw)
        }
        // −2/(f − n) = 2/d; −(f + n)/(f − n) = (f + n)/d; −n/(f − n) = n/d.
        (false, DepthRange::NegativeOneToOne) => (2.0 / d, sum(far + near)),
        (false, DepthRange::ZeroToOne) => (1.0 / d, near / d),
    }
}

fn check_matrix(m: DMat4, step: &'static str) -> Result<DMat4, MathError> {
    if m.is_finite() {
        Ok(m)
    } else {
        Err(MathError::Overflow { step })
    }
}

/// The perspective matrix for vertical field of view `fov_y` (radians), aspect ratio a = w/h,
/// and near/far distances n, f (positive, in front of the camera).
///
/// With t = tan(fov_y / 2):
///
/// ```text
/// z ∈ [−1, 1]                                   z ∈ [0, 1]
/// | 1/(a·t)  0    0            0          |     | 1/(a·t)  0    0          0          |
/// | 0        1/t  0            0          |     | 0        1/t  0          0          |
/// | 0        0    (f+n)/(n−f)  2fn/(n−f)  |     | 0        0    f/(n−f)    fn/(n−f)   |
/// | 0        0    −1           0          |     | 0        0    −1         0          |
/// ```
///
/// The entries are computed in an order that cannot overflow or underflow where the entry
/// itself is representable (GLM's order, 2·f·n/(f − n), overflows for n = 1e154); the results
/// differ from GLM's in the last bit at most.
///
/// # Errors
/// [`MathError::FovOutOfRange`] unless 0 < fov_y < π, [`MathError::AspectNotPositive`],
/// [`MathError::NearNotPositive`], [`MathError::NearNotLessThanFar`], [`MathError::NonFinite`],
/// [`MathError::Overflow`] when an entry is beyond f64 (aspect = 1e-310, fov = 1e-310°, or near
/// and far both near 1e300 and closer than a few ulps).
pub fn perspective(
    fov_y: f64,
    aspect: f64,
    near: f64,
    far: f64,
    depth: DepthRange,
) -> Result<DMat4, MathError> {
    finite("fov", fov_y)?;
    if fov_y <= 0.0 || fov_y >= std::f64::consts::PI {
        return Err(MathError::FovOutOfRange {
            fov_deg: fov_y.to_degrees(),
        });
    }
    check_aspect(aspect)?;
    check_near_far(near, far)?;
    let t = (fov_y / 2.0).tan();
    let (zz, zw) = depth_row(near, far, depth, true);
    check_matrix(
        DMat4::from_cols(
            DVec4::new(recip_product(aspect, t), 0.0, 0.0, 0.0),
            DVec4::new(0.0, 1.0 / t, 0.0, 0.0),
            DVec4::new(0.0, 0.0, zz, -1.0),
            DVec4::new(0.0, 0.0, zw, 0.0),
        ),
        "M_P",
    )
}

/// [`perspective`] with the field of view in degrees, as scenes give it: `fov_y_deg` in
/// (0°, 180°), checked before the conversion to radians.
///
/// Every value in that range is in range here, also those whose radians round to 0 or to π
/// (5e-324°, 179.99999999999997°): the smallest are rejected because 1/tan(fov/2) is beyond
/// f64, not as out of range; the largest are taken as the largest angle below π.
///
/// # Errors
/// [`MathError::FovOutOfRange`] unless 0° < fov_y_deg < 180°, [`MathError::Overflow`] when
/// an entry is beyond f64 (fov below about 1e-306°), and the other errors of [`perspective`].
pub fn perspective_deg(
    fov_y_deg: f64,
    aspect: f64,
    near: f64,
    far: f64,
    depth: DepthRange,
) -> Result<DMat4, MathError> {
    finite("fov", fov_y_deg)?;
    if fov_y_deg <= 0.0 || fov_y_deg >= 180.0 {
        return Err(MathError::FovOutOfRange { fov_deg: fov_y_deg });
    }
    let fov_y = fov_y_deg.to_radians();
    if fov_y == 0.0 {
        // The angle is in range, but 1/tan(fov/2) ≈ 2/fov is far beyond f64.
        check_aspect(aspect)?;
        check_near_far(near, far)?;
        return Err(MathError::Overflow { step: "M_P" });
    }
    perspective(
        fov_y.min(std::f64::consts::PI.next_down()),
        aspect,
        near,
        far,
        depth,
    )
}

/// The largest field of view in degrees, below 180°, whose radians are below π: what
/// [`perspective_deg`] and a conversion to radians both accept.
#[must_use]
pub fn max_fov_deg() -> f64 {
    let mut deg = 180f64.next_down();
    while deg.to_radians() >= std::f64::consts::PI {
        deg = deg.next_down();
    }
    deg
}

/// The smallest half height (or tan(fov/2)) whose entries 1/h and 1/(a·h) stay within f64 for
/// the aspect ratio a, with a factor 4 to spare for the rounding of conversions.
#[must_use]
pub fn min_half_height(aspect: f64) -> f64 {
    4.0 / f64::MAX / aspect.min(1.0)
}

/// The parallel (orthographic) projection of the box x ∈ [−a·h, a·h], y ∈ [−h, h],
/// z ∈ [−f, −n] (view space) onto NDC, with half height h and aspect a.
///
/// ```text
/// z ∈ [−1, 1]                                z ∈ [0, 1]
/// | 1/(a·h)  0    0         0            |   | 1/(a·h)  0    0         0         |
/// | 0        1/h  0         0            |   | 0        1/h  0         0         |
/// | 0        0    −2/(f−n)  −(f+n)/(f−n) |   | 0        0    −1/(f−n)  −n/(f−n)  |
/// | 0        0    0         1            |   | 0        0    0         1         |
/// ```
///
/// # Errors
/// [`MathError::HalfHeightNotPositive`], [`MathError::AspectNotPositive`],
/// [`MathError::NearNotPositive`], [`MathError::NearNotLessThanFar`], [`MathError::NonFinite`],
/// [`MathError::Overflow`] when an entry is beyond f64.
pub fn parallel(
    half_height: f64,
    aspect: f64,
    near: f64,
    far: f64,
    depth: DepthRange,
) -> Result<DMat4, MathError> {
    finite("half height", half_height)?;
    if half_height <= 0.0 {
        return Err(MathError::HalfHeightNotPositive { half_height });
    }
    check_aspect(aspect)?;
    check_near_far(near, far)?;
    let (zz, zw) = depth_row(near, far, depth, false);
    check_matrix(
        DMat4::from_cols(
            DVec4::new(recip_product(aspect, half_height), 0.0, 0.0, 0.0),
            DVec4::new(0.0, 1.0 / half_height, 0.0, 0.0),
            DVec4::new(0.0, 0.0, zz, 0.0),
            DVec4::new(0.0, 0.0, zw, 1.0),
        ),
        "M_P",
    )
}

/// The matrix that turns clip coordinates of the [−1, 1] convention into the [0, 1] one:
/// z' = (z + w) / 2, everything else unchanged. Identity when `from` is already [0, 1].
///
/// wgpu (like Vulkan) clips 0 ≤ z ≤ w, so the seed's OpenGL matrix goes through this step before
/// it reaches the GPU; the UI shows it as a step of its own.
#[must_use]
pub fn zero_to_one_from(from: DepthRange) -> DMat4 {
    match from {
        DepthRange::ZeroToOne => DMat4::IDENTITY,
        DepthRange::NegativeOneToOne => DMat4::from_cols(
            DVec4::X,
            DVec4::Y,
            DVec4::new(0.0, 0.0, 0.5, 0.0),
            DVec4::new(0.0, 0.0, 0.5, 1.0),
        ),
    }
}
