//! The semantics the app adds to egui's AccessKit tree ([`wvp_app::a11y`]): the tab list,
//! headings with levels, matrices and the stage table as tables, the 3D views as described
//! images, live regions and the announcement after an edit. kittest's harness has AccessKit on.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui::accesskit::{Live, Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use wvp_app::{ExplorerApp, Hooks, StartOptions};

fn open(fragment: &str) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(egui::Vec2::new(1500.0, 1300.0))
        .wgpu()
        .build_eframe(move |cc| ExplorerApp::new(cc, Hooks::default(), &start));
    h.run();
    h
}

/// The name of a node as a screen reader gives it.
fn name(n: &egui_kittest::Node<'_>) -> String {
    n.accesskit_node().label().unwrap_or_default()
}

#[test]
fn the_tab_bar_is_a_tab_list_of_five_with_the_selected_one() {
    let mut h = open("");
    let list = h.get_by_role(Role::TabList);
    let tabs: Vec<(String, bool)> = list
        .children()
        .map(|t| {
            assert_eq!(t.accesskit_node().role(), Role::Tab);
            (name(&t), t.accesskit_node().is_selected() == Some(true))
        })
        .collect();
    assert_eq!(
        tabs,
        [
            ("Starship pipeline".to_string(), true),
            ("Quaternions".into(), false),
            ("Euler angles".into(), false),
            ("Exercises".into(), false),
            ("Seed notes".into(), false),
        ]
    );
    h.get_by_role_and_label(Role::Tab, "Euler angles").click();
    h.run();
    let selected: Vec<String> = h
        .query_all_by_role(Role::Tab)
        .filter(|t| t.accesskit_node().is_selected() == Some(true))
        .map(|t| name(&t))
        .collect();
    assert_eq!(selected, ["Euler angles"]);
    // The selected tab controls the tab panel.
    let panel = h.get_by_role(Role::TabPanel).accesskit_node().id();
    let tab = h.get_by_role_and_label(Role::Tab, "Euler angles");
    let controls: Vec<_> = tab.accesskit_node().controls().map(|n| n.id()).collect();
    assert_eq!(controls, [panel]);
}

#[test]
fn the_starship_tab_has_its_title_and_steps_as_headings_with_levels() {
    let h = open("");
    let headings: Vec<(usize, String)> = h
        .query_all_by_role(Role::Heading)
        .map(|n| (n.accesskit_node().level().unwrap_or(0), name(&n)))
        .collect();
    for expected in [
        (1, wvp_app::panels::pipeline::TITLE),
        (2, "Step I · World matrix"),
        (2, "Step II · View matrix"),
        (2, "Step III · Projection"),
        (2, "Steps I-II-III · World-View-Projection"),
        (2, "Every vertex through every stage"),
        (2, "Observer: world, camera and view volume"),
        (2, "Camera image: the GPU's drawing and the tables' pixels"),
    ] {
        assert!(
            headings.contains(&(expected.0, expected.1.to_string())),
            "{expected:?} among {headings:#?}"
        );
    }
    assert_eq!(headings.iter().filter(|(l, _)| *l == 1).count(), 1);
}

#[test]
fn the_world_matrix_is_a_table_of_the_displayed_values() {
    let h = open("");
    // Step I shows M_W once in its product row.
    let tables: Vec<_> = h
        .query_all_by_role(Role::Table)
        .filter(|t| name(t) == "M_W · World matrix")
        .collect();
    assert!(!tables.is_empty(), "M_W is a table");
    let t = &tables[0];
    let data = t.accesskit_node();
    assert_eq!(data.data().row_count(), Some(4));
    assert_eq!(data.data().column_count(), Some(4));
    // Its formula is its description, as printed under it.
    assert_eq!(data.description().as_deref(), Some("T · Ry · Rx · Rz · S"));
    let rows: Vec<Vec<String>> = t
        .children()
        .map(|r| {
            assert_eq!(r.accesskit_node().role(), Role::Row);
            r.children()
                .map(|c| {
                    assert_eq!(c.accesskit_node().role(), Role::Cell);
                    name(&c)
                })
                .collect()
        })
        .collect();
    // The seed's M_W (slide values, 2 decimals, as the page prints them).
    let app = h.state();
    let w = &app.trace().unwrap().matrices.world_from_object;
    let expected: Vec<Vec<String>> = w
        .rows()
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| wvp_app::format::num(*v, app.state.display.digits()))
                .collect()
        })
        .collect();
    assert_eq!(rows, expected);
    assert_eq!(rows[0][3], "3.00", "the translation column: {rows:?}");
    assert_eq!(rows[3], ["0.00", "0.00", "0.00", "1.00"]);
}

#[test]
fn the_matrix_cells_follow_the_decimal_comma() {
    let h = open("decimal=comma");
    let t = h
        .query_all_by_role(Role::Table)
        .find(|t| name(t) == "M_W · World matrix")
        .unwrap();
    let last: Vec<String> = t
        .children()
        .nth(3)
        .unwrap()
        .children()
        .map(|c| name(&c))
        .collect();
    assert_eq!(last, ["0,00", "0,00", "0,00", "1,00"]);
}

#[test]
fn the_stage_table_has_column_and_row_headers() {
    let h = open("");
    let t = h
        .get_by_role_and_label(Role::Table, wvp_app::panels::pipeline::stages::TABLE_NAME)
        .accesskit_node();
    assert_eq!(t.role(), Role::Table);
    let rows: Vec<_> = t.children().collect();
    assert!(rows.iter().all(|r| r.role() == Role::Row));
    let header: Vec<(Role, String)> = rows[0]
        .children()
        .map(|c| (c.role(), c.label().unwrap_or_default()))
        .collect();
    assert_eq!(
        header,
        [
            (Role::ColumnHeader, "Stage".to_string()),
            (Role::ColumnHeader, "Coordinate".into()),
            (Role::ColumnHeader, "A".into()),
            (Role::ColumnHeader, "B".into()),
            (Role::ColumnHeader, "C".into()),
            (Role::ColumnHeader, "D".into()),
        ]
    );
    // The closest pixel's y row: two row headers, then A's to D's pixel y (y down).
    let y_row = rows
        .iter()
        .find(|r| {
            r.children()
                .next()
                .and_then(|c| c.label())
                .is_some_and(|l| l == "Step V · Closest pixel (continued)")
        })
        .expect("the closest pixel has an x and a y row");
    let cells: Vec<(Role, String)> = y_row
        .children()
        .map(|c| (c.role(), c.label().unwrap_or_default()))
        .collect();
    assert_eq!(
        cells,
        [
            (
                Role::RowHeader,
                "Step V · Closest pixel (continued)".to_string()
            ),
            (Role::RowHeader, "y".into()),
            (Role::Cell, "275".into()),
            (Role::Cell, "295".into()),
            (Role::Cell, "268".into()),
            (Role::Cell, "306".into()),
        ]
    );
    assert_eq!(t.data().column_count(), Some(6));
    assert_eq!(t.data().row_count(), Some(rows.len()));
}

#[test]
fn the_observer_is_an_image_described_by_the_core() {
    let h = open("");
    let image = h
        .get_by_label(wvp_app::panels::pipeline::observer::VIEW_NAME)
        .accesskit_node();
    assert_eq!(image.role(), Role::Image);
    // Focusable, as the view is (its keys orbit it).
    assert!(image.data().supports_action(egui::accesskit::Action::Focus));
    assert_eq!(
        image.description().as_deref(),
        Some(
            "Observer, world space: the camera at (0, 3, 0) looks along (0.61, −0.5, −0.61); \
             the ship is inside the view volume"
        )
    );
    let camera = h
        .get_by_label(wvp_app::panels::pipeline::camera_image::VIEW_NAME)
        .accesskit_node();
    assert_eq!(camera.role(), Role::Image);
    assert!(
        camera
            .description()
            .is_some_and(|d| d.contains("A at (343, 275), B at (375, 295)")),
        "{:?}",
        camera.description()
    );
}

#[test]
fn an_edit_is_announced_with_the_new_pixels() {
    let mut h = open("");
    let status = h.get_by_role(Role::Status).accesskit_node();
    assert_eq!(status.live(), Live::Polite);
    assert_eq!(status.label().unwrap_or_default(), "");
    h.get_by_label("Yaw").set_value_accesskit(90.0);
    h.run();
    let t = h.state().trace().unwrap();
    let pixels = wvp_core::views::describe::pixels(&t.vertices(), t.screen.pixel_y);
    assert!(pixels.starts_with("A ("), "{pixels}");
    let said = h
        .get_by_role(Role::Status)
        .accesskit_node()
        .label()
        .unwrap_or_default();
    assert_eq!(said, format!("Yaw 90°: {pixels}"));
    assert_ne!(
        pixels,
        "A (343, 275), B (375, 295), C (430, 268), D (466, 306)"
    );
    assert_eq!(wvp_app::a11y::announcement(&h.ctx), said);
}

#[test]
fn edits_while_dragging_are_announced_at_most_once_a_second() {
    let mut h = open("");
    h.get_by_label("Yaw").set_value_accesskit(100.0);
    h.run();
    let first = wvp_app::a11y::announcement(&h.ctx);
    assert!(first.starts_with("Yaw 100°: "), "{first}");
    // Within the second: the new value waits.
    h.get_by_label("Yaw").set_value_accesskit(110.0);
    h.step();
    assert_eq!(wvp_app::a11y::announcement(&h.ctx), first);
    // After it, the last value is said, with the pixels of that moment.
    for _ in 0..90 {
        h.step();
    }
    let later = wvp_app::a11y::announcement(&h.ctx);
    assert!(later.starts_with("Yaw 110°: A ("), "{later}");
}

#[test]
fn the_gimbal_lock_message_is_a_live_region_at_pitch_90() {
    let mut h = open("tab=euler");
    h.get_by_label("Pitch").set_value_accesskit(90.0);
    h.run();
    let live: Vec<String> = h
        .query_all_by_label_contains("Gimbal lock")
        .filter(|n| n.accesskit_node().live() == Live::Polite)
        .map(|n| n.accesskit_node().value().unwrap_or_default())
        .collect();
    assert!(
        live.iter()
            .any(|t| t
                .starts_with("Gimbal lock: at pitch = 90° the yaw and roll rings are coplanar")),
        "{live:#?}"
    );
    // The edit is announced with the rings' state.
    let said = wvp_app::a11y::announcement(&h.ctx);
    assert!(
        said.starts_with("Pitch 90°: Gimbal rings, R = Ry(yaw) · Rx(pitch) · Rz(roll)")
            && said.contains("gimbal lock: the yaw and roll rings are coplanar"),
        "{said}"
    );
    let image = h
        .get_by_label(wvp_app::panels::euler::gimbal::view_name(
            wvp_core::views::EulerOrder::Course,
        ))
        .accesskit_node();
    assert!(
        image
            .description()
            .is_some_and(|d| d.contains("pitch 90°") && d.contains("gimbal lock")),
        "{:?}",
        image.description()
    );
}

#[test]
fn a_problem_notice_is_an_assertive_live_region() {
    // A link that cannot be read all: the notice says so.
    let h = open("tab=nonsense");
    let notice: Vec<_> = h
        .query_all_by_role(Role::Label)
        .filter(|n| n.accesskit_node().live() == Live::Assertive)
        .map(|n| n.accesskit_node().value().unwrap_or_default())
        .collect();
    assert_eq!(notice.len(), 1, "{notice:?}");
}

#[test]
fn a_ring_drag_is_announced_as_its_angle() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 900.0))
        .wgpu()
        .build_eframe(|cc| {
            let start = StartOptions {
                query: String::new(),
                fragment: "tab=euler".into(),
                languages: Vec::new(),
            };
            ExplorerApp::new(cc, Hooks::default(), &start)
        });
    h.run();
    // The pitch ring is the course gimbal's middle ring.
    let (ring, k) =
        crate::views_tabs::euler::ring_on_screen(&h, wvp_core::views::RingLevel::Middle);
    let path: Vec<egui::Pos2> = (0..=8).map(|i| ring[k + i]).collect();
    h.hover_at(path[0]);
    h.step();
    h.drag_at(path[0]);
    h.step();
    for &p in &path[1..] {
        h.hover_at(p);
        h.step();
    }
    h.drop_at(*path.last().unwrap());
    h.step();
    // Past the second a value waits while dragging.
    for _ in 0..90 {
        h.step();
    }
    let pitch = h.state().state.euler.angles_deg[1];
    assert!((pitch - 75.0).abs() < 0.5, "pitch {pitch}");
    let said = wvp_app::a11y::announcement(&h.ctx);
    let shown = wvp_app::format::short_in(pitch, wvp_core::format::Separator::Point);
    assert!(
        said.starts_with(&format!("Pitch {shown}°: Gimbal rings")),
        "{said}"
    );
}

#[test]
fn a_section_header_says_whether_it_is_open() {
    let h = open("");
    // The header's label (not the text run inside it), found by how its text starts.
    let expanded = |start: &str| {
        let found: Vec<Option<bool>> = h
            .query_all_by(|n| {
                n.role() != Role::TextRun
                    && n.label()
                        .or_else(|| n.value())
                        .is_some_and(|t| t.starts_with(start))
            })
            .map(|n| n.accesskit_node().data().is_expanded())
            .collect();
        assert_eq!(found.len(), 1, "one header {start:?}");
        found[0]
    };
    // The editor's sections start open, the seed notes closed.
    assert_eq!(expanded("Ship (world matrix)"), Some(true));
    assert_eq!(expanded("Seed note · clarification · 960×540"), Some(false));
}

/// The nodes of a tree update by id.
fn nodes_of(
    update: &egui::accesskit::TreeUpdate,
) -> std::collections::HashMap<egui::accesskit::NodeId, &egui::accesskit::Node> {
    update.nodes.iter().map(|(id, n)| (*id, n)).collect()
}

#[test]
fn parts_out_of_sight_are_in_the_tree_with_their_values_and_paint_no_text() {
    // At 1280 × 800 the stage table is far below what is seen. With a screen reader listening
    // (AccessKit on) it is laid out, for its nodes, but not painted, and its cells hold the
    // values of this edit, not those of the last time it was seen.
    let ctx = egui::Context::default();
    let start = StartOptions {
        query: String::new(),
        fragment: "ship.rotation.euler.yaw_deg=90".into(),
        languages: Vec::new(),
    };
    let mut app = ExplorerApp::with_context(&ctx, Hooks::default(), &start);
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0));
    let mut out = None;
    for i in 0..3 {
        ctx.enable_accesskit();
        let input = egui::RawInput {
            screen_rect: Some(screen),
            time: Some(f64::from(i) * 0.2),
            ..Default::default()
        };
        let mut o = ctx.run_ui(input, |ui| app.show(ui));
        // No renderer takes the font atlas here.
        o.textures_delta.clear();
        out = Some(o);
    }
    let out = out.unwrap();
    let update = out.platform_output.accesskit_update.as_ref().unwrap();
    let nodes = nodes_of(update);
    let label = |id: &egui::accesskit::NodeId| nodes[id].label().unwrap_or_default().to_string();
    let (_, table) = nodes
        .iter()
        .find(|(_, n)| {
            n.role() == Role::Table
                && n.label() == Some(wvp_app::panels::pipeline::stages::TABLE_NAME)
        })
        .expect("the stage table is in the tree");
    let y_row = table
        .children()
        .iter()
        .find(|r| {
            nodes[*r]
                .children()
                .first()
                .is_some_and(|c| label(c) == "Step V · Closest pixel (continued)")
        })
        .expect("the closest pixel's y row");
    let cells: Vec<String> = nodes[y_row].children()[2..].iter().map(label).collect();
    // Where the table starts: its header row's first cell.
    let header = &nodes[&table.children()[0]];
    let top = nodes[&header.children()[0]].bounds().unwrap().y0;
    assert!(
        top > f64::from(screen.max.y) + 100.0,
        "the stage table starts at y = {top}: in sight"
    );
    let t = app.trace().unwrap();
    let expected: Vec<String> = t
        .vertices()
        .iter()
        .map(|v| v.pixel_rounded(t.screen.pixel_y).unwrap()[1].to_string())
        .collect();
    assert_eq!(cells, expected);
    assert_ne!(
        cells,
        ["275", "295", "268", "306"],
        "the slide's pixels, not yaw 90's"
    );
    // None of the table's text is painted (the part the table is in starts lower still).
    #[expect(clippy::cast_possible_truncation, reason = "a y in points")]
    let below: Vec<(String, egui::Rect)> = crate::painted::texts(&out.shapes)
        .into_iter()
        .filter(|(_, r)| r.max.y > top as f32)
        .collect();
    assert!(
        below.is_empty(),
        "{} texts painted out of sight: {below:?}",
        below.len()
    );
}
