//! Every degenerate input gets its own typed error, naming the field; nothing panics.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::{DVec3, DVec4};
use wvp_core::camera::look_at;
use wvp_core::pipeline::perspective_divide;
use wvp_core::projection::{DepthRange, parallel, perspective};
use wvp_core::scene::{Projection, Rotation, View};
use wvp_core::{MathError, Quaternion, Scene, SceneError, trace};

fn field_of(scene: &Scene) -> (String, MathError) {
    match trace(scene) {
        Err(SceneError::Invalid { field, error }) => (field, error),
        other => panic!("expected an invalid field, got {other:?}"),
    }
}

fn with_perspective(f: impl FnOnce(&mut f64, &mut f64, &mut f64, &mut f64)) -> Scene {
    let mut s = Scene::starship();
    if let Projection::Perspective {
        fov_y_deg,
        aspect,
        near,
        far,
    } = &mut s.camera.projection
    {
        f(fov_y_deg, aspect, near, far);
    }
    s
}

#[test]
fn quaternion_errors() {
    assert_eq!(
        Quaternion::from_axis_angle(DVec3::ZERO, 1.0),
        Err(MathError::ZeroAxis)
    );
    assert_eq!(
        Quaternion::ZERO.try_inverse(),
        Err(MathError::ZeroQuaternionInverse)
    );
    assert_eq!(
        Quaternion::ZERO.try_normalize(),
        Err(MathError::ZeroQuaternionNormalize)
    );
    assert_eq!(
        Quaternion::ZERO.phase(),
        Err(MathError::ZeroQuaternionPhase)
    );
    assert!(matches!(
        Quaternion::ZERO.powf(-1.0),
        Err(MathError::ZeroToNonPositivePower { .. })
    ));
    assert_eq!(
        Quaternion::new(-1.0, 0.0, 0.0, 0.0).powf(0.5),
        Err(MathError::PowerOfNegativeReal)
    );
    assert!(matches!(
        Quaternion::from_axis_angle(DVec3::new(f64::NAN, 0.0, 1.0), 1.0),
        Err(MathError::NonFinite { .. })
    ));
    assert!(matches!(
        Quaternion::new(f64::INFINITY, 0.0, 0.0, 0.0).try_normalize(),
        Err(MathError::NonFinite { .. })
    ));
}

#[test]
fn projection_errors() {
    let d = DepthRange::NegativeOneToOne;
    assert!(matches!(
        perspective(1.0, 1.0, 0.0, 1.0, d),
        Err(MathError::NearNotPositive { .. })
    ));
    assert!(matches!(
        perspective(1.0, 1.0, -1.0, 1.0, d),
        Err(MathError::NearNotPositive { .. })
    ));
    assert!(matches!(
        perspective(1.0, 1.0, 2.0, 2.0, d),
        Err(MathError::NearNotLessThanFar { .. })
    ));
    assert!(matches!(
        perspective(1.0, 1.0, 3.0, 2.0, d),
        Err(MathError::NearNotLessThanFar { .. })
    ));
    assert!(matches!(
        perspective(0.0, 1.0, 1.0, 2.0, d),
        Err(MathError::FovOutOfRange { .. })
    ));
    assert!(matches!(
        perspective(std::f64::consts::PI, 1.0, 1.0, 2.0, d),
        Err(MathError::FovOutOfRange { .. })
    ));
    assert!(matches!(
        perspective(1.0, 0.0, 1.0, 2.0, d),
        Err(MathError::AspectNotPositive { .. })
    ));
    assert!(matches!(
        perspective(1.0, f64::NAN, 1.0, 2.0, d),
        Err(MathError::NonFinite { .. })
    ));
    assert!(matches!(
        parallel(0.0, 1.0, 1.0, 2.0, d),
        Err(MathError::HalfHeightNotPositive { .. })
    ));
}

#[test]
fn look_at_and_divide_errors() {
    let p = DVec3::new(1.0, 2.0, 3.0);
    assert_eq!(
        look_at(p, p, DVec3::Y).unwrap_err(),
        MathError::EyeEqualsTarget
    );
    assert_eq!(
        look_at(p, p + DVec3::Y, DVec3::Y).unwrap_err(),
        MathError::UpParallelToView
    );
    assert_eq!(
        look_at(p, p + DVec3::X, DVec3::ZERO).unwrap_err(),
        MathError::UpParallelToView
    );
    assert!(matches!(
        perspective_divide(DVec4::new(1.0, 1.0, 1.0, 0.0)),
        Err(MathError::NonPositiveW { .. })
    ));
    assert!(matches!(
        perspective_divide(DVec4::new(1.0, 1.0, 1.0, -2.0)),
        Err(MathError::NonPositiveW { .. })
    ));
    assert!(perspective_divide(DVec4::new(1.0, 1.0, 1.0, f64::NAN)).is_err());
}

#[test]
fn scene_errors_name_the_field() {
    let (f, e) = field_of(&with_perspective(|_, _, n, _| *n = 0.0));
    assert_eq!(f, "camera.projection.perspective.near");
    assert!(matches!(e, MathError::NearNotPositive { .. }));
    let (f, _) = field_of(&with_perspective(|_, _, n, far| {
        *n = 5.0;
        *far = 4.0;
    }));
    assert_eq!(f, "camera.projection.perspective.near");
    let (f, _) = field_of(&with_perspective(|fov, _, _, _| *fov = 180.0));
    assert_eq!(f, "camera.projection.perspective.fov_y_deg");
    let (f, _) = field_of(&with_perspective(|_, a, _, _| *a = -1.0));
    assert_eq!(f, "camera.projection.perspective.aspect");
    let (f, _) = field_of(&with_perspective(|_, _, _, far| *far = f64::INFINITY));
    assert_eq!(f, "camera.projection.perspective.far");

    let mut s = Scene::starship();
    s.ship.rotation = Rotation::Quaternion(Quaternion::ZERO);
    assert_eq!(
        field_of(&s),
        (
            "ship.rotation.quaternion".into(),
            MathError::ZeroQuaternionNormalize
        )
    );

    let mut s = Scene::starship();
    s.ship.position[1] = f64::NAN;
    assert_eq!(field_of(&s).0, "ship.position[1]");

    let mut s = Scene::starship();
    s.camera.view = View::LookAt {
        eye: [0.0, 3.0, 0.0],
        target: [0.0, 3.0, 0.0],
        up: [0.0, 1.0, 0.0],
    };
    assert_eq!(
        field_of(&s),
        (
            "camera.view.look_at.target".into(),
            MathError::EyeEqualsTarget
        )
    );
    s.camera.view = View::LookAt {
        eye: [0.0, 3.0, 0.0],
        target: [0.0, 0.0, 0.0],
        up: [0.0, 1.0, 0.0],
    };
    assert_eq!(
        field_of(&s),
        ("camera.view.look_at.up".into(), MathError::UpParallelToView)
    );

    let mut s = Scene::starship();
    s.screen.width = 1;
    assert!(matches!(field_of(&s).1, MathError::ScreenTooSmall { .. }));

    let mut s = Scene::starship();
    s.model.edges.push(["A".into(), "Z".into()]);
    assert_eq!(
        trace(&s).unwrap_err(),
        SceneError::UnknownEdgeVertex {
            edge: 6,
            name: "Z".into()
        }
    );
    let mut s = Scene::starship();
    s.model.vertices[1].name = "A".into();
    assert!(matches!(
        trace(&s),
        Err(SceneError::DuplicateVertexName { index: 1, .. })
    ));
    let mut s = Scene::starship();
    s.model.vertices.clear();
    assert_eq!(trace(&s).unwrap_err(), SceneError::NoVertices);
}

#[test]
fn a_vertex_behind_the_camera_is_flagged_not_fatal() {
    let mut s = Scene::starship();
    // Turn the camera around: the ship is now behind it.
    s.camera.view = View::LookInDirection {
        position: [0.0, 3.0, 0.0],
        yaw_deg: 135.0,
        pitch_deg: 30.0,
        roll_deg: 0.0,
    };
    let t = trace(&s).unwrap();
    for v in &t.vertices() {
        assert!(v.behind_camera && !v.inside, "{}", v.name);
        assert!(matches!(v.ndc, Err(MathError::NonPositiveW { .. })));
        assert!(v.pixel.is_none() && v.pixel_y_up.is_none());
    }
    let json: serde_json::Value = serde_json::from_str(&t.to_json()).unwrap();
    assert!(json["vertices"][0]["ndc"].is_null());
    assert!(
        json["vertices"][0]["error"]
            .as_str()
            .unwrap()
            .contains("behind the camera")
    );
}

#[test]
fn outside_planes_are_reported() {
    let mut s = Scene::starship();
    if let Projection::Perspective { far, .. } = &mut s.camera.projection {
        *far = 6.0; // B, C, D are ~7.6–8.1 away; A is at 5.0
    }
    let t = trace(&s).unwrap();
    assert!(t.vertex("A").unwrap().inside);
    for name in ["B", "C", "D"] {
        let v = t.vertex(name).unwrap();
        assert_eq!(
            v.outside.iter().collect::<Vec<_>>(),
            [wvp_core::pipeline::Plane::Far],
            "{name}"
        );
    }
}

#[test]
fn malformed_scene_files_name_the_field() {
    let good = Scene::starship().to_json();
    assert_eq!(Scene::from_json(&good).unwrap(), Scene::starship());
    let missing = good.replacen("\"near\"", "\"nearr\"", 1);
    let err = Scene::from_json(&missing).unwrap_err().to_string();
    assert!(err.contains("nearr"), "{err}");
    let wrong_type = good.replacen("\"width\": 960", "\"width\": \"wide\"", 1);
    let err = Scene::from_json(&wrong_type).unwrap_err().to_string();
    assert!(err.contains("line"), "{err}");
    assert!(Scene::from_json("{").is_err());
    assert!(Scene::from_json("").is_err());
}

#[test]
fn no_input_panics_on_a_grid_of_nasty_values() {
    let nasty = [
        0.0,
        -0.0,
        1e-300,
        -1.0,
        1e300,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        90.0,
        180.0,
    ];
    for &x in &nasty {
        for &y in &nasty {
            let mut s = Scene::starship();
            s.ship.position = [x, y, x];
            s.camera.projection = Projection::Perspective {
                fov_y_deg: x,
                aspect: y,
                near: x,
                far: y,
            };
            let _ = trace(&s);
            s.camera.projection = Projection::Parallel {
                half_height: x,
                aspect: 1.0,
                near: 0.5,
                far: y,
            };
            let _ = trace(&s);
            s.camera.view = View::LookAt {
                eye: [x, y, 0.0],
                target: [y, x, 0.0],
                up: [0.0, x, y],
            };
            let _ = trace(&s);
            s.ship.rotation = Rotation::Quaternion(Quaternion::new(x, y, x, y));
            let _ = trace(&s).map(|t| t.to_json());
            let q = Quaternion::new(x, y, 0.0, 1.0);
            let _ = (q.powf(y), q.phase(), q.try_inverse(), q.try_normalize());
            let _ = wvp_core::euler::extract_course_order(
                wvp_core::EulerAngles::new(x, y, x).to_mat3(),
            );
        }
    }
}
