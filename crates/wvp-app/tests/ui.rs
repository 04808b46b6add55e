//! The page through egui_kittest, rendered with wgpu (software adapter) including the camera
//! view's paint callback.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::scene::{PixelY, Projection};

fn harness_at(size: egui::Vec2, fragment: &str) -> Harness<'static, ExplorerApp> {
    harness_with(size, fragment, false)
}

/// With `page`, a page takes the app's requests (so the File menu has its page items).
fn harness_with(size: egui::Vec2, fragment: &str, page: bool) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| {
            let hooks = Hooks {
                request: page.then(|| Box::new(|_| {}) as Box<dyn FnMut(wvp_app::PageRequest)>),
                ..Hooks::default()
            };
            ExplorerApp::new(cc, hooks, &start)
        })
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
        h.query_all_by_label_contains("bogus is not a setting of the explorer")
            .next()
            .is_some(),
        "the notice says what was ignored"
    );
}

/// The tab bar's buttons, on every tab.
const TAB_BAR: [&str; 6] = [
    "Starship pipeline",
    "Quaternions",
    "Euler angles",
    "Exercises",
    "Seed notes",
    "File",
];

/// Each tab and the widgets at its top, which every size shows without scrolling.
const TABS: [(&str, &[&str]); 5] = [
    (
        "Quaternions",
        &[
            "Quaternion algebra",
            "q1 a",
            "q1 d",
            "q2 a",
            "q2 d",
            "Scalar s",
            "Exponent α",
        ],
    ),
    (
        "Euler angles",
        &[
            "Euler angles: R = Ry(yaw) · Rx(pitch) · Rz(roll)",
            "Yaw",
            "Pitch",
            "Roll",
            "Animate pitch to 90°",
            "Gimbal rings in the course's order",
        ],
    ),
    (
        "Exercises",
        &[
            "Exercises to compute by hand",
            "Topic",
            "Step I · World matrix",
        ],
    ),
    (
        "Seed notes",
        &[
            "Where the slides are wrong or easy to misread",
            "changes numbers (6)",
        ],
    ),
    (
        "Starship pipeline",
        &[
            "Reset to the slide's values",
            "Model (local coordinates)",
            "px",
            "py",
            "pz",
            "Observer: world, camera and view volume",
            "Journey",
        ],
    ),
];

/// Whether two rects share an area (touching edges do not count).
fn overlap(a: egui::Rect, b: egui::Rect) -> bool {
    let i = a.intersect(b);
    i.width() > 0.0 && i.height() > 0.0
}

#[test]
fn every_tab_renders_at_every_size() {
    use egui_kittest::kittest::{By, NodeT as _};
    for (w, hgt) in [
        (1920.0, 1080.0),
        (1280.0, 800.0),
        (1024.0, 768.0),
        (800.0, 600.0),
        (390.0, 844.0),
    ] {
        let window = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w, hgt));
        let mut h = harness_at(egui::Vec2::new(w, hgt), "");
        for (tab, top) in TABS {
            h.get_by_label(tab).click();
            h.run();
            let at = format!("{tab} at {w}×{hgt}");
            // Each widget once (get_by_label fails on none or two), whole in the window, and no
            // two on top of each other; the tab's own widgets below the tab bar.
            let rect = |label: &str| (label.to_owned(), h.get_by_label(label).rect());
            // The pipeline's rotation has an "Euler angles" button too: the tab's is the top one.
            let bar: Vec<_> = TAB_BAR
                .iter()
                .map(|l| {
                    let r = h
                        .query_all_by_label(l)
                        .map(|n| n.rect())
                        .min_by(|a, b| a.top().total_cmp(&b.top()));
                    (l.to_string(), r.unwrap_or_else(|| panic!("{at}: no {l}")))
                })
                .collect();
            let widgets: Vec<_> = top.iter().map(|l| rect(l)).collect();
            let bar_bottom = bar.iter().map(|(_, r)| r.bottom()).fold(0.0, f32::max);
            for (label, r) in bar.iter().chain(&widgets) {
                assert!(
                    window.contains_rect(*r),
                    "{at}: {label} at {r:?} is not inside the window"
                );
            }
            for (label, r) in &widgets {
                assert!(
                    r.top() >= bar_bottom,
                    "{at}: {label} at {r:?} is not below the tab bar (bottom {bar_bottom})"
                );
            }
            let all: Vec<_> = bar.iter().chain(&widgets).collect();
            for (i, (a, ra)) in all.iter().enumerate() {
                for (b, rb) in &all[i + 1..] {
                    assert!(
                        !overlap(*ra, *rb),
                        "{at}: {a} at {ra:?} overlaps {b} at {rb:?}"
                    );
                }
            }

            // Every 3D view mostly in sight is drawn: more than a background and a frame.
            let img = h.render().expect("render the page");
            let views: Vec<_> = h
                .query_all(By::new().role(egui::accesskit::Role::Image))
                .map(|n| (format!("{:?}", n.accesskit_node().label()), n.rect()))
                .collect();
            let mut drawn = 0;
            for (label, r) in views {
                let seen = r.intersect(window);
                if seen.width() <= 0.0 || seen.height() * seen.width() < r.area() / 2.0 {
                    continue;
                }
                drawn += 1;
                let mut colours = std::collections::BTreeSet::new();
                for y in (seen.top() as u32..seen.bottom() as u32).step_by(2) {
                    for x in (seen.left() as u32..seen.right() as u32).step_by(2) {
                        colours.insert(img.get_pixel(x, y).0);
                    }
                }
                assert!(
                    colours.len() >= 3,
                    "{at}: the view {label} at {r:?} shows {} colours",
                    colours.len()
                );
            }
            if tab == "Euler angles" {
                assert!(drawn >= 1, "{at}: no gimbal view in sight");
            }
            // Kept for looking at, not compared: a snapshot of a whole page breaks on any edit.
            let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
            img.save(dir.join(format!("tab-{}-{w}x{hgt}.png", tab.replace(' ', "-"))))
                .unwrap();
        }
        assert!(h.query_all_by_label_contains("Step III").next().is_some());
    }
}

#[test]
fn the_pixel_comparison_says_in_words_why_y_differs() {
    let mut h = harness();
    h.run();
    assert!(
        h.query_all_by_label_contains("4 of 4 differ, because the table uses y up")
            .next()
            .is_some(),
        "y down: the y values differ from the slide's table, and the reason is given"
    );
    assert!(
        h.query_all_by_label_contains("pixel_y_up_rounded")
            .next()
            .is_none(),
        "no raw keys"
    );
    h.get_by_label("y up (slide's table)").click();
    h.run();
    assert!(
        h.query_all_by_label_contains("all 4 vertices match")
            .next()
            .is_some()
    );
}

#[test]
fn the_quaternion_tab_rotates_any_vector_both_ways_and_shows_the_normalization() {
    let mut h = harness_at(egui::Vec2::new(1280.0, 1600.0), "tab=quaternions");
    h.run();
    h.get_by_label("Δq: 6° about y").click();
    h.run();
    h.get_by_label("vx").set_value_accesskit(2.0);
    h.run();
    // 6° about y turns (2, 0, 0) into 2·(cos 6°, 0, −sin 6°), by q·v·q* and by R(q)·v.
    save(&mut h, "quaternions-vector");
    let expected = "(1.989, 0.000, −0.209)";
    let found: Vec<String> = h
        .query_all_by_label_contains("1.989")
        .map(|n| format!("{n:?}"))
        .collect();
    assert_eq!(
        h.query_all_by_label(expected).count(),
        2,
        "v' and R(q)·v, each {expected}; found {found:?}"
    );
    assert!(h.query_all_by_label_contains("q · p · q*").next().is_some());
    h.get_by_label("30° about B − A = (−3, 0, 0)").click();
    h.run();
    assert!(
        h.query_all_by_label_contains("has length 3.000")
            .next()
            .is_some(),
        "a non-unit axis is normalized visibly"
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

#[test]
fn copying_a_matrix_gives_plain_numbers_csv_or_glm_code() {
    let mut h = harness();
    h.run();
    for (item, expected) in [
        (
            "Copy numbers (for a spreadsheet)",
            "1\t0\t0\t3\n0\t1\t0\t-1\n0\t0\t1\t-5\n0\t0\t0\t1",
        ),
        ("Copy as CSV", "1,0,0,3\n0,1,0,-1\n0,0,1,-5\n0,0,0,1"),
        ("Copy as GLM code", "glm::mat4 T = glm::mat4("),
    ] {
        // The Copy button beside the world matrix's T (the first "T" of the tables).
        let t = h.query_all_by_label("T").next().unwrap().rect();
        let copy = h
            .query_all_by_label("Copy")
            .filter(|c| {
                (c.rect().center().y - t.center().y).abs() < 6.0 && c.rect().left() > t.left()
            })
            .min_by(|a, b| a.rect().left().total_cmp(&b.rect().left()))
            .unwrap();
        copy.click();
        h.run();
        h.get_by_label(item).click();
        h.step();
        let copied: Vec<&String> = h
            .output()
            .platform_output
            .commands
            .iter()
            .filter_map(|c| match c {
                egui::OutputCommand::CopyText(t) => Some(t),
                _ => None,
            })
            .collect();
        assert_eq!(copied.len(), 1, "{item}");
        assert!(copied[0].is_ascii(), "{item}: {}", copied[0]);
        assert!(copied[0].contains(expected), "{item}: {}", copied[0]);
    }
}

#[test]
fn orbiting_the_observer_turns_its_camera_and_leaves_the_scene_alone() {
    let mut h = harness_at(egui::Vec2::new(1280.0, 800.0), "");
    h.run();
    let scene = h.state().state.scene.clone();
    let before = h.state().state.views.observer;
    let heading = h
        .get_by_label("Observer: world, camera and view volume")
        .rect();
    // The view sits under its heading, the journey control and a caption.
    let start = egui::pos2(heading.center().x, heading.bottom() + 200.0);
    h.event(egui::Event::PointerMoved(start));
    h.event(egui::Event::PointerButton {
        pos: start,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.step();
    for i in 1..=10 {
        h.event(egui::Event::PointerMoved(
            start + egui::vec2(6.0 * i as f32, 2.0 * i as f32),
        ));
        h.step();
    }
    let end = start + egui::vec2(60.0, 20.0);
    h.event(egui::Event::PointerButton {
        pos: end,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    let after = h.state().state.views.observer;
    assert!(
        (after.yaw_deg - before.yaw_deg).abs() > 5.0
            && (after.pitch_deg - before.pitch_deg).abs() > 1.0,
        "{before:?} → {after:?}"
    );
    assert_eq!(h.state().state.scene, scene, "the scene did not move");
    assert!(
        h.state()
            .state_fragment()
            .contains("views.observer.yaw_deg=")
    );
    h.get_by_label("Reset view").click();
    h.run();
    assert_eq!(h.state().state.views.observer, before);
}

#[test]
fn the_space_control_and_the_stage_table_move_the_journey() {
    // Tall enough to show the stage table without scrolling.
    let mut h = harness_at(egui::Vec2::new(1280.0, 2600.0), "");
    h.run();
    assert!(
        (h.state().state.views.stop - 1.0).abs() < 1e-12,
        "world space at first"
    );
    h.get_by_label("NDC").click();
    // The journey animates to its stop, then stops asking for frames.
    h.run_steps(120);
    h.run();
    assert!(
        (h.state().state.views.stop - 4.0).abs() < 1e-12,
        "stop {}",
        h.state().state.views.stop
    );
    assert!(
        h.query_all_by_label_contains("after the divide by w the view volume is the cube")
            .next()
            .is_some()
    );
    // A click on a stage of the table takes the journey there.
    h.get_by_label("Step II · Camera space").click();
    h.run_steps(120);
    h.run();
    assert!(
        (h.state().state.views.stop - 2.0).abs() < 1e-12,
        "stop {}",
        h.state().state.views.stop
    );
    // The slider goes anywhere in between.
    h.get_by_label("Journey").set_value_accesskit(3.5);
    h.run();
    assert!((h.state().state.views.stop - 3.5).abs() < 1e-9);
    assert!(h.query_all_by_label("Clip → NDC 50 %").next().is_some());
}

#[test]
fn the_camera_image_shows_the_tables_pixels() {
    let mut h = harness_at(egui::Vec2::new(1280.0, 800.0), "");
    h.run();
    assert!(
        h.query_all_by_label_contains("Rings: the tables' Step V pixels")
            .next()
            .is_some()
    );
    h.get_by_label("Zoom to the ship").click();
    h.run();
    assert!(!h.state().state.views.zoom_to_ship);
    save(&mut h, "camera-image-whole-screen");
}

#[test]
fn the_frame_of_an_edit_shows_its_trace() {
    let mut h = harness();
    h.run();
    assert!(h.query_by_label("A (343, 275)").is_some());
    h.get_by_label("Yaw").set_value_accesskit(90.0);
    // One frame: the edit, and the tables and views of the edited scene, without waiting for
    // another repaint.
    h.step();
    let mut scene = wvp_core::Scene::starship();
    let wvp_core::scene::Rotation::Euler { yaw_deg, .. } = &mut scene.ship.rotation else {
        panic!("the starship is turned by Euler angles")
    };
    *yaw_deg = 90.0;
    let t = wvp_core::trace(&scene).unwrap();
    let [x, y] = t
        .vertex("A")
        .unwrap()
        .pixel_rounded(scene.screen.pixel_y)
        .unwrap();
    assert_ne!([x, y], [343, 275], "yaw 90° moves A");
    let label = format!("A ({x}, {y})");
    assert!(
        h.query_by_label(&label).is_some(),
        "the frame that took the edit shows {label}"
    );
    assert!(h.query_by_label("A (343, 275)").is_none());
}

fn choose_save_camera_image(h: &mut Harness<'_, ExplorerApp>) {
    h.get_by_label("File").click();
    h.run();
    h.get_by_label("Save camera image (PNG)").click();
    h.run();
}

#[test]
fn saving_the_camera_image_when_it_is_not_in_view_says_so() {
    let not_in_view = wvp_app::panels::pipeline::export::NOT_IN_VIEW;
    // Another tab: there is no camera image to cut from the page.
    let mut h = harness_with(egui::Vec2::new(1500.0, 1300.0), "tab=quaternions", true);
    h.run();
    choose_save_camera_image(&mut h);
    let notice = h.state().notice().map(|n| (n.text.clone(), n.problem));
    assert_eq!(notice, Some((not_in_view.to_owned(), true)));

    // Scrolled out of sight on a short window (the image is below the fold): the same message,
    // not a crop of whatever is painted where it last was.
    let mut h = harness_with(egui::Vec2::new(800.0, 600.0), "", true);
    h.run();
    choose_save_camera_image(&mut h);
    let notice = h.state().notice().map(|n| n.text.clone());
    assert_eq!(notice.as_deref(), Some(not_in_view));

    // In view: no such message.
    let mut h = harness_with(egui::Vec2::new(1500.0, 1300.0), "", true);
    h.run();
    choose_save_camera_image(&mut h);
    h.run();
    let notice = h.state().notice().map(|n| n.text.clone());
    assert_ne!(notice.as_deref(), Some(not_in_view));
}

#[test]
fn the_page_hears_of_each_change_of_the_scene_but_not_of_the_start() {
    use std::cell::RefCell;
    use std::rc::Rc;
    let scenes = Rc::new(RefCell::new(Vec::<String>::new()));
    let fragments = Rc::new(RefCell::new(Vec::<String>::new()));
    let (s, f) = (Rc::clone(&scenes), Rc::clone(&fragments));
    let start = StartOptions {
        query: String::new(),
        fragment: String::new(),
        languages: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(egui::Vec2::new(1280.0, 800.0))
        .build_eframe(move |cc| {
            let hooks = Hooks {
                scene_changed: Some(Box::new(move |json: &str| s.borrow_mut().push(json.into()))),
                state_changed: Some(Box::new(move |frag: &str| f.borrow_mut().push(frag.into()))),
                ..Hooks::default()
            };
            ExplorerApp::new(cc, hooks, &start)
        });
    h.run();
    // The start: its link (the page's address), no scene (the page asks for it when needed).
    assert!(scenes.borrow().is_empty(), "{:?}", scenes.borrow());
    assert_eq!(fragments.borrow().as_slice(), [String::new()]);
    h.get_by_label("Yaw").set_value_accesskit(90.0);
    h.run();
    let reported = scenes.borrow().clone();
    assert_eq!(reported.len(), 1, "one change, one report: {reported:?}");
    assert_eq!(reported[0], h.state().scene_json());
    assert!(reported[0].contains("90"), "{}", reported[0]);
    // A frame that changes nothing reports nothing.
    h.step();
    assert_eq!(scenes.borrow().len(), 1);
}

#[test]
fn the_toolbar_fits_one_line_at_a_laptop() {
    // A bar that wraps pushes the whole page down a line (it did when the decimal separator got
    // its own button): every item of the bar on the tab bar's line at 1280 × 800, as in a page.
    let mut h = harness_with(egui::Vec2::new(1280.0, 800.0), "", true);
    h.run();
    let line = h.get_by_label("Starship pipeline").rect();
    for label in [
        "Exercises",
        "Seed notes",
        "File",
        "Copy link",
        "Text view",
        "Theme: system",
        "Point",
        "A−",
        "100 %",
        "A+",
    ] {
        let r = h.get_by_label(label).rect();
        assert!(
            (r.center().y - line.center().y).abs() < 1.0 && r.max.x <= 1280.0,
            "{label} at {r:?}, the tab bar's line at {line:?}"
        );
    }
}
