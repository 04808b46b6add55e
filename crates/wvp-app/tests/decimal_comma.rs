//! The decimal comma: `decimal=comma` in the link (or a reader's language) writes every number
//! of the page with a comma, inputs take "0,75" and "0.75" alike, the CSV export switches to
//! `;`, and "Copy as GLM code" keeps the point because it is code.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::cell::RefCell;
use std::rc::Rc;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks, PageRequest, StartOptions};
use wvp_core::format::Separator;
use wvp_core::scene::Projection;

fn start(fragment: &str, languages: &[&str]) -> StartOptions {
    StartOptions {
        fragment: fragment.into(),
        languages: languages.iter().map(|l| (*l).to_string()).collect(),
        ..StartOptions::default()
    }
}

fn harness_with(start: StartOptions, hooks: Hooks) -> Harness<'static, ExplorerApp> {
    let mut hooks = Some(hooks);
    // Tall enough for the whole pipeline tab to be in sight: a part out of sight is laid out for
    // the accessibility tree (kittest has it on) but not painted, and the tests read the paint.
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 3200.0))
        .build_eframe(move |cc| ExplorerApp::new(cc, hooks.take().unwrap_or_default(), &start));
    h.run();
    h
}

fn harness(fragment: &str) -> Harness<'static, ExplorerApp> {
    harness_with(start(fragment, &[]), Hooks::default())
}

/// Every text painted in the last frame, in painting order.
fn painted(h: &Harness<'_, ExplorerApp>) -> Vec<String> {
    crate::painted::texts(&h.output().shapes)
        .into_iter()
        .map(|(text, _)| text)
        .collect()
}

fn near(app: &ExplorerApp) -> f64 {
    let Projection::Perspective { near, .. } = app.state.scene.camera.projection else {
        panic!("the starship has a perspective projection")
    };
    near
}

/// Types `text` into the input labelled `label` and leaves it with Enter.
fn type_into(h: &mut Harness<'_, ExplorerApp>, label: &str, text: &str) {
    h.get_by_label(label).focus();
    h.run();
    h.get_by_label(label).type_text(text);
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    h.run();
}

/// What the app put on the clipboard in the last frame.
fn copied(h: &Harness<'_, ExplorerApp>) -> Vec<String> {
    h.output()
        .platform_output
        .commands
        .iter()
        .filter_map(|c| match c {
            egui::OutputCommand::CopyText(t) => Some(t.clone()),
            _ => None,
        })
        .collect()
}

/// Opens the Copy menu beside the first matrix labelled `symbol` and picks `item`.
fn copy(h: &mut Harness<'_, ExplorerApp>, symbol: &str, item: &str) -> String {
    let at = h.query_all_by_label(symbol).next().unwrap().rect();
    h.query_all_by_label("Copy")
        .filter(|c| {
            (c.rect().center().y - at.center().y).abs() < 6.0 && c.rect().left() > at.left()
        })
        .min_by(|a, b| a.rect().left().total_cmp(&b.rect().left()))
        .unwrap()
        .click();
    h.run();
    h.get_by_label(item).click();
    h.step();
    let c = copied(h);
    assert_eq!(c.len(), 1, "{item}");
    c[0].clone()
}

#[test]
fn with_decimal_comma_in_the_link_the_stage_table_writes_commas() {
    let h = harness("decimal=comma");
    assert_eq!(h.state().state.display.decimal, Separator::Comma);
    let texts = painted(&h);
    assert!(texts.iter().any(|t| t == "343,16"), "{texts:?}");
    assert!(!texts.iter().any(|t| t == "343.16"), "{texts:?}");
    // No number of the stage table or the matrices is left with a point.
    assert!(
        !texts
            .iter()
            .any(|t| t.parse::<f64>().is_ok() && t.contains('.')),
        "{texts:?}"
    );
    // The link says so, and reads back.
    assert_eq!(h.state().state_fragment(), "decimal=comma");
}

#[test]
fn with_the_point_the_page_is_as_it_was() {
    let plain = harness("");
    let point = harness("decimal=point");
    let texts = painted(&plain);
    assert!(texts.iter().any(|t| t == "343.16"), "{texts:?}");
    assert_eq!(texts, painted(&point));
    assert_eq!(plain.state().state_fragment(), "");
    assert_eq!(point.state().state_fragment(), "");
}

#[test]
fn a_number_input_takes_a_comma_and_shows_one() {
    let mut h = harness("decimal=comma");
    type_into(&mut h, "Near", "0,75");
    assert!((near(h.state()) - 0.75).abs() < 1e-15);
    assert_eq!(h.get_by_label("Near").value().as_deref(), Some("0,75"));
    // The point still reads.
    type_into(&mut h, "Near", "0.25");
    assert!((near(h.state()) - 0.25).abs() < 1e-15);
    // And with the point chosen, so does the comma (the slides print "0,75").
    let mut h = harness("");
    type_into(&mut h, "Near", "0,75");
    assert!((near(h.state()) - 0.75).abs() < 1e-15);
    assert_eq!(h.get_by_label("Near").value().as_deref(), Some("0.75"));
}

#[test]
fn an_ambiguous_number_is_refused_with_both_readings() {
    let mut h = harness("");
    type_into(&mut h, "Near", "1,250");
    assert!((near(h.state()) - 0.5).abs() < 1e-15, "the value stays");
    assert!(
        h.query_all_by_label_contains("“1,250” could be 1.250 or 1250, so the value stays 0.5")
            .next()
            .is_some()
    );
    let mut h = harness("decimal=comma");
    type_into(&mut h, "Near", "1,250");
    assert!((near(h.state()) - 1.25).abs() < 1e-15);
}

#[test]
fn glm_code_keeps_the_point_and_the_copies_for_spreadsheets_follow_the_comma() {
    let mut h = harness("decimal=comma");
    let code = copy(&mut h, "M_W", "Copy as GLM code");
    assert!(code.contains("glm::mat4 M_W = glm::mat4("), "{code}");
    // C++ numbers: points inside them, ", " only between them.
    let values: Vec<&str> = code
        .lines()
        .filter(|l| l.starts_with("    "))
        .flat_map(|l| l.trim().trim_end_matches(',').split(", "))
        .collect();
    assert_eq!(values.len(), 16, "{code}");
    for v in &values {
        assert!(v.parse::<f64>().is_ok(), "{v} in {code}");
    }
    assert!(values.iter().any(|v| v.contains('.')), "{code}");
    let numbers = copy(&mut h, "M_W", "Copy numbers (for a spreadsheet)");
    assert!(numbers.contains(',') && !numbers.contains('.'), "{numbers}");
    let csv = copy(&mut h, "M_W", "Copy as CSV");
    assert_eq!(csv.lines().count(), 4);
    assert!(csv.lines().all(|l| l.matches(';').count() == 3), "{csv}");
    let back = wvp_core::format::parse_numbers(&csv, Separator::Comma).unwrap();
    let glm: Vec<f64> = values.iter().map(|v| v.parse().unwrap()).collect();
    // GLM's values are column by column: the first column is the first of each row.
    for (r, row) in back.iter().enumerate() {
        assert!((row[0] - glm[r]).abs() < 1e-12, "{row:?} vs {glm:?}");
    }
}

#[test]
fn the_toolbar_switches_the_separator() {
    let mut h = harness("");
    h.get_by_label("Point").click();
    h.run();
    h.get_by_label("Comma: 0,5").click();
    h.run();
    h.run();
    assert_eq!(h.state().state.display.decimal, Separator::Comma);
    assert!(painted(&h).iter().any(|t| t == "343,16"));
    assert_eq!(h.state().state_fragment(), "decimal=comma");
}

#[test]
fn the_readers_language_decides_when_the_link_does_not() {
    let h = harness_with(start("", &["de-DE", "en"]), Hooks::default());
    assert_eq!(h.state().state.display.decimal, Separator::Comma);
    assert!(painted(&h).iter().any(|t| t == "343,16"));
    // The reader's own default is not written into every link.
    assert_eq!(h.state().state_fragment(), "");
    let h = harness_with(start("decimal=point", &["de-DE"]), Hooks::default());
    assert_eq!(h.state().state.display.decimal, Separator::Point);
    assert_eq!(h.state().state_fragment(), "decimal=point");
    let h = harness_with(start("", &["en-US", "de"]), Hooks::default());
    assert_eq!(h.state().state.display.decimal, Separator::Point);
}

/// A file the page was asked to offer: its name and bytes.
type Download = (String, Vec<u8>);

#[test]
fn the_csv_export_uses_semicolons_under_the_comma() {
    let downloads: Rc<RefCell<Vec<Download>>> = Rc::default();
    let into = Rc::clone(&downloads);
    let hooks = Hooks {
        request: Some(Box::new(move |r| {
            if let PageRequest::Download {
                file_name, bytes, ..
            } = r
            {
                into.borrow_mut().push((file_name, bytes));
            }
        })),
        ..Hooks::default()
    };
    let mut h = harness_with(start("decimal=comma", &[]), hooks);
    h.get_by_label("File").click();
    h.run();
    h.get_by_label("Export trace (CSV)").click();
    h.run();
    let downloads = downloads.borrow();
    let (name, bytes) = downloads.last().expect("a download");
    assert_eq!(name, "trace.csv");
    let text = String::from_utf8(bytes.clone()).unwrap();
    assert!(
        text.starts_with("kind;name;stage_or_row;x;y;z;w\n"),
        "{text}"
    );
    assert!(text.contains("vertex;A;local;0,0;0,0;-2,0;1,0\n"), "{text}");
}

#[test]
fn an_exercises_givens_follow_the_comma() {
    let h = harness("ex=world_matrix&seed=3&decimal=comma");
    let texts = painted(&h);
    // The ship's position is given as (2, 0, 0): a list, written with "; " under the comma.
    assert!(texts.iter().any(|t| t == "(2; 0; 0)"), "{texts:?}");
    assert!(!texts.iter().any(|t| t == "(2, 0, 0)"), "{texts:?}");
}
