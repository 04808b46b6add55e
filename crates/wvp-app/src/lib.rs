//! # wvp-app: the explorer's egui interface
//!
//! The app renders data that `wvp-core` computed and does no maths of its own: each frame it
//! traces the scene being edited and shows the result (immediate mode, one copy of the state).
//! The 3D camera view is drawn by `wvp-render` from the same `clip_from_object` the tables show.
//!
//! It runs natively (`cargo run -p wvp-app`) and on the web through the `wvp-web` crate.

mod camera_view;
pub mod format;
pub mod panels;
pub mod theme;
pub mod widgets;

use wvp_core::notes::SeedNote;
use wvp_core::pipeline::Trace;
use wvp_core::{Scene, SceneError};
use wvp_render::WireframeFrame;

use panels::pipeline::Settings;

/// Receives the trace JSON.
pub type TraceCallback = Box<dyn FnMut(&str)>;

/// Callbacks for the page that embeds the app (the web entry exposes them as `window.wvp`).
#[derive(Default)]
pub struct Hooks {
    /// Called with the current trace JSON whenever it changes (and once at start).
    pub trace_changed: Option<TraceCallback>,
    /// Called once, after the first frame has been rendered.
    pub first_frame: Option<Box<dyn FnOnce()>>,
}

/// The explorer's panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Tab {
    /// The starship example, every matrix and stage.
    #[default]
    Pipeline,
    /// Quaternion algebra and R(q).
    Quaternions,
    /// Euler angles, extraction, gimbal lock, world/local increments.
    Euler,
    /// Every seed note.
    Notes,
}

impl Tab {
    const ALL: [(Self, &'static str); 4] = [
        (Self::Pipeline, "Starship pipeline"),
        (Self::Quaternions, "Quaternions"),
        (Self::Euler, "Euler angles"),
        (Self::Notes, "Seed notes"),
    ];
}

/// The explorer.
pub struct ExplorerApp {
    /// The scene being edited.
    pub scene: Scene,
    /// Display settings of the pipeline panel.
    pub settings: Settings,
    /// The selected panel.
    pub tab: Tab,
    quaternions: panels::quaternions::State,
    euler: panels::euler::State,
    notes: Vec<SeedNote>,
    conversion_problem: Option<String>,
    hooks: Hooks,
    last_reported: Option<Scene>,
    frames: u64,
}

/// The eframe options the app needs on the web: a depth buffer for the camera view.
#[cfg(target_arch = "wasm32")]
#[must_use]
pub fn web_options() -> eframe::WebOptions {
    eframe::WebOptions {
        depth_buffer: camera_view::DEPTH_BUFFER_BITS,
        ..Default::default()
    }
}

/// The eframe options the app needs natively.
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn native_options() -> eframe::NativeOptions {
    eframe::NativeOptions {
        depth_buffer: camera_view::DEPTH_BUFFER_BITS,
        viewport: egui::ViewportBuilder::default()
            .with_title("wvp-explorer")
            .with_inner_size([1400.0, 900.0]),
        ..Default::default()
    }
}

/// The data the GPU draws: the trace's `gpu.clip_from_object` (f32, column-major), the model's
/// vertices and edges. A conversion of types, not of values.
#[must_use]
pub fn camera_frame(t: &Trace) -> WireframeFrame {
    WireframeFrame {
        clip_from_object: t.gpu.clip_from_object.as_mat4().to_cols_array_2d(),
        vertices: t
            .vertices()
            .iter()
            .map(|v| v.object.as_vec3().to_array())
            .collect(),
        edges: t
            .edges
            .iter()
            .filter_map(|[a, b]| Some([u32::try_from(*a).ok()?, u32::try_from(*b).ok()?]))
            .collect(),
        line_color: theme::rgba(theme::EDGE),
        vertex_color: theme::rgba(theme::VERTEX),
        marker_px: 7.0,
    }
}

/// egui's proportional font lacks maths symbols the notes use (∈, ⇔, ‖, ∓, ⁻¹); the monospace
/// Hack, already bundled, has them, so it becomes the proportional fallback at no extra size.
fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        let at = family.len().min(1);
        family.insert(at, "Hack".to_owned());
    }
    ctx.set_fonts(fonts);
}

impl ExplorerApp {
    /// Creates the app; registers the wgpu renderer when eframe runs on wgpu.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, hooks: Hooks) -> Self {
        if let Some(rs) = cc.wgpu_render_state.as_ref() {
            camera_view::init(rs);
        }
        install_fonts(&cc.egui_ctx);
        Self {
            scene: Scene::starship(),
            settings: Settings::default(),
            tab: Tab::Pipeline,
            quaternions: panels::quaternions::State::default(),
            euler: panels::euler::State::default(),
            notes: wvp_core::notes::all(),
            conversion_problem: None,
            hooks,
            last_reported: None,
            frames: 0,
        }
    }

    /// The trace of the current scene.
    ///
    /// # Errors
    /// The scene's [`SceneError`], shown to the user in the panel.
    pub fn trace(&self) -> Result<Trace, SceneError> {
        wvp_core::trace(&self.scene)
    }

    /// The current trace as the export JSON, or a JSON object `{"error": …}`.
    #[must_use]
    pub fn trace_json(&self) -> String {
        match self.trace() {
            Ok(t) => t.to_json(),
            Err(e) => serde_json::json!({ "error": e.to_string(), "field": e.field() }).to_string(),
        }
    }

    fn report(&mut self) {
        if self.last_reported.as_ref() != Some(&self.scene) {
            self.last_reported = Some(self.scene.clone());
            let json = self.trace_json();
            if let Some(cb) = self.hooks.trace_changed.as_mut() {
                cb(&json);
            }
        }
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::Panel::top("tabs").show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.heading("wvp-explorer");
                ui.separator();
                for (tab, label) in Tab::ALL {
                    ui.selectable_value(&mut self.tab, tab, label);
                }
            });
        });
        let trace = self.trace();
        egui::CentralPanel::default().show(ui, |ui| match self.tab {
            Tab::Pipeline => panels::pipeline::ui(
                ui,
                &mut self.scene,
                &mut self.settings,
                &trace,
                &self.notes,
                &mut self.conversion_problem,
            ),
            Tab::Quaternions => {
                panels::quaternions::ui(
                    ui,
                    &mut self.quaternions,
                    self.settings.precision,
                    &self.notes,
                );
            }
            Tab::Euler => {
                panels::euler::ui(ui, &mut self.euler, self.settings.precision, &self.notes)
            }
            Tab::Notes => panels::notes::ui(ui, &self.notes),
        });
        self.report();
        self.frames += 1;
        if self.frames == 1
            && let Some(cb) = self.hooks.first_frame.take()
        {
            // The first frame is painted right after this returns; the page reads the time then.
            cb();
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
