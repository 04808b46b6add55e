//! Algebraic identities on many pseudo-random inputs, checked against glam.
//!
//! glam serves as an independent implementation.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::{DMat3, DMat4, DQuat, DVec3, EulerRot};
use wvp_core::euler::{
    EulerExtraction, ZyxAngles, ZyxExtraction, extract_course_order, extract_slide_zyx, wrap_angle,
};
use wvp_core::incremental::{Space, apply};
use wvp_core::projection::{DepthRange, parallel, perspective, zero_to_one_from};
use wvp_core::quaternion::Basis;
use wvp_core::{EulerAngles, Quaternion, glm};

use crate::rng::Rng;

/// A unit quaternion from four components spread over [−1, 1).
fn unit_quat(r: &mut Rng) -> Quaternion {
    Quaternion::new(
        r.range(-1.0, 1.0),
        r.range(-1.0, 1.0),
        r.range(-1.0, 1.0),
        r.range(-1.0, 1.0),
    )
    .try_normalize()
    .unwrap()
}

fn mat3_close(a: DMat3, b: DMat3, tol: f64) -> bool {
    a.to_cols_array()
        .iter()
        .zip(b.to_cols_array())
        .all(|(x, y)| (x - y).abs() <= tol)
}

fn mat4_close(a: DMat4, b: DMat4, tol: f64) -> bool {
    a.to_cols_array()
        .iter()
        .zip(b.to_cols_array())
        .all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn basis_products_follow_from_ijk_minus_one() {
    use Basis::{I, J, K, One};
    let table = [
        (I, I, -1, One),
        (J, J, -1, One),
        (K, K, -1, One),
        (I, J, 1, K),
        (J, K, 1, I),
        (K, I, 1, J),
        (J, I, -1, K),
        (K, J, -1, I),
        (I, K, -1, J),
    ];
    for (x, y, s, z) in table {
        assert_eq!(x.product(y), (s, z), "{}·{}", x.symbol(), y.symbol());
    }
    let ijk = I.quaternion() * J.quaternion() * K.quaternion();
    assert!((ijk.a + 1.0).abs() < 1e-15 && ijk.vector().length() < 1e-15);
}

#[test]
fn hamilton_product_matches_glam_and_is_not_commutative() {
    let mut r = Rng::new(1);
    for _ in 0..200 {
        let (p, q) = (unit_quat(&mut r), unit_quat(&mut r));
        let ours = p * q;
        let glam = Quaternion::from_dquat(p.to_dquat() * q.to_dquat());
        assert!(ours.sum(-glam).norm() < 1e-12);
    }
    let (i, j) = (Basis::I.quaternion(), Basis::J.quaternion());
    assert!((i * j).sum(-(j * i)).norm() > 1.0);
}

#[test]
fn q_and_minus_q_give_one_matrix_and_the_matrix_matches_glam() {
    let mut r = Rng::new(2);
    for _ in 0..200 {
        let q = unit_quat(&mut r);
        assert!(mat3_close(q.to_mat3(), (-q).to_mat3(), 1e-12));
        assert!(mat3_close(
            q.to_mat3(),
            DMat3::from_quat(q.to_dquat()),
            1e-12
        ));
        let v = DVec3::new(r.range(-2.0, 2.0), r.range(-2.0, 2.0), r.range(-2.0, 2.0));
        assert!((q.rotate(v) - q.to_mat3() * v).length() < 1e-12);
        // The printed matrix is the transpose, the rotation by −θ.
        assert!(mat3_close(
            q.to_mat3_as_printed(),
            q.conjugate().to_mat3(),
            1e-12
        ));
    }
}

#[test]
fn matrix_of_a_product_is_the_product_of_matrices() {
    let mut r = Rng::new(3);
    for _ in 0..200 {
        let (q1, q2) = (unit_quat(&mut r), unit_quat(&mut r));
        assert!(mat3_close(
            (q1 * q2).to_mat3(),
            q1.to_mat3() * q2.to_mat3(),
            1e-12
        ));
    }
}

#[test]
fn norm_inverse_conjugate_normalize_dot_power() {
    let mut r = Rng::new(4);
    for _ in 0..100 {
        let q = unit_quat(&mut r).scale(r.range(0.1, 3.0));
        let inv = q.try_inverse().unwrap();
        let one = q * inv;
        assert!(one.sum(-Quaternion::IDENTITY).norm() < 1e-12);
        assert!((q.try_normalize().unwrap().norm() - 1.0).abs() < 1e-12);
        assert!((q.dot(q) - q.norm().powi(2)).abs() < 1e-12);
        assert!(q.powf(1.0).unwrap().sum(-q).norm() < 1e-12);
        assert!(q.powf(2.0).unwrap().sum(-(q * q)).norm() < 1e-10);
        let h = q.powf(0.5).unwrap();
        assert!((h * h).sum(-q).norm() < 1e-10);
        assert!(q.powf(-1.0).unwrap().sum(-inv).norm() < 1e-10);
        // (a unit rotation by φ)^α is the rotation by α·φ about the same axis.
        let u = q.try_normalize().unwrap();
        // q^α scales the phase θ of this very representative (q and −q have different roots).
        let phi = 2.0 * u.phase().unwrap();
        let axis = u.vector().normalize();
        let third = u.powf(1.0 / 3.0).unwrap();
        let expected = Quaternion::from_axis_angle(axis, phi / 3.0).unwrap();
        assert!(third.rotation_distance(expected) < 1e-10);
        assert!((u.phase().unwrap() - u.a.clamp(-1.0, 1.0).acos()).abs() < 1e-15);
    }
    // Positive reals power like reals.
    let two = Quaternion::new(2.0, 0.0, 0.0, 0.0);
    assert!((two.powf(3.0).unwrap().a - 8.0).abs() < 1e-12);
}

#[test]
fn euler_to_quaternion_equals_the_product_of_base_quaternions_and_the_matrix() {
    let mut r = Rng::new(5);
    for _ in 0..200 {
        let e = EulerAngles::new(r.range(-3.1, 3.1), r.range(-1.5, 1.5), r.range(-3.1, 3.1));
        let q = e.to_quaternion();
        let [_, _, _, by_factors] = e.to_quaternion_by_factors();
        assert!(q.sum(-by_factors).norm() < 1e-12);
        assert!(mat3_close(q.to_mat3(), e.to_mat3(), 1e-12));
        // glam's YXZ intrinsic order is the same composition Ry·Rx·Rz.
        let g = DQuat::from_euler(EulerRot::YXZ, e.yaw, e.pitch, e.roll);
        assert!(q.rotation_distance(Quaternion::from_dquat(g)) < 1e-12);
        // GLM's vec3 constructor is qz·qy·qx.
        let glm_q = glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll);
        let zyx = DQuat::from_rotation_z(e.roll)
            * DQuat::from_rotation_y(e.yaw)
            * DQuat::from_rotation_x(e.pitch);
        assert!(glm_q.rotation_distance(Quaternion::from_dquat(zyx)) < 1e-12);
    }
}

#[test]
fn the_printed_expansion_is_wrong_unless_roll_is_zero() {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    assert!(e.to_quaternion_as_printed().sum(-e.to_quaternion()).norm() > 0.1);
    assert!((e.to_quaternion_as_printed().norm() - 1.0).abs() > 0.01);
    let e0 = EulerAngles::from_degrees(120.0, 45.0, 0.0);
    assert!(
        e0.to_quaternion_as_printed()
            .sum(-e0.to_quaternion())
            .norm()
            < 1e-12
    );
}

#[test]
fn euler_round_trips_away_from_the_lock_both_solutions() {
    let mut r = Rng::new(6);
    for _ in 0..300 {
        let e = EulerAngles::new(r.range(-3.1, 3.1), r.range(-1.55, 1.55), r.range(-3.1, 3.1));
        let m = e.to_mat3();
        let EulerExtraction::Regular { first, second } = extract_course_order(m).unwrap() else {
            panic!("unexpected lock for {e:?}");
        };
        for sol in [first, second] {
            assert!(mat3_close(sol.to_mat3(), m, 1e-9));
        }
        assert!((wrap_angle(first.yaw - e.yaw)).abs() < 1e-9);
        assert!((first.pitch - e.pitch).abs() < 1e-9);
        assert!((wrap_angle(first.roll - e.roll)).abs() < 1e-9);
    }
}

#[test]
fn gimbal_lock_keeps_only_the_combined_angle() {
    for (pitch, combine) in [(90.0, -1.0), (-90.0, 1.0)] {
        let e = EulerAngles::from_degrees(70.0, pitch, 25.0);
        let m = e.to_mat3();
        let EulerExtraction::GimbalLock { angles, combined } = extract_course_order(m).unwrap()
        else {
            panic!("expected the lock");
        };
        assert!(angles.roll.abs() < 1e-15);
        assert!(mat3_close(angles.to_mat3(), m, 1e-9));
        let expect = (70.0 + combine * 25.0f64).to_radians();
        assert!(wrap_angle(combined - expect).abs() < 1e-9, "{pitch}");
        // Another (yaw, roll) with the same combination gives the same matrix: a lost degree of freedom.
        let e2 = EulerAngles::from_degrees(70.0 + 10.0, pitch, 25.0 - combine * 10.0);
        assert!(mat3_close(e2.to_mat3(), m, 1e-9));
    }
}

#[test]
fn the_slides_extraction_is_right_for_zyx_and_wrong_for_the_course_order() {
    let mut r = Rng::new(7);
    for _ in 0..200 {
        let z = ZyxAngles {
            psi: r.range(-3.1, 3.1),
            theta: r.range(-1.55, 1.55),
            phi: r.range(-3.1, 3.1),
        };
        let m = z.to_mat3();
        let ZyxExtraction::Regular { first, second } = extract_slide_zyx(m).unwrap() else {
            panic!()
        };
        assert!(mat3_close(first.to_mat3(), m, 1e-9) && mat3_close(second.to_mat3(), m, 1e-9));
    }
    for theta in [90.0f64, -90.0] {
        let z = ZyxAngles {
            psi: 0.4,
            theta: theta.to_radians(),
            phi: 0.0,
        };
        let ZyxExtraction::GimbalLock { angles } = extract_slide_zyx(z.to_mat3()).unwrap() else {
            panic!()
        };
        assert!(mat3_close(angles.to_mat3(), z.to_mat3(), 1e-9));
    }
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let got = extract_slide_zyx(e.to_mat3()).unwrap().primary();
    // Reading ψ, θ, φ as pitch, yaw, roll does not give back the angles entered.
    assert!((got.psi - e.pitch).abs() > 0.1 || (got.theta - e.yaw).abs() > 0.1);
}

#[test]
fn world_and_local_increments() {
    let q = EulerAngles::from_degrees(90.0, 0.0, 0.0).to_quaternion();
    let dq = Quaternion::from_axis_angle(DVec3::X, 90f64.to_radians()).unwrap();
    let world = apply(q, dq, Space::World).unwrap();
    let local = apply(q, dq, Space::Local).unwrap();
    assert!(mat3_close(
        world.to_mat3(),
        dq.to_mat3() * q.to_mat3(),
        1e-12
    ));
    assert!(mat3_close(
        local.to_mat3(),
        q.to_mat3() * dq.to_mat3(),
        1e-12
    ));
    // Local: about the object's x axis, which yaw 90° turned onto world −z.
    let axis_world = q.rotate(DVec3::X);
    assert!((axis_world - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12);
    let about = Quaternion::from_axis_angle(axis_world, 90f64.to_radians()).unwrap() * q;
    assert!(local.rotation_distance(about) < 1e-12);
    assert!(world.rotation_distance(local) > 0.1);
}

#[test]
fn projections_match_glam_in_both_depth_conventions() {
    use glam::dcamera::rh::proj::{directx, opengl};
    let mut r = Rng::new(8);
    for _ in 0..100 {
        let (fov, a, n) = (r.range(0.1, 3.0), r.range(0.3, 3.0), r.range(0.01, 5.0));
        let f = n + r.range(0.01, 100.0);
        let gl = perspective(fov, a, n, f, DepthRange::NegativeOneToOne).unwrap();
        assert!(mat4_close(gl, opengl::perspective(fov, a, n, f), 1e-9));
        let zo = perspective(fov, a, n, f, DepthRange::ZeroToOne).unwrap();
        assert!(mat4_close(zo, directx::perspective(fov, a, n, f), 1e-9));
        assert!(mat4_close(
            zero_to_one_from(DepthRange::NegativeOneToOne) * gl,
            zo,
            1e-9
        ));
        let h = r.range(0.1, 10.0);
        let pgl = parallel(h, a, n, f, DepthRange::NegativeOneToOne).unwrap();
        assert!(mat4_close(
            pgl,
            opengl::orthographic(-a * h, a * h, -h, h, n, f),
            1e-9
        ));
        let pzo = parallel(h, a, n, f, DepthRange::ZeroToOne).unwrap();
        assert!(mat4_close(
            pzo,
            directx::orthographic(-a * h, a * h, -h, h, n, f),
            1e-9
        ));
    }
}

#[test]
fn near_and_far_planes_land_on_the_ndc_bounds() {
    let (n, f) = (0.5, 9.5);
    for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
        let p = perspective(1.2, 1.5, n, f, depth).unwrap();
        let near = p * glam::DVec4::new(0.0, 0.0, -n, 1.0);
        let far = p * glam::DVec4::new(0.0, 0.0, -f, 1.0);
        assert!((near.z / near.w - depth.near_z()).abs() < 1e-12);
        assert!((far.z / far.w - 1.0).abs() < 1e-12);
        // Right edge of the frustum at the near plane → x_n = +1.
        let right = p * glam::DVec4::new(n * (0.6f64).tan() * 1.5, 0.0, -n, 1.0);
        assert!((right.x / right.w - 1.0).abs() < 1e-12);
    }
}

#[test]
fn look_at_matches_glam_and_look_in_direction_inverts_the_camera_pose() {
    let mut r = Rng::new(9);
    for _ in 0..100 {
        let eye = DVec3::new(r.range(-5.0, 5.0), r.range(-5.0, 5.0), r.range(-5.0, 5.0));
        let target = DVec3::new(r.range(-5.0, 5.0), r.range(-5.0, 5.0), r.range(-5.0, 5.0));
        let v = wvp_core::camera::look_at(eye, target, DVec3::Y).unwrap();
        assert!(mat4_close(
            v.view_from_world,
            glam::dcamera::rh::view::look_at_mat4(eye, target, DVec3::Y),
            1e-9
        ));
        let (a, b, rho) = (r.range(-3.0, 3.0), r.range(-1.5, 1.5), r.range(-3.0, 3.0));
        let lid = wvp_core::camera::look_in_direction(eye, a, b, rho).unwrap();
        let pose = DMat4::from_translation(eye)
            * DMat4::from_rotation_y(a)
            * DMat4::from_rotation_x(b)
            * DMat4::from_rotation_z(rho);
        assert!(mat4_close(lid.view_from_world, pose.inverse(), 1e-9));
    }
}

#[test]
fn switching_representations_keeps_the_pipeline() {
    use wvp_core::scene::{Projection, Rotation};
    let s = wvp_core::Scene::starship();
    let base = wvp_core::trace(&s).unwrap();
    let mut q = s.clone();
    q.ship.rotation = s.ship.rotation.as_quaternion();
    let mut e = q.clone();
    e.ship.rotation = q.ship.rotation.as_euler().unwrap();
    let mut la = s.clone();
    la.camera.view = s.camera.view.as_look_at().unwrap();
    let mut lid = la.clone();
    lid.camera.view = la.camera.view.as_look_in_direction().unwrap();
    for scene in [q, e, la, lid] {
        let t = wvp_core::trace(&scene).unwrap();
        for (a, b) in t.vertices().iter().zip(&base.vertices()) {
            assert!((a.clip - b.clip).length() < 1e-9, "{scene:?}");
        }
    }
    let p = s.camera.projection.as_parallel().as_perspective();
    let (Projection::Perspective { fov_y_deg, .. }, true) =
        (p, matches!(s.ship.rotation, Rotation::Euler { .. }))
    else {
        panic!()
    };
    assert!((fov_y_deg - 90.0).abs() < 1e-9);
}
