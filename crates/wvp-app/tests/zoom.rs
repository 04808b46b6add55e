//! Zoom towards the pointer (issues 19 and 21): Ctrl + wheel and a pinch keep the point of the
//! observer's scene under the pointer (the fingers' centre) where it is, the keys zoom towards
//! the centre, and the pan a view keeps goes into the link and out again.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::ExplorerApp;
use wvp_app::panels::pipeline::observer;
use wvp_app::views3d::KEY_ZOOM;

use super::keyboard::{open, press, wheel};

/// The observer's camera for `view` in a rect of `size` points, as the panel builds it.
fn observer_camera(
    h: &Harness<'_, ExplorerApp>,
    view: &wvp_app::views3d::OrbitView,
    size: egui::Vec2,
) -> wvp_core::views::orbit::OrbitCamera {
    let state = &h.state().state;
    let t = wvp_core::trace(&state.scene).unwrap();
    let scene = wvp_core::views::observer::observer(&t).unwrap();
    let figure = wvp_core::views::morph::Journey::new(&t)
        .figure(&scene.figure, state.views.stop)
        .unwrap();
    observer::camera(view, &figure, f64::from(size.x / size.y))
}

#[test]
fn ctrl_wheel_zooms_towards_the_pointer_and_the_keys_towards_the_centre() {
    use wvp_core::glam::DVec2;
    let mut h = open(egui::vec2(1280.0, 900.0), "");
    let rect = h.get_by_label(observer::VIEW_NAME).rect();
    assert!(rect.bottom() < 900.0 && rect.width() > 200.0, "{rect:?}");
    let size = [rect.width().round() as u32, rect.height().round() as u32];
    let before = h.state().state.views.observer;
    // A point near the top-left corner: what lies under it on the plane through the point
    // looked at, facing the eye.
    let at = rect.min + rect.size() * 0.15;
    let px = DVec2::new(f64::from(at.x - rect.min.x), f64::from(at.y - rect.min.y));
    let cam = observer_camera(&h, &before, rect.size());
    let p = cam
        .ray(px, size)
        .unwrap()
        .hit_plane(cam.look(), cam.eye() - cam.look())
        .unwrap();
    wheel(&mut h, at, 120.0, egui::Modifiers::CTRL);
    let after = h.state().state.views.observer;
    assert!(
        after.zoom > before.zoom * 1.2,
        "it zoomed: {before:?} → {after:?}"
    );
    let landed = |view| {
        let cam = observer_camera(&h, view, rect.size());
        cam.project(p, size).unwrap().px
    };
    let towards = (landed(&after) - px).length();
    // The same zoom towards the centre, as before this change.
    let centred = wvp_app::views3d::OrbitView {
        pan: [0.0, 0.0],
        ..after
    };
    let plain = (landed(&centred) - px).length();
    println!("Ctrl + wheel at a corner: moved {towards:.3} px; centre zoom: {plain:.1} px");
    assert!(plain > 30.0, "the centre zoom moves it {plain} px");
    assert!(
        towards < 1.0 && towards < plain / 20.0,
        "under the pointer it moved {towards} px, {plain} px with the centre zoom"
    );
    // The keys zoom towards the view's centre: the pan stays, and 0 resets it.
    h.get_by_label(observer::VIEW_NAME).focus();
    h.run();
    press(&mut h, egui::Key::Plus);
    let keyed = h.state().state.views.observer;
    assert!((keyed.zoom - after.zoom * KEY_ZOOM).abs() < 1e-9);
    assert_eq!(keyed.pan.map(f64::to_bits), after.pan.map(f64::to_bits));
    press(&mut h, egui::Key::Num0);
    assert_eq!(
        h.state().state.views.observer,
        wvp_app::views3d::OrbitView::default()
    );
}

#[test]
fn a_pinch_zooms_towards_the_fingers_centre() {
    use wvp_core::glam::DVec2;
    let mut h = open(egui::vec2(1280.0, 900.0), "");
    let rect = h.get_by_label(observer::VIEW_NAME).rect();
    let size = [rect.width().round() as u32, rect.height().round() as u32];
    let before = h.state().state.views.observer;
    // Two fingers about a point near the bottom-right corner, moving apart: twice as far.
    let centre = rect.min + rect.size() * egui::vec2(0.8, 0.75);
    let px = DVec2::new(
        f64::from(centre.x - rect.min.x),
        f64::from(centre.y - rect.min.y),
    );
    let cam = observer_camera(&h, &before, rect.size());
    let p = cam
        .ray(px, size)
        .unwrap()
        .hit_plane(cam.look(), cam.eye() - cam.look())
        .unwrap();
    let touch = |id, phase, pos| egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(id),
        phase,
        pos,
        force: None,
    };
    h.event(egui::Event::PointerMoved(centre));
    let at = |spread: f32| {
        [
            centre - egui::vec2(spread, 0.0),
            centre + egui::vec2(spread, 0.0),
        ]
    };
    for (i, pos) in at(20.0).into_iter().enumerate() {
        h.event(touch(i as u64, egui::TouchPhase::Start, pos));
    }
    h.step();
    for k in 1..=10 {
        for (i, pos) in at(20.0 + 2.0 * k as f32).into_iter().enumerate() {
            h.event(touch(i as u64, egui::TouchPhase::Move, pos));
        }
        h.step();
    }
    for (i, pos) in at(40.0).into_iter().enumerate() {
        h.event(touch(i as u64, egui::TouchPhase::End, pos));
    }
    h.run_steps(4);
    let after = h.state().state.views.observer;
    assert!(
        (after.zoom / before.zoom - 2.0).abs() < 0.05,
        "the pinch doubled the zoom: {before:?} → {after:?}"
    );
    assert!((after.yaw_deg - before.yaw_deg).abs() < 1e-9, "no orbit");
    let landed = |view| {
        let cam = observer_camera(&h, view, rect.size());
        (cam.project(p, size).unwrap().px - px).length()
    };
    let centred = wvp_app::views3d::OrbitView {
        pan: [0.0, 0.0],
        ..after
    };
    let (towards, plain) = (landed(&after), landed(&centred));
    println!("pinch at a corner: moved {towards:.3} px; centre zoom: {plain:.1} px");
    assert!(
        plain > 30.0 && towards < 1.0,
        "{towards} px, {plain} px centred"
    );
}

#[test]
fn a_link_keeps_the_pan_and_old_links_still_read() {
    let mut s = wvp_app::AppState::default();
    s.views.observer.pan = [0.25, -0.5];
    s.views.observer.zoom = 2.0;
    let link = wvp_app::link::encode(&s);
    assert!(link.contains("views.observer.pan=0.25,-0.5"), "{link}");
    let d = wvp_app::link::decode("", &link);
    assert!(d.ignored.is_empty(), "{:?}", d.ignored);
    assert_eq!(d.state.views.observer, s.views.observer);
    // A link from before the pan: the view is centred.
    let old = wvp_app::link::decode("", "views.observer.zoom=2&views.gimbal.yaw_deg=80");
    assert!(old.ignored.is_empty(), "{:?}", old.ignored);
    assert_eq!(
        old.state.views.observer,
        wvp_app::views3d::OrbitView {
            zoom: 2.0,
            ..wvp_app::views3d::OrbitView::default()
        }
    );
    assert!((old.state.views.gimbal.yaw_deg - 80.0).abs() < 1e-12);
}
