//! The text view: the tab it is opened from as HTML outside the canvas, for screen readers,
//! Ctrl+F, selection and print: the tab's inputs with their values, the errors it shows, and
//! its tables and views as headings, captioned tables and lists.
//!
//! One child per tab ([`pipeline`], [`quaternions`], [`euler`], [`exercises`], [`notes`]), in
//! the shapes of [`html`]. They read the app's state and typed results, and call the core for
//! what a tab computes as it draws (as the trace is the core's); they only format: every number
//! goes through the app's own rounding ([`wvp_app::format`]) with the page's decimals and
//! decimal separator, so the two show the same digits. Text is always set as text, never
//! parsed as HTML.

mod euler;
mod exercises;
mod html;
mod notes;
mod pipeline;
mod quaternions;

use std::rc::Rc;

use wasm_bindgen::prelude::{JsCast as _, JsValue};
use wvp_app::{ExplorerApp, Tab, ThemeChoice};

use super::dom::{self, Listener, add};

/// The overlay: a title bar with Print and Close, and the tables below.
pub struct TextView {
    section: web_sys::HtmlElement,
    title: web_sys::HtmlElement,
    content: web_sys::Element,
    _listeners: Vec<Listener>,
}

impl TextView {
    /// Adds the (hidden) overlay to `doc`'s body; `on_close` runs when the user closes it with
    /// the button or Esc.
    ///
    /// # Errors
    /// When the document refuses an element or a listener.
    pub fn new(
        window: &web_sys::Window,
        doc: &web_sys::Document,
        on_close: impl Fn() + 'static,
    ) -> Result<Self, JsValue> {
        let section: web_sys::HtmlElement =
            dom::el(doc, "section", Some("text-view"), None)?.dyn_into()?;
        section.set_id("wvp-text-view");
        section.set_hidden(true);
        section.set_attribute("aria-labelledby", "wvp-text-view-title")?;
        let bar = add(&section, "div", Some("text-view-bar"), None)?;
        let title: web_sys::HtmlElement = add(&bar, "h1", None, Some("Text view"))?.dyn_into()?;
        title.set_id("wvp-text-view-title");
        // Focus lands on the title when the view opens, so a screen reader starts there.
        title.set_tab_index(-1);
        let print = add(&bar, "button", Some("print"), Some("Print"))?;
        print.set_attribute("type", "button")?;
        let close = add(&bar, "button", Some("close"), Some("Close"))?;
        close.set_attribute("type", "button")?;
        close.set_attribute("aria-keyshortcuts", "Escape")?;
        let content = add(&section, "div", Some("text-view-content"), None)?;
        doc.body()
            .ok_or_else(|| JsValue::from_str("no document body"))?
            .append_child(&section)?;

        let on_close = Rc::new(on_close);
        let close_button = Rc::clone(&on_close);
        let esc = Rc::clone(&on_close);
        let print_window = window.clone();
        let listeners = vec![
            Listener::new(&close, "click", false, move |_| close_button())?,
            Listener::new(&print, "click", false, move |_| {
                print_window.print().ok();
            })?,
            Listener::new(&section, "keydown", false, move |e| {
                if let Some(k) = e.dyn_ref::<web_sys::KeyboardEvent>()
                    && k.key() == "Escape"
                {
                    k.prevent_default();
                    esc();
                }
            })?,
        ];
        Ok(Self {
            section,
            title,
            content,
            _listeners: listeners,
        })
    }

    /// Whether the overlay is shown.
    pub fn is_open(&self) -> bool {
        !self.section.hidden()
    }

    /// Shows the overlay, with the focus on its title when it was hidden (fill it first with
    /// [`Self::render`]).
    pub fn open(&self) {
        let was_open = self.is_open();
        self.section.set_hidden(false);
        if !was_open {
            let options = web_sys::FocusOptions::new();
            options.set_prevent_scroll(true);
            self.title.focus_with_options(&options).ok();
        }
    }

    /// Hides the overlay.
    pub fn hide(&self) {
        self.section.set_hidden(true);
    }

    /// Replaces the content with the text of `app`'s tab, in the app's theme; `None` (the app
    /// is busy in a frame, or not running) says there is nothing to show yet.
    ///
    /// # Errors
    /// When the document refuses an element.
    pub fn render(&self, app: Option<&mut ExplorerApp>) -> Result<(), JsValue> {
        self.content.set_text_content(None);
        let c = &self.content;
        let Some(app) = app else {
            self.section.set_attribute("data-theme", "system")?;
            html::para(c, Some("text-view-error"), "There is nothing to show yet")?;
            return Ok(());
        };
        let theme = match app.state.display.theme {
            ThemeChoice::System => "system",
            ThemeChoice::Light => "light",
            ThemeChoice::Dark => "dark",
        };
        self.section.set_attribute("data-theme", theme)?;
        let tab = app.state.tab;
        self.section.set_attribute("data-tab", tab_id(tab))?;
        html::para(
            c,
            Some("text-view-tab"),
            &format!("The {} tab, as text", tab.label()),
        )?;
        let digits = app.state.display.digits();
        // The notice line's problem (a link not understood, a file refused) stands for the
        // whole page: first, as the app shows it under the tab bar.
        if let Some(n) = app.notice().filter(|n| n.problem) {
            html::para(c, Some("text-view-error"), &n.text)?;
        }
        match tab {
            Tab::Pipeline => pipeline::render(
                c,
                &pipeline::Pipeline {
                    scene: &app.state.scene,
                    trace: app.trace(),
                    steps: app.steps(),
                    observer_stop: app.state.views.stop,
                    digits,
                },
            ),
            Tab::Quaternions => quaternions::render(c, &app.state, digits),
            Tab::Euler => euler::render(c, &app.state, digits),
            Tab::Notes => notes::render(c, digits),
            Tab::Exercises => exercises::render(c, app, digits),
        }
    }
}

/// The tab's name in the page's address (`#tab=euler`), for styles and tests.
fn tab_id(tab: Tab) -> &'static str {
    match tab {
        Tab::Pipeline => "pipeline",
        Tab::Quaternions => "quaternions",
        Tab::Euler => "euler",
        Tab::Exercises => "exercises",
        Tab::Notes => "notes",
    }
}

impl Drop for TextView {
    fn drop(&mut self) {
        self.section.remove();
    }
}
