//! Euler angles in the course's convention, and the two extraction algorithms.
//!
//! The course composes R = Ry(yaw) · Rx(pitch) · Rz(roll): applied to a column vector, roll
//! about z acts first, then pitch about x, then yaw about y (the "zxy order" of the slides).
//! The quaternion with the same meaning is q = qy(yaw) · qx(pitch) · qz(roll), because
//! M1 · M2 ⇔ q1 · q2.
//!
//! Pitch = ±90° is gimbal lock: roll's axis is turned onto yaw's, and only yaw ∓ roll (for
//! ±90°) survives in the matrix.

use glam::DMat3;
use serde::{Deserialize, Serialize};

use crate::error::{MathError, finite};
use crate::quaternion::Quaternion;

/// How close to ±1 the sine of the pitch must come to be treated as gimbal lock.
pub const GIMBAL_TOLERANCE: f64 = 1e-9;

/// Yaw (about y), pitch (about x) and roll (about z), in radians.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EulerAngles {
    /// Rotation about the y axis, radians.
    pub yaw: f64,
    /// Rotation about the x axis, radians.
    pub pitch: f64,
    /// Rotation about the z axis, radians.
    pub roll: f64,
}

impl EulerAngles {
    /// From radians.
    #[must_use]
    pub const fn new(yaw: f64, pitch: f64, roll: f64) -> Self {
        Self { yaw, pitch, roll }
    }

    /// From degrees, as the UI and the scene file give them.
    #[must_use]
    pub fn from_degrees(yaw: f64, pitch: f64, roll: f64) -> Self {
        Self::new(yaw.to_radians(), pitch.to_radians(), roll.to_radians())
    }

    /// [yaw, pitch, roll] in degrees.
    #[must_use]
    pub fn to_degrees(self) -> [f64; 3] {
        [
            self.yaw.to_degrees(),
            self.pitch.to_degrees(),
            self.roll.to_degrees(),
        ]
    }

    /// Checks that the three angles are finite.
    ///
    /// # Errors
    /// [`MathError::NonFinite`] naming the angle.
    pub fn check_finite(self) -> Result<Self, MathError> {
        finite("yaw", self.yaw)?;
        finite("pitch", self.pitch)?;
        finite("roll", self.roll)?;
        Ok(self)
    }

    /// R = Ry(yaw) · Rx(pitch) · Rz(roll).
    #[must_use]
    pub fn to_mat3(self) -> DMat3 {
        DMat3::from_rotation_y(self.yaw)
            * DMat3::from_rotation_x(self.pitch)
            * DMat3::from_rotation_z(self.roll)
    }

    /// q = (cos(yaw/2) + j sin(yaw/2)) · (cos(pitch/2) + i sin(pitch/2)) · (cos(roll/2) + k sin(roll/2)).
    ///
    /// Expanded, with cy = cos(yaw/2), sy = sin(yaw/2) and so on:
    ///
    /// ```text
    /// a = cy·cp·cr + sy·sp·sr     b = cy·sp·cr + sy·cp·sr
    /// c = sy·cp·cr − cy·sp·sr     d = cy·cp·sr − sy·sp·cr
    /// ```
    ///
    /// The slide prints − in a and b; see [`EulerAngles::to_quaternion_as_printed`].
    #[must_use]
    pub fn to_quaternion(self) -> Quaternion {
        let (sy, cy) = (self.yaw / 2.0).sin_cos();
        let (sp, cp) = (self.pitch / 2.0).sin_cos();
        let (sr, cr) = (self.roll / 2.0).sin_cos();
        Quaternion::new(
            cy * cp * cr + sy * sp * sr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
            cy * cp * sr - sy * sp * cr,
        )
    }

    /// The product qy · qx · qz computed factor by factor with the Hamilton product.
    ///
    /// Equal to [`EulerAngles::to_quaternion`]; kept separate so the expansion is checked, not assumed.
    #[must_use]
    pub fn to_quaternion_by_factors(self) -> [Quaternion; 4] {
        let qy = Quaternion::new((self.yaw / 2.0).cos(), 0.0, (self.yaw / 2.0).sin(), 0.0);
        let qx = Quaternion::new((self.pitch / 2.0).cos(), (self.pitch / 2.0).sin(), 0.0, 0.0);
        let qz = Quaternion::new((self.roll / 2.0).cos(), 0.0, 0.0, (self.roll / 2.0).sin());
        [qy, qx, qz, qy * qx * qz]
    }

    /// The expanded formula exactly as the slide prints it, signs included:
    /// a = cy·cp·cr − sy·sp·sr and b = cy·sp·cr − sy·cp·sr (both should have +).
    ///
    /// It agrees with the correct product only when roll or both yaw and pitch vanish, and in
    /// general it is not even a unit quaternion.
    #[must_use]
    pub fn to_quaternion_as_printed(self) -> Quaternion {
        let (sy, cy) = (self.yaw / 2.0).sin_cos();
        let (sp, cp) = (self.pitch / 2.0).sin_cos();
        let (sr, cr) = (self.roll / 2.0).sin_cos();
        Quaternion::new(
            cy * cp * cr - sy * sp * sr,
            cy * sp * cr - sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
            cy * cp * sr - sy * sp * cr,
        )
    }
}

/// The result of extracting course-order Euler angles from a rotation matrix.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum EulerExtraction {
    /// Away from gimbal lock every rotation has exactly two angle triples (pitch and π − pitch).
    Regular {
        /// The solution with pitch in [−90°, 90°].
        first: EulerAngles,
        /// The solution with pitch = π − first.pitch.
        second: EulerAngles,
    },
    /// Pitch = ±90°: only yaw ∓ roll is determined; roll is set to 0 and yaw carries it all.
    GimbalLock {
        /// The representative with roll = 0.
        angles: EulerAngles,
        /// yaw − roll for pitch = +90°, yaw + roll for pitch = −90° (radians).
        combined: f64,
    },
}

impl EulerExtraction {
    /// The first (or only) solution.
    #[must_use]
    pub fn primary(&self) -> EulerAngles {
        match self {
            Self::Regular { first, .. } => *first,
            Self::GimbalLock { angles, .. } => *angles,
        }
    }
}

/// Largest deviation of RᵀR from I, and the determinant.
fn orthonormality(m: DMat3) -> (f64, f64) {
    let e = m.transpose() * m - DMat3::IDENTITY;
    let dev = e
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |acc, v| acc.max(v.abs()));
    (dev, m.determinant())
}

fn check_rotation(m: DMat3) -> Result<(), MathError> {
    for v in m.to_cols_array() {
        finite("matrix element", v)?;
    }
    let (dev, det) = orthonormality(m);
    if dev > 1e-6 || (det - 1.0).abs() > 1e-6 {
        return Err(MathError::NotARotation { deviation: dev });
    }
    Ok(())
}

/// Element R_rc (1-based row, column, as the slides number them) of a column-major matrix.
#[must_use]
pub fn element(m: DMat3, row: usize, col: usize) -> f64 {
    m.col(col - 1)[row - 1]
}

/// Extracts yaw, pitch, roll of R = Ry(yaw)·Rx(pitch)·Rz(roll), both solutions or the lock branch.
///
/// From the product: R23 = −sin(pitch), R13 = sin(yaw)cos(pitch), R33 = cos(yaw)cos(pitch),
/// R21 = cos(pitch)sin(roll), R22 = cos(pitch)cos(roll). At pitch = +90°, R11 = cos(yaw − roll)
/// and R12 = sin(yaw − roll); at −90°, R11 = cos(yaw + roll) and R12 = −sin(yaw + roll).
///
/// # Errors
/// [`MathError::NotARotation`] when `m` is not orthonormal with determinant 1, or
/// [`MathError::NonFinite`].
pub fn extract_course_order(m: DMat3) -> Result<EulerExtraction, MathError> {
    check_rotation(m)?;
    let r = |row, col| element(m, row, col);
    let s = -r(2, 3);
    if s.abs() >= 1.0 - GIMBAL_TOLERANCE {
        let (pitch, combined) = if s > 0.0 {
            (std::f64::consts::FRAC_PI_2, r(1, 2).atan2(r(1, 1)))
        } else {
            (-std::f64::consts::FRAC_PI_2, (-r(1, 2)).atan2(r(1, 1)))
        };
        return Ok(EulerExtraction::GimbalLock {
            angles: EulerAngles::new(combined, pitch, 0.0),
            combined,
        });
    }
    let p1 = s.asin();
    let p2 = std::f64::consts::PI - p1;
    let solve = |p: f64| {
        let c = p.cos();
        EulerAngles::new(
            (r(1, 3) / c).atan2(r(3, 3) / c),
            p,
            (r(2, 1) / c).atan2(r(2, 2) / c),
        )
    };
    Ok(EulerExtraction::Regular {
        first: solve(p1),
        second: solve(p2),
    })
}

/// Angles (ψ about x, θ about y, φ about z) of R = Rz(φ)·Ry(θ)·Rx(ψ), the convention of the
/// slide's extraction algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ZyxAngles {
    /// ψ, about x, radians.
    pub psi: f64,
    /// θ, about y, radians.
    pub theta: f64,
    /// φ, about z, radians.
    pub phi: f64,
}

impl ZyxAngles {
    /// Rz(φ)·Ry(θ)·Rx(ψ).
    #[must_use]
    pub fn to_mat3(self) -> DMat3 {
        DMat3::from_rotation_z(self.phi)
            * DMat3::from_rotation_y(self.theta)
            * DMat3::from_rotation_x(self.psi)
    }
}

/// What the slide's algorithm returns.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum ZyxExtraction {
    /// R31 ≠ ±1: two solutions.
    Regular {
        /// θ1 = −asin(R31).
        first: ZyxAngles,
        /// θ2 = π − θ1.
        second: ZyxAngles,
    },
    /// R31 = ±1: φ set to 0.
    GimbalLock {
        /// The representative with φ = 0.
        angles: ZyxAngles,
    },
}

impl ZyxExtraction {
    /// The first (or only) solution.
    #[must_use]
    pub fn primary(&self) -> ZyxAngles {
        match self {
            Self::Regular { first, .. } => *first,
            Self::GimbalLock { angles } => *angles,
        }
    }
}

/// The slide's extraction algorithm, line by line as printed (after Slabaugh).
///
/// It is correct for R = Rz(φ)·Ry(θ)·Rx(ψ), the convention printed above it, but that is not the
/// course's Ry·Rx·Rz: applied to a course matrix it returns angles of a different convention.
///
/// # Errors
/// [`MathError::NotARotation`] or [`MathError::NonFinite`].
pub fn extract_slide_zyx(m: DMat3) -> Result<ZyxExtraction, MathError> {
    check_rotation(m)?;
    let r = |row, col| element(m, row, col);
    let r31 = r(3, 1);
    if (r31.abs() - 1.0).abs() > GIMBAL_TOLERANCE {
        let t1 = -r31.clamp(-1.0, 1.0).asin();
        let t2 = std::f64::consts::PI - t1;
        let solve = |t: f64| {
            let c = t.cos();
            ZyxAngles {
                psi: (r(3, 2) / c).atan2(r(3, 3) / c),
                theta: t,
                phi: (r(2, 1) / c).atan2(r(1, 1) / c),
            }
        };
        return Ok(ZyxExtraction::Regular {
            first: solve(t1),
            second: solve(t2),
        });
    }
    let phi = 0.0;
    let angles = if r31 < 0.0 {
        ZyxAngles {
            psi: phi + r(1, 2).atan2(r(1, 3)),
            theta: std::f64::consts::FRAC_PI_2,
            phi,
        }
    } else {
        ZyxAngles {
            psi: -phi + (-r(1, 2)).atan2(-r(1, 3)),
            theta: -std::f64::consts::FRAC_PI_2,
            phi,
        }
    };
    Ok(ZyxExtraction::GimbalLock { angles })
}

/// Wraps an angle into (−π, π].
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let r = a.rem_euclid(tau);
    if r > std::f64::consts::PI { r - tau } else { r }
}
