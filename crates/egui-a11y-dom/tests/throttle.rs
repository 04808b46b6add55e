//! The plugin builds egui's AccessKit tree only on some frames (see the `plugin` module): a
//! real egui context with the plugin on, driven by a fake clock (`RawInput::time`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp)]

use std::sync::{Arc, Mutex};
use std::time::Duration;

use accesskit::Action;
use egui_a11y_dom::mirror::{Mirror, Op};
use egui_a11y_dom::plugin::TREE_INTERVAL;

/// Records, per tree update, the frame it came in and the operations.
#[derive(Clone, Default)]
struct Recorder {
    frame: Arc<Mutex<usize>>,
    updates: Arc<Mutex<Vec<Update>>>,
}

/// The frame (its number) of a tree update and the operations it gave.
type Update = (usize, Vec<Op>);

impl egui_a11y_dom::Sink for Recorder {
    fn apply(&mut self, ops: Vec<Op>, _mirror: &Mirror, _focus_first: bool) {
        let frame = *self.frame.lock().unwrap();
        self.updates.lock().unwrap().push((frame, ops));
    }
}

struct App {
    ctx: egui::Context,
    rec: Recorder,
    switch: egui_a11y_dom::Switch,
    /// The delays of the repaints egui was asked for, since the last `take_repaints`.
    repaints: Arc<Mutex<Vec<Duration>>>,
    frames: usize,
    value: f64,
    clicks: u32,
}

impl App {
    fn new() -> Self {
        let ctx = egui::Context::default();
        let repaints = Arc::new(Mutex::new(Vec::new()));
        let r = Arc::clone(&repaints);
        ctx.set_request_repaint_callback(move |info| r.lock().unwrap().push(info.delay));
        let rec = Recorder::default();
        let (plugin, switch) = egui_a11y_dom::plugin(&ctx, "ak", Box::new(rec.clone()));
        ctx.add_plugin(plugin);
        Self {
            ctx,
            rec,
            switch,
            repaints,
            frames: 0,
            value: 0.0,
            clicks: 0,
        }
    }

    /// One frame at `time` seconds, with `events`.
    fn frame(&mut self, time: f64, events: Vec<egui::Event>) {
        *self.rec.frame.lock().unwrap() = self.frames;
        let input = egui::RawInput {
            time: Some(time),
            events,
            ..Default::default()
        };
        let (value, clicks) = (&mut self.value, &mut self.clicks);
        let mut out = self.ctx.run_ui(input, |ui| {
            ui.add(egui::DragValue::new(value).range(0.0..=1000.0));
            if ui.button("Press me").clicked() {
                *clicks += 1;
            }
            for i in 0..20 {
                ui.label(format!("row {i}"));
            }
        });
        out.textures_delta.clear();
        self.frames += 1;
    }

    /// The frames (numbers) that brought a tree update.
    fn update_frames(&self) -> Vec<usize> {
        self.rec
            .updates
            .lock()
            .unwrap()
            .iter()
            .map(|u| u.0)
            .collect()
    }

    fn take_repaints(&self) -> Vec<Duration> {
        std::mem::take(&mut *self.repaints.lock().unwrap())
    }

    /// The id and `aria-valuenow` of the number field in everything mirrored so far (the
    /// last value set wins).
    fn mirrored_value(&self) -> (u64, String) {
        let mut found = None;
        for (_, ops) in self.rec.updates.lock().unwrap().iter() {
            for op in ops {
                match op {
                    Op::Create { id, element, .. }
                        if element.attr("role") == Some("spinbutton") =>
                    {
                        found = Some((*id, element.attr("aria-valuenow").unwrap().to_owned()));
                    }
                    Op::SetAttr { id, name, value }
                        if *name == "aria-valuenow"
                            && found.as_ref().is_some_and(|f| f.0 == *id) =>
                    {
                        found = Some((*id, value.clone()));
                    }
                    _ => {}
                }
            }
        }
        found.expect("no spinbutton mirrored")
    }

    fn button_id(&self) -> u64 {
        self.rec
            .updates
            .lock()
            .unwrap()
            .iter()
            .flat_map(|u| &u.1)
            .find_map(|op| match op {
                Op::Create { id, element, .. } if element.text.as_deref() == Some("Press me") => {
                    Some(*id)
                }
                _ => None,
            })
            .expect("no button mirrored")
    }
}

#[test]
fn a_burst_of_frames_builds_few_trees_and_the_trailing_frame_mirrors_the_last_state() {
    let mut app = App::new();
    // Off: no tree at all.
    for i in 0..3 {
        app.frame(f64::from(i) * 0.016, vec![]);
    }
    assert!(app.update_frames().is_empty());

    app.switch.turn_on(false);
    app.take_repaints();
    // 20 frames 16 ms apart, the value changing in each (as a scene being dragged).
    let start = 1.0;
    for i in 0..20 {
        app.value = f64::from(i) + 1.0;
        app.frame(start + f64::from(i) * 0.016, vec![]);
    }
    let updates = app.update_frames();
    let most = (20.0 * 0.016 / TREE_INTERVAL).ceil() as usize + 1;
    assert!(
        updates.len() <= most && updates.len() >= 2,
        "{} updates in 20 frames (at most {most}): {updates:?}",
        updates.len()
    );
    // The first frame after turning on has a tree, and trees are an interval apart.
    assert_eq!(updates[0], 3);
    for w in updates.windows(2) {
        let dt = (w[1] - w[0]) as f64 * 0.016;
        assert!(dt >= TREE_INTERVAL - 0.002, "{updates:?}");
    }
    // The last frame had no tree: the layer is behind (it shows an older value) ...
    assert_ne!(*updates.last().unwrap(), 22, "{updates:?}");
    let (_, before) = app.mirrored_value();
    assert_ne!(before, "20");
    // ... so egui was asked for a repaint once the interval is over, no later.
    let repaints = app.take_repaints();
    let last_tree_at = start + (*updates.last().unwrap() - 3) as f64 * 0.016;
    let due = last_tree_at + TREE_INTERVAL - (start + 19.0 * 0.016);
    assert!(
        repaints
            .iter()
            .any(|d| (d.as_secs_f64() - due).abs() < 1e-6),
        "asked for {repaints:?}, due in {due} s"
    );

    // The trailing frame, when the repaint comes: it has the tree with the last state.
    app.frame(start + 19.0 * 0.016 + due, vec![]);
    assert_eq!(*app.update_frames().last().unwrap(), 23);
    assert_eq!(app.mirrored_value().1, "20");
    // After it, the plugin asks for nothing more: an idle app stays idle.
    assert!(app.take_repaints().is_empty());
}

#[test]
fn a_frame_with_an_action_or_a_focus_change_builds_the_tree_at_once() {
    let mut app = App::new();
    app.switch.turn_on(false);
    app.frame(0.0, vec![]);
    app.frame(0.016, vec![]);
    assert_eq!(app.update_frames(), vec![0]);
    let (field, _) = app.mirrored_value();
    let button = app.button_id();

    // A click from the layer, well within the interval: answered and mirrored in that frame.
    app.switch.action(button, Action::Click, None);
    app.frame(0.032, vec![]);
    assert_eq!(app.clicks, 1);
    assert_eq!(app.update_frames(), vec![0, 2]);

    // A value typed into the mirrored field: the new value is mirrored in the same frame.
    app.switch.action(
        field,
        Action::SetValue,
        Some(accesskit::ActionData::NumericValue(42.0)),
    );
    app.frame(0.048, vec![]);
    assert_eq!(app.value, 42.0);
    assert_eq!(app.update_frames(), vec![0, 2, 3]);
    assert_eq!(app.mirrored_value().1, "42");

    // Focus from the layer: egui's focus moves and the tree says so in that frame.
    app.switch.action(field, Action::Focus, None);
    app.frame(0.064, vec![]);
    assert_eq!(app.update_frames(), vec![0, 2, 3, 4]);
    let focus = |app: &App| {
        app.rec
            .updates
            .lock()
            .unwrap()
            .iter()
            .flat_map(|u| &u.1)
            .filter_map(|op| match op {
                Op::Focus { id } => Some(*id),
                _ => None,
            })
            .next_back()
    };
    assert_eq!(focus(&app), Some(Some(field)));

    // Focus moved by egui itself (a widget asks for it) in a frame without a tree: the next
    // frame builds one at once and egui is asked for it now.
    app.frame(0.080, vec![]);
    app.take_repaints();
    let n = app.update_frames().len();
    *app.rec.frame.lock().unwrap() = app.frames;
    let input = egui::RawInput {
        time: Some(0.096),
        ..Default::default()
    };
    let mut out = app.ctx.run_ui(input, |ui| {
        // A widget of its own id (not the field's) takes the focus.
        ui.push_id("other", |ui| {
            let other = ui.button("Other");
            if !other.has_focus() {
                other.request_focus();
            }
        });
    });
    out.textures_delta.clear();
    app.frames += 1;
    assert_eq!(app.update_frames().len(), n, "no tree in that frame");
    assert!(
        app.take_repaints().contains(&Duration::ZERO),
        "no repaint asked for"
    );
    app.frame(0.112, vec![]);
    assert_eq!(
        app.update_frames().len(),
        n + 1,
        "the next frame has the tree"
    );

    // A Tab on the canvas moves egui's focus: that frame has the tree.
    let n = app.update_frames().len();
    app.frame(
        0.128,
        vec![egui::Event::Key {
            key: egui::Key::Tab,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        }],
    );
    assert_eq!(app.update_frames().len(), n + 1);
}

#[test]
fn off_the_plugin_asks_for_no_frames_and_builds_no_tree() {
    let mut app = App::new();
    app.switch.turn_on(false);
    app.frame(0.0, vec![]);
    app.switch.turn_off();
    let n = app.update_frames().len();
    // Turning off asks for a frame (egui makes it two); after those, nothing more.
    for i in 1..3 {
        app.frame(f64::from(i) * 0.2, vec![]);
    }
    app.take_repaints();
    for i in 3..10 {
        app.frame(f64::from(i) * 0.2, vec![]);
    }
    assert_eq!(app.update_frames().len(), n);
    let repaints = app.take_repaints();
    assert!(repaints.is_empty(), "{repaints:?}");
}
