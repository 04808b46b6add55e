//! How long the layer's work takes per frame for a UI of many widgets (printed; run with
//! `cargo test --release -p egui-a11y-dom --test cost -- --nocapture`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use egui_a11y_dom::mirror::{Mirror, Op};

/// Keeps the number of operations of the last tree and counts the trees.
struct Null {
    last_ops: Arc<AtomicUsize>,
    trees: Arc<AtomicUsize>,
}
impl egui_a11y_dom::Sink for Null {
    fn apply(&mut self, ops: Vec<Op>, _mirror: &Mirror, _focus_first: bool) {
        self.last_ops.store(ops.len(), Ordering::Relaxed);
        self.trees.fetch_add(1, Ordering::Relaxed);
    }
}

fn ui(ui: &mut egui::Ui, v: &mut [f64]) {
    egui::ScrollArea::vertical().show(ui, |ui| {
        for (i, x) in v.iter_mut().enumerate() {
            ui.horizontal(|ui| {
                ui.label(format!("value {i}"));
                ui.add(egui::DragValue::new(x));
                let _ = ui.button("Copy");
            });
        }
    });
}

#[test]
fn frame_cost_with_the_layer_off_and_on() {
    let ctx = egui::Context::default();
    let last_ops = Arc::new(AtomicUsize::new(0));
    let trees = Arc::new(AtomicUsize::new(0));
    let sink = Null {
        last_ops: Arc::clone(&last_ops),
        trees: Arc::clone(&trees),
    };
    let (plugin, switch) = egui_a11y_dom::plugin(&ctx, "ak", Box::new(sink));
    ctx.add_plugin(plugin);
    let mut v = vec![1.0; 150];
    // `every_frame`: the plugin is asked for a tree in each frame, as `Switch::turn_on` does;
    // otherwise it throttles (egui's input time advances by its predicted 1/60 s per frame
    // here, so about one frame in eight builds a tree).
    let run = |n: usize, v: &mut Vec<f64>, every_frame: bool| {
        let t = Instant::now();
        for f in 0..n {
            if every_frame {
                switch.turn_on(false);
            }
            v[0] = f as f64;
            let mut out = ctx.run_ui(egui::RawInput::default(), |u| ui(u, v));
            out.textures_delta.clear();
        }
        t.elapsed().as_secs_f64() * 1000.0 / n as f64
    };
    run(20, &mut v, false);
    let off = run(100, &mut v, false);
    // AccessKit alone (egui's nodes), without the plugin's mirror: compare with the layer on.
    ctx.enable_accesskit();
    run(20, &mut v, false);
    let egui_tree = run(100, &mut v, false);
    ctx.disable_accesskit();
    switch.turn_on(false);
    run(20, &mut v, true);
    let every = run(100, &mut v, true);
    run(20, &mut v, false);
    let trees_before = trees.load(Ordering::Relaxed);
    let throttled = run(100, &mut v, false);
    let throttled_trees = trees.load(Ordering::Relaxed) - trees_before;
    println!(
        "operations in the last tree: {}; trees in the 100 throttled frames: {throttled_trees}",
        last_ops.load(Ordering::Relaxed)
    );
    println!(
        "per frame: off {off:.3} ms; egui's AccessKit tree in every frame {egui_tree:.3} ms \
         (+{:.3}); layer on with a tree in every frame {every:.3} ms (+{:.3}, of which the \
         mirror +{:.3}); layer on, throttled (a tree every {} ms of egui's time, frames 1/60 s \
         apart) {throttled:.3} ms (+{:.3})",
        egui_tree - off,
        every - off,
        every - egui_tree,
        egui_a11y_dom::plugin::TREE_INTERVAL * 1000.0,
        throttled - off,
    );
    assert!(every > 0.0 && throttled > 0.0 && off > 0.0);
    // The throttled figure is what it says: fewer trees than frames, but some.
    assert!(
        (5..=30).contains(&throttled_trees),
        "{throttled_trees} trees"
    );
}

/// Does nothing with the changes: the consumer's diff alone.
struct Ignore;
impl accesskit_consumer::TreeChangeHandler for Ignore {
    fn node_added(&mut self, _: &accesskit_consumer::NodeRef<'_>) {}
    fn node_updated(
        &mut self,
        _: &accesskit_consumer::NodeRef<'_>,
        _: &accesskit_consumer::NodeRef<'_>,
    ) {
    }
    fn focus_moved(
        &mut self,
        _: Option<&accesskit_consumer::NodeRef<'_>>,
        _: Option<&accesskit_consumer::NodeRef<'_>>,
    ) {
    }
    fn node_removed(&mut self, _: &accesskit_consumer::NodeRef<'_>) {}
}

#[test]
fn where_the_mirror_spends_its_time() {
    let ctx = egui::Context::default();
    ctx.enable_accesskit();
    let mut v = vec![1.0; 150];
    let mut updates = Vec::new();
    for f in 0..120 {
        v[0] = f64::from(f);
        let mut out = ctx.run_ui(egui::RawInput::default(), |u| ui(u, &mut v));
        out.textures_delta.clear();
        updates.push(out.platform_output.accesskit_update.take().unwrap());
    }
    let nodes = updates[0].nodes.len();
    let first = updates.remove(0);
    let copy = updates.clone();

    // The best of five runs: the machine may be busy with other work.
    let mut consumer = f64::INFINITY;
    let mut mirror = f64::INFINITY;
    let mut ops = 0;
    for _ in 0..5 {
        let (first, updates, copy) = (first.clone(), updates.clone(), copy.clone());
        let t = Instant::now();
        let mut tree = accesskit_consumer::Tree::new(first.clone(), true);
        for u in updates {
            tree.update_and_process_changes(u, &mut Ignore);
        }
        consumer = consumer.min(t.elapsed().as_secs_f64() * 1000.0 / 119.0);

        let t = Instant::now();
        let mut m = Mirror::new("ak");
        m.update(first, 1.0);
        ops = 0;
        for u in copy {
            ops += m.update(u, 1.0).len();
        }
        mirror = mirror.min(t.elapsed().as_secs_f64() * 1000.0 / 119.0);
    }
    println!(
        "{nodes} nodes per update: the consumer's diff {consumer:.3} ms per frame, the whole \
         mirror {mirror:.3} ms ({ops} operations in 119 frames)"
    );
    assert!(ops > 0);
}
