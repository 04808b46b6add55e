//! # wvp-app: the explorer's egui interface
//!
//! The app renders data that `wvp-core` computed and does no maths of its own. All the user's
//! choices live in one [`AppState`] (scene, display settings, tab, panel inputs), which the URL
//! fragment ([`link`]), the page's JavaScript API, scene files and the panels read and write; the
//! trace of the scene is computed once per change of the scene, not once per frame.
//!
//! It runs natively (`cargo run -p wvp-app`) and on the web through the `wvp-web` crate, which
//! bridges [`Hooks`] and [`PageInput`] to the browser.
//!
//! ## Modules, from the top down
//! - this file: [`ExplorerApp`], one frame of the page, and what it does for the toolbar;
//!   [`state`] composes the one [`AppState`] from the tabs' own state types; [`link`] writes
//!   and reads it as a URL fragment; `toolbar` is the tab bar and menus.
//! - [`panels`]: a parent module per tab, its sections as children
//!   (`pipeline/{editor, labels, stages, observer, camera_image, export}`,
//!   `euler/{gimbal, motion, state}`, `quaternions/{axis_angle, slerp}`,
//!   `exercises/{session, inputs, report, paste}`, `notes`); each takes
//!   the shared [`panels::PanelCx`] plus its own state, and imports nothing above it.
//! - leaves that anything may use: [`display`] (settings that change no number), [`computed`]
//!   (the trace of the scene), [`host`] (what the app tells and asks of its page), [`widgets`],
//!   [`number_input`], [`format`](mod@format), [`theme`], [`layout`], [`page`], [`views3d`], [`notes`],
//!   [`skip`];
//!   `options` sets eframe up (window and web options, fonts, the theme preference).

pub mod a11y;
pub mod computed;
pub mod display;
pub mod format;
pub mod host;
pub mod layout;
pub mod link;
pub mod notes;
pub mod number_input;
mod options;
pub mod page;
pub mod panels;
pub mod skip;
pub mod state;
pub mod theme;
mod toolbar;
pub mod views3d;
pub mod widgets;

use wvp_core::pipeline::Trace;
use wvp_core::{Scene, SceneError};

pub use computed::Computed;
pub use display::{Display, ThemeChoice};
pub use host::{Hooks, Notice, PageRequest, StartOptions, TextCallback};
#[cfg(not(target_arch = "wasm32"))]
pub use options::native_options;
pub use options::reduce_motion;
#[cfg(target_arch = "wasm32")]
pub use options::web_options;
pub use page::PageInput;
pub use state::{AppState, Tab};

/// The explorer.
pub struct ExplorerApp {
    /// Everything the user chose.
    pub state: AppState,
    computed: Computed,
    notes: notes::Notes,
    notice: Option<Notice>,
    conversion_problem: Option<String>,
    hooks: Hooks,
    reported: Option<AppState>,
    frames: u64,
    ui_state: panels::UiState,
    gpu: Option<views3d::Gpu>,
    /// The decimal separator of the reader's language: what a link that does not say gets.
    reader_decimal: wvp_core::format::Separator,
}

/// The state a link is read over and written against: the defaults, with the reader's decimal
/// separator (so that a link that does not name one shows each reader their own).
fn defaults(decimal: wvp_core::format::Separator) -> AppState {
    let mut state = AppState::default();
    state.display.decimal = decimal;
    state
}

impl ExplorerApp {
    /// Creates the app in the state that `start` describes; registers the wgpu renderer when
    /// eframe runs on wgpu.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, hooks: Hooks, start: &StartOptions) -> Self {
        let mut app = Self::with_context(&cc.egui_ctx, hooks, start);
        if let Some(rs) = cc.wgpu_render_state.as_ref() {
            app.gpu = Some(views3d::Gpu::new(rs));
        }
        app
    }

    /// Creates the app on an egui context without eframe (benchmarks, headless tests): the
    /// same as [`Self::new`] but without the GPU views' renderer.
    #[must_use]
    pub fn with_context(ctx: &egui::Context, hooks: Hooks, start: &StartOptions) -> Self {
        options::install_fonts(ctx);
        theme::install(ctx);
        ctx.add_plugin(page::TouchGate::default());
        let reader_decimal = wvp_core::format::decimal_for_languages(&start.languages);
        let decoded = link::decode_over(&start.query, &start.fragment, &defaults(reader_decimal));
        let notice = link::describe(&decoded).map(|text| Notice {
            text,
            problem: true,
        });
        let mut app = Self::with_state(decoded.state, hooks);
        app.notice = notice;
        app.reader_decimal = reader_decimal;
        app.apply_display(ctx);
        app
    }

    fn with_state(state: AppState, hooks: Hooks) -> Self {
        Self {
            computed: Computed::of(&state.scene),
            state,
            notes: notes::Notes::default(),
            notice: None,
            conversion_problem: None,
            hooks,
            reported: None,
            frames: 0,
            ui_state: panels::UiState::default(),
            gpu: None,
            reader_decimal: wvp_core::format::Separator::Point,
        }
    }

    /// The link of the current state: what differs from the reader's defaults.
    fn fragment(&self) -> String {
        link::encode_over(&self.state, &defaults(self.reader_decimal))
    }

    /// The trace of the current scene.
    ///
    /// # Errors
    /// The scene's [`SceneError`], shown to the user in the panel.
    pub fn trace(&self) -> Result<&Trace, &SceneError> {
        self.computed.trace.as_ref()
    }

    /// Steps I, II and III of the current scene, each from its own inputs: those that stand when
    /// the trace fails.
    #[must_use]
    pub fn steps(&self) -> &wvp_core::pipeline::MatrixSteps {
        &self.computed.steps
    }

    /// The current trace as the export JSON, or a JSON object `{"error": …, "field": …}`.
    #[must_use]
    pub fn trace_json(&self) -> &str {
        self.computed.json()
    }

    /// The current scene as JSON, in the scene file format.
    #[must_use]
    pub fn scene_json(&self) -> String {
        self.state.scene.to_json()
    }

    /// The link fragment (without `#`) of the current state.
    #[must_use]
    pub fn state_fragment(&self) -> String {
        self.fragment()
    }

    /// The message shown under the tab bar, if any.
    #[must_use]
    pub fn notice(&self) -> Option<&Notice> {
        self.notice.as_ref()
    }

    /// Replaces the scene with one given as JSON (a scene file, or `wvp.setScene`).
    ///
    /// # Errors
    /// The [`SceneError`] that names the field when the text is not a scene; the scene is then
    /// left as it was. A scene that parses but cannot be traced (e.g. near = 0) is accepted and
    /// shows its error where the field is, as when the user types it.
    pub fn load_scene_text(&mut self, text: &str) -> Result<(), SceneError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let scene = Scene::from_json(text)?;
        self.set_scene(scene);
        Ok(())
    }

    /// Replaces the scene.
    pub fn set_scene(&mut self, scene: Scene) {
        self.state.scene = scene;
        self.conversion_problem = None;
        self.refresh();
    }

    /// Replaces the whole state with the one a link fragment describes, and says what of it was
    /// ignored (also as the page's notice).
    pub fn load_fragment(&mut self, fragment: &str) -> Vec<link::Ignored> {
        let decoded = link::decode_over("", fragment, &defaults(self.reader_decimal));
        self.notice = link::describe(&decoded).map(|text| Notice {
            text,
            problem: true,
        });
        self.state = decoded.state;
        self.refresh();
        decoded.ignored
    }

    /// Shows a message under the tab bar.
    pub fn set_notice(&mut self, notice: Option<Notice>) {
        self.notice = notice;
    }

    /// Recomputes the trace if the scene changed since it was computed.
    fn refresh(&mut self) {
        self.computed.update(&self.state.scene);
    }

    fn apply_display(&self, ctx: &egui::Context) {
        let d = self.state.display;
        ctx.set_theme(options::theme_preference(d.theme));
        if (ctx.zoom_factor() - d.scale).abs() > 1e-4 {
            ctx.set_zoom_factor(d.scale);
        }
    }

    /// Tells the page what changed since the last frame.
    fn report(&mut self) {
        if self.reported.as_ref() == Some(&self.state) {
            return;
        }
        // The start is not a change of scene.
        let scene_changed = self
            .reported
            .as_ref()
            .is_some_and(|r| r.scene != self.state.scene);
        self.reported = Some(self.state.clone());
        if scene_changed && let Some(cb) = self.hooks.scene_changed.as_mut() {
            cb(&self.state.scene.to_json());
        }
        let fragment = self.fragment();
        if let Some(cb) = self.hooks.state_changed.as_mut() {
            cb(&fragment);
        }
    }

    fn handle_dropped_files(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for file in dropped {
            // A browser reads files asynchronously: the page reads it and calls back.
            #[cfg(target_arch = "wasm32")]
            self.request(PageRequest::ReadDroppedFile(file));
            #[cfg(not(target_arch = "wasm32"))]
            {
                let name = file.path().display().to_string();
                let text = file
                    .bytes()
                    .and_then(|b| String::from_utf8(b).map_err(|_| "it is not UTF-8 text".into()));
                self.scene_file_loaded(&name, text);
            }
        }
    }

    /// Loads a scene file's text (or reports why it could not be read) and says so in the
    /// notice: for the page's file picker and dropped files.
    pub fn scene_file_loaded(&mut self, name: &str, text: Result<String, String>) {
        // The error is about the file, whose vertices may not be the current scene's.
        let result = text.and_then(|t| {
            self.load_scene_text(&t)
                .map_err(|e| panels::pipeline::labels::in_words(&e, None))
        });
        self.notice = Some(match result {
            Ok(()) => Notice {
                text: format!("Loaded the scene {name}"),
                problem: false,
            },
            Err(e) => Notice {
                text: format!("{name} is not a scene file: {e}"),
                problem: true,
            },
        });
    }

    /// Asks the page to do something; false when there is no page to ask.
    fn request(&mut self, r: PageRequest) -> bool {
        match self.hooks.request.as_mut() {
            Some(cb) => {
                cb(r);
                true
            }
            None => false,
        }
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    /// The page's background, so that no panel has to fill the window again (see
    /// [`layout::central_frame`]).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

impl ExplorerApp {
    /// One frame of the whole page in `ui` (eframe's `App::ui` calls this).
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        page::begin_frame(&ctx);
        let back_in = page::shift_tab_from_nothing(&ctx);
        self.handle_dropped_files(&ctx);
        // egui's own zoom keys (Ctrl +/−) change the zoom factor: keep the state in step.
        let zoom = ctx.zoom_factor();
        if (zoom - self.state.display.scale).abs() > 1e-4 && self.frames > 0 {
            self.state.display.scale = zoom;
        }
        // The page can take the keyboard back (Tab past the last control, Esc, a click on the
        // host page): forget the focused control then, so that coming back with Tab or Shift+Tab
        // starts at the first or the last control rather than where the user left. Web only: a
        // native window losing focus to another window should keep its place.
        #[cfg(target_arch = "wasm32")]
        if !ctx.input(|i| i.focused)
            && let Some(id) = ctx.memory(|m| m.focused())
        {
            ctx.memory_mut(|m| m.surrender_focus(id));
        }
        if ctx.input(|i| i.key_pressed(egui::Key::Escape)) && ctx.memory(|m| m.focused().is_none())
        {
            self.request(PageRequest::ReleaseFocus);
        }

        skip::links(ui);
        let actions = toolbar::ui(
            ui,
            &mut self.state,
            self.notice.as_ref(),
            self.hooks.request.is_some(),
        );
        self.perform(&ctx, actions);
        // The inputs show (and prefer, where a text could be read either way) the separator
        // chosen, from this frame on.
        number_input::set_decimal(&ctx, self.state.display.decimal);
        // Set again below if the camera image is shown, whole, in this frame.
        self.ui_state.pipeline.plot_rect = None;

        self.refresh();
        let editable = !self.state.display.readonly;
        let exercise = egui::CentralPanel::default()
            .frame(layout::central_frame(ui.style()))
            .show(ui, |ui| {
                let panel = panels::PanelCx {
                    display: self.state.display,
                    notes: &self.notes,
                    editable,
                    gpu: self.gpu.as_mut(),
                };
                match self.state.tab {
                    Tab::Pipeline => panels::pipeline::ui(
                        ui,
                        &mut panels::pipeline::Cx {
                            panel,
                            scene: &mut self.state.scene,
                            computed: &mut self.computed,
                            conversion_problem: &mut self.conversion_problem,
                            ui_state: &mut self.ui_state.pipeline,
                            views: self.state.views.pipeline(),
                        },
                    ),
                    Tab::Quaternions => panels::quaternions::ui(
                        ui,
                        &mut panels::quaternions::Cx {
                            panel,
                            state: &mut self.state.quaternions,
                            views: self.state.views.quaternions(),
                            ui_state: &mut self.ui_state.quaternions,
                        },
                    ),
                    Tab::Euler => panels::euler::ui(
                        ui,
                        &mut panels::euler::Cx {
                            panel,
                            state: &mut self.state.euler,
                            views: self.state.views.euler(),
                            ui_state: &mut self.ui_state.euler,
                            computed: &self.computed,
                        },
                    ),
                    Tab::Exercises => {
                        return Some(panels::exercises::ui(
                            ui,
                            &mut panels::exercises::Cx {
                                panel,
                                state: &mut self.state.exercises,
                                ui_state: &mut self.ui_state.exercises,
                            },
                        ));
                    }
                    Tab::Notes => panels::notes::ui(ui, self.notes.all()),
                }
                None
            })
            .inner;
        if let Some(out) = exercise {
            self.exercise_done(out);
        }
        self.state.display = self.state.display.clamped();
        self.apply_display(&ctx);
        self.refresh();
        self.report();
        if back_in {
            page::focus_last(&ctx);
        }
        page::paint_focus_ring(&ctx);
        if let Some(page) = &self.hooks.page_input {
            *page.borrow_mut() = page::end_frame(&ctx);
        }
        self.frames += 1;
        if self.gpu.as_ref().is_some_and(views3d::Gpu::has_drawn)
            && let Some(cb) = self.hooks.views_drawn.take()
        {
            cb();
        }
        if let Some(cb) = self.hooks.frame_done.as_mut() {
            cb(self.frames);
        }
        if self.frames == 1
            && let Some(cb) = self.hooks.first_frame.take()
        {
            // The first frame is painted right after this returns; the page reads the time then.
            cb();
        }
    }

    /// Carries out what the Exercises tab asked for: the page hears of a check; a variant's
    /// scene goes to the pipeline tab.
    fn exercise_done(&mut self, out: panels::exercises::Outcome) {
        if let Some(report) = out.checked {
            self.tell_checked(&report);
        }
        if let Some(scene) = out.open {
            self.set_scene(scene);
            self.state.tab = Tab::Pipeline;
            self.notice = Some(Notice {
                text: panels::exercises::opened(&self.state.exercises),
                problem: false,
            });
        }
    }

    fn tell_checked(&mut self, report: &wvp_core::exercise::Report) {
        if let Some(cb) = self.hooks.exercise_checked.as_mut()
            && let Ok(json) = serde_json::to_string(report)
        {
            cb(&json);
        }
    }

    /// Opens the Exercises tab on the variant `seed` of the topic `topic_id` (its stable id,
    /// e.g. `world_matrix`), for `wvp.exercise.start`.
    ///
    /// # Errors
    /// When `topic_id` is not a topic's id; nothing changes then.
    pub fn exercise_start(&mut self, topic_id: &str, seed: u64) -> Result<(), String> {
        let topic = panels::exercises::topic_of(topic_id)?;
        let e = &mut self.state.exercises;
        (e.topic, e.seed) = (Some(topic), seed);
        self.state.tab = Tab::Exercises;
        Ok(())
    }

    /// The exercise of the Exercises tab (made when first asked for), or `None` before a topic
    /// is picked.
    pub fn exercise_question(&mut self) -> Option<&wvp_core::exercise::Exercise> {
        let state = self.state.exercises;
        self.ui_state.exercises.session(&state).map(|s| &s.exercise)
    }

    /// The exercise in progress: what was entered and the last marks (for the text view).
    pub fn exercise_session(&mut self) -> Option<&panels::exercises::session::Session> {
        let state = self.state.exercises;
        self.ui_state.exercises.session(&state).map(|s| &*s)
    }

    /// Checks `answer` against the current exercise exactly as the Check button would, shows it
    /// in the tab's cells with its marks, and tells the page (as after the button); `None` before
    /// a topic is picked.
    pub fn exercise_submit(
        &mut self,
        answer: &wvp_core::exercise::Answer,
    ) -> Option<wvp_core::exercise::Report> {
        let state = self.state.exercises;
        let report = self.ui_state.exercises.session(&state)?.submit(answer);
        self.tell_checked(&report);
        Some(report)
    }

    fn perform(&mut self, ctx: &egui::Context, actions: Vec<toolbar::Action>) {
        for action in actions {
            match action {
                toolbar::Action::DismissNotice => self.notice = None,
                toolbar::Action::CopyLink => {
                    let fragment = self.fragment();
                    let base = self.hooks.base_url.clone().unwrap_or_default();
                    let url = if fragment.is_empty() {
                        base
                    } else {
                        format!("{base}#{fragment}")
                    };
                    ctx.copy_text(url);
                    self.notice = Some(Notice {
                        text: "Copied the link to this view".into(),
                        problem: false,
                    });
                }
                toolbar::Action::OpenScene => {
                    self.request(PageRequest::OpenSceneFile);
                }
                toolbar::Action::SaveScene => {
                    let bytes = self.state.scene.to_json().into_bytes();
                    self.request(PageRequest::Download {
                        file_name: "scene.json".into(),
                        mime: "application/json",
                        bytes,
                    });
                }
                toolbar::Action::ExportCsv => {
                    let decimal = self.state.display.decimal;
                    let csv = match &self.computed.trace {
                        Ok(t) => Ok(panels::pipeline::export::trace_csv_in(t, decimal)),
                        Err(e) => Err(e.to_string()),
                    };
                    match csv {
                        Ok(text) => {
                            self.request(PageRequest::Download {
                                file_name: "trace.csv".into(),
                                mime: "text/csv",
                                bytes: text.into_bytes(),
                            });
                        }
                        Err(e) => {
                            self.notice = Some(Notice {
                                text: format!("There is no trace to export: {e}"),
                                problem: true,
                            });
                        }
                    }
                }
                // Only what is on screen can be cut from the page: say so at once when the
                // image was not wholly in view in the last frame (another tab, scrolled away).
                toolbar::Action::SavePlot => {
                    if self.ui_state.pipeline.plot_rect.is_some() {
                        self.ui_state.pipeline.screenshot.requested = true;
                    } else {
                        self.notice = Some(Notice {
                            text: panels::pipeline::export::NOT_IN_VIEW.into(),
                            problem: true,
                        });
                    }
                }
                toolbar::Action::TextView => {
                    self.request(PageRequest::ShowTextView);
                }
                toolbar::Action::ResetAll => {
                    let display = self.state.display;
                    self.state = AppState {
                        display,
                        ..AppState::default()
                    };
                    self.conversion_problem = None;
                }
            }
        }
        let shot = &mut self.ui_state.pipeline;
        match panels::pipeline::export::take_screenshot(ctx, &mut shot.screenshot, shot.plot_rect) {
            Some(Ok(image)) => {
                self.request(PageRequest::DownloadImage {
                    file_name: "camera-image.png".into(),
                    width: image.width,
                    height: image.height,
                    rgba: image.rgba,
                });
            }
            Some(Err(why)) => {
                self.notice = Some(Notice {
                    text: why.into(),
                    problem: true,
                });
            }
            None => {}
        }
    }
}
