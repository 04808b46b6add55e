//! Euler extraction is exact up to gimbal lock: both algorithms, swept towards ±90°.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::DMat3;
use wvp_core::euler::{
    EulerExtraction, GIMBAL_TOLERANCE, ZyxAngles, ZyxExtraction, element, extract_course_order,
    extract_slide_zyx,
};
use wvp_core::{EulerAngles, Quaternion};

/// 89°, 89.9°, …, 89.9999999°, then 90°.
const SWEEP: [f64; 9] = [
    89.0, 89.9, 89.99, 89.999, 89.9999, 89.99999, 89.999999, 89.9999999, 90.0,
];

fn max_diff(a: DMat3, b: DMat3) -> f64 {
    (a - b)
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// The old method: each angle from its own pair, divided by cos(pitch). Near the lock the two
/// pairs are tiny and their rounding independent, so the rebuilt matrix drifts.
fn independent_pairs_error(m: DMat3) -> f64 {
    let r = |row, col| element(m, row, col);
    let pitch = (-r(2, 3)).clamp(-1.0, 1.0).asin();
    let c = pitch.cos();
    let e = EulerAngles::new(
        (r(1, 3) / c).atan2(r(3, 3) / c),
        pitch,
        (r(2, 1) / c).atan2(r(2, 2) / c),
    );
    max_diff(e.to_mat3(), m)
}

#[test]
fn course_order_rebuilds_the_matrix_up_to_the_lock() {
    for sign in [1.0, -1.0] {
        for deg in SWEEP {
            let pitch = sign * deg;
            // Non-zero yaw and roll, so that a wrong split of yaw ∓ roll shows.
            for m in [
                EulerAngles::from_degrees(37.0, pitch, -23.0).to_mat3(),
                EulerAngles::from_degrees(37.0, pitch, -23.0)
                    .to_quaternion()
                    .to_mat3(),
            ] {
                let got = extract_course_order(m).unwrap();
                let cos_pitch = element(m, 2, 1).hypot(element(m, 2, 2));
                match got {
                    EulerExtraction::Regular { first, second } => {
                        assert!(deg < 90.0, "{pitch}°: no lock at the lock");
                        for sol in [first, second] {
                            let err = max_diff(sol.to_mat3(), m);
                            assert!(err <= 1e-12, "{pitch}°: rebuilt matrix off by {err:e}");
                        }
                        // The first solution is the angle entered.
                        assert!((first.pitch.to_degrees() - pitch).abs() < 1e-9, "{pitch}°");
                    }
                    EulerExtraction::GimbalLock { angles, combined } => {
                        // Only at the lock itself: where cos(pitch) is rounding noise.
                        assert!(
                            deg >= 90.0 && cos_pitch <= GIMBAL_TOLERANCE,
                            "{pitch}°: lock reported at cos(pitch) = {cos_pitch:e}"
                        );
                        let err = max_diff(angles.to_mat3(), m);
                        assert!(err <= 1e-12, "{pitch}° lock: rebuilt off by {err:e}");
                        let expect = (37.0 - sign * -23.0_f64).to_radians();
                        assert!(wvp_core::euler::wrap_angle(combined - expect).abs() < 1e-12);
                    }
                }
            }
        }
    }
}

#[test]
fn the_independent_pairs_drift_near_the_lock() {
    // What the tied roll fixes: solving roll from its own pair rebuilds a matrix off by far
    // more than 1e-12 close to the lock (1e-5 at 89.999° for a matrix from a quaternion).
    let m = EulerAngles::from_degrees(37.0, 89.9999999, -23.0)
        .to_quaternion()
        .to_mat3();
    assert!(independent_pairs_error(m) > 1e-9);
    let e = extract_course_order(m).unwrap().primary();
    assert!(max_diff(e.to_mat3(), m) <= 1e-12);
}

#[test]
fn a_quaternion_at_the_lock_is_a_lock() {
    for pitch in [90.0, -90.0] {
        let q = Quaternion::from_axis_angle(glam::DVec3::X, f64::to_radians(pitch)).unwrap();
        let m = (EulerAngles::from_degrees(10.0, 0.0, 0.0).to_quaternion() * q).to_mat3();
        assert!(matches!(
            extract_course_order(m).unwrap(),
            EulerExtraction::GimbalLock { .. }
        ));
    }
}

#[test]
fn slide_zyx_rebuilds_the_matrix_up_to_the_lock() {
    for sign in [1.0, -1.0] {
        for deg in SWEEP {
            let z = ZyxAngles {
                psi: 0.4,
                theta: (sign * deg).to_radians(),
                phi: -0.3,
            };
            let m = z.to_mat3();
            match extract_slide_zyx(m).unwrap() {
                ZyxExtraction::Regular { first, second } => {
                    assert!(deg < 90.0, "θ = {}°: no lock at the lock", sign * deg);
                    for sol in [first, second] {
                        let err = max_diff(sol.to_mat3(), m);
                        assert!(err <= 1e-12, "θ = {}°: off by {err:e}", sign * deg);
                    }
                    assert!((first.theta - z.theta).abs() < 1e-9);
                }
                ZyxExtraction::GimbalLock { angles } => {
                    assert!(deg >= 90.0, "θ = {}°: lock reported", sign * deg);
                    let err = max_diff(angles.to_mat3(), m);
                    assert!(err <= 1e-12, "θ = {}° lock: off by {err:e}", sign * deg);
                }
            }
        }
    }
}
