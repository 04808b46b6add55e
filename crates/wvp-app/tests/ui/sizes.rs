//! Every tab at every size, from a phone to a wide screen, and the toolbar on one line.

use super::*;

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
