//! The trace's JSON, byte for byte, against files saved from the hand-written `json!` export
//! that the derived export structs replaced (`WVP_BLESS=1` rewrites them).

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::path::PathBuf;

use wvp_core::scene::{NamedVertex, PixelY, Rotation};
use wvp_core::{DepthRange, Scene, trace};

/// The scenes, each showing one part of the export: the slide's, a parallel projection, a
/// look-at view, a quaternion orientation, vertices behind the camera and outside the planes,
/// depth [0, 1] with pixel y up.
fn scenes() -> Vec<(&'static str, Scene)> {
    let starship = Scene::starship();
    let mut parallel = Scene::starship();
    parallel.camera.projection = parallel.camera.projection.as_parallel();
    let mut look_at = Scene::starship();
    look_at.camera.view = look_at.camera.view.as_look_at().unwrap();
    let mut quaternion = Scene::starship();
    quaternion.ship.rotation = quaternion.ship.rotation.as_quaternion();
    assert!(matches!(quaternion.ship.rotation, Rotation::Quaternion(_)));
    let mut behind = Scene::starship();
    behind.model.vertices.push(NamedVertex {
        name: "E".into(),
        position: [-40.0, 60.0, 30.0],
    });
    behind.model.vertices.push(NamedVertex {
        name: "F".into(),
        position: [0.0, 0.0, -200.0],
    });
    behind.model.vertices.push(NamedVertex {
        name: "G".into(),
        position: [3.2, 1.0, 0.0],
    });
    behind.model.edges.push(["E".into(), "F".into()]);
    let mut depth = Scene::starship();
    depth.camera.depth = DepthRange::ZeroToOne;
    depth.screen.pixel_y = PixelY::Up;
    depth.screen.width = 641;
    depth.screen.height = 2;
    vec![
        ("starship", starship),
        ("parallel", parallel),
        ("look_at", look_at),
        ("quaternion", quaternion),
        ("behind", behind),
        ("depth_zero_to_one_y_up", depth),
    ]
}

fn golden(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.json"))
}

#[test]
fn the_scenes_cover_what_they_are_meant_to() {
    let behind = scenes().remove(4).1;
    let t = trace(&behind).unwrap();
    let vs = t.vertices();
    assert!(
        vs.iter().any(|v| v.behind_camera),
        "no vertex behind the camera"
    );
    assert!(
        vs.iter().any(|v| !v.behind_camera && !v.inside),
        "no vertex outside the planes in front of the camera"
    );
}

#[test]
fn the_json_export_is_byte_identical_to_the_saved_files() {
    let bless = std::env::var_os("WVP_BLESS").is_some();
    for (name, scene) in scenes() {
        let json = trace(&scene).unwrap().to_json();
        let path = golden(name);
        if bless {
            std::fs::write(&path, &json).unwrap();
            continue;
        }
        let saved = std::fs::read_to_string(&path).unwrap();
        assert!(
            json == saved,
            "{name}: the JSON differs from {}",
            path.display()
        );
    }
}
