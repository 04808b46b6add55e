//! The app's requests to its page: the file picker, dropped files, downloads and the text view.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::JsValue;
use wvp_app::PageRequest;

use super::focus::focus_without_scroll;
use super::text_view;
use super::{Shared, files};

/// What the requests opened on the page: kept to be reused, and closed with the bridge.
#[derive(Default)]
pub(super) struct Requests {
    picker: RefCell<Option<files::Picker>>,
    text_view: RefCell<Option<text_view::TextView>>,
}

impl Requests {
    /// Removes the picker's input and the text view from the page.
    pub(super) fn close(&self) {
        self.picker.replace(None);
        self.text_view.replace(None);
    }
}

impl Shared {
    /// The hidden file input behind "Open scene file": its choice is loaded into the app.
    pub(super) fn install_picker(self: &Rc<Self>) -> Result<(), JsValue> {
        let picked = Rc::downgrade(self);
        let picker = files::Picker::new(&self.document, move |file| {
            if let Some(s) = picked.upgrade() {
                wasm_bindgen_futures::spawn_local(async move {
                    let name = file.name();
                    let text = files::bytes_of(&file).await.and_then(files::text_of);
                    s.with_app(|a| a.scene_file_loaded(&name, text));
                });
            }
        })?;
        self.requests.picker.replace(Some(picker));
        Ok(())
    }

    /// Does what the app asked for from inside a frame; a failure shows in the notice line.
    pub(super) async fn handle(self: Rc<Self>, request: PageRequest) {
        let result = match request {
            PageRequest::OpenSceneFile => {
                if let Some(p) = self.requests.picker.borrow().as_ref() {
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

    pub(super) fn text_view_open(&self) -> bool {
        self.requests
            .text_view
            .try_borrow()
            .is_ok_and(|t| t.as_ref().is_some_and(text_view::TextView::is_open))
    }

    /// Fills the text view with the app's tab, in the decimals and the theme the app shows it
    /// in, then opens it when `open`.
    fn fill_text_view(&self, open: bool) -> Result<(), JsValue> {
        let views = self.requests.text_view.borrow();
        let Some(view) = views.as_ref() else {
            return Ok(());
        };
        self.read_app(|a| view.render(Some(a)))
            .unwrap_or_else(|| view.render(None))?;
        // With the app released: moving the focus makes eframe's handlers run, and they need it.
        if open {
            view.open();
        }
        Ok(())
    }

    fn show_text_view(self: &Rc<Self>) -> Result<(), JsValue> {
        if self.requests.text_view.borrow().is_none() {
            let w = Rc::downgrade(self);
            let view = text_view::TextView::new(&self.window, &self.document, move || {
                if let Some(s) = w.upgrade() {
                    s.close_text_view();
                }
            })?;
            self.requests.text_view.replace(Some(view));
        }
        self.fill_text_view(true)?;
        self.set_app_inert(true);
        Ok(())
    }

    pub(super) fn render_text_view(&self) {
        if let Err(e) = self.fill_text_view(false) {
            log::warn!("could not update the text view: {}", files::describe(&e));
        }
    }

    fn close_text_view(&self) {
        if let Some(view) = self.requests.text_view.borrow().as_ref() {
            view.hide();
        }
        self.set_app_inert(false);
        focus_without_scroll(&self.canvas);
    }
}
