//! The promise of the crate, tested: finite where it claims to be, a typed error otherwise.
//!
//! A traced scene is finite everywhere it claims to be, and a scene that cannot be traced gets a
//! typed error, never a panic. 4 × 26,000 scenes from fixed seeds (four tests, so that they run
//! in parallel), built from the extremes: 0, ±1e-310, ±1e308, ±f64::MAX, exactly ±90°, the field
//! of view and near/far at their limits.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::{DVec2, DVec3, DVec4};
use serde_json::Value;
use wvp_core::scene::{Camera, Model, NamedVertex, Pose, Projection, Rotation, Screen, View};
use wvp_core::{DepthRange, PixelY, Quaternion, Scene, SceneError, Trace, trace};

use crate::rng::Rng;

/// Scenes per seed; four seeds.
const SCENES: usize = 26_000;

/// Numbers built from the extremes, for the scenes below.
trait Extremes {
    fn number(&mut self, extremes: &[f64], lo: f64, hi: f64) -> f64;
    fn vec3(&mut self, extremes: &[f64], lo: f64, hi: f64) -> [f64; 3];
}

impl Extremes for Rng {
    /// One time in six an extreme, otherwise an ordinary number: a scene has about twenty
    /// numbers, so most scenes hold a few extremes and some trace.
    fn number(&mut self, extremes: &[f64], lo: f64, hi: f64) -> f64 {
        if self.below(6) == 0 {
            self.pick(extremes)
        } else {
            self.range(lo, hi)
        }
    }
    fn vec3(&mut self, extremes: &[f64], lo: f64, hi: f64) -> [f64; 3] {
        [
            self.number(extremes, lo, hi),
            self.number(extremes, lo, hi),
            self.number(extremes, lo, hi),
        ]
    }
}

const COORDS: &[f64] = &[
    0.0,
    -0.0,
    1e-310,
    -1e-310,
    f64::MIN_POSITIVE,
    1e308,
    -1e308,
    f64::MAX,
    -f64::MAX,
    1e154,
    -1e154,
    1e-154,
    1.0,
    -1.0,
];
const ANGLES: &[f64] = &[
    0.0, 90.0, -90.0, 180.0, -180.0, 45.0, 89.999, 1e-310, 1e308, -1e308, 360.0,
];
const FOVS: &[f64] = &[
    1e-310,
    f64::MIN_POSITIVE,
    1e-300,
    1e-12,
    90.0,
    179.9999,
    179.999_999_999_999_97,
    1.0,
    0.0,
    180.0,
];
const RATIOS: &[f64] = &[
    1e-310,
    f64::MIN_POSITIVE,
    1e-300,
    1e-7,
    1.0,
    1e300,
    1e308,
    f64::MAX,
    0.0,
    -1.0,
];
/// (near, far) pairs at the limits, and a few invalid ones.
const DEPTHS: &[(f64, f64)] = &[
    (1e154, 1.000_000_000_000_000_2e154),
    (1e300, 1.000_000_000_000_000_2e300),
    (1e-310, f64::MAX),
    (1e-310, 2e-310),
    (f64::MIN_POSITIVE, 1.0),
    (1e-200, 1e-150),
    (0.5, 9.5),
    (1.0, 1.000_000_000_000_000_2),
    (f64::MAX / 2.0, f64::MAX),
    (1.0, 1.0),
    (0.0, 1.0),
];
const SIZES: &[u32] = &[2, 3, 960, 540, u32::MAX, 1];

fn scene(r: &mut Rng) -> Scene {
    let n = 1 + r.below(4);
    let vertices = (0..n)
        .map(|i| NamedVertex {
            name: format!("V{i}"),
            position: r.vec3(COORDS, -3.0, 3.0),
        })
        .collect();
    let rotation = if r.below(2) == 0 {
        Rotation::Euler {
            yaw_deg: r.number(ANGLES, -180.0, 180.0),
            pitch_deg: r.number(ANGLES, -90.0, 90.0),
            roll_deg: r.number(ANGLES, -180.0, 180.0),
        }
    } else {
        let [a, b, c] = r.vec3(COORDS, -1.0, 1.0);
        Rotation::Quaternion(Quaternion::new(a, b, c, r.number(COORDS, -1.0, 1.0)))
    };
    let view = if r.below(2) == 0 {
        View::LookInDirection {
            position: r.vec3(COORDS, -5.0, 5.0),
            yaw_deg: r.number(ANGLES, -180.0, 180.0),
            pitch_deg: r.number(ANGLES, -90.0, 90.0),
            roll_deg: r.number(ANGLES, -180.0, 180.0),
        }
    } else {
        View::LookAt {
            eye: r.vec3(COORDS, -5.0, 5.0),
            target: r.vec3(COORDS, -5.0, 5.0),
            up: r.vec3(COORDS, -1.0, 1.0),
        }
    };
    let (near, far) = if r.below(2) == 0 {
        r.pick(DEPTHS)
    } else {
        let near = r.number(&[1e-310, 1e-300, 1e300], 0.01, 2.0);
        (
            near,
            (near + r.number(&[1e-300, 1e300, f64::MAX], 0.01, 50.0)).min(f64::MAX),
        )
    };
    let projection = if r.below(3) == 0 {
        Projection::Parallel {
            half_height: r.number(RATIOS, 0.1, 5.0),
            aspect: r.number(RATIOS, 0.5, 2.0),
            near,
            far,
        }
    } else {
        Projection::Perspective {
            fov_y_deg: r.number(FOVS, 1.0, 179.0),
            aspect: r.number(RATIOS, 0.5, 2.0),
            near,
            far,
        }
    };
    Scene {
        model: Model {
            vertices,
            edges: vec![["V0".into(), format!("V{}", n - 1)]],
        },
        ship: Pose {
            position: r.vec3(COORDS, -5.0, 5.0),
            rotation,
            scale: r.vec3(COORDS, -2.0, 2.0),
        },
        camera: Camera {
            view,
            projection,
            depth: r.pick(&[DepthRange::NegativeOneToOne, DepthRange::ZeroToOne]),
        },
        screen: Screen {
            width: r.pick(SIZES),
            height: r.pick(SIZES),
            pixel_y: r.pick(&[PixelY::Down, PixelY::Up]),
        },
    }
}

fn finite4(v: DVec4) -> bool {
    v.is_finite()
}

/// Every claim of an `Ok` trace, checked. Returns how many vertices lacked NDC and pixels.
fn check(t: &Trace, json: bool) -> (usize, usize) {
    let (mut no_ndc, mut no_pixel) = (0, 0);
    for m in t.matrices.all() {
        assert!(m.matrix.is_finite(), "{} = {}", m.key, m.matrix);
    }
    assert!(t.gpu.clip_from_object.is_finite() && t.gpu.conversion.matrix.is_finite());
    assert!(
        (t.orientation.norm() - 1.0).abs() < 1e-12,
        "{:?}",
        t.orientation
    );
    let perspective = matches!(t.scene.camera.projection, Projection::Perspective { .. });
    for v in t.vertices() {
        let at = || format!("{} in {:?}", v.name, t.scene);
        assert!(
            v.object.is_finite() && finite4(v.local) && finite4(v.world),
            "{}",
            at()
        );
        assert!(finite4(v.view) && finite4(v.clip), "{}", at());
        if perspective {
            // w_C = −z_V exactly, so "behind" is the same test whichever is read.
            assert!((v.clip.w + v.view.z).abs() <= 0.0, "{}", at());
        }
        match &v.ndc {
            Ok(n) => assert!(n.is_finite() && v.clip.w > 0.0, "{}", at()),
            Err(_) => no_ndc += 1,
        }
        for y in [PixelY::Down, PixelY::Up] {
            match v.pixel_in(y) {
                Some(p) => {
                    assert!(p.is_finite() && v.ndc.is_ok(), "{}", at());
                    if let Some([x, yy]) = v.pixel_rounded(y) {
                        let r = DVec2::new(x as f64, yy as f64);
                        assert!((r - p).abs().max_element() <= 0.5, "{}", at());
                    }
                }
                None => {
                    no_pixel += 1;
                    assert!(
                        v.pixel_rounded(y).is_none() && v.error().is_some(),
                        "{}",
                        at()
                    );
                }
            }
        }
        if v.inside {
            let n = v.ndc.as_ref().unwrap();
            let z_lo = t.depth.near_z();
            assert!(n.x.abs() <= 1.0 && n.y.abs() <= 1.0, "{}", at());
            assert!((z_lo..=1.0).contains(&n.z) && !v.behind_camera, "{}", at());
        }
        let pv = t.projected[v.index];
        assert_eq!(pv.pixel(), v.pixel_in(t.screen.pixel_y), "{}", at());
    }
    if json {
        let j = t.to_json_value();
        for (key, m) in j["matrices"].as_object().unwrap() {
            for row in m["rows"].as_array().unwrap() {
                assert!(row.as_array().unwrap().iter().all(Value::is_f64), "{key}");
            }
        }
        for (jv, v) in j["vertices"].as_array().unwrap().iter().zip(t.vertices()) {
            for stage in ["object", "local", "world", "view", "clip"] {
                assert!(jv[stage].as_array().unwrap().iter().all(Value::is_f64));
            }
            assert_eq!(jv["ndc"].is_null(), v.ndc.is_err());
            assert_eq!(jv["pixel"].is_null(), v.pixel.is_none());
            assert_eq!(
                jv["pixel_rounded"].is_null(),
                v.pixel_rounded(PixelY::Down).is_none()
            );
        }
    }
    (no_ndc, no_pixel)
}

fn run(seed: u64) {
    let mut r = Rng::new(seed);
    let (mut ok, mut overflow, mut invalid) = (0, 0, 0);
    let (mut no_ndc, mut no_pixel) = (0, 0);
    for i in 0..SCENES {
        let s = scene(&mut r);
        match trace(&s) {
            Ok(t) => {
                ok += 1;
                let (a, b) = check(&t, i % 64 == 0);
                no_ndc += a;
                no_pixel += b;
            }
            Err(e) => {
                let msg = e.to_string();
                assert!(
                    !msg.contains("NaN") && !msg.contains("inf"),
                    "{msg} for {s:?}"
                );
                match e {
                    SceneError::Overflow { inputs, .. } => {
                        overflow += 1;
                        assert!(!inputs.is_empty(), "{msg} for {s:?}");
                    }
                    SceneError::Invalid { .. } => invalid += 1,
                    other => panic!("unexpected {other:?}"),
                }
            }
        }
    }
    println!(
        "seed {seed:#x}, {SCENES} scenes: {ok} traced ({no_ndc} vertices without NDC, {no_pixel} pixels missing), \
         {overflow} overflows, {invalid} rejected inputs"
    );
    // The mix must exercise every branch, or the test proves little.
    assert!(ok > SCENES / 10 && overflow > SCENES / 100 && invalid > SCENES / 10);
    assert!(no_ndc > 100 && no_pixel > 100);
    // Not a scene, but the same promise for the quaternion API.
    for _ in 0..SCENES / 10 {
        let q = Quaternion::new(
            r.pick(COORDS),
            r.pick(COORDS),
            r.pick(COORDS),
            r.pick(COORDS),
        );
        for v in [
            q.try_normalize().map(|q| q.to_array()),
            q.try_inverse().map(|q| q.to_array()),
            q.powf(r.pick(&[0.5, 2.0, -1.0, 3.0])).map(|q| q.to_array()),
            q.phase().map(|p| [p; 4]),
        ]
        .into_iter()
        .flatten()
        {
            assert!(v.iter().all(|c| c.is_finite()), "{q:?}");
        }
        let axis = DVec3::from_array([r.pick(COORDS), r.pick(COORDS), r.pick(COORDS)]);
        if let Ok(q) = wvp_core::glm::rotate(Quaternion::IDENTITY, 1.0, axis) {
            assert!(q.to_array().iter().all(|c| c.is_finite()), "{axis}");
        }
        if let Ok(q) = Quaternion::from_axis_angle(axis, 1.0) {
            assert!((q.norm() - 1.0).abs() < 1e-12, "{axis}");
        }
    }
}

#[test]
fn every_ok_trace_is_finite_where_it_claims_to_be_1() {
    run(0x5EED_2024);
}

#[test]
fn every_ok_trace_is_finite_where_it_claims_to_be_2() {
    run(0x5EED_2025);
}

#[test]
fn every_ok_trace_is_finite_where_it_claims_to_be_3() {
    run(0x5EED_2026);
}

#[test]
fn every_ok_trace_is_finite_where_it_claims_to_be_4() {
    run(0x5EED_2027);
}
