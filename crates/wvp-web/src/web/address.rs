//! The address bar: the state's fragment written back after an edit, and read on `hashchange`.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};

use super::{Shared, files, strip};

/// How long the address bar waits for the user to stop editing before it shows the new state:
/// `history.replaceState` on every keystroke of a number would be wasted work.
const URL_DELAY_MS: i32 = 250;

/// What the address bar shows and the timer that will update it.
#[derive(Default)]
pub(super) struct Address {
    /// The fragment the address bar holds (without `#`).
    shown: RefCell<String>,
    timer: Cell<Option<i32>>,
    write: RefCell<Option<Closure<dyn FnMut()>>>,
}

impl Address {
    /// The page was opened with `fragment` (without `#`) in its address.
    pub(super) fn opened_with(&self, fragment: &str) {
        fragment.clone_into(&mut self.shown.borrow_mut());
    }

    /// Cancels a pending write and drops the timer's callback.
    pub(super) fn stop(&self, window: &web_sys::Window) {
        self.cancel(window);
        self.write.replace(None);
    }

    fn cancel(&self, window: &web_sys::Window) {
        if let Some(id) = self.timer.take() {
            window.clear_timeout_with_handle(id);
        }
    }
}

impl Shared {
    /// The timer's callback, made once: it holds the bridge weakly.
    pub(super) fn install_url_writer(self: &Rc<Self>) {
        let weak = Rc::downgrade(self);
        self.address
            .write
            .replace(Some(Closure::<dyn FnMut()>::own_aborting(move || {
                if let Some(s) = weak.upgrade() {
                    s.write_url();
                }
            })));
    }

    pub(super) fn schedule_url_write(&self) {
        self.address.cancel(&self.window);
        if let Some(cb) = self.address.write.borrow().as_ref() {
            let id = self
                .window
                .set_timeout_with_callback_and_timeout_and_arguments_0(
                    cb.as_ref().unchecked_ref(),
                    URL_DELAY_MS,
                )
                .ok();
            self.address.timer.set(id);
        }
    }
    /// Puts the current state in the address bar, replacing (not adding) the history entry.
    fn write_url(&self) {
        self.address.timer.set(None);
        let fragment = self.reported.borrow().fragment.clone();
        if fragment == *self.address.shown.borrow() {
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
            Ok(()) => *self.address.shown.borrow_mut() = fragment,
            Err(e) => log::warn!("could not update the address: {}", files::describe(&e)),
        }
    }

    /// The user edited the fragment or went back in history: load what it says.
    pub(super) fn hash_changed(&self) {
        let location = self.window.location();
        let (Ok(hash), Ok(query)) = (location.hash(), location.search()) else {
            return;
        };
        let hash = strip(&hash, '#');
        if hash == *self.address.shown.borrow() {
            return;
        }
        self.address.cancel(&self.window);
        hash.clone_into(&mut self.address.shown.borrow_mut());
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
}
