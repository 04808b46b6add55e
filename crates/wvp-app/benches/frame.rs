//! CPU time of one frame of each tab, natively, without a GPU: the egui pass (the app's UI)
//! plus tessellation, on a 1920 × 1080 window, the size that shows the most at once.
//!
//! `cargo bench -p wvp-app --bench frame` prints, per tab, the median and the 90th percentile
//! of 200 frames in two states: idle (nothing changes between frames) and editing (the ship's
//! yaw changes every frame, so the trace and every table follow). A measurement, not a test:
//! the budget (2 ms median for the densest tab) is printed beside the figures.

use std::time::{Duration, Instant};

use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::scene::Rotation;

const FRAMES: usize = 200;
const WARM_UP: usize = 20;
const BUDGET_MS: f64 = 2.0;

fn raw_input(time: f64) -> egui::RawInput {
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(1920.0, 1080.0),
        )),
        time: Some(time),
        ..Default::default()
    }
}

fn percentile(sorted: &[Duration], p: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i].as_secs_f64() * 1e3
}

fn measure(fragment: &str, edit: bool) -> (f64, f64) {
    let ctx = egui::Context::default();
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
    };
    let mut app = ExplorerApp::with_context(&ctx, Hooks::default(), &start);
    let mut times = Vec::with_capacity(FRAMES);
    for i in 0..WARM_UP + FRAMES {
        if edit && let Rotation::Euler { yaw_deg, .. } = &mut app.state.scene.ship.rotation {
            *yaw_deg = 120.0 + (i % 90) as f64;
        }
        let t0 = Instant::now();
        let out = ctx.run_ui(raw_input(i as f64 / 60.0), |ui| app.show(ui));
        let prims = ctx.tessellate(out.shapes, out.pixels_per_point);
        let dt = t0.elapsed();
        std::hint::black_box(prims);
        if i >= WARM_UP {
            times.push(dt);
        }
    }
    times.sort();
    (percentile(&times, 0.5), percentile(&times, 0.9))
}

fn main() {
    println!("CPU per frame, 1920 × 1080, egui pass + tessellation (no GPU), {FRAMES} frames");
    println!(
        "{:<22} {:>16} {:>16}",
        "tab", "idle med / p90", "editing med / p90"
    );
    let mut worst: f64 = 0.0;
    for (name, fragment) in [
        ("Starship pipeline", ""),
        ("Quaternions", "tab=quaternions"),
        ("Euler angles", "tab=euler"),
        ("Seed notes", "tab=notes"),
    ] {
        let (idle, idle90) = measure(fragment, false);
        let (edit, edit90) = measure(fragment, true);
        worst = worst.max(idle).max(edit);
        println!("{name:<22} {idle:>7.2} / {idle90:>5.2} ms {edit:>7.2} / {edit90:>5.2} ms");
    }
    let verdict = if worst <= BUDGET_MS { "within" } else { "OVER" };
    println!("densest tab median {worst:.2} ms: {verdict} the {BUDGET_MS} ms budget");
}
