//! TODO(wvp-app has no `ExplorerApp` yet): a stand-in with the agreed `Hooks` contract, so that
//! the web build, the page and the browser test can be developed. Removed once wvp-app has it.

/// Receives the trace JSON.
pub type TraceChanged = Box<dyn FnMut(&str)>;

/// Callbacks from the app to the web shell.
#[derive(Default)]
pub struct Hooks {
    /// Called with the current trace JSON whenever it changes (and once at start).
    pub trace_changed: Option<TraceChanged>,
    /// Called once, after the first frame has been rendered.
    pub first_frame: Option<Box<dyn FnOnce()>>,
}

/// A label and nothing else.
pub struct ExplorerApp {
    hooks: Hooks,
    frames: u64,
}

impl ExplorerApp {
    /// Reports the starship's trace at once.
    pub fn new(_cc: &eframe::CreationContext<'_>, mut hooks: Hooks) -> Self {
        let json = wvp_core::trace(&wvp_core::Scene::starship())
            .map(|t| t.to_json())
            .unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"));
        if let Some(f) = hooks.trace_changed.as_mut() {
            f(&json);
        }
        Self { hooks, frames: 0 }
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut eframe::egui::Ui, _frame: &mut eframe::Frame) {
        eframe::egui::CentralPanel::default().show(ui, |ui| {
            ui.heading("Placeholder explorer");
            ui.label(format!("frame {}", self.frames));
        });
        self.frames += 1;
        // `ui` runs before the frame is painted: the first frame is on screen by the second call.
        if self.frames == 2 {
            if let Some(f) = self.hooks.first_frame.take() {
                f();
            }
        } else if self.frames == 1 {
            ui.ctx().request_repaint();
        }
    }
}

/// The options the app needs on the web.
pub fn web_options() -> eframe::WebOptions {
    eframe::WebOptions {
        depth_buffer: 24,
        ..Default::default()
    }
}
