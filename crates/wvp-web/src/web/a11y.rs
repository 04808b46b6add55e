//! The screen reader layer (`egui-a11y-dom`) on the explorer's page, and `window.wvp.a11y`.
//!
//! The layer is off until the reader presses the visually hidden "Turn on screen reader
//! support" button (the first stop of the explorer's tab order) or the page is opened with
//! `a11y=on` in its query. `wvp.a11y.on()`, `off()` and `isOn()` are for tests and host pages.

use std::cell::RefCell;
use std::rc::{Rc, Weak};

use eframe::egui;
use wasm_bindgen::prelude::{Closure, JsValue};

use super::Shared;
use super::dom::set;

/// The layer's handle, once the app has started.
#[derive(Default)]
pub(super) struct A11y {
    handle: RefCell<Option<egui_a11y_dom::Handle>>,
}

/// Whether the page's query (`location.search`) asks for the layer at start: `a11y=on`.
pub(super) fn asked_on(query: &str) -> bool {
    query
        .strip_prefix('?')
        .unwrap_or(query)
        .split('&')
        .any(|p| p == "a11y=on")
}

impl Shared {
    /// Puts the layer before the canvas and registers its plugin with eframe's context (from
    /// the app creator, before the first frame).
    pub(super) fn install_a11y(&self, ctx: &egui::Context, query: &str) {
        let options = egui_a11y_dom::Options {
            start_on: asked_on(query),
            id_prefix: "wvp-a11y-".to_owned(),
            ..egui_a11y_dom::Options::default()
        };
        match egui_a11y_dom::install(ctx, &self.canvas, options) {
            Ok(h) => {
                if let Some(old) = self.a11y.handle.replace(Some(h)) {
                    old.remove();
                }
            }
            Err(err) => log::warn!("no screen reader layer: {err:?}"),
        }
    }

    /// `window.wvp.a11y = { on, off, isOn }`, once `window.wvp` is there.
    pub(super) fn install_a11y_global(self: &Rc<Self>) -> Result<(), JsValue> {
        let wvp = js_sys::Reflect::get(&self.window, &JsValue::from_str("wvp"))?;
        let api = js_sys::Object::new();
        let w = Rc::downgrade(self);
        let call = |f: fn(&egui_a11y_dom::Handle) -> JsValue| {
            let w = Weak::clone(&w);
            Closure::<dyn Fn() -> JsValue>::own_aborting(move || {
                w.upgrade()
                    .and_then(|s| s.a11y.handle.borrow().as_ref().map(f))
                    .unwrap_or(JsValue::UNDEFINED)
            })
            .into_js_value()
        };
        set(
            &api,
            "on",
            &call(|h| {
                h.turn_on();
                JsValue::TRUE
            }),
        )?;
        set(
            &api,
            "off",
            &call(|h| {
                h.turn_off();
                JsValue::FALSE
            }),
        )?;
        set(&api, "isOn", &call(|h| h.is_on().into()))?;
        set(&wvp, "a11y", &api)
    }

    /// Takes the layer off the page.
    pub(super) fn remove_a11y(&self) {
        if let Some(h) = self.a11y.handle.take() {
            h.remove();
        }
    }
}
