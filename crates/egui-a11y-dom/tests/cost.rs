//! How long the layer's work takes per frame for a UI of many widgets (printed; run with
//! `cargo test --release -p egui-a11y-dom --test cost -- --nocapture`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use egui_a11y_dom::mirror::{Mirror, Op};

struct Null;
impl egui_a11y_dom::Sink for Null {
    fn apply(&mut self, _ops: Vec<Op>, _mirror: &Mirror, _focus_first: bool) {}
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
    let (plugin, switch) = egui_a11y_dom::plugin(&ctx, "ak", Box::new(Null));
    ctx.add_plugin(plugin);
    let mut v = vec![1.0; 150];
    let mut run = |n: usize, v: &mut Vec<f64>| {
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
    switch.turn_on(false);
    run(20, &mut v);
    let on = run(100, &mut v);
    println!("per frame: off {off:.3} ms, on {on:.3} ms (+{:.3} ms)", on - off);
    assert!(on > 0.0 && off > 0.0);
}
