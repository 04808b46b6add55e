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

/// How small cos(pitch) must be for a matrix to be treated as gimbal lock.
///
/// cos(pitch) is read as the length of the two entries beside the sine (`hypot`), which stays
/// exact near ±90° where 1 − |sin| does not (1 − sin(90° − δ) ≈ δ²/2 is below 1e-9 for every δ
/// under 0.0026°). A matrix built at exactly ±90° in f64 has cos(pitch) ≈ 6e-17 plus a few
/// ulps of rounding; 8 ε ≈ 1.8e-15 (pitch within 1e-13° of ±90°) leaves room for that and for a
/// matrix that went through a quaternion, and nothing more: every pitch the UI can show as
/// different from 90° is extracted as a regular solution.
pub const GIMBAL_TOLERANCE: f64 = 8.0 * f64::EPSILON;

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
/// Near the lock the method matters (it is GLM's `extractEulerAngleYXZ`):
/// - pitch = atan2(−R23, cos(pitch)) with cos(pitch) = hypot(R21, R22), not asin(−R23): asin of a
///   number within rounding of ±1 loses half the digits, atan2 none (and needs no clamping);
/// - yaw = atan2(±R13, ±R33), and roll is then solved from yaw rather than from its own pair:
///   Ry(yaw)ᵀ·R = Rx(pitch)·Rz(roll) gives cos(roll) = cos(yaw)·R11 − sin(yaw)·R31 and
///   sin(roll) = sin(yaw)·R32 − cos(yaw)·R12 for any pitch. Near ±90° the two pairs are tiny
///   and their rounding errors independent, so solving each on its own rebuilds a matrix off
///   by 1e-5 at 89.999°; tied to yaw, the rebuilt matrix matches to about 1e-16 up to the lock.
///
/// The lock is reported only when cos(pitch) ≤ [`GIMBAL_TOLERANCE`].
///
/// # Errors
/// [`MathError::NotARotation`] when `m` is not orthonormal with determinant 1, or
/// [`MathError::NonFinite`].
pub fn extract_course_order(m: DMat3) -> Result<EulerExtraction, MathError> {
    check_rotation(m)?;
    let r = |row, col| element(m, row, col);
    let s = -r(2, 3);
    let c = r(2, 1).hypot(r(2, 2));
    if c <= GIMBAL_TOLERANCE {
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
    let p1 = s.atan2(c);
    let p2 = std::f64::consts::PI - p1;
    // cos(p2) = −c < 0 flips the signs of the yaw pair.
    let solve = |pitch: f64, sign: f64| {
        let yaw = (sign * r(1, 3)).atan2(sign * r(3, 3));
        let (sy, cy) = yaw.sin_cos();
        let roll = (sy * r(3, 2) - cy * r(1, 2)).atan2(cy * r(1, 1) - sy * r(3, 1));
        EulerAngles::new(yaw, pitch, roll)
    };
    Ok(EulerExtraction::Regular {
        first: solve(p1, 1.0),
        second: solve(p2, -1.0),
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
    /// cos θ > [`GIMBAL_TOLERANCE`]: two solutions.
    Regular {
        /// θ1 = −asin(R31), computed as atan2(−R31, cos θ).
        first: ZyxAngles,
        /// θ2 = π − θ1.
        second: ZyxAngles,
    },
    /// cos θ ≤ [`GIMBAL_TOLERANCE`] (R31 = ±1): φ set to 0.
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

/// The slide's extraction algorithm (after Slabaugh), with two changes that keep it exact up
/// to the lock.
///
/// It is correct for R = Rz(φ)·Ry(θ)·Rx(ψ), the convention printed above it, but that is not the
/// course's Ry·Rx·Rz: applied to a course matrix it returns angles of a different convention.
///
/// As printed, θ = −asin(R31), ψ = atan2(R32/cos θ, R33/cos θ), φ = atan2(R21/cos θ, R11/cos θ),
/// and the lock is R31 = ±1. Here:
/// - θ = atan2(−R31, cos θ) with cos θ = hypot(R32, R33): the same angle for a rotation, but
///   asin(R31) is exactly ±90° for every θ within 1e-8 rad of the lock (R31 rounds to ±1);
/// - φ is solved from ψ: R·Rx(ψ)ᵀ = Rz(φ)·Ry(θ) gives sin φ = sin ψ·R13 − cos ψ·R12 and
///   cos φ = cos ψ·R22 − sin ψ·R23 for any θ, so the rebuilt matrix matches near the lock too;
/// - the lock is cos θ ≤ [`GIMBAL_TOLERANCE`], not |R31| within 1e-9 of 1 (which snaps every
///   θ within 0.0026° of ±90°).
///
/// The lock branch is the slide's: φ = 0, ψ = atan2(R12, R13) for θ = +90°,
/// atan2(−R12, −R13) for θ = −90°.
///
/// # Errors
/// [`MathError::NotARotation`] or [`MathError::NonFinite`].
pub fn extract_slide_zyx(m: DMat3) -> Result<ZyxExtraction, MathError> {
    check_rotation(m)?;
    let r = |row, col| element(m, row, col);
    let r31 = r(3, 1);
    let c = r(3, 2).hypot(r(3, 3));
    if c > GIMBAL_TOLERANCE {
        let t1 = (-r31).atan2(c);
        let t2 = std::f64::consts::PI - t1;
        let solve = |theta: f64, sign: f64| {
            let psi = (sign * r(3, 2)).atan2(sign * r(3, 3));
            let (sp, cp) = psi.sin_cos();
            let phi = (sp * r(1, 3) - cp * r(1, 2)).atan2(cp * r(2, 2) - sp * r(2, 3));
            ZyxAngles { psi, theta, phi }
        };
        return Ok(ZyxExtraction::Regular {
            first: solve(t1, 1.0),
            second: solve(t2, -1.0),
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
