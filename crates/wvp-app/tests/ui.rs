//! The page through egui_kittest, rendered with wgpu (software adapter) including the camera
//! view's paint callback.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::scene::{PixelY, Projection};

fn harness_at(size: egui::Vec2, fragment: &str) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
    };
    Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| ExplorerApp::new(cc, Hooks::default(), &start))
}

fn harness() -> Harness<'static, ExplorerApp> {
    harness_at(egui::Vec2::new(1500.0, 1300.0), "")
}

fn pixel_a(app: &ExplorerApp) -> [i64; 2] {
    let t = app.trace().unwrap();
    t.vertex("A")
        .unwrap()
        .pixel_rounded(app.state.scene.screen.pixel_y)
        .unwrap()
}

fn save(h: &mut Harness<'_, ExplorerApp>, name: &str) {
    // Kept for looking at, not compared: a snapshot of a whole page breaks on any edit.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let img = h.render().expect("render the page");
    img.save(dir.join(format!("{name}.png"))).unwrap();
}

#[test]
fn switching_to_the_slides_pixel_convention_changes_the_pixel_stage() {
    let mut h = harness();
    h.run();
    assert_eq!(pixel_a(h.state()), [343, 275]);
    assert!(
        h.query_all_by_label("A (343, 275)").next().is_some(),
        "the stage table shows A's pixel"
    );
    h.get_by_label("y up (slide's table)").click();
    h.run();
    assert_eq!(h.state().state.scene.screen.pixel_y, PixelY::Up);
    assert_eq!(pixel_a(h.state()), [343, 264]);
    assert!(
        h.query_all_by_label("A (343, 264)").next().is_some(),
        "the table follows the input"
    );
    assert!(h.query_all_by_label("A (343, 275)").next().is_none());
}

#[test]
fn typing_a_bad_near_plane_shows_an_error_and_the_app_goes_on() {
    let mut h = harness();
    h.run();
    h.get_by_label("Near").set_value_accesskit(0.0);
    h.run();
    let Projection::Perspective { near, .. } = h.state().state.scene.camera.projection else {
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
fn far_below_near_is_reported_on_both_fields() {
    let mut h = harness();
    h.run();
    h.get_by_label("Far").set_value_accesskit(0.25);
    h.run();
    let messages = h
        .query_all_by_label_contains("must be less than far")
        .count();
    assert_eq!(
        messages, 3,
        "under Near, under Far, and in place of the tables"
    );
}

#[test]
fn an_edit_marks_only_the_matrices_it_moved() {
    let mut h = harness();
    h.run();
    let matching =
        |h: &Harness<'_, ExplorerApp>| h.query_all_by_label_contains("matches the slide").count();
    let before = matching(&h);
    assert!(
        before >= 10,
        "every printed matrix matches at first: {before}"
    );
    // Yaw moves Ry, M_W and everything after it; T, Rx, Rz, S, M_V and M_P stay as printed.
    h.get_by_label("Yaw").set_value_accesskit(90.0);
    h.run();
    let after = matching(&h);
    assert!(after < before && after >= 6, "{before} → {after}");
    assert!(
        h.query_all_by_label_contains("differ from the slide (marked)")
            .next()
            .is_some()
    );
}

#[test]
fn a_link_opens_its_state_and_reports_what_it_ignored() {
    let mut h = harness_at(
        egui::Vec2::new(1280.0, 800.0),
        "tab=euler&ship.rotation.euler.yaw_deg=90&bogus=1",
    );
    h.run();
    let app = h.state();
    assert_eq!(app.state.tab, wvp_app::Tab::Euler);
    assert!(
        app.state_fragment()
            .contains("ship.rotation.euler.yaw_deg=90"),
        "{}",
        app.state_fragment()
    );
    assert!(
        h.query_all_by_label_contains("unknown field `bogus`")
            .next()
            .is_some(),
        "the notice says what was ignored"
    );
}

#[test]
fn every_tab_renders_at_every_size() {
    for (w, hgt) in [
        (1920.0, 1080.0),
        (1280.0, 800.0),
        (1024.0, 768.0),
        (800.0, 600.0),
        (390.0, 844.0),
    ] {
        let mut h = harness_at(egui::Vec2::new(w, hgt), "");
        for tab in [
            "Quaternions",
            "Euler angles",
            "Seed notes",
            "Starship pipeline",
        ] {
            h.get_by_label(tab).click();
            h.run();
            save(&mut h, &format!("tab-{}-{w}x{hgt}", tab.replace(' ', "-")));
        }
        assert!(h.query_all_by_label_contains("Step III").next().is_some());
    }
}
