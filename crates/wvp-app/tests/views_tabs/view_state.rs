//! The views' own state: orbiting changes a view's camera and not the scene, and a link
//! keeps the views a teacher set up.

use super::*;

#[test]
fn orbiting_a_view_changes_its_camera_and_not_the_scene() {
    let mut h = open(egui::vec2(1280.0, 1800.0), "tab=euler");
    let before = h.state().state.clone();
    let rect = h.get_by_label(gimbal::view_name(EulerOrder::Course)).rect();
    // A corner of the view, far from every ring.
    let from = rect.min + egui::vec2(15.0, 15.0);
    drag(
        &mut h,
        &[
            from,
            from + egui::vec2(30.0, 10.0),
            from + egui::vec2(60.0, 20.0),
        ],
    );
    let after = h.state().state.clone();
    assert!(
        (after.views.gimbal.yaw_deg - before.views.gimbal.yaw_deg).abs() > 10.0,
        "{:?} → {:?}",
        before.views.gimbal,
        after.views.gimbal
    );
    assert!(after.views.gimbal.pitch_deg > before.views.gimbal.pitch_deg);
    assert_eq!(
        after.euler, before.euler,
        "the angles and the stepped copies stay"
    );
    // The camera follows the orbit: the same ring point lands elsewhere on screen.
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let g = gimbal::rings(EulerOrder::Course, e).unwrap();
    let aspect = f64::from(rect.width() / rect.height());
    let size_px = [rect.width() as u32, rect.height() as u32];
    let mark = g.rings[0].points[0];
    let at = |o: &wvp_app::views3d::OrbitView| -> DVec2 {
        let clip = gimbal::camera(o, rect.size())
            .clip_from_world(aspect)
            .unwrap();
        project_to_pixels(clip, mark, size_px).unwrap().px
    };
    assert!((at(&after.views.gimbal) - at(&before.views.gimbal)).length() > 20.0);
    // The motion view orbits on its own.
    let rect = h.get_by_label(motion::VIEW_NAME).rect();
    let motion_before = h.state().state.views.motion;
    let from = rect.min + egui::vec2(12.0, 12.0);
    assert!(
        rect.bottom() < 1800.0,
        "the motion view is on screen: {rect:?}"
    );
    drag(&mut h, &[from, from + egui::vec2(40.0, 0.0)]);
    assert_ne!(h.state().state.views.motion, motion_before);
    assert_eq!(h.state().state.euler, before.euler);
    // "Reset view" brings the rings' view back.
    h.query_all_by_label("Reset view")
        .next()
        .unwrap()
        .click_accesskit();
    h.run();
    assert_eq!(h.state().state.views.gimbal, gimbal::DEFAULT_VIEW);
}

#[test]
fn a_link_keeps_the_views_a_teacher_set_up() {
    let mut state = wvp_app::AppState {
        tab: wvp_app::Tab::Quaternions,
        ..wvp_app::AppState::default()
    };
    state.views.slerp_t = 0.25;
    state.views.glm_rings = false;
    state.views.gimbal.yaw_deg = 80.0;
    state.views.motion.zoom = 2.0;
    state.euler.angles_deg = [120.0, 90.0, 30.0];
    let fragment = wvp_app::link::encode(&state);
    for key in [
        "views.slerp_t=0.25",
        "views.glm_rings=false",
        "views.gimbal.yaw_deg=80",
        "views.motion.zoom=2",
    ] {
        assert!(fragment.contains(key), "{key} in {fragment}");
    }
    let decoded = wvp_app::link::decode("", &fragment);
    assert!(decoded.ignored.is_empty(), "{:?}", decoded.ignored);
    assert_eq!(decoded.state, state);
}
