//! `window.wvp`: the scene, the trace and the state for scripts, tests and course pages.

use std::cell::{Cell, RefCell};
use std::rc::{Rc, Weak};

use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};

use super::dom::{self, set};
use super::{Shared, files};

/// Name of the global object the page, the browser test and the measurement read.
const GLOBAL_NAME: &str = "wvp";

/// `window.wvp` and the callbacks subscribed to its `change` event.
pub(super) struct Global {
    /// `window.wvp`.
    wvp: js_sys::Object,
    subscribers: RefCell<Vec<(u32, js_sys::Function)>>,
    next_subscriber: Cell<u32>,
}

impl Default for Global {
    fn default() -> Self {
        Self {
            wvp: js_sys::Object::new(),
            subscribers: RefCell::new(Vec::new()),
            next_subscriber: Cell::new(1),
        }
    }
}

impl Global {
    pub(super) fn has_subscribers(&self) -> bool {
        !self.subscribers.borrow().is_empty()
    }

    /// `wvp.frameCount`, for tests that wait for frames.
    pub(super) fn set_frame_count(&self, n: f64) {
        set(&self.wvp, "frameCount", &JsValue::from_f64(n)).ok();
    }

    /// `wvp.firstFrameMs`, set in a microtask: it runs once the task that paints the first
    /// frame is over, so the time includes the paint.
    pub(super) fn set_first_frame_ms_after_paint(&self, window: &web_sys::Window) {
        let window = window.clone();
        let wvp = self.wvp.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let now = window.performance().map_or(f64::NAN, |p| p.now());
            if let Err(err) = set(&wvp, "firstFrameMs", &JsValue::from_f64(now)) {
                log::warn!("could not set window.{GLOBAL_NAME}.firstFrameMs: {err:?}");
            }
        });
    }

    /// Forgets the subscribers and removes `window.wvp`.
    pub(super) fn remove(&self, window: &web_sys::Window) {
        self.subscribers.borrow_mut().clear();
        // Best effort: a page that replaced `window.wvp` itself keeps its own value.
        let current = js_sys::Reflect::get(window, &JsValue::from_str(GLOBAL_NAME));
        if current.is_ok_and(|c| js_sys::Object::is(&c, &self.wvp)) {
            js_sys::Reflect::delete_property(window, &JsValue::from_str(GLOBAL_NAME)).ok();
        }
    }
}

impl Shared {
    /// Calls every `on('change')` callback with the scene just reported.
    pub(super) fn tell_subscribers(&self) {
        let scene = self.reported.borrow().scene.clone();
        let callbacks: Vec<js_sys::Function> = self
            .global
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

    /// Sets `window.wvp = { trace, getScene, setScene, on, state, notice, firstFrameMs,
    /// frameCount, exercise }`.
    pub(super) fn install_global(self: &Rc<Self>) -> Result<(), JsValue> {
        let w = Rc::downgrade(self);
        let getter = |f: fn(&Rc<Self>) -> JsValue| {
            let w = Weak::clone(&w);
            Closure::<dyn Fn() -> JsValue>::own_aborting(move || {
                w.upgrade().map_or(JsValue::UNDEFINED, |s| f(&s))
            })
            .into_js_value()
        };
        let wvp = &self.global.wvp;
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
        self.install_exercise(wvp)?;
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
        let id = self.global.next_subscriber.get();
        self.global.next_subscriber.set(id.wrapping_add(1));
        self.global.subscribers.borrow_mut().push((id, f));
        let w = Rc::downgrade(self);
        let unsubscribe = Closure::<dyn FnMut()>::own_aborting(move || {
            if let Some(s) = w.upgrade() {
                s.global.subscribers.borrow_mut().retain(|(i, _)| *i != id);
            }
        });
        Ok(unsubscribe.into_js_value())
    }
}
