//! What one animated frame of the observer view costs on the CPU: building the geometry in the
//! core (trace, observer scene, the journey at a stop), turning it into a draw list, and
//! uploading and drawing it with wgpu. Prints medians; run with `cargo bench -p wvp-render`.
//!
//! The GPU part runs on whatever adapter the environment offers (lavapipe with the test
//! environment, where "draw + wait" includes the software rasterizer's own work).

#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench that cannot run should stop loudly

use std::time::{Duration, Instant};

use wvp_core::scene::Rotation;
use wvp_core::views::morph::Journey;
use wvp_core::views::observer::observer;
use wvp_core::views::orbit::OrbitCamera;
use wvp_core::views::{Primitive, Role};
use wvp_core::{Scene, trace};
use wvp_render::{DrawList, Headless, SceneRenderer, Style, TargetFormat, ViewTarget};

const FRAMES: usize = 300;
const SIZE: [u32; 2] = [1200, 800];

fn style(p: &Primitive) -> Option<Style> {
    let color = match p.role {
        Role::FrustumFace(_) => [0, 30, 60, 60],
        Role::Grid => [90, 90, 90, 255],
        _ => [230, 200, 40, 255],
    };
    Some(Style {
        color,
        size_px: 2.0,
    })
}

fn median(mut samples: Vec<Duration>) -> Duration {
    samples.sort();
    samples[samples.len() / 2]
}

fn report(what: &str, samples: Vec<Duration>) {
    let m = median(samples);
    println!("{what:<52} {:>9.1} µs", m.as_secs_f64() * 1e6);
}

/// The frame's geometry with the ship turned by `frame` degrees and the journey at stop `s`.
fn build(frame: usize, s: f64, camera: &OrbitCamera) -> DrawList {
    let mut scene = Scene::starship();
    scene.ship.rotation = Rotation::Euler {
        yaw_deg: 120.0 + frame as f64,
        pitch_deg: 45.0,
        roll_deg: 0.0,
    };
    let t = trace(&scene).unwrap();
    let obs = observer(&t).unwrap();
    let figure = Journey::new(&t).figure(&obs.figure, s).unwrap();
    let m = camera.clip_from_world_for(SIZE).unwrap();
    let mut list = DrawList::from_matrix(m);
    list.add_figure(&figure, style);
    list
}

fn main() {
    let t = trace(&Scene::starship()).unwrap();
    let obs = observer(&t).unwrap();
    let camera = OrbitCamera::default().fitted(obs.extent, 1.5);

    for (name, s) in [
        ("world (s = 1)", 1.0),
        ("between clip and NDC (s = 3.5)", 3.5),
    ] {
        let samples = (0..FRAMES)
            .map(|f| {
                let start = Instant::now();
                let list = build(f, s, &camera);
                std::hint::black_box(&list);
                start.elapsed()
            })
            .collect();
        report(&format!("core + draw list, {name}"), samples);
    }
    let list = build(0, 3.5, &camera);
    println!(
        "{:<52} {:>9} lines, {} points, {} triangle vertices",
        "draw list size",
        list.lines.len(),
        list.points.len(),
        list.triangles.len()
    );

    let gpu = Headless::new().unwrap();
    let format = TargetFormat::texture(1).supported(&gpu.adapter);
    let mut renderer = SceneRenderer::new(&gpu.device, format);
    let target = ViewTarget::new(&gpu.device, format, SIZE);
    let lists: Vec<DrawList> = (0..FRAMES).map(|f| build(f, 3.5, &camera)).collect();
    let mut prepare = Vec::with_capacity(FRAMES);
    let mut encode = Vec::with_capacity(FRAMES);
    let mut wait = Vec::with_capacity(FRAMES);
    for list in &lists {
        let start = Instant::now();
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        renderer.prepare(
            &gpu.device,
            &gpu.queue,
            list,
            [SIZE[0] as f32, SIZE[1] as f32],
        );
        let prepared = Instant::now();
        {
            let mut pass = target.begin_pass(&mut encoder, [0.1, 0.1, 0.1, 1.0]);
            renderer.paint(&mut pass);
        }
        gpu.queue.submit([encoder.finish()]);
        let submitted = Instant::now();
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .unwrap();
        prepare.push(prepared - start);
        encode.push(submitted - prepared);
        wait.push(submitted.elapsed());
    }
    let info = gpu.adapter.get_info();
    println!("adapter: {} ({:?})", info.name, info.backend);
    report("upload (prepare)", prepare);
    report("record + submit the pass", encode);
    report("wait for the GPU (software: rasterizing)", wait);
}
