//! The keyboard focus, as a good guest in an iframe keeps it.
//!
//! No focus taken on load, Tab and Esc leave, and the app is inert while the text view covers it.

use std::cell::RefCell;

use wasm_bindgen::prelude::JsCast as _;

use super::Shared;

/// Where the explorer sits and which of its elements can hold the focus.
pub(super) struct Focus {
    /// Inside an iframe (of any origin).
    embedded: bool,
    /// eframe's hidden text input, the canvas's sibling.
    text_agent: RefCell<Option<web_sys::HtmlElement>>,
    /// An empty element just after the explorer that Esc puts the focus on: out of the Tab
    /// order itself, it makes the next Tab go to the page's element after the explorer (or, in
    /// an iframe, the host page's element after the frame), not to the top of the page.
    end: RefCell<Option<web_sys::HtmlElement>>,
    /// The marker's `blur` listener, which takes it out of the Tab order again.
    end_blur: RefCell<Option<super::dom::Listener>>,
}

impl Focus {
    pub(super) fn new(window: &web_sys::Window) -> Self {
        // `window.top` is readable across origins; a top-level page is its own top.
        let embedded = window
            .top()
            .ok()
            .flatten()
            .is_some_and(|top| !js_sys::Object::is(&top, window));
        Self {
            embedded,
            text_agent: RefCell::new(None),
            end: RefCell::new(None),
            end_blur: RefCell::new(None),
        }
    }
}

impl Shared {
    /// The element to make inert while eframe starts: the canvas's container, unless that is
    /// the whole body (a page without one keeps eframe's focus, and [`Self::settle_focus`] takes
    /// it back).
    pub(super) fn focus_guard(&self) -> Option<web_sys::HtmlElement> {
        let parent = self.canvas.parent_element()?;
        let tag = parent.tag_name();
        if tag.eq_ignore_ascii_case("body") || tag.eq_ignore_ascii_case("html") {
            return None;
        }
        parent.dyn_into().ok()
    }

    /// Once eframe runs: a guest gives the keyboard back to its host page, a page of its own
    /// keeps it on the canvas.
    pub(super) fn settle_focus(&self) {
        let agent = self
            .canvas
            .next_element_sibling()
            .filter(|e| e.tag_name().eq_ignore_ascii_case("input"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
        if let Some(a) = &agent {
            // Tab reaches the explorer through its canvas only, never a hidden input.
            a.set_tab_index(-1);
            // It holds the focus while egui edits text: a screen reader names it then, and a
            // form field must have a name (WCAG 4.1.2). Typing and IME are unchanged.
            a.set_attribute("aria-label", "Text entry of the explorer")
                .ok();
        }
        let after = agent
            .as_ref()
            .map_or_else(|| self.canvas.clone().into(), |a| a.clone().into());
        self.focus.text_agent.replace(agent);
        self.focus.end.replace(self.end_marker(&after));

        if self.focus.embedded {
            // A guest takes the keyboard only when the user clicks or tabs into it.
            if let Some(a) = self.focus.text_agent.borrow().as_ref() {
                a.blur().ok();
            }
        } else {
            // The page is the explorer: keys work at once, as eframe intends.
            focus_without_scroll(&self.canvas);
        }
    }

    /// Whether the keyboard focus is on the explorer (its canvas or eframe's text input).
    fn has_focus(&self) -> bool {
        let Some(active) = self.document.active_element() else {
            return false;
        };
        let canvas: &web_sys::Element = self.canvas.as_ref();
        &active == canvas
            || self
                .focus
                .text_agent
                .borrow()
                .as_ref()
                .is_some_and(|a| AsRef::<web_sys::Element>::as_ref(a) == &active)
    }

    /// Tab past the last control, or Shift+Tab past the first, leaves the explorer: the event
    /// is kept from eframe, so the browser moves the focus to the page's next element.
    pub(super) fn key_down(&self, e: &web_sys::KeyboardEvent) {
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

    /// The element Esc leaves the focus on, made once just after `after` (the text input or
    /// the canvas); `None` where the page has no room for it.
    fn end_marker(&self, after: &web_sys::Element) -> Option<web_sys::HtmlElement> {
        let end: web_sys::HtmlElement =
            self.document.create_element("span").ok()?.dyn_into().ok()?;
        end.set_class_name("wvp-focus-end");
        // Out of the Tab order, but in it while it has the focus: Chromium moves on from an
        // element outside the order to the frame's first control, not past the frame.
        end.set_tab_index(-1);
        after.after_with_node_1(&end).ok()?;
        let marker = end.clone();
        let blur = super::dom::Listener::new(end.as_ref(), "blur", false, move |_| {
            marker.set_tab_index(-1);
        })
        .ok()?;
        self.focus.end_blur.replace(Some(blur));
        Some(end)
    }

    /// Esc with no control focused: the keyboard leaves the explorer, so that the next Tab goes
    /// to the element after it (in a host page: after the frame), Shift+Tab back into it.
    pub(super) fn release_focus(&self) {
        if !self.has_focus() {
            return;
        }
        if let Some(end) = self.focus.end.borrow().as_ref() {
            end.set_tab_index(0);
            focus_without_scroll(end);
            if self.has_focus() {
                // The marker could not take it (removed by the page): blur as before.
                self.canvas.blur().ok();
            }
            return;
        }
        if let Some(a) = self.focus.text_agent.borrow().as_ref() {
            a.blur().ok();
        }
        self.canvas.blur().ok();
    }

    /// Removes the Esc marker from the page (the explorer is stopped).
    pub(super) fn remove_end_marker(&self) {
        self.focus.end_blur.take();
        if let Some(end) = self.focus.end.take() {
            end.remove();
        }
    }

    /// A pointer is pressed: tells the app whether it is a finger, before eframe reports the
    /// press (see `wvp_app::page::TouchGate`).
    pub(super) fn pointer_down(&self, e: &web_sys::PointerEvent) {
        if let Some(ctx) = self.ctx.borrow().as_ref() {
            wvp_app::page::set_touch_pointer(ctx, e.pointer_type() == "touch");
        }
    }

    /// While the text view is open the explorer stays visible behind it but out of reach of Tab
    /// and the mouse, and a printout shows the tables instead of the canvas.
    pub(super) fn set_app_inert(&self, inert: bool) {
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
}

/// Focuses `e` without scrolling the page to it (a guest must not move its host page).
pub(super) fn focus_without_scroll(e: &web_sys::HtmlElement) {
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    e.focus_with_options(&options).ok();
}
