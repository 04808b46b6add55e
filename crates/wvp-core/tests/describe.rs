//! The views in words ([`wvp_core::views::describe`]), against the seed's starship and scenes
//! that move a vertex out of the view volume or behind the camera.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::DVec3;
use wvp_core::euler::EulerAngles;
use wvp_core::format::{Format, Separator};
use wvp_core::scene::PixelY;
use wvp_core::views::EulerOrder;
use wvp_core::views::arcs::{Interpolation, axis_angle};
use wvp_core::views::describe::{self, words};
use wvp_core::views::gimbal::gimbal;
use wvp_core::views::morph::PipelineSpace;
use wvp_core::views::motion::MotionPair;
use wvp_core::views::observer::observer;
use wvp_core::{Quaternion, Scene, trace};

const POINT: Format = words(Separator::Point);
const COMMA: Format = words(Separator::Comma);

/// The starship with vertex D moved to (−1, 0, 5) in object space: beyond the far plane.
fn d_beyond_far() -> Scene {
    let mut s = Scene::starship();
    s.model.vertices[3].position = [-1.0, 0.0, 5.0];
    s
}

/// The ship moved to just behind the camera at (0, 3, 0).
fn ship_at_the_camera() -> Scene {
    let mut s = Scene::starship();
    s.ship.position = [0.0, 3.0, 1.5];
    s
}

#[test]
fn the_starship_observer_names_the_camera_its_direction_and_the_ship_inside() {
    let t = trace(&Scene::starship()).unwrap();
    let o = observer(&t).unwrap();
    assert_eq!(
        describe::observer(&o, &t.vertices(), PipelineSpace::World, &POINT),
        "Observer, world space: the camera at (0, 3, 0) looks along (0.61, −0.5, −0.61); the \
         ship is inside the view volume"
    );
    // The direction is the camera's −z: Ry(−45°) · Rx(−30°) · (0, 0, −1).
    let (a, b) = ((-45.0_f64).to_radians(), (-30.0_f64).to_radians());
    let expected = DVec3::new(-a.sin() * b.cos(), b.sin(), -a.cos() * b.cos());
    assert!((expected - DVec3::new(0.612, -0.5, -0.612)).length() < 1e-3);
    assert_eq!(
        describe::observer(&o, &t.vertices(), PipelineSpace::Ndc, &COMMA),
        "Observer, NDC space: the camera at (0; 3; 0) looks along (0,61; −0,5; −0,61); the \
         ship is inside the view volume"
    );
}

#[test]
fn a_vertex_beyond_the_far_plane_is_named_with_its_plane() {
    let t = trace(&d_beyond_far()).unwrap();
    let o = observer(&t).unwrap();
    assert!(!t.vertex("D").unwrap().inside);
    assert_eq!(
        describe::observer(&o, &t.vertices(), PipelineSpace::View, &POINT),
        "Observer, view space: the camera at (0, 3, 0) looks along (0.61, −0.5, −0.61); the \
         ship is inside the view volume except vertex D, outside the far plane"
    );
}

#[test]
fn vertices_behind_the_camera_are_grouped_by_where_they_are() {
    let t = trace(&ship_at_the_camera()).unwrap();
    let v = t.vertices();
    assert_eq!(
        describe::containment(&v),
        "no vertex of the ship is inside the view volume: vertices A and D (behind the camera), \
         B (outside the bottom and near planes) and C (outside the right and near planes)"
    );
    assert_eq!(
        describe::pixels(&v, PixelY::Down),
        "A (no pixel), B (905, 992), C (2549, 114), D (no pixel)"
    );
    let image = describe::camera_image(&t, &v);
    assert!(
        image.starts_with(
            "Camera image, 960 × 540 pixels, y down: A not drawn (behind the camera), B at \
             (905, 992), off the screen, C at (2549, 114), off the screen, D not drawn"
        ),
        "{image}"
    );
}

#[test]
fn the_camera_image_and_the_pixels_are_the_stage_tables() {
    let t = trace(&Scene::starship()).unwrap();
    let v = t.vertices();
    assert_eq!(
        describe::pixels(&v, PixelY::Down),
        "A (343, 275), B (375, 295), C (430, 268), D (466, 306)"
    );
    // The slide's convention: y up, h − 1 − y.
    assert_eq!(
        describe::pixels(&v, PixelY::Up),
        "A (343, 264), B (375, 244), C (430, 271), D (466, 233)"
    );
    assert_eq!(
        describe::camera_image(&t, &v),
        "Camera image, 960 × 540 pixels, y down: A at (343, 275), B at (375, 295), C at \
         (430, 268), D at (466, 306); the ship is inside the view volume"
    );
}

fn course(yaw: f64, pitch: f64, roll: f64) -> String {
    let e = EulerAngles::from_degrees(yaw, pitch, roll);
    let g = gimbal(EulerOrder::Course, e, DVec3::ZERO, 1.0, 16, 0.01).unwrap();
    describe::gimbal(&g, &POINT)
}

#[test]
fn the_gimbal_says_how_far_from_the_lock_and_what_survives_it() {
    assert_eq!(
        course(30.0, 0.0, 0.0),
        "Gimbal rings, R = Ry(yaw) · Rx(pitch) · Rz(roll): yaw 30°, pitch 0°, roll 0°; the yaw \
         and roll axes are 90° from parallel"
    );
    assert_eq!(
        course(30.0, 89.5, 10.0),
        "Gimbal rings, R = Ry(yaw) · Rx(pitch) · Rz(roll): yaw 30°, pitch 89.5°, roll 10°; \
         nearly locked: the yaw and roll axes are 0.5° from parallel"
    );
    assert_eq!(
        course(30.0, 90.0, 10.0),
        "Gimbal rings, R = Ry(yaw) · Rx(pitch) · Rz(roll): yaw 30°, pitch 90°, roll 10°; gimbal \
         lock: the yaw and roll rings are coplanar, only yaw − roll = 20° is determined"
    );
    assert!(course(30.0, -90.0, 10.0).ends_with("only yaw + roll = 40° is determined"));
}

#[test]
fn the_motion_view_follows_the_steps() {
    let mut m = MotionPair::slides();
    let start = describe::motion(&m, &POINT);
    assert!(
        start.starts_with("World and local steps: 0 steps of Δq = 6° about (0, 1, 0); world copy"),
        "{start}"
    );
    m.step().unwrap();
    let one = describe::motion(&m, &POINT);
    assert!(
        one.starts_with("World and local steps: 1 step of Δq = 6°"),
        "{one}"
    );
    assert!(
        one.contains(
            "world copy (Δq · q) q = 0.42 + 0.17i + 0.82j − 0.34k, turning about (0, 1, 0)"
        ),
        "{one}"
    );
    assert!(
        one.contains("local copy (q · Δq) q = 0.42 + 0.21i + 0.82j − 0.32k"),
        "{one}"
    );
}

#[test]
fn axis_angle_and_slerp_in_words() {
    let q = Quaternion::from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
    let a = axis_angle(q, DVec3::X, 8).unwrap();
    assert_eq!(
        describe::axis_angle(&a, &COMMA),
        "Axis-angle picture: q = 0,71 + 0i + 0j + 0,71k turns by 90° about (0; 0; 1); v = \
         (1; 0; 0) goes to (0; 1; 0)"
    );
    let i = Interpolation::new(Quaternion::IDENTITY, q).unwrap();
    let half = i.at(0.5).unwrap();
    assert_eq!(
        describe::slerp(&half, &POINT),
        "Slerp at t = 0.5: q(t) = 0.92 + 0i + 0j + 0.38k, a rotation: its frame keeps unit, \
         perpendicular axes"
    );
    assert_eq!(
        describe::matrix_lerp(&half, &POINT),
        "Matrix lerp at t = 0.5: not a rotation: determinant 0.5, axis lengths (0.71, 0.71, 1), \
         largest |cos| between axes 0"
    );
    assert!(
        describe::matrix_lerp(&i.at(1.0).unwrap(), &POINT)
            .starts_with("Matrix lerp at t = 1: a rotation here")
    );
}
