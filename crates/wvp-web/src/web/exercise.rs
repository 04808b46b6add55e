//! `window.wvp.exercise`: the Exercises tab for host pages and the SCORM shim: `topics()`,
//! `start(topicId, seed)`, `question()`, `submit(answer)` and `on('change', callback)`, called
//! with the report after every check (the page's Check button or `submit`).

use std::cell::{Cell, RefCell};
use std::rc::{Rc, Weak};

use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};
use wvp_core::exercise::{Answer, Topic};

use super::dom::{self, set};
use super::{Shared, files};

/// The callbacks subscribed to `wvp.exercise.on('change')`.
#[derive(Default)]
pub(super) struct Subscribers {
    list: RefCell<Vec<(u32, js_sys::Function)>>,
    next: Cell<u32>,
}

impl Subscribers {
    pub(super) fn clear(&self) {
        self.list.borrow_mut().clear();
    }
}

/// `{ ok: false, error }`.
fn failure(error: &str) -> JsValue {
    let answer = js_sys::Object::new();
    set(&answer, "ok", &JsValue::FALSE).ok();
    set(&answer, "error", &error.into()).ok();
    answer.into()
}

/// A value made in Rust, as the JavaScript object of its JSON.
fn to_js(value: &impl serde::Serialize) -> JsValue {
    serde_json::to_string(value)
        .ok()
        .and_then(|t| js_sys::JSON::parse(&t).ok())
        .unwrap_or(JsValue::NULL)
}

/// A seed from JavaScript: a whole number from 0 to 2⁵³ (or its text).
fn seed_of(v: &JsValue) -> Result<u64, String> {
    let n = v
        .as_f64()
        .or_else(|| v.as_string().and_then(|s| s.trim().parse().ok()));
    match n {
        Some(n) if n.fract() == 0.0 && (0.0..=9_007_199_254_740_992.0).contains(&n) => {
            #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // whole, 0 to 2⁵³
            let seed = n as u64;
            Ok(seed)
        }
        _ => Err("start(topicId, seed): the seed is a whole number from 0 up".into()),
    }
}

impl Shared {
    /// Sets `wvp.exercise = { topics, start, question, submit, on }`.
    pub(super) fn install_exercise(self: &Rc<Self>, wvp: &js_sys::Object) -> Result<(), JsValue> {
        let api = js_sys::Object::new();
        let topics = Closure::<dyn Fn() -> JsValue>::own_aborting(|| {
            let list = js_sys::Array::new();
            for t in Topic::ALL {
                let o = js_sys::Object::new();
                set(&o, "id", &t.id().into()).ok();
                set(&o, "title", &t.title().into()).ok();
                list.push(&o);
            }
            list.into()
        });
        set(&api, "topics", &topics.into_js_value())?;
        let w = Rc::downgrade(self);
        let ws = Weak::clone(&w);
        let start =
            Closure::<dyn Fn(JsValue, JsValue) -> JsValue>::own_aborting(move |id, seed| {
                ws.upgrade()
                    .map_or(JsValue::UNDEFINED, |s| s.exercise_start(&id, &seed))
            });
        set(&api, "start", &start.into_js_value())?;
        let wq = Weak::clone(&w);
        let question = Closure::<dyn Fn() -> JsValue>::own_aborting(move || {
            wq.upgrade().map_or(JsValue::NULL, |s| {
                s.read_app(|a| a.exercise_question().map(to_js))
                    .flatten()
                    .unwrap_or(JsValue::NULL)
            })
        });
        set(&api, "question", &question.into_js_value())?;
        let wa = Weak::clone(&w);
        let submit = Closure::<dyn Fn(JsValue) -> JsValue>::own_aborting(move |answer| {
            wa.upgrade()
                .map_or(JsValue::UNDEFINED, |s| s.exercise_submit(&answer))
        });
        set(&api, "submit", &submit.into_js_value())?;
        let wo = Weak::clone(&w);
        let on = Closure::<dyn Fn(JsValue, JsValue) -> Result<JsValue, JsValue>>::own_aborting(
            move |name, callback| match wo.upgrade() {
                Some(s) => s.exercise_subscribe(&name, callback),
                None => Err(dom::error("the explorer has stopped")),
            },
        );
        set(&api, "on", &on.into_js_value())?;
        set(wvp, "exercise", &api)
    }

    fn exercise_start(&self, id: &JsValue, seed: &JsValue) -> JsValue {
        let Some(id) = id.as_string() else {
            return failure("start(topicId, seed): the topic is its id, e.g. 'world_matrix'");
        };
        let seed = match seed_of(seed) {
            Ok(s) => s,
            Err(e) => return failure(&e),
        };
        match self.with_app(|a| a.exercise_start(&id, seed)) {
            None => failure("the explorer is not running"),
            Some(Err(e)) => failure(&e),
            Some(Ok(())) => {
                let answer = js_sys::Object::new();
                set(&answer, "ok", &JsValue::TRUE).ok();
                answer.into()
            }
        }
    }

    fn exercise_submit(&self, answer: &JsValue) -> JsValue {
        let text = js_sys::JSON::stringify(answer)
            .ok()
            .and_then(|t| t.as_string())
            .unwrap_or_default();
        let answer: Answer = match serde_json::from_str(&text) {
            Ok(a) => a,
            Err(e) => {
                return failure(&format!(
                    "submit(answer): the answer is {{ partId: [numbers] | 'choice' | ['a', …] }}: {e}"
                ));
            }
        };
        match self.with_app(|a| a.exercise_submit(&answer)) {
            None => failure("the explorer is not running"),
            Some(None) => failure("there is no exercise: call start(topicId, seed) first"),
            Some(Some(report)) => to_js(&report),
        }
    }

    /// The app's hook after every check: the subscribers hear of it after the frame (or the
    /// `submit` call), since a callback may call back into the app.
    pub(super) fn exercise_checked(self: &Rc<Self>, report: &str) {
        if self.exercise.list.borrow().is_empty() {
            return;
        }
        let s = Rc::clone(self);
        let report = report.to_owned();
        wasm_bindgen_futures::spawn_local(async move {
            let callbacks: Vec<js_sys::Function> = s
                .exercise
                .list
                .borrow()
                .iter()
                .map(|(_, f)| f.clone())
                .collect();
            for f in callbacks {
                // Each callback gets its own object: one cannot change what the next one sees.
                let Ok(value) = js_sys::JSON::parse(&report) else {
                    return;
                };
                if let Err(e) = f.call1(&JsValue::NULL, &value) {
                    log::error!(
                        "a wvp.exercise.on('change') callback threw: {}",
                        files::describe(&e)
                    );
                }
            }
        });
    }

    fn exercise_subscribe(
        self: &Rc<Self>,
        name: &JsValue,
        callback: JsValue,
    ) -> Result<JsValue, JsValue> {
        if name.as_string().as_deref() != Some("change") {
            return Err(dom::error(
                "wvp.exercise.on: the only event is 'change' (called with the report of each check)",
            ));
        }
        let f: js_sys::Function = callback
            .dyn_into()
            .map_err(|_| dom::error("wvp.exercise.on: the second argument must be a function"))?;
        let id = self.exercise.next.get().wrapping_add(1);
        self.exercise.next.set(id);
        self.exercise.list.borrow_mut().push((id, f));
        let w = Rc::downgrade(self);
        let unsubscribe = Closure::<dyn FnMut()>::own_aborting(move || {
            if let Some(s) = w.upgrade() {
                s.exercise.list.borrow_mut().retain(|(i, _)| *i != id);
            }
        });
        Ok(unsubscribe.into_js_value())
    }
}
