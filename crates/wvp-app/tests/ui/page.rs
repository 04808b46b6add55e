//! The page around the app: a link opens its state, and the page hears of each change.

use super::*;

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
