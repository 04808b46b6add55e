//! The Exercises tab through egui_kittest: cells typed (Tab moves on) and pasted, with commas and
//! points; the marks in words; the hint after two tries; the variant's scene in the explorer; the
//! link; the page's `submit` and its report.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::cell::RefCell;
use std::rc::Rc;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks, StartOptions, Tab};
use wvp_core::exercise::{self, Answer, Part, Shape, Topic, Value};

/// A window tall enough that a question and its marks need no scrolling.
fn open(
    fragment: &str,
    checked: Option<Rc<RefCell<Vec<String>>>>,
) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        ..StartOptions::default()
    };
    // Rendered (for the pictures) only where a test saves one.
    let builder = Harness::builder().with_size(egui::Vec2::new(1280.0, 2400.0));
    let builder = if checked.is_some() {
        builder.wgpu()
    } else {
        builder
    };
    builder.build_eframe(move |cc| {
        let hooks = Hooks {
            exercise_checked: checked.map(|c| {
                Box::new(move |json: &str| c.borrow_mut().push(json.into()))
                    as wvp_app::TextCallback
            }),
            ..Hooks::default()
        };
        ExplorerApp::new(cc, hooks, &start)
    })
}

/// The first part of the exercise shown that is a matrix, and its key, row by row.
fn matrix_part(h: &mut Harness<'_, ExplorerApp>) -> (Part, usize, Vec<f64>) {
    let q = h
        .state_mut()
        .exercise_question()
        .expect("an exercise")
        .clone();
    let part = q
        .parts
        .iter()
        .find(|p| matches!(p.shape, Shape::Matrix { .. }))
        .expect("a matrix part")
        .clone();
    let Shape::Matrix { cols, .. } = part.shape else {
        unreachable!()
    };
    let key = exercise::key(q.topic, q.seed);
    let Some(Value::Numbers(v)) = key.values.get(part.id) else {
        panic!("the key of {} is numbers", part.id)
    };
    (part, cols, v.clone())
}

/// `v` as the student types it, to the part's decimals; with `comma`, a decimal comma.
fn typed(v: f64, decimals: usize, comma: bool) -> String {
    let t = format!("{v:.decimals$}");
    if comma { t.replace('.', ",") } else { t }
}

fn cell_label(part: &Part, cols: usize, k: usize) -> String {
    format!("{} row {}, column {}", part.id, k / cols + 1, k % cols + 1)
}

fn cell_text(h: &Harness<'_, ExplorerApp>, label: &str) -> String {
    h.get_by_label(label).value().unwrap_or_default()
}

fn check(h: &mut Harness<'_, ExplorerApp>) {
    h.get_by_label("Check").click();
    h.run();
}

fn has(h: &Harness<'_, ExplorerApp>, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

#[test]
fn the_link_opens_its_variant() {
    let mut h = open("ex=world_matrix&seed=3", None);
    h.run();
    assert_eq!(h.state().state.tab, Tab::Exercises);
    let q = h.state_mut().exercise_question().unwrap().clone();
    assert_eq!((q.topic, q.seed), (Topic::WorldMatrix, 3));
    assert_eq!(q, exercise::generate(Topic::WorldMatrix, 3));
    assert!(has(&h, &q.statement), "the statement is shown");
    assert!(has(&h, "Variant 3"));
    assert!(
        has(&h, "the key is in the page"),
        "it says the check is for practice"
    );
    assert!(
        h.query_all_by_label("Key").next().is_none(),
        "no key without key=1"
    );
    assert_eq!(h.state().state_fragment(), "ex=world_matrix&seed=3");
    // "New variant" changes the seed, and the link with it.
    h.get_by_label("New variant").click();
    h.run();
    let seed = h.state().state.exercises.seed;
    assert_ne!(seed, 3);
    assert_eq!(
        h.state().state_fragment(),
        format!("ex=world_matrix&seed={seed}")
    );
    assert_eq!(h.state_mut().exercise_question().unwrap().seed, seed);
}

#[test]
fn the_teachers_link_shows_the_key_beside_the_question() {
    let mut h = open("ex=world_matrix&seed=3&key=1", None);
    h.run();
    let (part, _, key) = matrix_part(&mut h);
    assert!(h.query_all_by_label("Key").next().is_some());
    let first = wvp_app::format::num(key[0], part.decimals);
    assert!(
        h.query_all_by_label(&first).next().is_some(),
        "the key's first cell {first} is shown"
    );
}

#[test]
fn a_matrix_typed_cell_by_cell_with_commas_and_points_and_tab_is_right() {
    let mut h = open("ex=world_matrix&seed=3", None);
    h.run();
    let (part, cols, key) = matrix_part(&mut h);
    h.get_by_label(&cell_label(&part, cols, 0)).click();
    h.run();
    for (k, v) in key.iter().enumerate() {
        // Tab moves from each cell to the next in reading order.
        assert!(
            h.get_by_label(&cell_label(&part, cols, k)).is_focused(),
            "cell {k} has the focus"
        );
        h.get_by_label(&cell_label(&part, cols, k))
            .type_text(&typed(*v, part.decimals, k % 2 == 1));
        h.run();
        h.key_press(egui::Key::Tab);
        h.run();
    }
    assert_eq!(
        cell_text(&h, &cell_label(&part, cols, 1)),
        typed(key[1], part.decimals, true),
        "a decimal comma stays as typed"
    );
    check(&mut h);
    assert!(
        has(&h, &format!("{} is right", part.id)),
        "the part is marked right"
    );
}

#[test]
fn a_matrix_pasted_into_one_cell_fills_them_all() {
    let mut h = open("ex=world_matrix&seed=3", None);
    h.run();
    let (part, cols, key) = matrix_part(&mut h);
    let rows = key.len() / cols;
    // From a spreadsheet with decimal commas, pasted into the last cell.
    let sheet: String = (0..rows)
        .map(|r| {
            (0..cols)
                .map(|c| typed(key[r * cols + c], part.decimals, true))
                .collect::<Vec<_>>()
                .join("\t")
        })
        .collect::<Vec<_>>()
        .join("\n");
    let last = cell_label(&part, cols, key.len() - 1);
    h.get_by_label(&last).click();
    h.run();
    h.event(egui::Event::Paste(sheet));
    h.run();
    for (k, v) in key.iter().enumerate() {
        let shown = cell_text(&h, &cell_label(&part, cols, k));
        let read: f64 = shown.parse().unwrap();
        assert!(
            (read - v).abs() <= 0.51 * 10f64.powi(-(part.decimals as i32)),
            "cell {k}: {shown} for {v}"
        );
    }
    assert!(has(&h, "row by row"));
    check(&mut h);
    assert!(has(&h, &format!("{} is right", part.id)));

    // GLM code with points, column by column, into the first cell: the same matrix.
    let glm: Vec<String> = (0..cols)
        .flat_map(|c| (0..rows).map(move |r| (r, c)))
        .map(|(r, c)| format!("{}f", typed(key[r * cols + c], part.decimals, false)))
        .collect();
    let code = format!("glm::mat{rows} M = glm::mat{rows}({});", glm.join(", "));
    h.get_by_label(&cell_label(&part, cols, 0)).click();
    h.run();
    h.event(egui::Event::Paste(code));
    h.run();
    assert!(has(&h, "GLM's constructor takes columns"));
    let top_right: f64 = cell_text(&h, &cell_label(&part, cols, cols - 1))
        .parse()
        .unwrap();
    assert!((top_right - key[cols - 1]).abs() < 0.01, "{top_right}");
    check(&mut h);
    assert!(has(&h, &format!("{} is right", part.id)));

    // Too few numbers: nothing changes, and the reason is given.
    h.get_by_label(&cell_label(&part, cols, 0)).click();
    h.run();
    h.event(egui::Event::Paste("1\t2\n3\t4".into()));
    h.run();
    assert!(has(&h, "The paste was not used: it holds 4 numbers"));
    let still: f64 = cell_text(&h, &cell_label(&part, cols, cols - 1))
        .parse()
        .unwrap();
    assert!(
        (still - top_right).abs() < 1e-12,
        "the cells kept their numbers"
    );
}

/// Enters the key with row 2, column 3 off by one and checks.
fn enter_one_wrong(h: &mut Harness<'_, ExplorerApp>, part: &Part, cols: usize, key: &[f64]) {
    for (k, v) in key.iter().enumerate() {
        let v = if k == cols + 2 { v + 1.0 } else { *v };
        let label = cell_label(part, cols, k);
        h.get_by_label(&label).click();
        h.run();
        h.get_by_label(&label)
            .type_text(&typed(v, part.decimals, false));
        h.run();
    }
    check(h);
}

#[test]
fn check_marks_the_wrong_cell_in_words_and_the_hint_follows_two_tries() {
    let checked = Rc::new(RefCell::new(Vec::new()));
    let mut h = open("ex=world_matrix&seed=3", Some(Rc::clone(&checked)));
    h.run();
    let (part, cols, key) = matrix_part(&mut h);
    enter_one_wrong(&mut h, &part, cols, &key);
    assert!(
        has(&h, "Row 2, column 3 is wrong"),
        "the wrong cell in words"
    );
    assert!(!has(&h, "Hint: "), "no hint after one try");
    assert_eq!(checked.borrow().len(), 1, "the page heard of the check");
    let report: serde_json::Value = serde_json::from_str(&checked.borrow()[0]).unwrap();
    let marked = report["parts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["id"] == part.id)
        .unwrap()
        .clone();
    assert_eq!(marked["right"], false);
    assert_eq!(marked["cells"][cols + 2], false);
    assert_eq!(marked["cells"][0], true);
    save(&mut h, "exercise-one-wrong-1280");

    check(&mut h);
    assert!(
        has(&h, &format!("Hint: {}", part.hint)),
        "the hint after the second wrong try"
    );
    assert_eq!(checked.borrow().len(), 2);
    h.get_by_label("Show solution").click();
    h.run();
    let solution = exercise::key(Topic::WorldMatrix, 3).solution;
    assert!(!solution.is_empty());
    for step in &solution {
        assert!(has(&h, &step.title), "the step {} is shown", step.title);
    }
    save(&mut h, "exercise-hint-and-solution-1280");
}

#[test]
fn enter_in_a_cell_checks_and_names_the_cells_left_empty() {
    let mut h = open("ex=world_matrix&seed=3", None);
    h.run();
    let (part, cols, key) = matrix_part(&mut h);
    let first = cell_label(&part, cols, 0);
    h.get_by_label(&first).click();
    h.run();
    h.get_by_label(&first)
        .type_text(&typed(key[0], part.decimals, true));
    h.key_press(egui::Key::Enter);
    h.run();
    assert!(has(&h, "Score 0 of"), "Enter made the check");
    assert!(
        has(
            &h,
            &format!("Not checked: {} cells are empty", key.len() - 1)
        ),
        "many empty cells are counted"
    );
    // A few empty cells are named, and text that is no number is quoted.
    for (k, v) in key.iter().enumerate().skip(2) {
        let text = if k == 2 {
            "abc".to_owned()
        } else {
            typed(*v, part.decimals, false)
        };
        let label = cell_label(&part, cols, k);
        h.get_by_label(&label).click();
        h.run();
        h.get_by_label(&label).type_text(&text);
        h.run();
    }
    check(&mut h);
    assert!(
        has(
            &h,
            "Not checked: row 1, column 2 is empty; row 1, column 3 is not read: “abc” is not a \
             number"
        ),
        "the cells are named"
    );
}

#[test]
fn a_transposed_matrix_is_named_and_explained() {
    let mut h = open("ex=world_matrix&seed=3", None);
    h.run();
    let (part, cols, key) = matrix_part(&mut h);
    let rows = key.len() / cols;
    let transposed: Vec<f64> = (0..key.len())
        .map(|i| key[(i % cols) * rows + i / cols])
        .collect();
    let answer = Answer::from([(part.id.to_string(), Value::Numbers(transposed))]);
    let report = h.state_mut().exercise_submit(&answer).unwrap();
    let marked = report.parts.iter().find(|p| p.id == part.id).unwrap();
    assert_eq!(
        marked.mistakes,
        [exercise::Mistake::Transposed],
        "{marked:?}"
    );
    h.run();
    assert!(
        has(&h, exercise::Mistake::Transposed.sentence()),
        "the mistake's sentence is shown"
    );
}

#[test]
fn open_this_variant_puts_its_scene_in_the_pipeline_tab() {
    let topic = Topic::ALL
        .into_iter()
        .find(|t| exercise::generate(*t, 5).scene.is_some())
        .expect("a pipeline topic has a scene");
    let mut h = open(&format!("ex={}&seed=5", topic.id()), None);
    h.run();
    let scene = exercise::generate(topic, 5).scene.unwrap();
    h.get_by_label("Open this variant in the explorer").click();
    h.run();
    assert_eq!(h.state().state.tab, Tab::Pipeline);
    assert_eq!(h.state().state.scene, scene);
    assert!(h.state().trace().is_ok(), "the variant's scene traces");
    assert!(has(&h, "variant 5"), "the notice says which");
    // The exercise stays in the link, to come back to.
    assert!(
        h.state()
            .state_fragment()
            .starts_with(&format!("ex={}&seed=5&tab=pipeline", topic.id())),
        "{}",
        h.state().state_fragment()
    );
}

#[test]
fn submit_marks_as_the_check_button_does_and_shows_the_answer() {
    let checked = Rc::new(RefCell::new(Vec::new()));
    let mut h = open("", Some(Rc::clone(&checked)));
    h.run();
    assert!(h.state_mut().exercise_question().is_none(), "no topic yet");
    assert!(h.state_mut().exercise_start("bogus", 1).is_err());
    h.state_mut().exercise_start("world_matrix", 3).unwrap();
    h.run();
    assert_eq!(h.state().state.tab, Tab::Exercises);
    let (part, cols, mut key) = matrix_part(&mut h);
    key[cols + 2] += 1.0;
    let mut answer = Answer::new();
    answer.insert(part.id.into(), Value::Numbers(key.clone()));
    let report = h.state_mut().exercise_submit(&answer).unwrap();
    assert_eq!(report, exercise::check(Topic::WorldMatrix, 3, &answer));
    h.run();
    assert_eq!(checked.borrow().len(), 1);
    assert!(has(&h, "Row 2, column 3 is wrong"));
    let shown: f64 = cell_text(&h, &cell_label(&part, cols, cols + 2))
        .parse()
        .unwrap();
    assert!(
        (shown - key[cols + 2]).abs() < 1e-12,
        "the cells show the answer"
    );
}

#[test]
fn every_topic_shows_its_parts_and_its_key_is_right_through_the_page() {
    for topic in Topic::ALL {
        let mut h = open(&format!("ex={}&seed=1", topic.id()), None);
        h.run();
        let q = h.state_mut().exercise_question().unwrap().clone();
        assert!(has(&h, &q.statement), "{topic:?}");
        let key = exercise::key(topic, 1);
        let report = h.state_mut().exercise_submit(&key.answer()).unwrap();
        assert!(
            (report.score - report.max).abs() < 1e-9,
            "{topic:?}: {report:?}"
        );
        h.run();
        for p in &q.parts {
            assert!(
                h.query_all_by_label(&format!("{} is right", p.id))
                    .next()
                    .is_some(),
                "{topic:?}: {} is marked right",
                p.id
            );
        }
    }
}

#[test]
fn the_tab_fits_a_laptop_and_a_phone_with_the_key_and_the_marks() {
    for (w, hgt, theme) in [
        (1280.0, 800.0, "light"),
        (1280.0, 800.0, "dark"),
        (390.0, 844.0, "dark"),
    ] {
        let mut h = Harness::builder()
            .with_size(egui::Vec2::new(w, hgt))
            .wgpu()
            .build_eframe(move |cc| {
                let start = StartOptions {
                    query: String::new(),
                    fragment: format!("ex=world_matrix&seed=3&key=1&theme={theme}"),
                    ..StartOptions::default()
                };
                ExplorerApp::new(cc, Hooks::default(), &start)
            });
        h.run();
        let (part, cols, mut key) = matrix_part(&mut h);
        key[cols + 2] += 1.0;
        let answer = Answer::from([(part.id.to_string(), Value::Numbers(key))]);
        h.state_mut().exercise_submit(&answer).unwrap();
        h.run();
        let last = h.get_by_label(&cell_label(&part, cols, cols - 1)).rect();
        assert!(
            last.right() <= w,
            "{w}: the matrix fits the width: {last:?}"
        );
        let first = h.get_by_label(&cell_label(&part, cols, 0)).rect();
        assert!(
            first.width() >= 60.0,
            "{w}: a cell has room for −0.87: {first:?}"
        );
        assert!(has(&h, "Row 2, column 3 is wrong"));
        save(&mut h, &format!("exercise-{theme}-{w}x{hgt}"));
    }
}

fn save(h: &mut Harness<'_, ExplorerApp>, name: &str) {
    // Kept for looking at, not compared.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    if let Ok(img) = h.render() {
        img.save(dir.join(format!("{name}.png"))).unwrap();
    }
}
