//! The Starship pipeline tab's tables and views: the pixel comparison, copying a matrix, the
//! observer's orbit, the journey through the spaces, the camera image and saving it.

use super::*;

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
