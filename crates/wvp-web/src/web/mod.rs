//! The JavaScript-facing handle and the bridge between the app and its page.
//!
//! The handle follows egui's `egui_demo_app/src/web.rs`; the bridge carries `window.wvp`
//! ([`global`], and `window.wvp.exercise` in [`exercise`]), the URL fragment ([`address`]), files in and out and the text view
//! ([`requests`]), and the keyboard and wheel routing that make the explorer a good guest in a
//! course page's iframe ([`focus`]).
//!
//! Nothing here computes: the app owns the state and its codec; this only moves text between the
//! app ([`Hooks`], [`ExplorerApp`]'s methods) and the browser.

mod a11y;
mod address;
mod dom;
mod exercise;
mod files;
mod focus;
mod global;
mod requests;
mod text_view;

use std::cell::RefCell;
use std::rc::{Rc, Weak};

use eframe::egui;
use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue, wasm_bindgen};
use wvp_app::{ExplorerApp, Hooks, Notice, PageInput, StartOptions};

use dom::Listener;

/// The explorer as seen from JavaScript: start it on a canvas, watch it for panics, stop it.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
    shared: RefCell<Option<Rc<Shared>>>,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic hook and the console logger; starts nothing yet.
    #[expect(clippy::new_without_default)] // JavaScript calls `new WebHandle()`, never `default`.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Self {
        // Redirect `log` messages to `console.log` and friends. A second handle finds the logger
        // already set; that is fine.
        eframe::WebLogger::init(log::LevelFilter::Info).ok();
        Self {
            runner: eframe::WebRunner::new(),
            shared: RefCell::new(None),
        }
    }

    /// Installs `window.wvp`, then starts the explorer on `canvas` in the state that the page's
    /// address describes (`location.search`, then `location.hash`).
    ///
    /// # Errors
    /// When there is no `window` (not a browser page), when the graphics context cannot be created
    /// (neither WebGPU nor WebGL2), or when the app fails to start.
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        let window = web_sys::window().ok_or_else(|| JsValue::from_str("no global window"))?;
        let shared = Shared::new(self.runner.clone(), window, canvas.clone())?;
        shared.install_global()?;
        shared.install_a11y_global()?;
        if let Some(old) = self.shared.replace(Some(Rc::clone(&shared))) {
            old.teardown();
        }

        let location = shared.window.location();
        let start = StartOptions {
            query: location.search()?,
            fragment: location.hash()?,
            languages: languages(&shared.window),
        };
        shared.address.opened_with(strip(&start.fragment, '#'));
        let href = location.href()?;
        let base_url = href.split('#').next().unwrap_or_default().to_owned();
        let hooks = shared.hooks(base_url);

        let mut options = wvp_app::web_options();
        let input = Rc::clone(&shared.page_input);
        options.should_prevent_default = Box::new(move |e| explorer_takes(&input, e));
        let input = Rc::clone(&shared.page_input);
        options.should_stop_propagation = Box::new(move |e| explorer_takes(&input, e));

        // eframe focuses its text input as it starts, which would take the keyboard from a host
        // page (PageDown and Space stop scrolling the course). An inert container makes that
        // focus call do nothing; the page gives the focus itself afterwards where it should.
        let guard = shared.focus_guard();
        if let Some(g) = &guard {
            g.set_inert(true);
        }
        let creator = Rc::clone(&shared);
        let result = self
            .runner
            .start(
                canvas,
                options,
                Box::new(move |cc| {
                    *creator.ctx.borrow_mut() = Some(cc.egui_ctx.clone());
                    creator.install_a11y(&cc.egui_ctx, &start.query);
                    let app = ExplorerApp::new(cc, hooks, &start);
                    if reduced_motion(&creator.window) {
                        wvp_app::reduce_motion(&cc.egui_ctx);
                    }
                    Ok(Box::new(app))
                }),
            )
            .await;
        if let Some(g) = &guard {
            g.set_inert(false);
        }
        result?;
        shared.after_start()
    }

    /// Stops the explorer and removes `window.wvp` and the page's listeners.
    pub fn destroy(&self) {
        self.runner.destroy();
        if let Some(shared) = self.shared.take() {
            shared.teardown();
        }
    }

    /// Has the app panicked? The page polls this to replace the canvas with a message.
    #[must_use]
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app has panicked.
    #[must_use]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    /// The JavaScript call stack at the panic, if the app has panicked.
    #[must_use]
    pub fn panic_callstack(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.callstack())
    }
}

/// The reader's languages, most preferred first: `navigator.languages`, or `[navigator.language]`
/// where a browser has only that. Read through `Reflect`, which needs no more `web-sys`
/// features; anything missing gives an empty list (the decimal point).
fn languages(window: &web_sys::Window) -> Vec<String> {
    let get = |target: &JsValue, key: &str| js_sys::Reflect::get(target, &JsValue::from_str(key));
    let Ok(navigator) = get(window, "navigator") else {
        return Vec::new();
    };
    let listed: Vec<String> = get(&navigator, "languages")
        .ok()
        .filter(js_sys::Array::is_array)
        .map(|v| {
            js_sys::Array::from(&v)
                .iter()
                .filter_map(|l| l.as_string())
                .collect()
        })
        .unwrap_or_default();
    if !listed.is_empty() {
        return listed;
    }
    get(&navigator, "language")
        .ok()
        .and_then(|l| l.as_string())
        .into_iter()
        .collect()
}

/// Whether eframe should keep an event from the page (`preventDefault`, `stopPropagation`): a
/// wheel event only where the pointer is over an area that scrolls that way or a view that zooms
/// with it (otherwise the host page scrolls, or the browser zooms), every other event as eframe
/// does by default.
fn explorer_takes(input: &RefCell<PageInput>, e: &egui::Event) -> bool {
    match e {
        egui::Event::MouseWheel {
            delta, modifiers, ..
        } => input.try_borrow().map_or(true, |p| {
            p.wants_wheel(*delta, modifiers.command || modifiers.ctrl)
        }),
        // A trackpad's pinch, or Ctrl + wheel while eframe has not seen Ctrl go down (the
        // frame has no keyboard focus): a view's zoom, else the browser's.
        egui::Event::Zoom(_) => input
            .try_borrow()
            .map_or(true, |p| p.wants_wheel(egui::Vec2::ZERO, true)),
        _ => true,
    }
}

/// Whether the reader asked for less motion (`prefers-reduced-motion: reduce`).
fn reduced_motion(window: &web_sys::Window) -> bool {
    window
        .match_media("(prefers-reduced-motion: reduce)")
        .ok()
        .flatten()
        .is_some_and(|m| m.matches())
}

fn strip(s: &str, prefix: char) -> &str {
    s.strip_prefix(prefix).unwrap_or(s)
}

/// The latest values the app reported, the answers while the app cannot be asked (before it has
/// started, or from inside a frame).
#[derive(Default)]
struct Reported {
    trace: String,
    scene: String,
    fragment: String,
    /// Whether the state was reported once (the start), so later reports may be changes.
    state_seen: bool,
}

/// What the handle, the app's hooks and the page's event handlers share. Closures that the app
/// or the page keep hold it weakly, so dropping the handle frees it.
///
/// Each concern keeps its own part, private to its module: `window.wvp` ([`global::Global`]),
/// the address bar ([`address::Address`]), the keyboard focus ([`focus::Focus`]), and what the
/// app's requests opened on the page ([`requests::Requests`]).
struct Shared {
    runner: eframe::WebRunner,
    window: web_sys::Window,
    document: web_sys::Document,
    canvas: web_sys::HtmlCanvasElement,
    /// eframe's context, to ask for a frame after a change from outside one.
    ctx: RefCell<Option<egui::Context>>,
    reported: RefCell<Reported>,
    /// What the app says about its pointer and keyboard, for the wheel and Tab routing.
    page_input: Rc<RefCell<PageInput>>,
    /// The window's listeners (keys, `hashchange`), removed when dropped.
    listeners: RefCell<Vec<Listener>>,
    global: global::Global,
    /// `wvp.exercise.on('change')`'s callbacks.
    exercise: exercise::Subscribers,
    address: address::Address,
    focus: focus::Focus,
    requests: requests::Requests,
    /// The screen reader layer.
    a11y: a11y::A11y,
}

impl Shared {
    fn new(
        runner: eframe::WebRunner,
        window: web_sys::Window,
        canvas: web_sys::HtmlCanvasElement,
    ) -> Result<Rc<Self>, JsValue> {
        let document = window
            .document()
            .ok_or_else(|| JsValue::from_str("no document"))?;
        let focus = focus::Focus::new(&window);
        let shared = Rc::new(Self {
            runner,
            window,
            document,
            canvas,
            ctx: RefCell::new(None),
            reported: RefCell::new(Reported::default()),
            page_input: Rc::new(RefCell::new(PageInput::default())),
            listeners: RefCell::new(Vec::new()),
            global: global::Global::default(),
            exercise: exercise::Subscribers::default(),
            address: address::Address::default(),
            focus,
            requests: requests::Requests::default(),
            a11y: a11y::A11y::default(),
        });
        shared.install_url_writer();
        Ok(shared)
    }

    // --- The app -------------------------------------------------------------------------------

    /// Runs `f` on the app and asks for a frame to show the result; `None` when the app is not
    /// running (not started yet, stopped, panicked) or is inside a frame.
    fn with_app<R>(&self, f: impl FnOnce(&mut ExplorerApp) -> R) -> Option<R> {
        let r = self.read_app(f)?;
        if let Some(ctx) = self.ctx.borrow().as_ref() {
            ctx.request_repaint();
        }
        Some(r)
    }

    /// Runs `f` on the app, without asking for a frame.
    fn read_app<R>(&self, f: impl FnOnce(&mut ExplorerApp) -> R) -> Option<R> {
        let mut app = self.runner.app_mut::<ExplorerApp>()?;
        Some(f(&mut app))
    }

    /// Shows `text` as a problem in the app's notice line.
    fn problem(&self, text: String) {
        log::warn!("{text}");
        self.with_app(|a| {
            a.set_notice(Some(Notice {
                text,
                problem: true,
            }))
        });
    }

    fn hooks(self: &Rc<Self>, base_url: String) -> Hooks {
        let w = Rc::downgrade(self);
        let on = |f: fn(&Rc<Self>, &str)| -> Option<wvp_app::TextCallback> {
            let w = Weak::clone(&w);
            Some(Box::new(move |text: &str| {
                if let Some(s) = w.upgrade() {
                    f(&s, text);
                }
            }))
        };
        let first = Weak::clone(&w);
        let frame = Weak::clone(&w);
        let request = Weak::clone(&w);
        Hooks {
            state_changed: on(Self::state_changed),
            scene_changed: on(Self::scene_changed),
            exercise_checked: on(Self::exercise_checked),
            first_frame: Some(Box::new(move || {
                if let Some(s) = first.upgrade() {
                    s.first_frame();
                }
            })),
            views_drawn: Some(Box::new(|| {
                // For scripts/measure.sh: the first frame with the 3D views.
                if let Some(p) = web_sys::window().and_then(|w| w.performance()) {
                    p.mark("wvp-views-drawn").ok();
                }
            })),
            frame_done: Some(Box::new(move |n| {
                if let Some(s) = frame.upgrade() {
                    // f64: exact for any frame count a page reaches.
                    #[expect(clippy::cast_precision_loss)]
                    s.global.set_frame_count(n as f64);
                }
            })),
            // The app asks from inside a frame, while eframe holds it: answer just after.
            request: Some(Box::new(move |r| {
                if let Some(s) = request.upgrade() {
                    wasm_bindgen_futures::spawn_local(s.handle(r));
                }
            })),
            page_input: Some(Rc::clone(&self.page_input)),
            base_url: Some(base_url),
        }
    }

    fn first_frame(self: &Rc<Self>) {
        // The app calls this as its first `ui` returns; eframe then paints in the same task. A
        // microtask runs once that task is over, so the time includes the paint.
        if let Some(p) = self.window.performance() {
            // For scripts/measure.sh: the first frame's UI, before its paint.
            p.mark("wvp-first-ui").ok();
        }
        self.global.set_first_frame_ms_after_paint(&self.window);
        // The app reports no scene at start (its JSON is not needed for the first frame): the
        // answer for calls while the app is busy is made in a task of its own, after the frame.
        let w = Rc::downgrade(self);
        let fill = Closure::once_into_js(move || {
            if let Some(s) = w.upgrade()
                && let Some(json) = s.read_app(|a| a.scene_json())
            {
                let mut r = s.reported.borrow_mut();
                if r.scene.is_empty() {
                    r.scene = json;
                }
            }
        });
        if let Err(err) = self
            .window
            .set_timeout_with_callback_and_timeout_and_arguments_0(fill.unchecked_ref(), 0)
        {
            log::warn!("could not schedule the start's scene: {err:?}");
        }
    }

    fn state_changed(self: &Rc<Self>, fragment: &str) {
        let changed = {
            let mut r = self.reported.borrow_mut();
            let changed = r.fragment != fragment;
            fragment.clone_into(&mut r.fragment);
            std::mem::replace(&mut r.state_seen, true) && changed
        };
        // The address bar keeps the link the page was opened with until the user changes
        // something: a malformed link stays visible next to the notice that explains it.
        if changed {
            self.schedule_url_write();
        }
        if self.text_view_open() {
            let s = Rc::clone(self);
            wasm_bindgen_futures::spawn_local(async move { s.render_text_view() });
        }
    }

    /// The app reports changes only, not the start (see [`Hooks::scene_changed`]).
    fn scene_changed(self: &Rc<Self>, json: &str) {
        json.clone_into(&mut self.reported.borrow_mut().scene);
        if self.global.has_subscribers() {
            let s = Rc::clone(self);
            // After the frame: a callback may call back into the app (`wvp.setScene`).
            wasm_bindgen_futures::spawn_local(async move { s.tell_subscribers() });
        }
    }

    /// Once eframe runs: the focus where a guest or a page of its own wants it, the window's
    /// listeners, and the file picker.
    fn after_start(self: &Rc<Self>) -> Result<(), JsValue> {
        self.settle_focus();
        let w = Rc::downgrade(self);
        let keys = Weak::clone(&w);
        let hash = Weak::clone(&w);
        let window: &web_sys::EventTarget = self.window.as_ref();
        let mut listeners = self.listeners.borrow_mut();
        // Capture phase: this runs before eframe's own handler on the canvas, which would
        // otherwise prevent the browser's default for Tab.
        listeners.push(Listener::new(window, "keydown", true, move |e| {
            if let (Some(s), Some(k)) = (keys.upgrade(), e.dyn_ref::<web_sys::KeyboardEvent>()) {
                s.key_down(k);
            }
        })?);
        let pointer = Weak::clone(&w);
        // Capture phase too: the app must know a finger from a mouse before eframe's handler on
        // the canvas reports the press.
        listeners.push(Listener::new(window, "pointerdown", true, move |e| {
            if let (Some(s), Some(p)) = (pointer.upgrade(), e.dyn_ref::<web_sys::PointerEvent>()) {
                s.pointer_down(p);
            }
        })?);
        listeners.push(Listener::new(window, "hashchange", false, move |_| {
            if let Some(s) = hash.upgrade() {
                s.hash_changed();
            }
        })?);
        drop(listeners);
        self.install_picker()
    }

    /// Stops everything this bridge started on the page.
    fn teardown(&self) {
        self.address.stop(&self.window);
        self.remove_end_marker();
        self.listeners.borrow_mut().clear();
        self.requests.close();
        self.global.remove(&self.window);
        self.exercise.clear();
        self.remove_a11y();
    }
}
