//! The page through egui_kittest, rendered with wgpu (software adapter) including the camera
//! view's paint callback.
//!
//! A module per part of the page; the helpers they share are here.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::{ExplorerApp, Hooks, StartOptions};

mod editor;
mod page;
mod pipeline;
mod quaternions;
mod sizes;

fn harness_at(size: egui::Vec2, fragment: &str) -> Harness<'static, ExplorerApp> {
    harness_with(size, fragment, false)
}

/// With `page`, a page takes the app's requests (so the File menu has its page items).
fn harness_with(size: egui::Vec2, fragment: &str, page: bool) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| {
            let hooks = Hooks {
                request: page.then(|| Box::new(|_| {}) as Box<dyn FnMut(wvp_app::PageRequest)>),
                ..Hooks::default()
            };
            ExplorerApp::new(cc, hooks, &start)
        })
}

fn harness() -> Harness<'static, ExplorerApp> {
    harness_at(egui::Vec2::new(1500.0, 1300.0), "")
}

fn save(h: &mut Harness<'_, ExplorerApp>, name: &str) {
    // Kept for looking at, not compared: a snapshot of a whole page breaks on any edit.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let img = h.render().expect("render the page");
    img.save(dir.join(format!("{name}.png"))).unwrap();
}
