//! Quaternions in 3D: the axis-angle arc, slerp versus matrix lerp, the box a frame spans.

use glam::{DMat3, DVec3};
use wvp_core::Quaternion;
use wvp_core::views::arcs::{Interpolation, axis_angle, matrix_lerp, slerp, spanned_box};
use wvp_core::views::{Axis, Body, Kind, Primitive, Role, ViewError};

use super::{close3, deg, mat3_close};

#[test]
fn the_arc_runs_from_v_to_its_image() {
    let q = Quaternion::from_axis_angle(DVec3::new(1.0, 2.0, 2.0), deg(100.0)).unwrap();
    let v = DVec3::new(0.5, -1.0, 2.0);
    let pic = axis_angle(q, v, 32).unwrap();
    assert!((pic.angle - deg(100.0)).abs() < 1e-12);
    let n = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    assert!(close3(pic.axis.unwrap(), n, 1e-15));
    assert_eq!(pic.arc.len(), 33);
    assert!(close3(pic.arc[0], v, 1e-12));
    let image = q.to_mat3() * v;
    assert!(close3(*pic.arc.last().unwrap(), image, 1e-12));
    assert!(close3(pic.image, image, 1e-12));
    // Every arc point is as far from the centre as v, in the plane through the centre ⊥ n.
    let r = (v - pic.centre).length();
    for p in &pic.arc {
        assert!(((*p - pic.centre).length() - r).abs() < 1e-12);
        assert!((*p - pic.centre).dot(n).abs() < 1e-12);
    }
    // −q: the same image, the other way round (angle 2π − θ about −n).
    let neg = axis_angle(-q, v, 32).unwrap();
    assert!((neg.angle - deg(260.0)).abs() < 1e-12);
    assert!(close3(*neg.arc.last().unwrap(), image, 1e-12));
    // The figure has the axis arrow, both vectors, the arc and its spokes.
    let f = pic.figure(2.0);
    for role in [Role::QuaternionAxis, Role::Vector, Role::RotatedVector] {
        assert!(f.find(role, Kind::Lines).is_some() && f.find(role, Kind::Triangles).is_some());
    }
    let arc = f.find(Role::RotationArc, Kind::Lines).unwrap();
    assert_eq!(arc.points.len(), 64);
}

#[test]
fn the_identity_has_no_axis_and_zero_has_no_picture() {
    let pic = axis_angle(Quaternion::IDENTITY, DVec3::X, 8).unwrap();
    assert!(pic.axis.is_none() && pic.angle == 0.0);
    assert!(pic.arc.iter().all(|p| *p == DVec3::X));
    assert!(
        pic.figure(1.0)
            .find(Role::QuaternionAxis, Kind::Lines)
            .is_none()
    );
    assert!(matches!(
        axis_angle(Quaternion::ZERO, DVec3::X, 8),
        Err(ViewError::Math(_))
    ));
    assert!(axis_angle(Quaternion::IDENTITY, DVec3::NAN, 8).is_err());
    // A non-unit q is normalized first.
    let q = Quaternion::new(2.0, 0.0, 0.0, 2.0);
    let pic = axis_angle(q, DVec3::X, 4).unwrap();
    assert!(close3(pic.image, DVec3::Y, 1e-12));
}

#[test]
fn slerp_stays_a_rotation_and_the_matrix_lerp_does_not() {
    let from = Quaternion::from_axis_angle(DVec3::new(1.0, 0.3, -0.2), deg(20.0)).unwrap();
    let to = Quaternion::from_axis_angle(DVec3::new(-0.4, 1.0, 0.5), deg(150.0)).unwrap();
    let interp = Interpolation::new(from, to).unwrap();
    for k in 0..=20 {
        let t = f64::from(k) / 20.0;
        let b = interp.at(t).unwrap();
        assert!((b.slerp.norm() - 1.0).abs() < 1e-12);
        assert!((b.slerp_matrix.determinant() - 1.0).abs() < 1e-12);
        // glam's slerp as the reference.
        let reference = from.to_dquat().slerp(to.to_dquat(), t);
        assert!(
            b.slerp.rotation_distance(Quaternion::from_dquat(reference)) < 1e-9,
            "t = {t}"
        );
        assert!(b.lerp_determinant <= 1.0 + 1e-12);
    }
    assert!(interp.at(0.0).unwrap().slerp.rotation_distance(from) < 1e-15);
    assert!(interp.at(1.0).unwrap().slerp.rotation_distance(to) < 1e-12);
    let mid = interp.at(0.5).unwrap();
    // 130° apart: halfway, the lerped frame has shrunk.
    assert!(mid.lerp_determinant < 0.5, "{}", mid.lerp_determinant);
    assert!(mid.lerp_axis_lengths.iter().all(|l| *l < 1.0 - 1e-3));
}

#[test]
fn halfway_between_frames_180_degrees_apart_the_lerp_collapses() {
    let half_turn = Quaternion::from_axis_angle(DVec3::Z, deg(180.0)).unwrap();
    let interp = Interpolation::new(Quaternion::IDENTITY, half_turn).unwrap();
    let b = interp.at(0.5).unwrap();
    // (I + diag(−1, −1, 1)) / 2 = diag(0, 0, 1).
    assert!(b.lerp_determinant.abs() < 1e-15);
    assert!(b.lerp_axis_lengths[0] < 1e-15 && b.lerp_axis_lengths[1] < 1e-15);
    assert!((b.lerp_axis_lengths[2] - 1.0).abs() < 1e-15);
    // Slerp is 90° about z there.
    let quarter = Quaternion::from_axis_angle(DVec3::Z, deg(90.0)).unwrap();
    assert!(b.slerp.rotation_distance(quarter) < 1e-12);
    // A quarter turn: (I + Rz(90°)) / 2 has det 1/2 and columns of length √½ at 45°.
    let interp = Interpolation::new(Quaternion::IDENTITY, quarter).unwrap();
    let b = interp.at(0.5).unwrap();
    assert!((b.lerp_determinant - 0.5).abs() < 1e-15);
    assert!((b.lerp_axis_lengths[0] - 0.5f64.sqrt()).abs() < 1e-15);
    assert!(
        b.lerp_skew.abs() < 1e-15,
        "still perpendicular, only shorter"
    );
    assert!(mat3_close(
        matrix_lerp(DMat3::IDENTITY, DMat3::from_rotation_z(deg(90.0)), 0.5),
        b.lerp_matrix,
        1e-15
    ));
}

#[test]
fn slerp_takes_the_short_way_and_rejects_bad_input() {
    let a = Quaternion::from_axis_angle(DVec3::Y, deg(10.0)).unwrap();
    let b = Quaternion::from_axis_angle(DVec3::Y, deg(50.0)).unwrap();
    let mid = slerp(a, -b, 0.5).unwrap();
    let expected = Quaternion::from_axis_angle(DVec3::Y, deg(30.0)).unwrap();
    assert!(mid.rotation_distance(expected) < 1e-12);
    assert!(slerp(a, a, 0.3).unwrap().rotation_distance(a) < 1e-15);
    assert!(slerp(a, b, f64::NAN).is_err());
    assert!(slerp(Quaternion::ZERO, b, 0.5).is_err());
    assert!(Interpolation::new(a, Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)).is_err());
}

#[test]
fn the_interpolation_figure_draws_frames_and_paths() {
    let quarter = Quaternion::from_axis_angle(DVec3::Z, deg(90.0)).unwrap();
    let interp = Interpolation::new(Quaternion::IDENTITY, quarter).unwrap();
    let f = interp.figure(0.5, 2.0, 10).unwrap();
    // The lerp path of the x axis tip is the straight chord from (2, 0, 0) to (0, 2, 0).
    let path = f
        .find(Role::AxisPath(Body::MatrixLerp, Axis::X), Kind::Lines)
        .unwrap();
    assert_eq!(path.points.len(), 20);
    for p in &path.points {
        assert!((p.x + p.y - 2.0).abs() < 1e-12 && p.z == 0.0);
    }
    // The slerp path stays on the sphere of radius 2.
    let path = f
        .find(Role::AxisPath(Body::Slerp, Axis::X), Kind::Lines)
        .unwrap();
    assert!(path.points.iter().all(|p| (p.length() - 2.0).abs() < 1e-12));
    let lerp_x = f
        .find(Role::BodyAxis(Body::MatrixLerp, Axis::X), Kind::Lines)
        .unwrap();
    assert!(close3(lerp_x.points[1], DVec3::new(1.0, 1.0, 0.0), 1e-12));
    // The ends are named at the tips of their x axes: (2, 0, 0) and Rz(90°)·(2, 0, 0).
    let label = |text: &str| f.labels.iter().find(|l| l.text == text).unwrap().at;
    assert!(close3(label("t = 0"), DVec3::new(2.0, 0.0, 0.0), 1e-12));
    assert!(close3(label("t = 1"), DVec3::new(0.0, 2.0, 0.0), 1e-12));
    assert!(interp.figure(f64::INFINITY, 1.0, 4).is_err());
}

#[test]
fn the_box_a_frame_spans_has_the_determinant_as_its_volume() {
    // A cube for a rotation: every corner at ±half along each column.
    let r = DMat3::from_rotation_z(deg(30.0));
    let cols = [r.x_axis, r.y_axis, r.z_axis];
    let centre = DVec3::new(1.0, 2.0, 3.0);
    let b = spanned_box(Role::Grid, centre, cols, 0.5);
    assert_eq!(b.points.len(), 24);
    for p in &b.points {
        let local = r.transpose() * (*p - centre);
        assert!(local.abs().abs_diff_eq(DVec3::splat(0.5), 1e-12), "{local}");
    }
    // Every edge is parallel to one column and 2·half long.
    for [a, c] in b.segments() {
        let d = c - a;
        assert!((d.length() - 1.0).abs() < 1e-12);
        assert!(cols.iter().any(|col| d.cross(*col).length() < 1e-12));
    }
    // Halfway between the identity and a quarter turn about z: det 1/2, so the box from corner
    // (−,−,−) spans edges 2·half·cᵢ whose triple product is (2·half)³ · 1/2.
    let quarter = Quaternion::from_axis_angle(DVec3::Z, deg(90.0)).unwrap();
    let blend = Interpolation::new(Quaternion::IDENTITY, quarter)
        .unwrap()
        .at(0.5)
        .unwrap();
    let [slerp_box, lerp_box] = blend.boxes(0.75);
    assert_eq!(slerp_box.role, Role::BodyEdge(Body::Slerp));
    assert_eq!(lerp_box.role, Role::BodyEdge(Body::MatrixLerp));
    let edges_from_first = |p: &Primitive| -> [DVec3; 3] {
        // The first corner's three edges come first.
        [
            p.points[1] - p.points[0],
            p.points[3] - p.points[2],
            p.points[5] - p.points[4],
        ]
    };
    for (prim, det) in [(&lerp_box, 0.5), (&slerp_box, 1.0)] {
        let [a, b, c] = edges_from_first(prim);
        assert!(close3(prim.points[0], prim.points[2], 0.0));
        let volume = a.dot(b.cross(c));
        assert!((volume - 1.5f64.powi(3) * det).abs() < 1e-12, "{volume}");
    }
    // The lerped x column is (1/2, 1/2, 0): the box's first edge is 1.5 times it.
    assert!(close3(
        lerp_box.points[1] - lerp_box.points[0],
        DVec3::new(0.75, 0.75, 0.0),
        1e-12
    ));
}
