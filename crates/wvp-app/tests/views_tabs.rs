//! The 3D views of the Euler angles and Quaternions tabs through egui_kittest, rendered with
//! wgpu (software adapter): gimbal lock, ring drags, world and local steps, slerp against matrix
//! lerp, orbiting, and no repaint while nothing moves. Expected values come from glam (its own
//! quaternions and matrices) or from the slides, never from the functions under test.
//!
//! A module per tab (`euler`, `quaternions`), one for the views' own state and one for the
//! themes; the helpers they share are here.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::panels::euler::{gimbal, motion};
use wvp_app::panels::quaternions::slerp;
use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::glam::{DMat3, DQuat, DVec2};
use wvp_core::views::screen::project_to_pixels;
use wvp_core::views::{EulerOrder, RingLevel};
use wvp_core::{EulerAngles, Quaternion};

pub(crate) mod euler;
mod quaternions;
mod themes;
mod view_state;

fn open(size: egui::Vec2, fragment: &str) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| ExplorerApp::new(cc, Hooks::default(), &start));
    h.run();
    h
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

fn shows(h: &Harness<'_, ExplorerApp>, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

/// Every label that contains `part`, for a failure message.
fn found(h: &Harness<'_, ExplorerApp>, part: &str) -> Vec<String> {
    h.query_all_by_label_contains(part)
        .map(|n| format!("{n:?}"))
        .collect()
}

fn repaint_delay(h: &Harness<'_, ExplorerApp>) -> Duration {
    h.output()
        .viewport_output
        .get(&egui::ViewportId::ROOT)
        .map_or(Duration::MAX, |v| v.repaint_delay)
}

fn drag(h: &mut Harness<'_, ExplorerApp>, path: &[egui::Pos2]) {
    h.hover_at(path[0]);
    h.step();
    h.drag_at(path[0]);
    h.step();
    for &p in &path[1..] {
        h.hover_at(p);
        h.step();
    }
    h.drop_at(*path.last().unwrap());
    h.step();
    h.run();
}
