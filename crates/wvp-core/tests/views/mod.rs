//! The 3D views' geometry, one module per module of `wvp_core::views`, and their shared helpers.
//!
//! Observer scene, journey through the spaces, orbit camera and screen projection, gimbal rings,
//! world/local motion, axis-angle arc and slerp vs matrix lerp, the camera image. Expected values
//! come from independent formulas (view-space frustum corners from n, f, fov;
//! glam's own quaternions and rotations; closed forms), not from the functions under test.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

mod arcs;
mod camera_image;
mod gimbal;
mod morph;
mod motion;
mod observer;
mod orbit;
mod screen;
mod shapes;

use glam::{DMat3, DVec3};
use wvp_core::projection::DepthRange;
use wvp_core::scene::Projection;
use wvp_core::{Scene, Trace, trace};

fn starship() -> Trace {
    trace(&Scene::starship()).unwrap()
}

fn close3(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

fn mat3_close(a: DMat3, b: DMat3, tol: f64) -> bool {
    (0..3).all(|c| close3(a.col(c), b.col(c), tol))
}

fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-15 * b.abs().max(1.0)
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

fn parallel_scene(depth: DepthRange) -> Scene {
    let mut s = Scene::starship();
    s.camera.projection = s.camera.projection.as_parallel();
    s.camera.depth = depth;
    s
}

/// The corners of the view volume in view space, from n, f, the field of view and the aspect
/// (not from any matrix), in the corner order of `observer::CORNER_NDC_XY`.
fn view_space_corners(p: Projection) -> [DVec3; 8] {
    let xy = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    std::array::from_fn(|i| {
        let [x, y] = xy[i % 4];
        match p {
            Projection::Perspective {
                fov_y_deg,
                aspect,
                near,
                far,
            } => {
                let d = if i < 4 { near } else { far };
                let h = d * (fov_y_deg.to_radians() / 2.0).tan();
                DVec3::new(x * h * aspect, y * h, -d)
            }
            Projection::Parallel {
                half_height,
                aspect,
                near,
                far,
            } => {
                let d = if i < 4 { near } else { far };
                DVec3::new(x * half_height * aspect, y * half_height, -d)
            }
        }
    })
}
