//! How long the layer's work takes per frame for a UI of many widgets (printed; run with
//! `cargo test --release -p egui-a11y-dom --test cost -- --nocapture`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use egui_a11y_dom::mirror::{Mirror, Op};

struct Null(std::sync::Arc<std::sync::atomic::AtomicUsize>);
impl egui_a11y_dom::Sink for Null {
    fn apply(&mut self, ops: Vec<Op>, _mirror: &Mirror, _focus_first: bool) {
        self.0
            .store(ops.len(), std::sync::atomic::Ordering::Relaxed);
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
    let last_ops = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let (plugin, switch) =
        egui_a11y_dom::plugin(&ctx, "ak", Box::new(Null(std::sync::Arc::clone(&last_ops))));
    ctx.add_plugin(plugin);
    let mut v = vec![1.0; 150];
    let run = |n: usize, v: &mut Vec<f64>| {
        let t = Instant::now();
        for f in 0..n {
            v[0] = f as f64;
            let mut out = ctx.run_ui(egui::RawInput::default(), |u| ui(u, v));
            out.textures_delta.clear();
        }
        t.elapsed().as_secs_f64() * 1000.0 / n as f64
    };
    run(20, &mut v);
    let off = run(100, &mut v);
    // AccessKit alone (egui's nodes), without the plugin's mirror: compare with the layer on.
    ctx.enable_accesskit();
    run(20, &mut v);
    let egui_tree = run(100, &mut v);
    switch.turn_on(false);
    run(20, &mut v);
    let on = run(100, &mut v);
    println!(
        "operations in the last frame: {}",
        last_ops.load(std::sync::atomic::Ordering::Relaxed)
    );
    println!(
        "per frame: off {off:.3} ms, egui's AccessKit tree {egui_tree:.3} ms (+{:.3}), \
         layer on {on:.3} ms (+{:.3} more for the mirror)",
        egui_tree - off,
        on - egui_tree
    );
    assert!(on > 0.0 && off > 0.0);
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
