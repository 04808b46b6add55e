//! The keyboard and the wheel through egui_kittest (issue 19, items 3 and 4): a focused 3D view
//! keeps the focus while its keys orbit and zoom it, the tab bar is one Tab stop that the arrow
//! keys move within, the wheel zooms a view only when it is focused or with Ctrl (towards the
//! pointer: `zoom.rs`), the panels' splitters move with Left and Right, and the page scrolls the
//! control that gains the focus into sight.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable};
use wvp_app::panels::euler::gimbal;
use wvp_app::views3d::{KEY_STEP_DEG, KEY_ZOOM};
use wvp_app::{ExplorerApp, Hooks, StartOptions, Tab};
use wvp_core::views::EulerOrder;

pub(crate) fn open(size: egui::Vec2, fragment: &str) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| ExplorerApp::new(cc, Hooks::default(), &start));
    h.run();
    h
}

fn rings_view() -> &'static str {
    gimbal::view_name(EulerOrder::Course)
}

pub(crate) fn press(h: &mut Harness<'_, ExplorerApp>, key: egui::Key) {
    h.key_press(key);
    h.run();
}

pub(crate) fn wheel(
    h: &mut Harness<'_, ExplorerApp>,
    at: egui::Pos2,
    dy: f32,
    modifiers: egui::Modifiers,
) {
    h.hover_at(at);
    h.step();
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, dy),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers,
    });
    // egui's smooth scrolling spreads a wheel step over a few frames.
    h.run_steps(12);
}

#[test]
fn a_focused_view_keeps_the_focus_while_the_arrows_orbit_it() {
    let mut h = open(egui::vec2(1280.0, 900.0), "tab=euler");
    h.get_by_label(rings_view()).focus();
    h.run();
    assert!(h.get_by_label(rings_view()).is_focused());
    let yaw0 = h.state().state.views.gimbal.yaw_deg;
    let euler = h.state().state.euler.clone();
    for n in 1..=3 {
        press(&mut h, egui::Key::ArrowLeft);
        assert!(
            h.get_by_label(rings_view()).is_focused(),
            "the view still has the focus after {n} arrow presses"
        );
        let yaw = h.state().state.views.gimbal.yaw_deg;
        let want = (yaw0 + f64::from(n) * KEY_STEP_DEG).rem_euclid(360.0);
        assert!(
            (yaw - want).abs() < 1e-9,
            "after {n}: yaw {yaw}, want {want}"
        );
    }
    let pitch0 = h.state().state.views.gimbal.pitch_deg;
    press(&mut h, egui::Key::ArrowDown);
    assert!((h.state().state.views.gimbal.pitch_deg - (pitch0 - KEY_STEP_DEG)).abs() < 1e-9);
    assert!(h.get_by_label(rings_view()).is_focused());
    assert_eq!(h.state().state.euler, euler, "the keys turn the view only");
}

#[test]
fn plus_and_minus_zoom_a_focused_view_and_zero_resets_it() {
    let mut h = open(egui::vec2(1280.0, 900.0), "tab=euler");
    h.get_by_label(rings_view()).focus();
    h.run();
    let z0 = h.state().state.views.gimbal.zoom;
    // "+" as the web sends it, and "=" (the same key without Shift).
    press(&mut h, egui::Key::Plus);
    let z1 = h.state().state.views.gimbal.zoom;
    assert!((z1 - z0 * KEY_ZOOM).abs() < 1e-9, "{z0} → {z1}");
    press(&mut h, egui::Key::Equals);
    let z2 = h.state().state.views.gimbal.zoom;
    assert!((z2 - z1 * KEY_ZOOM).abs() < 1e-9, "{z1} → {z2}");
    press(&mut h, egui::Key::Minus);
    assert!((h.state().state.views.gimbal.zoom - z1).abs() < 1e-9);
    press(&mut h, egui::Key::ArrowLeft);
    press(&mut h, egui::Key::Num0);
    assert_eq!(h.state().state.views.gimbal, gimbal::DEFAULT_VIEW);
    assert!(h.get_by_label(rings_view()).is_focused());
}

#[test]
fn the_tab_bar_is_one_stop_that_the_arrows_move_within() {
    let mut h = open(egui::vec2(1280.0, 900.0), "");
    h.get_by_label("Starship pipeline").focus();
    h.run();
    assert!(h.get_by_label("Starship pipeline").is_focused());
    press(&mut h, egui::Key::ArrowRight);
    assert_eq!(h.state().state.tab, Tab::Quaternions);
    assert!(
        h.get_by_label("Quaternions").is_focused(),
        "the focus moved with the selection"
    );
    press(&mut h, egui::Key::ArrowRight);
    assert_eq!(h.state().state.tab, Tab::Euler);
    press(&mut h, egui::Key::ArrowLeft);
    assert_eq!(h.state().state.tab, Tab::Quaternions);
    press(&mut h, egui::Key::End);
    assert_eq!(h.state().state.tab, Tab::Notes);
    assert!(h.get_by_label("Seed notes").is_focused());
    press(&mut h, egui::Key::ArrowRight);
    assert_eq!(h.state().state.tab, Tab::Notes, "no wrap past the last");
    press(&mut h, egui::Key::Home);
    assert_eq!(h.state().state.tab, Tab::Pipeline);
    // Tab leaves the bar at once: the next stop is not another tab.
    press(&mut h, egui::Key::Tab);
    assert_eq!(h.state().state.tab, Tab::Pipeline);
    for (_, label) in Tab::ALL {
        assert!(
            h.query_all_by_label(label).all(|n| !n.is_focused()),
            "{label} has the focus after Tab"
        );
    }
}

/// The number of Tab presses from the first control until the focus comes back to it (or
/// leaves the page), on `tab`.
fn tab_stops(tab: &str) -> usize {
    let mut h = open(egui::vec2(1280.0, 800.0), &format!("tab={tab}"));
    press(&mut h, egui::Key::Tab);
    let first = h
        .ctx
        .memory(|m| m.focused())
        .expect("Tab focuses a control");
    for n in 1..400 {
        press(&mut h, egui::Key::Tab);
        match h.ctx.memory(|m| m.focused()) {
            Some(id) if id == first => return n,
            None => return n,
            Some(_) => {}
        }
    }
    panic!("no end to the Tab order of {tab}");
}

#[test]
fn tab_stops_per_tab() {
    let mut counts = Vec::new();
    for tab in ["pipeline", "quaternions", "euler", "exercises", "notes"] {
        counts.push((tab, tab_stops(tab)));
    }
    println!("Tab stops per tab: {counts:?}");
    for (tab, n) in counts {
        // Four tabs fewer than before (one stop for the tab bar); the pipeline had 105.
        assert!(n > 3, "{tab}: {n}");
    }
}

#[test]
fn the_wheel_over_an_unfocused_view_scrolls_the_page_and_ctrl_wheel_zooms() {
    let mut h = open(egui::vec2(1280.0, 700.0), "tab=euler");
    let rect = h.get_by_label(rings_view()).rect();
    let z0 = h.state().state.views.gimbal.zoom;
    wheel(&mut h, rect.center(), -120.0, egui::Modifiers::NONE);
    assert_eq!(
        h.state().state.views.gimbal.zoom.to_bits(),
        z0.to_bits(),
        "a plain wheel leaves an unfocused view's zoom"
    );
    let moved = h.get_by_label(rings_view()).rect();
    assert!(
        moved.top() < rect.top() - 10.0,
        "the page scrolled instead: {rect:?} → {moved:?}"
    );
    wheel(&mut h, moved.center(), 120.0, egui::Modifiers::CTRL);
    let z1 = h.state().state.views.gimbal.zoom;
    assert!(z1 > z0 * 1.01, "Ctrl + wheel zooms: {z0} → {z1}");
    // Focused, the plain wheel zooms too, and the page stays.
    h.get_by_label(rings_view()).focus();
    h.run();
    let at = h.get_by_label(rings_view()).rect();
    wheel(&mut h, at.center(), 120.0, egui::Modifiers::NONE);
    let z2 = h.state().state.views.gimbal.zoom;
    assert!(z2 > z1 * 1.01, "focused, the wheel zooms: {z1} → {z2}");
    let still = h.get_by_label(rings_view()).rect();
    assert!((still.top() - at.top()).abs() < 1.0, "{at:?} → {still:?}");
    // Within limits, however far the wheel goes.
    for _ in 0..60 {
        wheel(&mut h, at.center(), 2000.0, egui::Modifiers::NONE);
    }
    let far = h.state().state.views.gimbal.zoom;
    assert!(
        (far - wvp_app::views3d::ZOOM_RANGE.end()).abs() < 1e-9,
        "zoom {far}"
    );
}

/// The panels' splitters (egui names each "Resize panel"), left to right.
fn splitters(h: &Harness<'_, ExplorerApp>) -> Vec<egui::Rect> {
    let mut out: Vec<_> = h
        .query_all_by_label("Resize panel")
        .inspect(|n| assert_eq!(n.accesskit_node().role(), egui::accesskit::Role::Splitter))
        .map(|n| n.rect())
        .collect();
    out.sort_by(|a, b| a.left().total_cmp(&b.left()));
    out
}

fn focus_splitter(h: &mut Harness<'_, ExplorerApp>, index: usize) {
    let mut nodes: Vec<_> = h.query_all_by_label("Resize panel").collect();
    nodes.sort_by(|a, b| a.rect().left().total_cmp(&b.rect().left()));
    nodes[index].focus();
    h.run();
}

/// A key press on a splitter: the panel's grids take a few frames to settle at the new width.
fn resize(h: &mut Harness<'_, ExplorerApp>, key: egui::Key) {
    h.key_press(key);
    h.run_steps(8);
}

#[test]
fn left_and_right_move_a_focused_splitter() {
    let mut h = open(egui::vec2(1280.0, 900.0), "");
    let before = splitters(&h);
    assert_eq!(
        before.len(),
        2,
        "the inputs' and the views' splitters: {before:?}"
    );
    let step = h.ctx.global_style().spacing.interact_size.x;
    // The inputs' panel, on the left: Right widens it, Left narrows it.
    focus_splitter(&mut h, 0);
    resize(&mut h, egui::Key::ArrowRight);
    let wider = splitters(&h);
    let moved = wider[0].center().x - before[0].center().x;
    assert!(
        (moved - step).abs() < 1.0,
        "moved {moved}, one step is {step}"
    );
    assert_eq!(
        h.query_all_by_label("Resize panel")
            .filter(|n| n.is_focused())
            .count(),
        1,
        "the splitter keeps the focus"
    );
    resize(&mut h, egui::Key::ArrowRight);
    resize(&mut h, egui::Key::ArrowLeft);
    let back = splitters(&h)[0].center().x - before[0].center().x;
    assert!(
        (back - step).abs() < 1.0,
        "two steps right, one left: {back}"
    );
    // It is a Tab stop: Tab leaves it, Shift+Tab comes back to it.
    let on_splitter =
        |h: &Harness<'_, ExplorerApp>| h.query_all_by_label("Resize panel").any(|n| n.is_focused());
    h.key_press(egui::Key::Tab);
    h.run_steps(4);
    assert!(!on_splitter(&h));
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::Tab);
    h.run_steps(4);
    assert!(on_splitter(&h), "Shift+Tab comes back to the splitter");
    // The views' panel, on the right: Left widens it (its splitter moves left).
    focus_splitter(&mut h, 1);
    let at = splitters(&h)[1];
    resize(&mut h, egui::Key::ArrowLeft);
    let moved = splitters(&h)[1].center().x - at.center().x;
    assert!((moved + step).abs() < 1.0, "moved {moved}");
    // A pointer drag keeps working, and the width it leaves stays.
    let from = splitters(&h)[0].center();
    h.hover_at(from);
    h.step();
    h.event(egui::Event::PointerButton {
        pos: from,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.step();
    for i in 1..=6 {
        h.hover_at(from + egui::vec2(10.0 * i as f32, 0.0));
        h.step();
    }
    h.event(egui::Event::PointerButton {
        pos: from + egui::vec2(60.0, 0.0),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(12);
    let dragged = splitters(&h)[0].center().x - from.x;
    assert!((dragged - 60.0).abs() < 2.0, "dragged {dragged}");
    // The quaternion tab's algebra panel.
    let mut h = open(egui::vec2(1280.0, 900.0), "tab=quaternions");
    let at = splitters(&h);
    assert_eq!(at.len(), 1, "{at:?}");
    focus_splitter(&mut h, 0);
    resize(&mut h, egui::Key::ArrowRight);
    let moved = splitters(&h)[0].center().x - at[0].center().x;
    assert!((moved - step).abs() < 1.0, "moved {moved}");
}

#[test]
fn the_control_that_gains_the_focus_is_scrolled_into_sight() {
    // A short window: most of the pipeline tab lies below the fold.
    let mut h = open(egui::vec2(1280.0, 600.0), "");
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 600.0));
    let mut below = 0;
    for _ in 0..80 {
        press(&mut h, egui::Key::Tab);
        let Some(id) = h.ctx.memory(|m| m.focused()) else {
            break;
        };
        let rect = h
            .ctx
            .read_response(id)
            .map(|r| r.rect)
            .expect("the focused control was drawn");
        assert!(
            screen.intersects(rect) && rect.bottom() <= 600.0 + 1.0 && rect.top() >= -1.0,
            "focused control out of sight at {rect:?}"
        );
        if rect.top() > 300.0 {
            below += 1;
        }
    }
    assert!(below > 5, "the Tab walk went down the page: {below}");
}

/// A one-finger swipe from `from` by `by`, as eframe's web runner reports it: the pointer's
/// press twice (pointerdown, touchstart), moves, release, with the touch events.
fn swipe(h: &mut Harness<'_, ExplorerApp>, from: egui::Pos2, by: egui::Vec2) {
    let touch = |phase, pos| egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(7),
        phase,
        pos,
        force: None,
    };
    let button = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    wvp_app::page::set_touch_pointer(&h.ctx, true);
    h.event(button(from, true));
    h.step();
    h.event(button(from, true));
    h.event(touch(egui::TouchPhase::Start, from));
    h.step();
    let steps = 12;
    for i in 1..=steps {
        let p = from + by * (i as f32 / steps as f32);
        h.event(egui::Event::PointerMoved(p));
        h.event(touch(egui::TouchPhase::Move, p));
        h.step();
    }
    let end = from + by;
    h.event(button(end, false));
    h.event(egui::Event::PointerGone);
    h.event(touch(egui::TouchPhase::End, end));
    h.run_steps(12);
}

#[test]
fn a_vertical_swipe_over_a_number_or_a_view_scrolls_the_page_and_changes_nothing() {
    let mut h = open(egui::vec2(390.0, 844.0), "tab=euler");
    let before = h.state().state.clone();
    // Upwards, starting just below the field (the "sy" case). The toolbar wraps onto
    // a few lines at this width: every gesture starts well below it.
    let pitch = h.get_by_label("Pitch").rect();
    assert!(pitch.top() > 150.0, "{pitch:?}");
    swipe(
        &mut h,
        pitch.center_bottom() + egui::vec2(0.0, 4.0),
        egui::vec2(3.0, -40.0),
    );
    assert_eq!(
        h.state().state.euler,
        before.euler,
        "the angles did not change"
    );
    let now = h.get_by_label("Pitch").rect();
    assert!(
        now.top() < pitch.top() - 30.0,
        "the page scrolled: {pitch:?} → {now:?}"
    );
    // Downwards, starting on the field itself: the page scrolls back.
    swipe(&mut h, now.center(), egui::vec2(-3.0, 40.0));
    assert_eq!(
        h.state().state.euler,
        before.euler,
        "the angles did not change"
    );
    let back = h.get_by_label("Pitch").rect();
    assert!(
        back.top() > now.top() + 30.0,
        "the page scrolled: {now:?} → {back:?}"
    );
    // Over the rings' view: the page scrolls, the view does not orbit.
    h.run();
    let view = h.get_by_label(rings_view()).rect();
    let at = egui::pos2(view.center().x, view.top().max(300.0) + 40.0);
    assert!(at.y < 800.0 && view.contains(at), "{view:?}");
    let top = view.top();
    swipe(&mut h, at, egui::vec2(0.0, -150.0));
    assert_eq!(h.state().state.views.gimbal, before.views.gimbal);
    assert_eq!(h.state().state.euler, before.euler);
    let now = h.get_by_label(rings_view()).rect().top();
    assert!(now < top - 50.0, "the page scrolled: {top} → {now}");
    // A sideways drag on a number still changes it (the drag is the control's).
    let mut h = open(egui::vec2(390.0, 844.0), "tab=euler");
    let pitch = h.get_by_label("Pitch").rect();
    swipe(&mut h, pitch.center(), egui::vec2(60.0, 0.0));
    let [_, p, _] = h.state().state.euler.angles_deg;
    assert!(p > 45.5, "a sideways drag edits the pitch: {p}");
}

/// The node that has the keyboard focus, if any.
fn focused_label(h: &Harness<'_, ExplorerApp>) -> Option<String> {
    let id = h.ctx.memory(|m| m.focused())?;
    h.query_all(egui_kittest::kittest::By::new())
        .find(|n| n.is_focused())
        .map(|n| {
            format!(
                "{:?} {}",
                n.accesskit_node().role(),
                n.accesskit_node().label().unwrap_or_default()
            )
        })
        .or_else(|| Some(format!("{id:?}")))
}

#[test]
fn the_skip_links_come_first_and_move_the_focus_to_their_targets() {
    let mut h = open(egui::vec2(1280.0, 600.0), "tab=euler");
    press(&mut h, egui::Key::Tab);
    assert!(
        h.get_by_label("Skip to the inputs").is_focused(),
        "the first stop: {:?}",
        focused_label(&h)
    );
    press(&mut h, egui::Key::Enter);
    let at = focused_label(&h).unwrap_or_default();
    assert!(at.starts_with("SpinButton"), "an input has the focus: {at}");
    // Back to the top: the third link goes to the rings' view, which scrolls into sight.
    let mut h = open(egui::vec2(1280.0, 400.0), "tab=euler");
    for _ in 0..3 {
        press(&mut h, egui::Key::Tab);
    }
    assert!(h.get_by_label("Skip to the views").is_focused());
    press(&mut h, egui::Key::Enter);
    let view = h.get_by_label(rings_view());
    assert!(view.is_focused(), "{:?}", focused_label(&h));
    let r = view.rect();
    assert!(
        r.top() < 400.0 && r.bottom() > 0.0,
        "the view is in sight: {r:?}"
    );
    // The second goes to the tables: a control below the inputs.
    let mut h = open(egui::vec2(1280.0, 800.0), "tab=euler");
    press(&mut h, egui::Key::Tab);
    press(&mut h, egui::Key::Tab);
    assert!(h.get_by_label("Skip to the tables").is_focused());
    press(&mut h, egui::Key::Enter);
    assert!(
        h.ctx.memory(|m| m.focused()).is_some(),
        "a control of the tables has the focus"
    );
    assert!(!h.get_by_label("Skip to the tables").is_focused());
}
