//! Quaternions in the slides' notation q = a + ib + jc + kd.
//!
//! `a` is the scalar part, `(b, c, d)` the vector part. GLM and glam store the same numbers as
//! `(x, y, z, w) = (b, c, d, a)`; [`Quaternion::to_dquat`] and [`Quaternion::from_dquat`] convert.
//!
//! The basis obeys i² = j² = k² = ijk = −1, from which ij = k, jk = i, ki = j and
//! ji = −k, kj = −i, ik = −j: the product is not commutative.

use std::fmt;
use std::ops::{Add, Mul, Neg};

use glam::{DMat3, DMat4, DQuat, DVec3};
use serde::{Deserialize, Serialize};

use crate::error::{MathError, finite};

/// A quaternion a + ib + jc + kd, in f64.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quaternion {
    /// Scalar (real) part.
    pub a: f64,
    /// Coefficient of i.
    pub b: f64,
    /// Coefficient of j.
    pub c: f64,
    /// Coefficient of k.
    pub d: f64,
}

/// One of the four basis elements 1, i, j, k.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Basis {
    /// The real unit.
    One,
    /// The first imaginary unit.
    I,
    /// The second imaginary unit.
    J,
    /// The third imaginary unit.
    K,
}

impl Basis {
    /// All four, in the order 1, i, j, k.
    pub const ALL: [Self; 4] = [Self::One, Self::I, Self::J, Self::K];

    /// The unit quaternion this basis element stands for.
    #[must_use]
    pub const fn quaternion(self) -> Quaternion {
        match self {
            Self::One => Quaternion::new(1.0, 0.0, 0.0, 0.0),
            Self::I => Quaternion::new(0.0, 1.0, 0.0, 0.0),
            Self::J => Quaternion::new(0.0, 0.0, 1.0, 0.0),
            Self::K => Quaternion::new(0.0, 0.0, 0.0, 1.0),
        }
    }

    /// The symbol: "1", "i", "j" or "k".
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::One => "1",
            Self::I => "i",
            Self::J => "j",
            Self::K => "k",
        }
    }

    /// The product `self · rhs` as a sign (±1) and a basis element, computed with the Hamilton
    /// product so the table follows from i² = j² = k² = ijk = −1 rather than being typed in.
    #[must_use]
    pub fn product(self, rhs: Self) -> (i8, Self) {
        let p = self.quaternion() * rhs.quaternion();
        let parts = [p.a, p.b, p.c, p.d];
        // Exactly one component is ±1: the Hamilton product of two basis units is a signed unit.
        let (index, value) = parts
            .iter()
            .copied()
            .enumerate()
            .fold((0, 0.0), |best, (i, v)| {
                if v.abs() > f64::abs(best.1) {
                    (i, v)
                } else {
                    best
                }
            });
        (if value < 0.0 { -1 } else { 1 }, Self::ALL[index])
    }
}

impl Quaternion {
    /// The identity rotation 1 + 0i + 0j + 0k.
    pub const IDENTITY: Self = Self::new(1.0, 0.0, 0.0, 0.0);
    /// The zero quaternion.
    pub const ZERO: Self = Self::new(0.0, 0.0, 0.0, 0.0);

    /// a + ib + jc + kd.
    #[must_use]
    pub const fn new(a: f64, b: f64, c: f64, d: f64) -> Self {
        Self { a, b, c, d }
    }

    /// The quaternion with scalar part `a` and vector part `v`.
    #[must_use]
    pub fn from_scalar_vector(a: f64, v: DVec3) -> Self {
        Self::new(a, v.x, v.y, v.z)
    }

    /// The vector part (b, c, d).
    #[must_use]
    pub fn vector(self) -> DVec3 {
        DVec3::new(self.b, self.c, self.d)
    }

    /// The four components [a, b, c, d].
    #[must_use]
    pub fn to_array(self) -> [f64; 4] {
        [self.a, self.b, self.c, self.d]
    }

    /// Checks that all four components are finite.
    ///
    /// # Errors
    /// [`MathError::NonFinite`] naming the first bad component.
    pub fn check_finite(self) -> Result<Self, MathError> {
        finite("quaternion a", self.a)?;
        finite("quaternion b", self.b)?;
        finite("quaternion c", self.c)?;
        finite("quaternion d", self.d)?;
        Ok(self)
    }

    /// The rotation of `angle` radians about `axis`: q = cos(θ/2) + sin(θ/2)(ix + jy + kz).
    ///
    /// The axis is normalized first (with a scaled norm, so any finite non-zero length works,
    /// 1e-300 or 1e300 alike); the result is unitary. This is the course's definition; GLM's
    /// `angleAxis` does not normalize and `rotate` only sometimes, see [`crate::glm`].
    ///
    /// # Errors
    /// [`MathError::ZeroAxis`] for the zero axis, [`MathError::NonFinite`] for NaN or infinite
    /// input.
    pub fn from_axis_angle(axis: DVec3, angle: f64) -> Result<Self, MathError> {
        finite("axis x", axis.x)?;
        finite("axis y", axis.y)?;
        finite("axis z", axis.z)?;
        finite("angle", angle)?;
        let m = axis.abs().max_element();
        if m == 0.0 {
            return Err(MathError::ZeroAxis);
        }
        let scaled = axis / m;
        let v = scaled / scaled.length();
        let (s, c) = (angle / 2.0).sin_cos();
        Ok(Self::from_scalar_vector(c, v * s))
    }

    /// Sum, component by component.
    #[must_use]
    pub fn sum(self, rhs: Self) -> Self {
        Self::new(
            self.a + rhs.a,
            self.b + rhs.b,
            self.c + rhs.c,
            self.d + rhs.d,
        )
    }

    /// Product with a real scalar.
    #[must_use]
    pub fn scale(self, s: f64) -> Self {
        Self::new(self.a * s, self.b * s, self.c * s, self.d * s)
    }

    /// The Hamilton product `self · rhs`, as printed in the slides:
    ///
    /// ```text
    ///   (a1a2 − b1b2 − c1c2 − d1d2)
    /// + i(a1b2 + b1a2 + c1d2 − d1c2)
    /// + j(a1c2 + c1a2 + d1b2 − b1d2)
    /// + k(a1d2 + d1a2 + b1c2 − c1b2)
    /// ```
    ///
    /// In IEEE arithmetic, as GLM computes it: components whose products exceed f64 (beyond
    /// about 1.3e154 each for unit-free input) give ±∞ or NaN; unit quaternions never do.
    #[must_use]
    pub fn hamilton(self, rhs: Self) -> Self {
        let (a1, b1, c1, d1) = (self.a, self.b, self.c, self.d);
        let (a2, b2, c2, d2) = (rhs.a, rhs.b, rhs.c, rhs.d);
        Self::new(
            a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
            a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
            a1 * c2 + c1 * a2 + d1 * b2 - b1 * d2,
            a1 * d2 + d1 * a2 + b1 * c2 - c1 * b2,
        )
    }

    /// The norm ‖q‖ = √(a² + b² + c² + d²), computed as `hypot` does: scaled by the largest
    /// component before squaring, so components up to f64::MAX or down to subnormals give the
    /// right norm instead of ∞ or 0. ∞ only when the norm itself exceeds f64 (it can reach
    /// 2 · f64::MAX); NaN for NaN input.
    #[must_use]
    pub fn norm(self) -> f64 {
        let m = self.max_abs();
        if m == 0.0 || !m.is_finite() {
            // 0, ∞ or NaN: the scaled sum would be 0/0 or ∞/∞.
            return if self.to_array().iter().any(|v| v.is_nan()) {
                f64::NAN
            } else {
                m
            };
        }
        m * self.divide(m).dot(self.divide(m)).sqrt()
    }

    /// The largest |component|.
    fn max_abs(self) -> f64 {
        self.a
            .abs()
            .max(self.b.abs())
            .max(self.c.abs())
            .max(self.d.abs())
    }

    /// Each component divided by `s` (a division, not a product with 1/s, which overflows for
    /// subnormal s).
    fn divide(self, s: f64) -> Self {
        Self::new(self.a / s, self.b / s, self.c / s, self.d / s)
    }

    /// The dot product a1a2 + b1b2 + c1c2 + d1d2 (GLM's `dot`), as IEEE arithmetic gives it:
    /// ±∞ when the exact value is beyond f64.
    #[must_use]
    pub fn dot(self, rhs: Self) -> f64 {
        self.a * rhs.a + self.b * rhs.b + self.c * rhs.c + self.d * rhs.d
    }

    /// The phase θ = arccos(a / ‖q‖), in radians, in [0, π].
    ///
    /// # Errors
    /// [`MathError::ZeroQuaternionPhase`] for the zero quaternion.
    pub fn phase(self) -> Result<f64, MathError> {
        self.check_finite()?;
        let m = self.max_abs();
        if m == 0.0 {
            return Err(MathError::ZeroQuaternionPhase);
        }
        // The phase is scale-free: q/m has norm in [1, 2], so nothing overflows or underflows.
        let s = self.divide(m);
        // Rounding can push a/‖q‖ a hair past ±1, where acos is NaN.
        Ok((s.a / s.norm()).clamp(-1.0, 1.0).acos())
    }

    /// The power q^α = ‖q‖^α (cos(αθ) + (ib + jc + kd)/√(b² + c² + d²) · sin(αθ)), θ the phase.
    ///
    /// For a unit quaternion this scales the rotation angle by α: (rotation by φ)^α is the
    /// rotation by αφ about the same axis, which is what slerp from 1 to q walks along.
    ///
    /// # Errors
    /// [`MathError::ZeroToNonPositivePower`] for 0^α with α ≤ 0, [`MathError::PowerOfNegativeReal`]
    /// for a negative real quaternion (vector part zero, so no axis) and a non-integer α,
    /// [`MathError::Overflow`] when ‖q‖^α is beyond f64 (e.g. ‖q‖ = 1e200, α = 2),
    /// [`MathError::NonFinite`] for NaN or infinite input.
    pub fn powf(self, alpha: f64) -> Result<Self, MathError> {
        finite("exponent", alpha)?;
        self.check_finite()?;
        let n = self.norm();
        if !n.is_finite() {
            return Err(MathError::Overflow { step: "‖q‖" });
        }
        if n == 0.0 {
            return if alpha > 0.0 {
                Ok(Self::ZERO)
            } else {
                Err(MathError::ZeroToNonPositivePower { exponent: alpha })
            };
        }
        let theta = self.phase()?;
        let v = self.vector();
        let vlen = norm3(v);
        let scale = n.powf(alpha);
        if !scale.is_finite() {
            return Err(MathError::Overflow { step: "‖q‖^α" });
        }
        if vlen == 0.0 {
            // A real quaternion: positive reals have θ = 0, where sin(αθ) = 0 and any axis works.
            if self.a > 0.0 {
                return Ok(Self::new(scale, 0.0, 0.0, 0.0));
            }
            // Negative reals have θ = π; only integer powers stay real and unique.
            if alpha.fract() == 0.0 {
                return Ok(Self::new(scale * (alpha * theta).cos(), 0.0, 0.0, 0.0));
            }
            return Err(MathError::PowerOfNegativeReal);
        }
        let (s, c) = (alpha * theta).sin_cos();
        Ok(Self::from_scalar_vector(scale * c, v / vlen * (scale * s)))
    }

    /// The conjugate a − ib − jc − kd.
    #[must_use]
    pub fn conjugate(self) -> Self {
        Self::new(self.a, -self.b, -self.c, -self.d)
    }

    /// The inverse q⁻¹ = q* / ‖q‖², so that q · q⁻¹ = 1.
    ///
    /// Computed as (q* / ‖q‖) / ‖q‖ with the scaled norm, so ‖q‖² never has to exist in f64:
    /// q = 1e200 has the inverse 1e-200. Where ‖q‖ itself exceeds f64 ({−f64::MAX, f64::MAX, 0,
    /// 0}), q is divided by its largest component m first: q⁻¹ = (u* / ‖u‖²) / m with u = q / m.
    ///
    /// # Errors
    /// [`MathError::ZeroQuaternionInverse`] for the zero quaternion, [`MathError::Overflow`]
    /// when 1/‖q‖ is beyond f64 (‖q‖ below about 5.6e-309), [`MathError::NonFinite`].
    pub fn try_inverse(self) -> Result<Self, MathError> {
        self.check_finite()?;
        let n = self.norm();
        if n == 0.0 {
            return Err(MathError::ZeroQuaternionInverse);
        }
        let inv = if n.is_finite() {
            self.conjugate().divide(n).divide(n)
        } else {
            // ‖q‖ = ∞ but every component is finite: q / m has a norm in [1, 2], so neither
            // step overflows (the result is tiny, perhaps subnormal, but not 0).
            let m = self.max_abs();
            let u = self.divide(m);
            u.conjugate().divide(u.dot(u)).divide(m)
        };
        if inv.to_array().iter().all(|v| v.is_finite()) {
            Ok(inv)
        } else {
            Err(MathError::Overflow {
                step: "q⁻¹ = q* / ‖q‖²",
            })
        }
    }

    /// The unit quaternion q / ‖q‖ (GLM's `normalize`, which multiplies by 1/‖q‖ and so
    /// differs from this in the last bit at most).
    ///
    /// q is first divided by its largest component, so every finite non-zero q normalizes,
    /// {1, 1, f64::MAX, 1} to {0, 0, 1, 0} and 1e-310 to 1.
    ///
    /// # Errors
    /// [`MathError::ZeroQuaternionNormalize`] for the zero quaternion, [`MathError::NonFinite`].
    pub fn try_normalize(self) -> Result<Self, MathError> {
        self.check_finite()?;
        let m = self.max_abs();
        if m == 0.0 {
            return Err(MathError::ZeroQuaternionNormalize);
        }
        let s = self.divide(m);
        Ok(s.divide(s.norm()))
    }

    /// Whether ‖q‖ is 1 within `tolerance`.
    #[must_use]
    pub fn is_unit(self, tolerance: f64) -> bool {
        (self.norm() - 1.0).abs() <= tolerance
    }

    /// The 3×3 rotation matrix of a unit quaternion, for column vectors (p' = R·p).
    ///
    /// ```text
    /// | 1 − 2c² − 2d²   2bc − 2ad       2bd + 2ac     |
    /// | 2bc + 2ad       1 − 2b² − 2d²   2cd − 2ab     |
    /// | 2bd − 2ac       2cd + 2ab       1 − 2b² − 2c² |
    /// ```
    ///
    /// For a unit quaternion every entry lies in [−1, 1]; for another one the entries are the
    /// IEEE products of its components (so beyond about 1e154 they overflow).
    ///
    /// This is GLM's `mat3_cast` and glam's `DMat3::from_quat`. The slides print its transpose
    /// (see [`Quaternion::to_mat3_as_printed`]). q and −q give the same matrix: every term is a
    /// product of two components.
    #[must_use]
    pub fn to_mat3(self) -> DMat3 {
        let Self { a, b, c, d } = self;
        DMat3::from_cols(
            DVec3::new(
                1.0 - 2.0 * c * c - 2.0 * d * d,
                2.0 * b * c + 2.0 * a * d,
                2.0 * b * d - 2.0 * a * c,
            ),
            DVec3::new(
                2.0 * b * c - 2.0 * a * d,
                1.0 - 2.0 * b * b - 2.0 * d * d,
                2.0 * c * d + 2.0 * a * b,
            ),
            DVec3::new(
                2.0 * b * d + 2.0 * a * c,
                2.0 * c * d - 2.0 * a * b,
                1.0 - 2.0 * b * b - 2.0 * c * c,
            ),
        )
    }

    /// The 4×4 homogeneous rotation matrix (GLM's `mat4_cast`, `glm::mat4(q)`).
    #[must_use]
    pub fn to_mat4(self) -> DMat4 {
        DMat4::from_mat3(self.to_mat3())
    }

    /// R(q) exactly as the slide prints it: rows (1 − 2c² − 2d², 2bc + 2ad, 2bd − 2ac), …
    ///
    /// Read as a matrix for column vectors this is the transpose of [`Quaternion::to_mat3`], the
    /// rotation by −θ; it is the right matrix only for row vectors (p' = p·R). Kept to show
    /// the misprint, never used by the pipeline.
    #[must_use]
    pub fn to_mat3_as_printed(self) -> DMat3 {
        self.to_mat3().transpose()
    }

    /// Applies the slide's printed R(q) to a column vector: the rotation by −θ, see
    /// [`Quaternion::to_mat3_as_printed`].
    #[must_use]
    pub fn rotate_as_printed(self, v: DVec3) -> DVec3 {
        self.to_mat3_as_printed() * v
    }

    /// The largest element of R(self · rhs) − R(self) · R(rhs): zero (up to rounding) because
    /// M1 · M2 ⇔ q1 · q2.
    #[must_use]
    pub fn composition_error(self, rhs: Self) -> f64 {
        let d = (self * rhs).to_mat3() - self.to_mat3() * rhs.to_mat3();
        d.to_cols_array()
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()))
    }

    /// Rotates a vector: q · (0 + v) · q*, for a unit quaternion.
    #[must_use]
    pub fn rotate(self, v: DVec3) -> DVec3 {
        (self * Self::from_scalar_vector(0.0, v) * self.conjugate()).vector()
    }

    /// The rotation angle 2·acos(|a|) in [0, π] and the unit axis, of a unit quaternion.
    ///
    /// For the identity the axis is undefined; +x is returned.
    #[must_use]
    pub fn angle_axis(self) -> (f64, DVec3) {
        // q and −q are the same rotation: pick the representative with a ≥ 0 so the angle is ≤ π.
        let q = if self.a < 0.0 { -self } else { self };
        let angle = 2.0 * q.a.clamp(-1.0, 1.0).acos();
        let v = q.vector();
        let len = v.length();
        let axis = if len > 1e-12 { v / len } else { DVec3::X };
        (angle, axis)
    }

    /// The same quaternion as glam's `DQuat` (x, y, z, w) = (b, c, d, a).
    #[must_use]
    pub fn to_dquat(self) -> DQuat {
        DQuat::from_xyzw(self.b, self.c, self.d, self.a)
    }

    /// From glam's `DQuat`.
    #[must_use]
    pub fn from_dquat(q: DQuat) -> Self {
        Self::new(q.w, q.x, q.y, q.z)
    }

    /// The component-wise distance to `rhs`, treating q and −q as equal (they encode one rotation).
    #[must_use]
    pub fn rotation_distance(self, rhs: Self) -> f64 {
        let d1 = self.sum(-rhs).norm();
        let d2 = self.sum(rhs).norm();
        d1.min(d2)
    }
}

/// |v| with the scaling `hypot` uses: no overflow for components up to f64::MAX, no underflow
/// to 0 for subnormal ones. ∞ only when |v| itself exceeds f64.
#[must_use]
pub fn norm3(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return if v.is_nan() { f64::NAN } else { m };
    }
    m * (v / m).length()
}

impl Add for Quaternion {
    type Output = Self;
    fn add(self, rhs: Self) -> Self {
        self.sum(rhs)
    }
}

impl Neg for Quaternion {
    type Output = Self;
    fn neg(self) -> Self {
        self.scale(-1.0)
    }
}

impl Mul for Quaternion {
    type Output = Self;
    /// The Hamilton product.
    fn mul(self, rhs: Self) -> Self {
        self.hamilton(rhs)
    }
}

impl Mul<Quaternion> for f64 {
    type Output = Quaternion;
    fn mul(self, rhs: Quaternion) -> Quaternion {
        rhs.scale(self)
    }
}

impl fmt::Display for Quaternion {
    /// Writes `a + bi + cj + dk` with signs folded in (`0.966 - 0.259i + 0j + 0k`); honours the
    /// formatter's precision.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = f.precision().unwrap_or(4);
        let term = |v: f64| {
            if v < 0.0 {
                format!(" - {:.p$}", -v)
            } else {
                format!(" + {v:.p$}")
            }
        };
        write!(
            f,
            "{:.p$}{}i{}j{}k",
            self.a,
            term(self.b),
            term(self.c),
            term(self.d)
        )
    }
}
