//! Which editor fields an error is shown under.

use wvp_core::{MathError, SceneError};

#[test]
fn an_error_concerns_its_field_and_what_lies_under_it() {
    let e = SceneError::invalid(
        "ship.position[2]",
        MathError::NonFinite {
            what: "coordinate",
            value: f64::NAN,
        },
    );
    assert!(e.concerns("ship.position[2]"));
    assert!(e.concerns("ship.position"));
    assert!(e.concerns("ship"));
    assert!(!e.concerns("ship.pos"));
    assert!(!e.concerns("ship.position[1]"));
    assert!(!e.concerns("camera"));
    let e = SceneError::EmptyVertexName { index: 1 };
    assert!(e.concerns("model.vertices"));
    assert!(!e.concerns("model.vertices[10]"));
    assert!(!e.concerns("model.vert"));
}

#[test]
fn near_not_less_than_far_concerns_both_fields() {
    let e = SceneError::invalid(
        "camera.projection.perspective.near",
        MathError::NearNotLessThanFar {
            near: 2.0,
            far: 1.0,
        },
    );
    assert!(e.concerns("camera.projection.perspective.near"));
    assert!(e.concerns("camera.projection.perspective.far"));
    assert!(!e.concerns("camera.projection.parallel.far"));
    assert!(!e.concerns("camera.projection.perspective.aspect"));
    // Another near error is not shown under far.
    let e = SceneError::invalid(
        "camera.projection.perspective.near",
        MathError::NearNotPositive { near: 0.0 },
    );
    assert!(!e.concerns("camera.projection.perspective.far"));
}

#[test]
fn a_parse_error_concerns_its_path_and_a_document_error_none() {
    let e = wvp_core::Scene::from_json("{\"model\": 1}").unwrap_err();
    assert!(e.concerns("model"));
    assert!(!e.concerns("ship"));
    let e = wvp_core::Scene::from_json("{").unwrap_err();
    assert!(!e.concerns(""));
    assert!(!e.concerns("model"));
    let e = SceneError::Overflow {
        step: "M_WVP".into(),
        inputs: vec![],
    };
    assert!(!e.concerns("ship"));
}
