//! CPU time of one frame of each tab, natively, without a GPU: the egui pass (the app's UI,
//! including building every 3D view's draw list from the core's figure) plus tessellation, on a
//! 1920 × 1080 window, the size that shows the most at once.
//!
//! `cargo bench -p wvp-app --bench frame` prints, per tab, the median and the 90th percentile
//! of 200 frames in two states: idle (nothing changes between frames) and editing (the ship's
//! yaw changes every frame, so the trace and every table follow); then the frames of the
//! Euler angles and Quaternions tabs while one of their 3D views animates (what the animation
//! changes each frame is set directly, so every frame moves); then the Starship pipeline tab
//! editing with the screen reader layer off and on (egui's AccessKit tree and the layer's mirror
//! of it, every frame, as in the browser measure, whose frames come further apart than the
//! layer's throttle; without the DOM). A measurement, not a test: the budgets (2 ms median for
//! the densest tab, 4 ms for a frame with a 3D view animating) are printed beside the figures.
//!
//! Times are this thread's CPU time (`CLOCK_THREAD_CPUTIME_ID` on Linux, else the wall clock),
//! so that other work on a shared machine counts less.

use std::time::{Duration, Instant};

use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::EulerAngles;
use wvp_core::glam::DVec3;
use wvp_core::scene::Rotation;
use wvp_core::views::motion::MotionPair;

const FRAMES: usize = 200;
const WARM_UP: usize = 20;
const BUDGET_MS: f64 = 2.0;
const ANIMATING_BUDGET_MS: f64 = 4.0;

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

/// This thread's CPU time so far (`CLOCK_THREAD_CPUTIME_ID`), where the system has it.
#[cfg(target_os = "linux")]
fn thread_cpu() -> Option<Duration> {
    let t = rustix::time::clock_gettime(rustix::time::ClockId::ThreadCPUTime);
    Some(Duration::new(
        u64::try_from(t.tv_sec).ok()?,
        u32::try_from(t.tv_nsec).ok()?,
    ))
}

#[cfg(not(target_os = "linux"))]
fn thread_cpu() -> Option<Duration> {
    None
}

/// Times `f`: CPU time where the kernel gives it, else wall time.
fn timed<R>(f: impl FnOnce() -> R) -> (R, Duration) {
    let (cpu0, wall0) = (thread_cpu(), Instant::now());
    let r = f();
    let wall = wall0.elapsed();
    let dt = match (cpu0, thread_cpu()) {
        (Some(a), Some(b)) => b.saturating_sub(a),
        _ => wall,
    };
    (r, dt)
}

/// A sink for the layer that keeps nothing: the mirror's work is measured, not the DOM's.
struct NoDom;
impl egui_a11y_dom::Sink for NoDom {
    fn apply(
        &mut self,
        ops: Vec<egui_a11y_dom::mirror::Op>,
        _mirror: &egui_a11y_dom::mirror::Mirror,
        _focus_first: bool,
    ) {
        std::hint::black_box(ops);
    }
}

/// How a measured frame runs.
#[derive(Clone, Copy)]
struct Frames {
    /// Seconds of egui's input time from one frame to the next.
    step: f64,
    /// With the screen reader layer on.
    layer: bool,
}

const AT_60_HZ: Frames = Frames {
    step: 1.0 / 60.0,
    layer: false,
};

/// Median and 90th percentile of a frame, with `change` applied before frame `i`.
fn measure(fragment: &str, change: impl FnMut(&mut ExplorerApp, usize)) -> (f64, f64) {
    measure_with(fragment, AT_60_HZ, change)
}

/// [`measure`] with frames run as `frames` says.
fn measure_with(
    fragment: &str,
    frames: Frames,
    mut change: impl FnMut(&mut ExplorerApp, usize),
) -> (f64, f64) {
    let ctx = egui::Context::default();
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut app = ExplorerApp::with_context(&ctx, Hooks::default(), &start);
    let _switch = frames.layer.then(|| {
        let (plugin, switch) = egui_a11y_dom::plugin(&ctx, "bench-", Box::new(NoDom));
        ctx.add_plugin(plugin);
        switch.turn_on(false);
        switch
    });
    let mut times = Vec::with_capacity(FRAMES);
    for i in 0..WARM_UP + FRAMES {
        change(&mut app, i);
        let (prims, dt) = timed(|| {
            let out = ctx.run_ui(raw_input(i as f64 * frames.step), |ui| app.show(ui));
            ctx.tessellate(out.shapes, out.pixels_per_point)
        });
        std::hint::black_box(prims);
        if i >= WARM_UP {
            times.push(dt);
        }
    }
    times.sort();
    (percentile(&times, 0.5), percentile(&times, 0.9))
}

/// Triangles and the area they cover (in window areas: 1 = every pixel once) of a frame at
/// 1280 × 800, what a software rasterizer (the browser's SwiftShader) has to shade; and the
/// passes and time of the first frame (fonts, first layout of everything in sight).
fn triangles(fragment: &str) -> (usize, f64, usize, f64) {
    let ctx = egui::Context::default();
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut app = ExplorerApp::with_context(&ctx, Hooks::default(), &start);
    let size = egui::vec2(1280.0, 800.0);
    let input = |t: f64| egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
        time: Some(t),
        ..Default::default()
    };
    let mut result = (0, 0.0, 0, 0.0);
    for i in 0..3 {
        let t0 = Instant::now();
        let out = ctx.run_ui(input(f64::from(i) / 60.0), |ui| app.show(ui));
        if i == 0 {
            result.2 = out.platform_output.num_completed_passes;
            result.3 = t0.elapsed().as_secs_f64() * 1e3;
        }
        let prims = ctx.tessellate(out.shapes, out.pixels_per_point);
        let (mut n, mut area) = (0, 0.0);
        for p in &prims {
            if let egui::epaint::Primitive::Mesh(m) = &p.primitive {
                for t in m.indices.chunks_exact(3) {
                    let [a, b, c] = [t[0], t[1], t[2]].map(|i| m.vertices[i as usize].pos);
                    area += f64::from(((b - a).x * (c - a).y - (b - a).y * (c - a).x).abs() / 2.0);
                    n += 1;
                }
            }
        }
        (result.0, result.1) = (n, area / f64::from(size.x * size.y));
    }
    result
}

fn edit_yaw(app: &mut ExplorerApp, i: usize) {
    if let Rotation::Euler { yaw_deg, .. } = &mut app.state.scene.ship.rotation {
        *yaw_deg = 120.0 + (i % 90) as f64;
    }
}

fn main() {
    // `cargo bench -p wvp-app --bench frame -- layer`: only the layer's figures.
    if std::env::args().any(|a| a == "layer") {
        layer();
        return;
    }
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
        let (idle, idle90) = measure(fragment, |_, _| {});
        let (edit, edit90) = measure(fragment, edit_yaw);
        worst = worst.max(idle).max(edit);
        println!("{name:<22} {idle:>7.2} / {idle90:>5.2} ms {edit:>7.2} / {edit90:>5.2} ms");
    }
    let verdict = if worst <= BUDGET_MS { "within" } else { "OVER" };
    println!("densest tab median {worst:.2} ms: {verdict} the {BUDGET_MS} ms budget");

    println!();
    println!(
        "a frame at 1280 × 800: what it gives the rasterizer (3D views not counted), and the first frame"
    );
    for (name, fragment) in [
        ("Starship pipeline", ""),
        ("Quaternions", "tab=quaternions"),
        ("Euler angles", "tab=euler"),
        ("Seed notes", "tab=notes"),
    ] {
        let (n, area, passes, first) = triangles(fragment);
        println!(
            "{name:<22} {n:>7} triangles covering {area:>5.2} windows; first frame {passes} pass(es), {first:.1} ms"
        );
    }

    println!();
    println!("{:<44} {:>16}", "a 3D view animating", "med / p90");
    let mut worst_animating: f64 = 0.0;
    let mut report = |name: &str, (med, p90): (f64, f64)| {
        worst_animating = worst_animating.max(med);
        println!("{name:<44} {med:>7.2} / {p90:>5.2} ms");
    };
    // "Animate pitch to 90°": both ring sets, the ship in them, and the two stepped copies
    // (which start again from the moving angles) change every frame.
    report(
        "Euler angles: pitch on its way to the lock",
        measure("tab=euler", |app, i| {
            app.state.euler.angles_deg[1] = 45.0 + (i % 45) as f64;
        }),
    );
    // "Play": one step of Δq on each copy every frame.
    let mut pair = MotionPair::new(
        EulerAngles::from_degrees(120.0, 45.0, 30.0).to_quaternion(),
        DVec3::Y,
        6f64.to_radians(),
    )
    .ok();
    report(
        "Euler angles: world and local steps playing",
        measure("tab=euler", move |app, _| {
            if let Some(pair) = pair.as_mut()
                && pair.step().is_ok()
            {
                let s = &mut app.state.euler;
                (s.world, s.local, s.steps) = (pair.world, pair.local, pair.steps);
            }
        }),
    );
    // A drag orbiting the ring views: both redraw from a new camera.
    report(
        "Euler angles: orbiting the ring views",
        measure("tab=euler", |app, _| {
            app.state.views.gimbal.yaw_deg = (app.state.views.gimbal.yaw_deg + 1.0) % 360.0;
        }),
    );
    // "Play" of slerp versus matrix lerp: t moves every frame.
    report(
        "Quaternions: slerp and matrix lerp playing",
        measure("tab=quaternions", |app, i| {
            app.state.views.slerp_t = (i % 100) as f64 / 100.0;
        }),
    );
    // The axis-angle picture following an edit of its angle.
    report(
        "Quaternions: axis-angle picture, angle edited",
        measure("tab=quaternions", |app, i| {
            app.state.quaternions.angle_deg = (i % 360) as f64;
        }),
    );
    let verdict = if worst_animating <= ANIMATING_BUDGET_MS {
        "within"
    } else {
        "OVER"
    };
    println!(
        "slowest animating median {worst_animating:.2} ms: {verdict} the {ANIMATING_BUDGET_MS} ms \
         budget"
    );
    layer();
}

/// The Starship pipeline tab editing, with the screen reader layer off and on.
fn layer() {
    println!();
    println!(
        "Starship pipeline, editing, frames 0.2 s apart (each builds the layer's tree when on)"
    );
    let slow = |layer| Frames { step: 0.2, layer };
    let (off, off90) = measure_with("", slow(false), edit_yaw);
    let (on, on90) = measure_with("", slow(true), edit_yaw);
    println!("layer off {off:>7.2} / {off90:>5.2} ms");
    println!("layer on  {on:>7.2} / {on90:>5.2} ms");
    println!(
        "the layer adds {:.2} ms a frame natively, egui's tree and the mirror, without the DOM \
         (budget in the browser: 1 ms)",
        on - off
    );
}
