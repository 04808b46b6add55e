//! The page at the sizes its users have, checked on egui's own layout (accessibility rects) in
//! egui_kittest: laptops and monitors, a course page's 800 × 600 iframe, a phone, and 1280 × 800
//! at 150 % and 200 % browser zoom (the same points as an 853 or 640 wide window). Screenshots of
//! the same sizes in Chromium come from the browser test.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::cell::RefCell;
use std::rc::Rc;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable};
use wvp_app::{ExplorerApp, Hooks, PageInput, StartOptions};

struct Page {
    harness: Harness<'static, ExplorerApp>,
    input: Rc<RefCell<PageInput>>,
    size: egui::Vec2,
}

fn open(width: f32, height: f32, ppp: f32, fragment: &str) -> Page {
    open_with(width, height, ppp, fragment, false)
}

fn open_with(width: f32, height: f32, ppp: f32, fragment: &str, gpu: bool) -> Page {
    let input = Rc::new(RefCell::new(PageInput::default()));
    let shared = Rc::clone(&input);
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut builder = Harness::builder()
        .with_size(egui::Vec2::new(width, height))
        .with_pixels_per_point(ppp);
    if gpu {
        builder = builder.wgpu();
    }
    let mut harness = builder.build_eframe(move |cc| {
        let hooks = Hooks {
            page_input: Some(Rc::clone(&shared)),
            ..Hooks::default()
        };
        ExplorerApp::new(cc, hooks, &start)
    });
    harness.run();
    Page {
        harness,
        input,
        size: egui::Vec2::new(width, height),
    }
}

/// The sizes of the issue, in points (CSS pixels at the page's zoom), with the device scale.
const SIZES: [(&str, f32, f32, f32); 11] = [
    ("2560x1440", 2560.0, 1440.0, 1.0),
    ("1920x1080", 1920.0, 1080.0, 1.0),
    ("1366x768", 1366.0, 768.0, 1.0),
    ("1280x800", 1280.0, 800.0, 1.0),
    ("1024x768", 1024.0, 768.0, 1.0),
    ("1280x800 at 150 %", 853.0, 533.0, 1.5),
    ("1280x800 at 200 %", 640.0, 400.0, 2.0),
    ("800x600 iframe", 800.0, 600.0, 1.0),
    ("390x844 phone", 390.0, 844.0, 1.0),
    ("360x740 small phone", 360.0, 740.0, 1.0),
    // WCAG 1.4.10 reflow: 320 CSS pixels wide (1280 at 400 %).
    ("320x640 reflow", 320.0, 640.0, 1.0),
];

fn label_rect(h: &Harness<'_, ExplorerApp>, text: &str) -> Option<egui::Rect> {
    h.query_all_by_label(text).next().map(|n| n.rect())
}

/// The right edge of the area the tables are shown in: the views' column when there is one.
fn tables_right(p: &Page) -> f32 {
    let h = &p.harness;
    let table_left = label_rect(h, "Step I · World matrix").unwrap().left();
    match label_rect(h, "Observer: world, camera and view volume") {
        Some(views) if views.left() > table_left + 50.0 => views.left(),
        _ => p.size.x,
    }
}

#[test]
fn the_stage_table_shows_every_vertex_without_sideways_scrolling_where_it_fits() {
    for (name, w, h, ppp) in SIZES {
        let p = open(w, h, ppp, "");
        let found: Vec<String> = p
            .harness
            .query_all_by_label_contains("Stage")
            .map(|n| format!("{n:?}"))
            .collect();
        let stage = label_rect(&p.harness, "Stage").unwrap_or_else(|| panic!("{name}: {found:?}"));
        // The innermost wheel zone holding the table is its own horizontal scroll area.
        let input = p.input.borrow();
        let zone = input
            .zones
            .iter()
            .filter(|z| z.rect.contains(stage.center()))
            .min_by(|a, b| a.rect.area().total_cmp(&b.rect.area()))
            .unwrap_or_else(|| panic!("{name}: no zone holds {stage:?}: {:?}", input.zones));
        let sideways = zone.room_before.x + zone.room_after.x;
        if w >= 1024.0 {
            assert!(
                sideways < 0.5,
                "{name}: the stage table needs {sideways} points of sideways scrolling"
            );
            let d = p
                .harness
                .query_all_by_label("D")
                .map(|n| n.rect())
                .find(|r| (r.center().y - stage.center().y).abs() < 4.0)
                .unwrap();
            assert!(d.right() <= tables_right(&p), "{name}: column D at {d:?}");
        } else {
            // On a phone the table may scroll sideways in its own area, never cut off.
            assert!(zone.rect.width() > 0.0, "{name}");
        }
    }
}

#[test]
fn every_matrix_is_whole_and_every_note_wraps() {
    for (name, w, h, ppp) in SIZES {
        let p = open(w, h, ppp, "");
        let right = tables_right(&p) + 0.5;
        let app = p.harness.state();
        let t = app.trace().unwrap();
        let mut checked = 0;
        for m in t.matrices.all() {
            for caption in p.harness.query_all_by_label(&m.formula) {
                let r = caption.rect();
                assert!(
                    r.right() <= right && r.left() >= 0.0,
                    "{name}: the block of {} is cut: {r:?}, area ends at {right}",
                    m.symbol
                );
                checked += 1;
            }
        }
        assert!(
            checked >= 16,
            "{name}: only {checked} matrix captions found"
        );
        let notes: Vec<egui::Rect> = p
            .harness
            .query_all_by_label_contains("Seed note ·")
            .map(|n| n.rect())
            .collect();
        assert!(!notes.is_empty(), "{name}");
        for r in notes {
            assert!(
                r.right() <= p.size.x + 0.5,
                "{name}: a note title runs off: {r:?}"
            );
        }
    }
}

/// The tabs whose every label is checked, by their link.
const TABS: [(&str, &str); 4] = [
    ("pipeline", ""),
    ("Euler angles", "tab=euler"),
    ("Quaternions", "tab=quaternions"),
    ("Exercises", "ex=world_matrix&seed=3&key=1"),
];

#[test]
fn no_label_is_narrower_than_one_word() {
    for (tab, fragment) in TABS {
        for (size, w, h, ppp) in SIZES {
            let name = format!("{tab}, {size}");
            no_label_is_narrower_than_one_word_on(&open(w, h, ppp, fragment), &name);
        }
    }
}

fn no_label_is_narrower_than_one_word_on(p: &Page, name: &str) {
    {
        let ctx = p.harness.ctx.clone();
        let font = egui::FontId::proportional(12.5);
        let mut narrow = Vec::new();
        for node in p.harness.query_all(By::new().role(Role::Label)) {
            let Some(text) = node.value() else { continue };
            let r = node.rect();
            if r.width() <= 0.0 || r.right() < 0.0 || r.left() > p.size.x {
                continue; // scrolled out of view
            }
            let longest = text
                .split_whitespace()
                .max_by_key(|s| s.chars().count())
                .unwrap_or("");
            let word = ctx.fonts_mut(|f| {
                f.layout_no_wrap(longest.to_string(), font.clone(), egui::Color32::WHITE)
                    .size()
                    .x
            });
            // Letter-by-letter wrapping leaves a label far narrower than its longest word, or
            // (for a monospace label, wider than the font measured here) a narrow tower of
            // lines.
            let tower = text.chars().count() > 12 && r.height() > 4.0 * 17.0 && r.width() < 100.0;
            if r.width() < 0.7 * word.min(p.size.x * 0.9) || tower {
                narrow.push(format!(
                    "“{text}” is {:.0} wide, its word “{longest}” {word:.0}",
                    r.width()
                ));
            }
        }
        assert!(narrow.is_empty(), "{name}:\n{}", narrow.join("\n"));
    }
}

/// Whether `r` lies in an area that scrolls sideways (a wide table): it is not cut, it scrolls.
fn scrolls_sideways(input: &PageInput, r: egui::Rect) -> bool {
    input.zones.iter().any(|z| {
        z.room_before.x + z.room_after.x > 0.5
            && z.room_before.x.is_finite()
            && z.rect.contains(r.left_top() + egui::vec2(0.5, 0.5))
    })
}

#[test]
fn nothing_is_cut_at_the_right_edge_of_the_euler_and_quaternion_tabs() {
    let roles = [
        Role::Label,
        Role::Button,
        Role::Image,
        Role::SpinButton,
        Role::CheckBox,
        Role::RadioButton,
        Role::Slider,
    ];
    for (tab, fragment) in &TABS[1..] {
        for (size, w, h, ppp) in SIZES {
            let p = open(w, h, ppp, fragment);
            let input = p.input.borrow();
            let mut cut = Vec::new();
            let mut views = 0;
            for role in roles {
                for node in p.harness.query_all(By::new().role(role)) {
                    let r = node.rect();
                    if r.width() <= 0.0 || scrolls_sideways(&input, r) {
                        continue;
                    }
                    if role == Role::Image {
                        views += 1;
                    }
                    if r.right() > p.size.x + 0.5 || r.left() < -0.5 {
                        let ak = node.accesskit_node();
                        cut.push(format!(
                            "{role:?} “{}” at {r:?}",
                            ak.label().or_else(|| ak.value()).unwrap_or_default()
                        ));
                    }
                }
            }
            // The Exercises tab has no 3D view; its cells and key are checked for cuts too.
            assert!(
                views >= 2 || *tab == "Exercises",
                "{tab}, {size}: only {views} 3D views found"
            );
            assert!(
                cut.is_empty(),
                "{tab}, {size}, cut at {}:\n{}",
                p.size.x,
                cut.join("\n")
            );
        }
    }
}

#[test]
fn a_phone_gets_one_column_with_the_views_reachable() {
    let p = open(390.0, 844.0, 1.0, "");
    let inputs = label_rect(&p.harness, "Inputs").unwrap();
    let plot = label_rect(&p.harness, "Observer: world, camera and view volume").unwrap();
    let tables = label_rect(&p.harness, "Step I · World matrix").unwrap();
    assert!(
        inputs.top() < plot.top() && plot.top() < tables.top(),
        "inputs, views, tables"
    );
    assert!((inputs.left() - plot.left()).abs() < 40.0, "one column");
}

#[test]
fn the_text_size_control_and_the_scale_parameter_zoom_the_page() {
    let mut p = open(1280.0, 800.0, 1.0, "scale=1.5");
    assert!((p.harness.ctx.zoom_factor() - 1.5).abs() < 1e-4);
    p.harness.get_by_label("A+").click();
    p.harness.run();
    let app = p.harness.state();
    assert!((app.state.display.scale - 1.6).abs() < 1e-4);
    assert!(
        app.state_fragment().contains("scale=1.6"),
        "{}",
        app.state_fragment()
    );
    assert!((p.harness.ctx.zoom_factor() - 1.6).abs() < 1e-4);
}

#[test]
fn the_theme_follows_the_link_and_the_toggle() {
    let mut p = open(1280.0, 800.0, 1.0, "theme=light");
    assert_eq!(p.harness.ctx.theme(), egui::Theme::Light);
    assert_eq!(
        p.harness.ctx.global_style().visuals.panel_fill,
        wvp_app::theme::LIGHT.panel
    );
    p.harness.get_by_label("Theme: light").click();
    p.harness.run();
    p.harness.get_by_label("Dark").click();
    p.harness.run();
    assert_eq!(p.harness.ctx.theme(), egui::Theme::Dark);
    assert_eq!(
        p.harness.ctx.global_style().visuals.panel_fill,
        wvp_app::theme::DARK.panel
    );
    assert!(p.harness.state().state_fragment().contains("theme=dark"));
}

#[test]
#[ignore = "for looking at"]
fn tall_page_picture() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    for (name, fragment) in [
        ("world", ""),
        ("view", "views.stop=2"),
        ("clip", "views.stop=3"),
        ("ndc", "views.stop=4&theme=light"),
        ("between", "views.stop=3.5"),
    ] {
        let mut p = open_with(1280.0, 2600.0, 1.0, fragment, true);
        p.harness
            .render()
            .unwrap()
            .save(dir.join(format!("tall-1280-{name}.png")))
            .unwrap();
    }
}
