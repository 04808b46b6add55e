//! Errors in the user's words: text that is not a number, fields named as their labels read,
//! plain notices, messages shown whole.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::scene::Projection;

/// The app without a GPU (nothing here looks at the 3D views), at a laptop's size.
fn harness(fragment: &str) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1300.0))
        .build_eframe(move |cc| ExplorerApp::new(cc, Hooks::default(), &start));
    h.run();
    h
}

fn near(app: &ExplorerApp) -> f64 {
    let Projection::Perspective { near, .. } = app.state.scene.camera.projection else {
        panic!("the starship has a perspective projection")
    };
    near
}

#[test]
fn text_that_is_not_a_number_is_reported_under_its_field() {
    let mut h = harness("");
    let before = near(h.state());
    h.get_by_label("Near").focus();
    h.run();
    h.get_by_label("Near").type_text("abc");
    h.run();
    assert!(
        h.query_all_by_label_contains("is not a number")
            .next()
            .is_none(),
        "nothing is said while the user is typing"
    );
    h.key_press(egui::Key::Enter);
    h.run();
    h.run();
    assert_eq!(
        near(h.state()).to_bits(),
        before.to_bits(),
        "the value stays"
    );
    assert!(
        h.query_all_by_label_contains("“abc” is not a number, so the value stays 0.5")
            .next()
            .is_some(),
        "the refusal is said under the field"
    );
    // A number typed next clears it.
    h.get_by_label("Near").focus();
    h.run();
    h.get_by_label("Near").type_text("0.25");
    h.key_press(egui::Key::Enter);
    h.run();
    h.run();
    assert!((near(h.state()) - 0.25).abs() < 1e-12);
    assert!(
        h.query_all_by_label_contains("is not a number")
            .next()
            .is_none()
    );
}

#[test]
fn a_zero_q1_says_each_problem_whole_under_the_table() {
    let h = harness("tab=quaternions&quaternions.q1.a=0&quaternions.q1.b=0&quaternions.q1.c=0");
    assert_eq!(
        h.state().state.quaternions.q1,
        wvp_core::Quaternion::new(0.0, 0.0, 0.0, 0.0)
    );
    let beside = h.get_by_label("Rotation from axis and angle").rect().left();
    for whole in [
        "inverse q1⁻¹: the zero quaternion has no inverse (its norm is 0)",
        "normalize(q1): the zero quaternion cannot be normalized (its norm is 0)",
        "phase θ of q1: the zero quaternion has no phase",
    ] {
        let message = h.get_by_label(whole);
        assert!(
            message.rect().right() <= beside,
            "{whole} runs under the next panel: {:?}",
            message.rect()
        );
    }
}

#[test]
fn an_error_names_the_field_as_its_label_reads() {
    let mut h = harness("");
    h.get_by_label("Near").set_value_accesskit(0.0);
    h.run();
    let said = "Near (Projection): near must be greater than 0 (got 0)";
    assert!(
        h.query_all_by_label_contains(said).count() >= 2,
        "under the field and in place of the tables"
    );
    assert!(
        h.query_all_by_label_contains("camera.projection")
            .next()
            .is_none(),
        "no dotted path on the page"
    );
}

#[test]
fn a_whole_number_field_says_so_too() {
    let mut h = harness("");
    let before = h.state().state.scene.screen.width;
    h.get_by_label("Width").focus();
    h.run();
    h.get_by_label("Width").type_text("wide");
    h.key_press(egui::Key::Enter);
    h.run();
    h.run();
    assert_eq!(h.state().state.scene.screen.width, before);
    assert!(
        h.query_all_by_label_contains(&format!(
            "Width: “wide” is not a number, so the value stays {before}"
        ))
        .next()
        .is_some()
    );
}
