//! The scene editor: the pixel convention, an input the maths refuses (its message, the steps
//! that stand), the matrices an edit moves, and a huge number in a field.

use wvp_core::scene::{PixelY, Projection};

use super::*;

fn pixel_a(app: &ExplorerApp) -> [i64; 2] {
    let t = app.trace().unwrap();
    t.vertex("A")
        .unwrap()
        .pixel_rounded(app.state.scene.screen.pixel_y)
        .unwrap()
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
        messages, 4,
        "under Near, under Far, in place of M_P, and where M_WVP and the stages are missing"
    );
}

#[test]
fn a_bad_projection_leaves_steps_i_and_ii_and_says_why_the_rest_is_missing() {
    let mut h = harness();
    h.run();
    h.get_by_label("Near").set_value_accesskit(0.0);
    h.run();
    assert!(h.state().trace().is_err());
    for heading in ["Step I · World matrix", "Step II · View matrix"] {
        assert!(
            h.query_by_label(heading).is_some(),
            "{heading} stays when only the projection is bad"
        );
    }
    // The matrices themselves, under their symbols, with their formulas.
    for label in ["M_W", "T · Ry · Rx · Rz · S", "M_V", "Rz · Rx · Ry · T"] {
        assert!(
            h.query_all_by_label(label).next().is_some(),
            "{label} is shown"
        );
    }
    assert!(
        h.query_all_by_label_contains("M_P cannot be built: ")
            .next()
            .is_some(),
        "Step III says why it is missing"
    );
    assert!(
        h.query_all_by_label_contains("needs M_P, which could not be built: ")
            .next()
            .is_some(),
        "what needs M_P says so"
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
fn a_huge_number_keeps_its_field_short_and_the_panel_narrow() {
    let mut h = harness_at(egui::Vec2::new(1280.0, 800.0), "");
    h.run();
    let before = h.get_by_label("Yaw").rect();
    h.get_by_label("Yaw").set_value_accesskit(1e308);
    h.run();
    h.run();
    let field = h.get_by_label("Yaw");
    assert!(
        (field.rect().width() - before.width()).abs() < 0.5,
        "{:?} vs {before:?}",
        field.rect()
    );
    assert_eq!(field.value().as_deref(), Some("1e308°"));
    let reset = h.get_by_label("Reset to the slide's values").rect();
    h.get_by_label("Reset to the slide's values").click();
    h.run();
    assert!(
        (h.get_by_label("Reset to the slide's values").rect().width() - reset.width()).abs() < 0.5
    );
}
