//! Prints the scale figures of the README's Testing section:
//!
//! - a 1,000,000-vertex scene (and 999,999 edges): `Scene::from_json` + `trace_owned` (`trace`
//!   without the copy of the scene it keeps), budget 2 s;
//! - the per-vertex work of the trace (`Trace::project_vertices`, what `trace` runs per vertex)
//!   against a bare glam loop doing the same M_WVP · p, divide and Step V over the same
//!   vertices in the same run, budget 1.5×.
//!
//! `cargo bench -p wvp-core --bench scale` (release profile). Each figure is the median of
//! several runs, interleaved so that a busy machine slows both sides alike, in wall-clock time
//! and, where Linux reports it (`/proc/thread-self/schedstat`), in time on the CPU: on a machine
//! shared with other builds the thread waits for a core, and only the second figure leaves the
//! wait out. The CPU figure is updated at scheduler ticks (a few ms), so each per-vertex sample
//! is 10 passes over the model.

#![allow(clippy::expect_used)] // a bench whose generated scene fails has nothing to measure

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use wvp_core::glam::{DMat4, DVec2, DVec4};
use wvp_core::scene::NamedVertex;
use wvp_core::{Scene, trace_owned};

const VERTICES: usize = 1_000_000;

/// The starship's setup with a model of `n` vertices on a spiral in front of the camera, most of
/// them inside the view volume, and a chain of edges.
fn big_scene_json(n: usize) -> String {
    let mut s = Scene::starship();
    s.model.vertices.clear();
    s.model.edges.clear();
    let mut text = s.to_json();
    let mut vertices = String::with_capacity(n * 64);
    let mut edges = String::with_capacity(n * 24);
    for i in 0..n {
        let t = i as f64 / n as f64;
        let a = t * 400.0;
        let (x, y, z) = (1.5 * t * a.cos(), 1.5 * t * a.sin(), 1.0 - 3.0 * t);
        let sep = if i == 0 { "" } else { "," };
        let _ = write!(
            vertices,
            "{sep}{{\"name\":\"v{i}\",\"position\":[{x},{y},{z}]}}"
        );
        if i > 0 {
            let _ = write!(
                edges,
                "{}[\"v{}\",\"v{i}\"]",
                if i == 1 { "" } else { "," },
                i - 1
            );
        }
    }
    text = text.replacen(
        "\"vertices\": []",
        &format!("\"vertices\": [{vertices}]"),
        1,
    );
    text.replacen("\"edges\": []", &format!("\"edges\": [{edges}]"), 1)
}

fn bare_glam(m: DMat4, vertices: &[NamedVertex], hw: f64, hh: f64) -> Vec<DVec2> {
    vertices
        .iter()
        .map(|v| {
            let p = v.position;
            let c = m * DVec4::new(p[0], p[1], p[2], 1.0);
            let n = c.truncate() / c.w;
            DVec2::new(hw * (1.0 + n.x), hh * (1.0 - n.y))
        })
        .collect()
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

/// Time this thread has spent on a CPU, where Linux reports it.
fn cpu_time() -> Option<Duration> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    Some(Duration::from_nanos(
        s.split_whitespace().next()?.parse().ok()?,
    ))
}

/// Wall-clock and CPU time of `f`.
fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration, Option<Duration>) {
    let (c0, t0) = (cpu_time(), Instant::now());
    let out = f();
    let wall = t0.elapsed();
    let cpu = c0.zip(cpu_time()).map(|(a, b)| b.saturating_sub(a));
    (out, wall, cpu)
}

fn seconds(wall: Vec<Duration>, cpu: Vec<Option<Duration>>) -> String {
    let wall = median(wall).as_secs_f64();
    match cpu.into_iter().collect::<Option<Vec<_>>>() {
        Some(cpu) => format!(
            "{wall:.3} s wall, {:.3} s on the CPU",
            median(cpu).as_secs_f64()
        ),
        None => format!("{wall:.3} s wall"),
    }
}

fn main() {
    // `cargo bench` passes --bench; a filter that does not name this bench means "not me".
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    if args
        .iter()
        .any(|a| !a.starts_with('-') && !"scale".contains(a.as_str()))
    {
        return;
    }
    let text = big_scene_json(VERTICES);
    println!(
        "scene: {VERTICES} vertices, {} edges, {:.1} MB of JSON",
        VERTICES - 1,
        text.len() as f64 / 1e6
    );

    let mut runs = [(); 3].map(|()| (Vec::new(), Vec::new()));
    let mut last = None;
    for _ in 0..5 {
        let (scene, pw, pc) = timed(|| Scene::from_json(black_box(&text)));
        let scene = scene.expect("the generated scene parses");
        let (t, tw, tc) = timed(|| trace_owned(scene));
        let t = t.expect("the generated scene traces");
        for (k, (w, c)) in [
            (pw, pc),
            (tw, tc),
            (pw + tw, pc.zip(tc).map(|(a, b)| a + b)),
        ]
        .into_iter()
        .enumerate()
        {
            runs[k].0.push(w);
            runs[k].1.push(c);
        }
        black_box(&t);
        last = Some(t);
    }
    let t = last.expect("five runs");
    let on_screen = t.projected.iter().filter(|p| p.pixel().is_some()).count();
    let [parse, traced, total] = runs.map(|(w, c)| seconds(w, c));
    println!("parse:         {parse}");
    println!("trace:         {traced}");
    println!("parse + trace: {total} (budget 2 s); {on_screen} vertices with a pixel");

    let m = t.matrices.clip_from_object.matrix;
    let vertices = &t.scene.model.vertices;
    let (hw, hh) = (
        (f64::from(t.screen.width) - 1.0) / 2.0,
        (f64::from(t.screen.height) - 1.0) / 2.0,
    );
    // Both sides compute the same pixels (the scene's screen has y down).
    let ours = t.project_vertices(vertices).expect("projects");
    let bare = bare_glam(m, vertices, hw, hh);
    let same = ours
        .iter()
        .zip(&bare)
        .filter(|(a, b)| a.pixel() == Some(**b))
        .count();
    assert_eq!(same, VERTICES, "the two loops disagree");
    let mut samples = [(); 2].map(|()| (Vec::new(), Vec::new()));
    for _ in 0..15 {
        let ((), w, c) = timed(|| {
            for _ in 0..10 {
                black_box(t.project_vertices(black_box(vertices)).expect("projects"));
            }
        });
        samples[0].0.push(w / 10);
        samples[0].1.push(c.map(|c| c / 10));
        let ((), w, c) = timed(|| {
            for _ in 0..10 {
                black_box(bare_glam(black_box(m), black_box(vertices), hw, hh));
            }
        });
        samples[1].0.push(w / 10);
        samples[1].1.push(c.map(|c| c / 10));
    }
    let per = |d: Duration| d.as_secs_f64() * 1e9 / VERTICES as f64;
    let [core, glam] = samples.map(|(w, c)| {
        (
            per(median(w)),
            c.into_iter()
                .collect::<Option<Vec<_>>>()
                .map(|c| per(median(c))),
        )
    });
    println!(
        "per vertex, wall:   trace {:.2} ns, bare glam loop {:.2} ns, ratio {:.2} (budget 1.5)",
        core.0,
        glam.0,
        core.0 / glam.0
    );
    if let (Some(a), Some(b)) = (core.1, glam.1) {
        println!(
            "per vertex, on CPU: trace {a:.2} ns, bare glam loop {b:.2} ns, ratio {:.2} (budget 1.5)",
            a / b
        );
    }
}
