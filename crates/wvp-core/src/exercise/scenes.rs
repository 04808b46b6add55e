//! The pipeline topics' scenes: a starship pose, a camera that sees it, a projection, a screen.
//!
//! Every number is drawn as it is shown (integers, multiples of 15°, short decimals), so the
//! scene is the variant exactly and the key is its trace.

use glam::DVec3;

use super::rng::Rng;
use crate::euler::EulerAngles;
use crate::pipeline::{Trace, trace};
use crate::projection::DepthRange;
use crate::scene::{PixelY, Projection, Rotation, Scene, Screen, View};

/// A scene and its trace.
pub(super) struct Traced {
    /// The scene, as the explorer opens it.
    pub scene: Scene,
    /// Its trace: every matrix and every vertex.
    pub trace: Trace,
}

/// A scene drawn from `rng`.
pub(super) fn draw(rng: &mut Rng) -> Scene {
    let mut scene = Scene::starship();
    let camera = [rng.int(-3, 3), rng.int(0, 4), rng.int(-3, 3)];
    let alpha = 15.0 * rng.int(-6, 6);
    let beta = 15.0 * rng.int(-2, 2);
    let rho = rng.pick(&[0.0, 0.0, 0.0, 15.0, -15.0, 30.0]);
    // The ship goes where the camera looks, a few units ahead and a little aside.
    let r = EulerAngles::from_degrees(alpha, beta, rho).to_mat3();
    let ahead = rng.int(4, 8);
    let aside = r * DVec3::new(rng.int(-1, 1), rng.int(-1, 1), 0.0);
    let ship = DVec3::from_array(camera) + r * DVec3::NEG_Z * ahead + aside;
    scene.ship.position = ship.round().to_array().map(|v| v + 0.0);
    scene.ship.rotation = Rotation::Euler {
        yaw_deg: 15.0 * rng.int(-12, 12),
        pitch_deg: 15.0 * rng.int(-5, 5),
        roll_deg: 15.0 * rng.int(-4, 4),
    };
    scene.ship.scale = if rng.one_in(2) {
        [1.0; 3]
    } else {
        let s = [0.5, 1.0, 2.0];
        [rng.pick(&s), rng.pick(&s), rng.pick(&s)]
    };
    scene.camera.view = View::LookInDirection {
        position: camera,
        yaw_deg: alpha,
        pitch_deg: beta,
        roll_deg: rho,
    };
    let aspect = rng.pick(&[1.0, 1.25, 1.5, 2.0]);
    scene.camera.projection = if rng.one_in(4) {
        Projection::Parallel {
            half_height: rng.pick(&[2.0, 3.0, 4.0, 5.0]),
            aspect,
            near: rng.pick(&[0.5, 1.0]),
            far: rng.pick(&[10.0, 20.0]),
        }
    } else {
        Projection::Perspective {
            fov_y_deg: rng.pick(&[45.0, 60.0, 90.0, 120.0]),
            aspect,
            near: rng.pick(&[0.1, 0.5, 1.0]),
            far: rng.pick(&[9.5, 10.0, 20.0, 50.0]),
        }
    };
    scene.camera.depth = if rng.one_in(2) {
        DepthRange::ZeroToOne
    } else {
        DepthRange::NegativeOneToOne
    };
    let (width, height) = rng.pick(&[
        (640, 480),
        (800, 600),
        (960, 540),
        (1280, 720),
        (1920, 1080),
    ]);
    scene.screen = Screen {
        width,
        height,
        pixel_y: PixelY::Down,
    };
    scene
}

/// The first drawn scene whose trace `accept`s, within a bounded number of draws; `None`
/// only if none does (then the variant says it could not be built).
pub(super) fn traced(rng: &mut Rng, accept: impl Fn(&Traced) -> bool) -> Option<Traced> {
    (0..200).find_map(|_| {
        let scene = draw(rng);
        let trace = trace(&scene).ok()?;
        let t = Traced { scene, trace };
        accept(&t).then_some(t)
    })
}

/// The ship's yaw, pitch and roll in degrees (the drawn scenes always give Euler angles).
pub(super) fn euler_deg(rotation: Rotation) -> [f64; 3] {
    match rotation {
        Rotation::Euler {
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => [yaw_deg, pitch_deg, roll_deg],
        Rotation::Quaternion(_) => [0.0; 3],
    }
}
