//! The page through egui_kittest, rendered with wgpu (software adapter) including the camera
//! view's paint callback.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks};
use wvp_core::scene::{PixelY, Projection};

fn harness() -> Harness<'static, ExplorerApp> {
    Harness::builder()
        .with_size(egui::Vec2::new(1500.0, 1300.0))
        .wgpu()
        .build_eframe(|cc| ExplorerApp::new(cc, Hooks::default()))
}

fn pixel_a(app: &ExplorerApp) -> [i64; 2] {
    let t = app.trace().unwrap();
    t.vertex("A")
        .unwrap()
        .pixel_rounded(app.scene.screen.pixel_y)
        .unwrap()
}

#[test]
fn switching_to_the_slides_pixel_convention_changes_the_pixel_stage() {
    let mut h = harness();
    h.run();
    assert_eq!(pixel_a(h.state()), [343, 275]);
    assert!(
        h.query_by_label("(343, 275)").is_some(),
        "the stage table shows A's pixel"
    );
    h.get_by_label("y up (slide's table)").click();
    h.run();
    assert_eq!(h.state().scene.screen.pixel_y, PixelY::Up);
    assert_eq!(pixel_a(h.state()), [343, 264]);
    assert!(
        h.query_by_label("(343, 264)").is_some(),
        "the table follows the input"
    );
    assert!(h.query_by_label("(343, 275)").is_none());
}

#[test]
fn typing_a_bad_near_plane_shows_an_error_and_the_app_goes_on() {
    let mut h = harness();
    h.run();
    h.get_by_label("Near").set_value_accesskit(0.0);
    h.run();
    let Projection::Perspective { near, .. } = h.state().scene.camera.projection else {
        panic!("the starship has a perspective projection")
    };
    assert!(
        near.abs() < 1e-12,
        "the input reached the scene: near = {near}"
    );
    assert!(h.state().trace().is_err());
    assert!(
        h.query_all_by_label_contains("near must be greater than 0")
            .next()
            .is_some(),
        "the message is shown where the user is looking"
    );
    h.get_by_label("Reset to the slide's values").click();
    h.run();
    assert_eq!(pixel_a(h.state()), [343, 275]);
}

#[test]
fn every_tab_renders() {
    let mut h = harness();
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    for tab in [
        "Quaternions",
        "Euler angles",
        "Seed notes",
        "Starship pipeline",
    ] {
        h.get_by_label(tab).click();
        h.run();
        // Kept for looking at, not compared: a snapshot of a whole page breaks on any edit.
        let img = h.render().expect("render the page");
        img.save(dir.join(format!("tab-{}.png", tab.replace(' ', "-"))))
            .unwrap();
    }
    assert!(h.query_all_by_label_contains("Step III").next().is_some());
}
