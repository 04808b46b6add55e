//! Why a view's geometry could not be computed, and the checks that say so.

use glam::{DMat4, DVec3};
use thiserror::Error;

use crate::error::MathError;

/// Why a view's geometry could not be computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ViewError {
    /// An input was NaN or infinite.
    #[error("{what} must be a finite number (got {value})")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The value received.
        value: f64,
    },
    /// A matrix that must be inverted is singular (or not finite).
    #[error("{what} is not invertible (determinant {determinant:e}), so {consequence}")]
    Singular {
        /// The matrix, e.g. "M_W".
        what: &'static str,
        /// Its determinant.
        determinant: f64,
        /// What cannot be computed because of it.
        consequence: &'static str,
    },
    /// A size or length must be positive.
    #[error("{what} must be greater than 0 (got {value})")]
    NotPositive {
        /// Which input.
        what: &'static str,
        /// The value received.
        value: f64,
    },
    /// A direction was the zero vector.
    #[error("{what} is the zero vector, so it has no direction")]
    ZeroVector {
        /// Which input.
        what: &'static str,
    },
    /// The point is behind the camera that looks at it (w ≤ 0 in its clip space).
    #[error("the point is behind the camera (w = {w} ≤ 0), so it has no pixel")]
    BehindCamera {
        /// The clip-space w.
        w: f64,
    },
    /// A viewport without pixels.
    #[error("the viewport must be at least 1 × 1 pixels (got {width} × {height})")]
    EmptyViewport {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// A maths error of the core (an invalid projection, look-at, quaternion…).
    #[error(transparent)]
    Math(#[from] MathError),
}

/// Checks that `value` is finite.
pub(crate) fn finite(what: &'static str, value: f64) -> Result<f64, ViewError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ViewError::NonFinite { what, value })
    }
}

/// Checks that every component of `v` is finite.
pub(crate) fn finite_vec(what: &'static str, v: DVec3) -> Result<DVec3, ViewError> {
    for c in v.to_array() {
        finite(what, c)?;
    }
    Ok(v)
}

/// The inverse of `m`, or [`ViewError::Singular`] when it has none worth the name.
pub(crate) fn inverse(
    m: DMat4,
    what: &'static str,
    consequence: &'static str,
) -> Result<DMat4, ViewError> {
    let determinant = m.determinant();
    // Relative to the size of the entries, so that a tiny but regular matrix still inverts.
    let scale = m
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |acc, v| acc.max(v.abs()));
    let singular = ViewError::Singular {
        what,
        determinant,
        consequence,
    };
    if !determinant.is_finite() || !scale.is_finite() || scale == 0.0 {
        return Err(singular);
    }
    if determinant.abs() <= 1e-14 * scale.powi(4) {
        return Err(singular);
    }
    let inv = m.inverse();
    if inv.to_cols_array().iter().all(|v| v.is_finite()) {
        Ok(inv)
    } else {
        Err(singular)
    }
}
