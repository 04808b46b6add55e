//! Finite input never gives a silent ∞ or NaN: the right finite answer where one exists, a typed
//! error naming the step and the inputs where none does.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::{DMat4, DVec3, DVec4};
use wvp_core::camera::look_at;
use wvp_core::pipeline::{Plane, outside_planes, perspective_divide};
use wvp_core::projection::{DepthRange, perspective};
use wvp_core::scene::{Model, NamedVertex, Projection, Rotation, View};
use wvp_core::{InputValue, MathError, PixelY, Quaternion, Scene, SceneError, trace};

fn set_perspective(s: &mut Scene, fov_y_deg: f64, aspect: f64, near: f64, far: f64) {
    s.camera.projection = Projection::Perspective {
        fov_y_deg,
        aspect,
        near,
        far,
    };
}

/// The ship at the origin, unrotated, the camera at the origin looking down −z: p_V = p_M.
fn identity_scene(points: &[[f64; 3]]) -> Scene {
    let mut s = Scene::starship();
    s.model = Model {
        vertices: points
            .iter()
            .enumerate()
            .map(|(i, p)| NamedVertex {
                name: format!("P{i}"),
                position: *p,
            })
            .collect(),
        edges: Vec::new(),
    };
    s.ship.position = [0.0; 3];
    s.ship.rotation = Rotation::Euler {
        yaw_deg: 0.0,
        pitch_deg: 0.0,
        roll_deg: 0.0,
    };
    s.camera.view = View::LookInDirection {
        position: [0.0; 3],
        yaw_deg: 0.0,
        pitch_deg: 0.0,
        roll_deg: 0.0,
    };
    s
}

#[test]
fn an_overflowing_wvp_names_the_step_and_the_inputs() {
    let mut s = Scene::starship();
    s.ship.position[2] = 1e308;
    set_perspective(&mut s, 90.0, 1e-7, 0.5, 9.5);
    let err = trace(&s).unwrap_err();
    assert_eq!(
        err,
        SceneError::Overflow {
            step: "M_WVP".into(),
            inputs: vec![
                InputValue {
                    field: "ship.position[2]".into(),
                    value: 1e308
                },
                InputValue {
                    field: "camera.projection.perspective.aspect".into(),
                    value: 1e-7
                },
            ],
        }
    );
    assert_eq!(
        err.to_string(),
        "M_WVP overflows: ship.position[2] = 1e308 with camera.projection.perspective.aspect = 1e-7"
    );
    assert_eq!(err.field().as_deref(), Some("ship.position[2]"));
}

#[test]
fn near_and_far_at_1e154_give_the_true_projection() {
    let (n, f) = (1e154, 1.000_000_000_000_000_2e154);
    let m = perspective(1.0, 1.0, n, f, DepthRange::NegativeOneToOne).unwrap();
    // 2fn/(n − f) with every factor scaled by 2^-512 first: the same roundings, no overflow.
    let k = 2f64.powi(-512);
    let zw = 2.0 * (f * k) * (n * k) / ((n - f) * k) / k;
    let zz = (f + n) / (n - f);
    assert!(
        ((m.w_axis.z - zw) / zw).abs() < 1e-15,
        "{} vs {zw}",
        m.w_axis.z
    );
    assert!(((m.z_axis.z - zz) / zz).abs() < 1e-15);
    // The plain formula overflows here: this is what was wrong.
    assert!(!(2.0 * f * n / (n - f)).is_finite());

    let mut s = Scene::starship();
    set_perspective(&mut s, 90.0, 1.25, n, f);
    let t = trace(&s).unwrap();
    assert!(t.matrices.clip_from_view.matrix.is_finite());
    for v in t.vertices() {
        assert!(
            v.clip.is_finite() && v.ndc.unwrap().is_finite(),
            "{}",
            v.name
        );
    }
    // fn underflows to 0 for tiny near and far, and the entry does not.
    let m = perspective(1.0, 1.0, 1e-200, 1e-150, DepthRange::ZeroToOne).unwrap();
    assert!(m.w_axis.z < 0.0 && (m.w_axis.z + 1e-200).abs() < 1e-214);
}

#[test]
fn a_vertex_all_but_on_the_camera_plane_has_no_ndc() {
    // w_C = −z_V = 1e-310 > 0 while x_C = 1/(a·t) · 1: x/w overflows.
    let s = identity_scene(&[[1.0, 0.0, -1e-310], [0.0, 0.0, -2.0]]);
    let t = trace(&s).unwrap();
    let v = t.vertex_at(0).unwrap();
    assert!(v.clip.w > 0.0 && v.clip.w < 1e-300);
    assert_eq!(v.ndc, Err(MathError::NdcOverflow { w: v.clip.w }));
    assert!(v.pixel.is_none() && v.pixel_y_up.is_none());
    assert!(v.pixel_rounded(PixelY::Down).is_none());
    assert!(!v.inside && !v.behind_camera);
    assert!(t.projected[0].pixel().is_none());
    let json = t.to_json_value();
    let j = &json["vertices"][0];
    assert!(j["ndc"].is_null() && j["pixel"].is_null() && j["pixel_rounded"].is_null());
    assert!(j["error"].as_str().unwrap().contains("overflows at w = "));
    // The other vertex is unaffected.
    assert!(t.vertex_at(1).unwrap().inside);

    // On the axis x/w = y/w = 0 are finite, but z/w = z_C / 1e-310 is not: no NDC, so no
    // pixel, although Step V reads only x_n and y_n.
    let s = identity_scene(&[[0.0, 0.0, -1e-310], [0.0, 0.0, -2.0]]);
    let t = trace(&s).unwrap();
    let v = t.vertex_at(0).unwrap();
    assert!((v.clip.x / v.clip.w).abs() <= 0.0 && !(v.clip.z / v.clip.w).is_finite());
    assert!(matches!(v.ndc, Err(MathError::NdcOverflow { .. })));
    assert!(v.pixel.is_none() && t.projected[0].pixel().is_none());
    assert!(t.projected[1].pixel().is_some());
}

#[test]
fn pixels_exist_only_where_finite_and_round_only_where_they_fit() {
    // x_n = 0.8 · 1/w: finite but beyond i64 at w = 1e-290; beyond f64 after Step V at 1e-306.
    let s = identity_scene(&[[1.0, 0.0, -1e-290], [1.0, 0.0, -1e-306], [0.0, 0.0, -2.0]]);
    let t = trace(&s).unwrap();
    let far = t.vertex_at(0).unwrap();
    let p = far.pixel.unwrap();
    assert!(p.is_finite() && p.x > 1e290);
    assert_eq!(far.pixel_rounded(PixelY::Down), None);
    assert_eq!(t.projected[0].pixel_rounded(), None);
    let beyond = t.vertex_at(1).unwrap();
    assert!(beyond.ndc.as_ref().unwrap().is_finite());
    assert!(beyond.pixel.is_none());
    assert!(matches!(beyond.error(), Some(MathError::Overflow { .. })));
    assert!(t.projected[1].pixel().is_none());
    let centre = t.vertex_at(2).unwrap();
    assert_eq!(centre.pixel_rounded(PixelY::Down), Some([480, 270]));
}

#[test]
fn a_huge_quaternion_normalizes_to_its_direction() {
    let q = Quaternion::new(1.0, 1.0, f64::MAX, 1.0)
        .try_normalize()
        .unwrap();
    assert!((q.c - 1.0).abs() < 1e-15 && q.a.abs() < 1e-300);
    assert!((q.norm() - 1.0).abs() < 1e-15);
    // And a subnormal one.
    let q = Quaternion::new(0.0, 1e-310, 0.0, 0.0)
        .try_normalize()
        .unwrap();
    assert!((q.b - 1.0).abs() < 1e-15);
    assert!((Quaternion::new(1e-310, 0.0, 0.0, 0.0).norm() - 1e-310).abs() < 1e-320);
    assert!((Quaternion::new(1e300, 1e300, 1e300, 1e300).norm() - 2e300).abs() < 1e285);
    // The inverse without ‖q‖², which would overflow.
    let inv = Quaternion::new(1e200, 0.0, 0.0, 0.0).try_inverse().unwrap();
    assert!((inv.a - 1e-200).abs() < 1e-214);
    assert!(matches!(
        Quaternion::new(1e-310, 0.0, 0.0, 0.0).try_inverse(),
        Err(MathError::Overflow { .. })
    ));
    assert!(matches!(
        Quaternion::new(1e200, 0.0, 0.0, 0.0).powf(2.0),
        Err(MathError::Overflow { .. })
    ));

    // In a scene: the ship turns 180° about y instead of silently keeping the identity.
    let mut s = Scene::starship();
    s.ship.rotation = Rotation::Quaternion(Quaternion::new(1.0, 1.0, f64::MAX, 1.0));
    let t = trace(&s).unwrap();
    let r = t.matrices.world_factors[1].matrix;
    let half_turn = DMat4::from_rotation_y(std::f64::consts::PI);
    assert!(r.abs_diff_eq(half_turn, 1e-15), "{r}");
}

#[test]
fn nan_is_never_inside_and_never_behind_the_camera() {
    for clip in [
        DVec4::new(f64::NAN, 0.0, 0.0, 1.0),
        DVec4::new(0.0, 0.0, f64::NAN, 1.0),
        DVec4::new(0.0, 0.0, 0.0, f64::NAN),
    ] {
        for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
            assert!(!outside_planes(clip, depth).is_empty(), "{clip}");
        }
        assert!(matches!(
            perspective_divide(clip),
            Err(MathError::NonFinite { .. })
        ));
    }
    let planes = outside_planes(DVec4::new(f64::NAN, 0.0, 0.0, 1.0), DepthRange::ZeroToOne);
    assert_eq!(
        planes.iter().collect::<Vec<_>>(),
        [Plane::Left, Plane::Right]
    );
    assert!(matches!(
        perspective_divide(DVec4::new(1.0, 0.0, 0.0, -0.0)),
        Err(MathError::NonPositiveW { .. })
    ));
}

#[test]
fn a_vertex_stage_that_overflows_names_the_vertex() {
    let mut s = identity_scene(&[[0.0, 0.0, -2.0], [1e300, 0.0, -2.0]]);
    s.ship.scale = [1e10, 1.0, 1.0];
    let err = trace(&s).unwrap_err();
    assert_eq!(
        err.to_string(),
        "p_W = M_W × p_L of model.vertices[1] overflows: ship.scale[0] = 1e10 with \
         model.vertices[1].position[0] = 1e300"
    );
}

#[test]
fn look_at_from_and_to_the_ends_of_f64() {
    let la = look_at(
        DVec3::new(1e308, 0.0, 0.0),
        DVec3::new(-1e308, 0.0, 0.0),
        DVec3::new(0.0, 1e-310, 0.0),
    )
    .unwrap();
    assert!(la.view_from_world.is_finite());
    assert!((la.w - DVec3::X).length() < 1e-15);
    assert!((la.v - DVec3::Y).length() < 1e-15);
    // w · (−eye) = −√2 · f64::MAX: a typed error, not a matrix of ∞.
    assert!(matches!(
        look_at(DVec3::new(f64::MAX, f64::MAX, 0.0), DVec3::ZERO, DVec3::Z),
        Err(MathError::Overflow { .. })
    ));
}

#[test]
fn messages_show_extreme_numbers_short() {
    let mut s = Scene::starship();
    set_perspective(&mut s, 90.0, 1.25, 1e300, 1e-310);
    let msg = trace(&s).unwrap_err().to_string();
    assert_eq!(
        msg,
        "camera.projection.perspective.near: near (1e300) must be less than far (1e-310)"
    );
}
