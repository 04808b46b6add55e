//! The JavaScript-facing handle (after egui's `egui_demo_app/src/web.rs`) and the bridge between
//! the app and its page: `window.wvp`, the URL fragment, files in and out, the text view, and the
//! keyboard and wheel routing that make the explorer a good guest in a course page's iframe.
//!
//! Nothing here computes: the app owns the state and its codec; this only moves text between the
//! app ([`Hooks`], [`ExplorerApp`]'s methods) and the browser.

mod dom;
mod files;
mod text_view;

use std::cell::{Cell, RefCell};
use std::rc::{Rc, Weak};

use eframe::egui;
use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue, wasm_bindgen};
use wvp_app::{ExplorerApp, Hooks, Notice, PageInput, PageRequest, StartOptions, ThemeChoice};

use dom::{Listener, set};

/// Name of the global object the page, the browser test and the measurement read.
const GLOBAL_NAME: &str = "wvp";

/// How long the address bar waits for the user to stop editing before it shows the new state:
/// `history.replaceState` on every keystroke of a number would be wasted work.
const URL_DELAY_MS: i32 = 250;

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
        if let Some(old) = self.shared.replace(Some(Rc::clone(&shared))) {
            old.teardown();
        }

        let location = shared.window.location();
        let start = StartOptions {
            query: location.search()?,
            fragment: location.hash()?,
        };
        *shared.shown_fragment.borrow_mut() = strip(&start.fragment, '#').to_owned();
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
                    Ok(Box::new(ExplorerApp::new(cc, hooks, &start)))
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

/// Whether eframe should keep an event from the page (`preventDefault`, `stopPropagation`): a
/// wheel event only where the pointer is over an area that scrolls that way (otherwise the host
/// page scrolls), every other event as eframe does by default.
fn explorer_takes(input: &RefCell<PageInput>, e: &egui::Event) -> bool {
    match e {
        egui::Event::MouseWheel { delta, .. } => {
            input.try_borrow().map_or(true, |p| p.wants_wheel(*delta))
        }
        _ => true,
    }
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
struct Shared {
    runner: eframe::WebRunner,
    window: web_sys::Window,
    document: web_sys::Document,
    canvas: web_sys::HtmlCanvasElement,
    /// Inside an iframe (of any origin).
    embedded: bool,
    /// `window.wvp`.
    wvp: js_sys::Object,
    /// eframe's context, to ask for a frame after a change from outside one.
    ctx: RefCell<Option<egui::Context>>,
    /// eframe's hidden text input, the canvas's sibling.
    text_agent: RefCell<Option<web_sys::HtmlElement>>,
    reported: RefCell<Reported>,
    /// The fragment the address bar holds (without `#`).
    shown_fragment: RefCell<String>,
    url_timer: Cell<Option<i32>>,
    url_write: RefCell<Option<Closure<dyn FnMut()>>>,
    subscribers: RefCell<Vec<(u32, js_sys::Function)>>,
    next_subscriber: Cell<u32>,
    page_input: Rc<RefCell<PageInput>>,
    picker: RefCell<Option<files::Picker>>,
    text_view: RefCell<Option<text_view::TextView>>,
    listeners: RefCell<Vec<Listener>>,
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
        // `window.top` is readable across origins; a top-level page is its own top.
        let embedded = window
            .top()
            .ok()
            .flatten()
            .is_some_and(|top| !js_sys::Object::is(&top, &window));
        let shared = Rc::new(Self {
            runner,
            window,
            document,
            canvas,
            embedded,
            wvp: js_sys::Object::new(),
            ctx: RefCell::new(None),
            text_agent: RefCell::new(None),
            reported: RefCell::new(Reported::default()),
            shown_fragment: RefCell::new(String::new()),
            url_timer: Cell::new(None),
            url_write: RefCell::new(None),
            subscribers: RefCell::new(Vec::new()),
            next_subscriber: Cell::new(1),
            page_input: Rc::new(RefCell::new(PageInput::default())),
            picker: RefCell::new(None),
            text_view: RefCell::new(None),
            listeners: RefCell::new(Vec::new()),
        });
        let weak = Rc::downgrade(&shared);
        shared
            .url_write
            .replace(Some(Closure::<dyn FnMut()>::own_aborting(move || {
                if let Some(s) = weak.upgrade() {
                    s.write_url();
                }
            })));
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
                    set(&s.wvp, "frameCount", &JsValue::from_f64(n as f64)).ok();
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
        let window = self.window.clone();
        let wvp = self.wvp.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let now = window.performance().map_or(f64::NAN, |p| p.now());
            if let Err(err) = set(&wvp, "firstFrameMs", &JsValue::from_f64(now)) {
                log::warn!("could not set window.{GLOBAL_NAME}.firstFrameMs: {err:?}");
            }
        });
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
        if !self.subscribers.borrow().is_empty() {
            let s = Rc::clone(self);
            // After the frame: a callback may call back into the app (`wvp.setScene`).
            wasm_bindgen_futures::spawn_local(async move { s.tell_subscribers() });
        }
    }

    fn tell_subscribers(&self) {
        let scene = self.reported.borrow().scene.clone();
        let callbacks: Vec<js_sys::Function> = self
            .subscribers
            .borrow()
            .iter()
            .map(|(_, f)| f.clone())
            .collect();
        for f in callbacks {
            // Each callback gets its own object: one cannot change what the next one sees.
            let Ok(value) = js_sys::JSON::parse(&scene) else {
                return;
            };
            if let Err(e) = f.call1(&JsValue::NULL, &value) {
                log::error!(
                    "a window.{GLOBAL_NAME}.on('change') callback threw: {}",
                    files::describe(&e)
                );
            }
        }
    }

    // --- window.wvp ----------------------------------------------------------------------------

    /// Sets `window.wvp = { trace, getScene, setScene, on, state, notice, firstFrameMs,
    /// frameCount }`.
    fn install_global(self: &Rc<Self>) -> Result<(), JsValue> {
        let w = Rc::downgrade(self);
        let getter = |f: fn(&Rc<Self>) -> JsValue| {
            let w = Weak::clone(&w);
            Closure::<dyn Fn() -> JsValue>::own_aborting(move || {
                w.upgrade().map_or(JsValue::UNDEFINED, |s| f(&s))
            })
            .into_js_value()
        };
        let wvp = &self.wvp;
        set(wvp, "trace", &getter(|s| s.trace().into()))?;
        set(wvp, "getScene", &getter(|s| s.scene()))?;
        set(wvp, "state", &getter(|s| s.fragment().into()))?;
        set(wvp, "notice", &getter(|s| s.notice()))?;
        let ws = Weak::clone(&w);
        let set_scene = Closure::<dyn Fn(JsValue) -> JsValue>::own_aborting(move |arg| {
            ws.upgrade()
                .map_or(JsValue::UNDEFINED, |s| s.set_scene(&arg))
        });
        set(wvp, "setScene", &set_scene.into_js_value())?;
        let wo = Weak::clone(&w);
        let on = Closure::<dyn Fn(JsValue, JsValue) -> Result<JsValue, JsValue>>::own_aborting(
            move |name, callback| match wo.upgrade() {
                Some(s) => s.subscribe(&name, callback),
                None => Err(dom::error("the explorer has stopped")),
            },
        );
        set(wvp, "on", &on.into_js_value())?;
        set(wvp, "firstFrameMs", &JsValue::NULL)?;
        set(wvp, "frameCount", &JsValue::from_f64(0.0))?;
        set(&self.window, GLOBAL_NAME, wvp)
    }

    /// The app makes the trace's JSON when first asked for it; the last one read is kept for a
    /// call while the app is busy.
    fn trace(&self) -> String {
        match self.read_app(|a| a.trace_json().to_owned()) {
            Some(json) => {
                json.clone_into(&mut self.reported.borrow_mut().trace);
                json
            }
            None => self.reported.borrow().trace.clone(),
        }
    }

    fn scene(&self) -> JsValue {
        let text = self
            .read_app(|a| a.scene_json())
            .unwrap_or_else(|| self.reported.borrow().scene.clone());
        js_sys::JSON::parse(&text).unwrap_or(JsValue::NULL)
    }

    fn fragment(&self) -> String {
        self.read_app(|a| a.state_fragment())
            .unwrap_or_else(|| self.reported.borrow().fragment.clone())
    }

    /// `wvp.notice()`: the message under the tab bar as `{ text, problem }`, or `null`.
    fn notice(&self) -> JsValue {
        let Some(Some((text, problem))) =
            self.read_app(|a| a.notice().map(|n| (n.text.clone(), n.problem)))
        else {
            return JsValue::NULL;
        };
        let answer = js_sys::Object::new();
        if set(&answer, "text", &text.into())
            .and_then(|()| set(&answer, "problem", &problem.into()))
            .is_err()
        {
            return JsValue::NULL;
        }
        answer.into()
    }

    /// `wvp.setScene(sceneOrJsonText)`: the scene is replaced only when it is a scene the
    /// pipeline can trace; otherwise it stays as it was and the answer names the field at fault.
    fn set_scene(&self, arg: &JsValue) -> JsValue {
        let text = match arg.as_string() {
            Some(t) => Some(t),
            None => js_sys::JSON::stringify(arg)
                .ok()
                .and_then(|t| t.as_string()),
        };
        let outcome = match text {
            None => Err((
                "setScene needs a scene: an object or its JSON text".to_owned(),
                None,
            )),
            Some(text) => self
                .with_app(|app| {
                    let before = app.state.scene.clone();
                    app.load_scene_text(&text)
                        .map_err(|e| (e.to_string(), e.field()))?;
                    // A scene that parses but has no trace (e.g. near = 0) is what a user may
                    // type on the way to a valid one; a script gets the error and no change.
                    let failed = app.trace().err().map(|e| (e.to_string(), e.field()));
                    match failed {
                        Some(e) => {
                            app.set_scene(before);
                            Err(e)
                        }
                        None => Ok(()),
                    }
                })
                .unwrap_or_else(|| Err(("the explorer is not running".to_owned(), None))),
        };
        let answer = js_sys::Object::new();
        let filled = match outcome {
            Ok(()) => set(&answer, "ok", &JsValue::TRUE),
            Err((error, field)) => set(&answer, "ok", &JsValue::FALSE)
                .and_then(|()| set(&answer, "error", &error.into()))
                .and_then(|()| {
                    set(
                        &answer,
                        "field",
                        &field.map_or(JsValue::NULL, JsValue::from),
                    )
                }),
        };
        if let Err(e) = filled {
            log::warn!("setScene: {}", files::describe(&e));
        }
        answer.into()
    }

    /// `wvp.on('change', callback)`: returns the function that unsubscribes.
    fn subscribe(self: &Rc<Self>, name: &JsValue, callback: JsValue) -> Result<JsValue, JsValue> {
        if name.as_string().as_deref() != Some("change") {
            return Err(dom::error(
                "wvp.on: the only event is 'change' (called with the scene after each change)",
            ));
        }
        let f: js_sys::Function = callback
            .dyn_into()
            .map_err(|_| dom::error("wvp.on: the second argument must be a function"))?;
        let id = self.next_subscriber.get();
        self.next_subscriber.set(id.wrapping_add(1));
        self.subscribers.borrow_mut().push((id, f));
        let w = Rc::downgrade(self);
        let unsubscribe = Closure::<dyn FnMut()>::own_aborting(move || {
            if let Some(s) = w.upgrade() {
                s.subscribers.borrow_mut().retain(|(i, _)| *i != id);
            }
        });
        Ok(unsubscribe.into_js_value())
    }

    // --- The address bar -----------------------------------------------------------------------

    fn schedule_url_write(&self) {
        if let Some(id) = self.url_timer.take() {
            self.window.clear_timeout_with_handle(id);
        }
        if let Some(cb) = self.url_write.borrow().as_ref() {
            let id = self
                .window
                .set_timeout_with_callback_and_timeout_and_arguments_0(
                    cb.as_ref().unchecked_ref(),
                    URL_DELAY_MS,
                )
                .ok();
            self.url_timer.set(id);
        }
    }

    /// Puts the current state in the address bar, replacing (not adding) the history entry.
    fn write_url(&self) {
        self.url_timer.set(None);
        let fragment = self.reported.borrow().fragment.clone();
        if fragment == *self.shown_fragment.borrow() {
            return;
        }
        let location = self.window.location();
        let (Ok(path), Ok(query)) = (location.pathname(), location.search()) else {
            return;
        };
        let url = if fragment.is_empty() {
            format!("{path}{query}")
        } else {
            format!("{path}{query}#{fragment}")
        };
        let written = self.window.history().and_then(|h| {
            let state = h.state().unwrap_or(JsValue::NULL);
            h.replace_state_with_url(&state, "", Some(&url))
        });
        match written {
            Ok(()) => *self.shown_fragment.borrow_mut() = fragment,
            Err(e) => log::warn!("could not update the address: {}", files::describe(&e)),
        }
    }

    /// The user edited the fragment or went back in history: load what it says.
    fn hash_changed(&self) {
        let location = self.window.location();
        let (Ok(hash), Ok(query)) = (location.hash(), location.search()) else {
            return;
        };
        let hash = strip(&hash, '#');
        if hash == *self.shown_fragment.borrow() {
            return;
        }
        if let Some(id) = self.url_timer.take() {
            self.window.clear_timeout_with_handle(id);
        }
        hash.clone_into(&mut self.shown_fragment.borrow_mut());
        // The embed parameters of the query stay; the fragment's pairs come after and win.
        let query = strip(&query, '?');
        let link = match (query.is_empty(), hash.is_empty()) {
            (true, _) => hash.to_owned(),
            (false, true) => query.to_owned(),
            (false, false) => format!("{query}&{hash}"),
        };
        let loaded = self.with_app(|a| {
            a.load_fragment(&link);
            a.state_fragment()
        });
        // As at the start, the address keeps what the user typed (a malformed pair stays next
        // to the notice that explains it) until the next edit in the page: the report of the
        // state just loaded is not an edit.
        if let Some(f) = loaded {
            self.reported.borrow_mut().fragment = f;
        }
    }

    // --- Focus ---------------------------------------------------------------------------------

    /// The element to make inert while eframe starts: the canvas's container, unless that is
    /// the whole body (a page without one keeps eframe's focus, and [`Self::after_start`] takes
    /// it back).
    fn focus_guard(&self) -> Option<web_sys::HtmlElement> {
        let parent = self.canvas.parent_element()?;
        let tag = parent.tag_name();
        if tag.eq_ignore_ascii_case("body") || tag.eq_ignore_ascii_case("html") {
            return None;
        }
        parent.dyn_into().ok()
    }

    fn after_start(self: &Rc<Self>) -> Result<(), JsValue> {
        let agent = self
            .canvas
            .next_element_sibling()
            .filter(|e| e.tag_name().eq_ignore_ascii_case("input"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
        if let Some(a) = &agent {
            // Tab reaches the explorer through its canvas only, never a hidden input.
            a.set_tab_index(-1);
        }
        self.text_agent.replace(agent);

        if self.embedded {
            // A guest takes the keyboard only when the user clicks or tabs into it.
            if let Some(a) = self.text_agent.borrow().as_ref() {
                a.blur().ok();
            }
        } else {
            // The page is the explorer: keys work at once, as eframe intends.
            focus_without_scroll(&self.canvas);
        }

        let w = Rc::downgrade(self);
        let keys = Weak::clone(&w);
        let hash = Weak::clone(&w);
        let picked = Weak::clone(&w);
        let window: &web_sys::EventTarget = self.window.as_ref();
        let mut listeners = self.listeners.borrow_mut();
        // Capture phase: this runs before eframe's own handler on the canvas, which would
        // otherwise prevent the browser's default for Tab.
        listeners.push(Listener::new(window, "keydown", true, move |e| {
            if let (Some(s), Some(k)) = (keys.upgrade(), e.dyn_ref::<web_sys::KeyboardEvent>()) {
                s.key_down(k);
            }
        })?);
        listeners.push(Listener::new(window, "hashchange", false, move |_| {
            if let Some(s) = hash.upgrade() {
                s.hash_changed();
            }
        })?);
        drop(listeners);
        let picker = files::Picker::new(&self.document, move |file| {
            if let Some(s) = picked.upgrade() {
                wasm_bindgen_futures::spawn_local(async move {
                    let name = file.name();
                    let text = files::bytes_of(&file).await.and_then(files::text_of);
                    s.with_app(|a| a.scene_file_loaded(&name, text));
                });
            }
        })?;
        self.picker.replace(Some(picker));
        Ok(())
    }

    /// Whether the keyboard focus is on the explorer (its canvas or eframe's text input).
    fn has_focus(&self) -> bool {
        let Some(active) = self.document.active_element() else {
            return false;
        };
        let canvas: &web_sys::Element = self.canvas.as_ref();
        &active == canvas
            || self
                .text_agent
                .borrow()
                .as_ref()
                .is_some_and(|a| AsRef::<web_sys::Element>::as_ref(a) == &active)
    }

    /// Tab past the last control, or Shift+Tab past the first, leaves the explorer: the event
    /// is kept from eframe, so the browser moves the focus to the page's next element.
    fn key_down(&self, e: &web_sys::KeyboardEvent) {
        if e.key() != "Tab" || e.ctrl_key() || e.alt_key() || e.meta_key() || !self.has_focus() {
            return;
        }
        let leaves = self
            .page_input
            .try_borrow()
            .is_ok_and(|p| p.tab_leaves(e.shift_key()));
        if leaves {
            e.stop_propagation();
        }
    }

    /// Esc with no control focused: the keyboard goes back to the page (or the host page).
    fn release_focus(&self) {
        if self.has_focus() {
            if let Some(a) = self.text_agent.borrow().as_ref() {
                a.blur().ok();
            }
            self.canvas.blur().ok();
        }
        if self.embedded
            && let Ok(Some(parent)) = self.window.parent()
        {
            // Without this the host page's focus stays on the iframe element, and its keys
            // (PageDown, Space) still go to the explorer's now empty document.
            parent.focus().ok();
        }
    }

    // --- Page requests -------------------------------------------------------------------------

    async fn handle(self: Rc<Self>, request: PageRequest) {
        let result = match request {
            PageRequest::OpenSceneFile => {
                if let Some(p) = self.picker.borrow().as_ref() {
                    p.open();
                }
                Ok(())
            }
            PageRequest::ReadDroppedFile(file) => {
                let name = file.path().display().to_string();
                let text = file.bytes_async().await.and_then(files::text_of);
                self.with_app(|a| a.scene_file_loaded(&name, text));
                Ok(())
            }
            PageRequest::Download {
                file_name,
                mime,
                bytes,
            } => files::download(&self.window, &file_name, mime, &bytes)
                .map_err(|e| format!("Could not save {file_name}: {}", files::describe(&e))),
            PageRequest::DownloadImage {
                file_name,
                width,
                height,
                rgba,
            } => files::download_png(&self.window, &file_name, width, height, &rgba)
                .await
                .map_err(|e| format!("Could not save {file_name}: {}", files::describe(&e))),
            PageRequest::ShowTextView => self
                .show_text_view()
                .map_err(|e| format!("Could not show the text view: {}", files::describe(&e))),
            PageRequest::ReleaseFocus => {
                self.release_focus();
                Ok(())
            }
        };
        if let Err(text) = result {
            self.problem(text);
        }
    }

    // --- Text view -----------------------------------------------------------------------------

    fn text_view_open(&self) -> bool {
        self.text_view
            .try_borrow()
            .is_ok_and(|t| t.as_ref().is_some_and(text_view::TextView::is_open))
    }

    /// The trace, and the decimals and the theme the app shows it in.
    fn text_view_input(&self) -> (String, usize, &'static str) {
        self.read_app(|a| {
            let theme = match a.state.display.theme {
                ThemeChoice::System => "system",
                ThemeChoice::Light => "light",
                ThemeChoice::Dark => "dark",
            };
            (a.trace_json().to_owned(), a.state.display.decimals, theme)
        })
        .unwrap_or_else(|| (self.reported.borrow().trace.clone(), 2, "system"))
    }

    fn show_text_view(self: &Rc<Self>) -> Result<(), JsValue> {
        if self.text_view.borrow().is_none() {
            let w = Rc::downgrade(self);
            let view = text_view::TextView::new(&self.window, &self.document, move || {
                if let Some(s) = w.upgrade() {
                    s.close_text_view();
                }
            })?;
            self.text_view.replace(Some(view));
        }
        let (json, decimals, theme) = self.text_view_input();
        if let Some(view) = self.text_view.borrow().as_ref() {
            view.show(&json, decimals, theme)?;
        }
        self.set_app_inert(true);
        Ok(())
    }

    fn render_text_view(&self) {
        let (json, decimals, theme) = self.text_view_input();
        if let Some(view) = self.text_view.borrow().as_ref()
            && let Err(e) = view.render(&json, decimals, theme)
        {
            log::warn!("could not update the text view: {}", files::describe(&e));
        }
    }

    fn close_text_view(&self) {
        if let Some(view) = self.text_view.borrow().as_ref() {
            view.hide();
        }
        self.set_app_inert(false);
        focus_without_scroll(&self.canvas);
    }

    /// While the text view is open the explorer stays visible behind it but out of reach of Tab
    /// and the mouse, and a printout shows the tables instead of the canvas.
    fn set_app_inert(&self, inert: bool) {
        match self.focus_guard() {
            Some(g) => g.set_inert(inert),
            None => self.canvas.set_inert(inert),
        }
        if let Some(root) = self.document.document_element() {
            root.class_list()
                .toggle_with_force("wvp-text-view-open", inert)
                .ok();
        }
    }

    /// Stops everything this bridge started on the page.
    fn teardown(&self) {
        if let Some(id) = self.url_timer.take() {
            self.window.clear_timeout_with_handle(id);
        }
        self.url_write.replace(None);
        self.listeners.borrow_mut().clear();
        self.picker.replace(None);
        self.text_view.replace(None);
        self.subscribers.borrow_mut().clear();
        // Best effort: a page that replaced `window.wvp` itself keeps its own value.
        let current = js_sys::Reflect::get(&self.window, &JsValue::from_str(GLOBAL_NAME));
        if current.is_ok_and(|c| js_sys::Object::is(&c, &self.wvp)) {
            js_sys::Reflect::delete_property(&self.window, &JsValue::from_str(GLOBAL_NAME)).ok();
        }
    }
}

fn focus_without_scroll(e: &web_sys::HtmlElement) {
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    e.focus_with_options(&options).ok();
}
