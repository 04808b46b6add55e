//! The layer on the page (wasm32 only): applies the mirror's operations to a `<div>` over the
//! canvas, and turns what happens on its elements into AccessKit actions.
//!
//! The DOM objects live in a thread-local table (egui wants its plugins `Send + Sync`, and
//! browser objects are neither); the plugin's [`DomSink`] and the listeners find their layer
//! there by its key. The listeners sit on the layer itself (event delegation): one closure
//! per event type, not per element.
//!
//! - `apply`: the mirror's operations on the elements;
//! - `events`: the listeners, and what each event on an element asks of egui;
//! - `styles`: the layer's style sheet.

use std::cell::{Cell, RefCell};
use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use wasm_bindgen::prelude::{JsCast as _, JsValue};

use crate::Options;
use crate::mapping::{Kind, Tag};
use crate::mirror::{Mirror, Op};
use crate::plugin::{Sink, Switch, plugin};

mod apply;
mod events;
mod styles;

use apply::{box_style, set_field};
use events::Listener;
use styles::add_styles;

thread_local! {
    static LAYERS: RefCell<HashMap<u32, Rc<Layer>>> = RefCell::new(HashMap::new());
    static NEXT_KEY: Cell<u32> = const { Cell::new(1) };
}

fn layer(key: u32) -> Option<Rc<Layer>> {
    LAYERS.with(|l| l.borrow().get(&key).cloned())
}

/// The layer of one app: installed with [`install`], controlled through this handle.
#[derive(Clone)]
pub struct Handle {
    key: u32,
    switch: Switch,
}

impl Handle {
    /// Is the layer on?
    #[must_use]
    pub fn is_on(&self) -> bool {
        self.switch.is_on()
    }

    /// Turns the layer on (as `a11y=on` does: the keyboard focus stays where it is).
    pub fn turn_on(&self) {
        turn_on(self.key, false);
    }

    /// Turns the layer off and empties it; the turn-on button comes back.
    pub fn turn_off(&self) {
        if let Some(l) = layer(self.key) {
            let had_focus = l.contains_focus();
            self.switch.turn_off();
            l.clear();
            l.restore_canvas_tab_order();
            l.button.set_hidden(false);
            if had_focus {
                l.button.focus().ok();
            }
        }
    }

    /// Removes the button, the layer and its listeners from the page (the plugin stays
    /// registered, off).
    pub fn remove(&self) {
        self.switch.turn_off();
        if let Some(l) = LAYERS.with(|t| t.borrow_mut().remove(&self.key)) {
            l.listeners.borrow_mut().clear();
            l.restore_canvas_tab_order();
            l.root.remove();
            l.button.remove();
        }
    }
}

fn turn_on(key: u32, move_focus: bool) {
    if let Some(l) = layer(key) {
        l.switch.turn_on(move_focus);
        l.button.set_hidden(true);
        l.take_canvas_out_of_tab_order();
    }
}

/// Puts the turn-on button and the layer before `canvas` in its container (so they come first
/// in the tab order), injects the styles and registers the plugin with `ctx`.
///
/// # Errors
/// When the canvas has no parent element or no document, or the page refuses an element or a
/// listener.
pub fn install(
    ctx: &egui::Context,
    canvas: &web_sys::HtmlCanvasElement,
    options: Options,
) -> Result<Handle, JsValue> {
    let document = canvas
        .owner_document()
        .ok_or_else(|| JsValue::from_str("canvas without a document"))?;
    let parent = canvas
        .parent_element()
        .ok_or_else(|| JsValue::from_str("canvas without a parent element"))?;
    add_styles(&document)?;

    let key = NEXT_KEY.with(|k| {
        let v = k.get();
        k.set(v + 1);
        v
    });
    let prefix = format!("{}{key}-", options.id_prefix);

    let button: web_sys::HtmlElement = document.create_element("button")?.dyn_into()?;
    button.set_attribute("type", "button")?;
    button.set_class_name("eguia11y-turn-on");
    button.set_text_content(Some(&options.turn_on_label));
    let root: web_sys::HtmlElement = document.create_element("div")?.dyn_into()?;
    root.set_class_name("eguia11y-layer");
    parent.insert_before(&button, Some(canvas))?;
    parent.insert_before(&root, Some(canvas))?;

    let (plugin, switch) = plugin(ctx, &prefix, Box::new(DomSink { key }));
    let l = Rc::new(Layer {
        document,
        canvas: canvas.clone(),
        root,
        button,
        switch: switch.clone(),
        prefix,
        state: RefCell::new(State::default()),
        listeners: RefCell::new(Vec::new()),
        canvas_tabindex: RefCell::new(None),
    });
    l.listen(key)?;
    LAYERS.with(|t| t.borrow_mut().insert(key, l));
    ctx.add_plugin(plugin);
    let handle = Handle { key, switch };
    if options.start_on {
        handle.turn_on();
    }
    Ok(handle)
}

/// How often the layer looks whether the canvas moved, in milliseconds, when egui's root did
/// not change size.
const REFIT_MS: f64 = 1000.0;

/// The plugin's end: finds its layer by key.
struct DomSink {
    key: u32,
}

impl Sink for DomSink {
    fn apply(&mut self, ops: Vec<Op>, mirror: &Mirror, focus_first: bool) {
        let Some(l) = layer(self.key) else {
            return;
        };
        let root = mirror.root();
        let resized = ops
            .iter()
            .any(|op| matches!(op, Op::SetRect { id, .. } if Some(*id) == root));
        l.fit(resized);
        let mut active = l.document.active_element();
        for op in ops {
            if let Err(err) = l.apply(op, &mut active) {
                log::warn!("accessibility layer: {err:?}");
            }
        }
        l.resync();
        if focus_first {
            l.focus_first();
        }
    }
}

/// One mirrored element.
struct Mirrored {
    el: web_sys::HtmlElement,
    text: Option<web_sys::Text>,
    tag: Tag,
    kind: Kind,
    /// The value egui last reported (fields only).
    value: Option<String>,
}

#[derive(Default)]
struct State {
    elements: HashMap<u64, Mirrored>,
    /// Fields the user is typing in: egui's value does not overwrite them until committed.
    editing: HashSet<u64>,
    /// Fields just committed: shown egui's value after the next frame, whatever it is.
    resync: Vec<u64>,
    /// The node egui's focus is on.
    egui_focus: Option<u64>,
    /// The layer's box (left, top, width, height), to move it only when the canvas moves.
    fitted: (f64, f64, f64, f64),
    /// When the canvas's box was last read (`Date.now()`, milliseconds).
    fitted_at: f64,
}

struct Layer {
    document: web_sys::Document,
    canvas: web_sys::HtmlCanvasElement,
    root: web_sys::HtmlElement,
    button: web_sys::HtmlElement,
    switch: Switch,
    prefix: String,
    state: RefCell<State>,
    listeners: RefCell<Vec<Listener>>,
    /// While the layer is on: the canvas's `tabindex` attribute from before (`Some(None)`
    /// where it had none). The mirrored elements are the Tab stops then; the canvas would be
    /// one more after them, which Tab would cycle through egui's own focus.
    canvas_tabindex: RefCell<Option<Option<String>>>,
}

impl Layer {
    /// The layer is on: the canvas leaves the Tab order (a click still focuses it).
    fn take_canvas_out_of_tab_order(&self) {
        let mut saved = self.canvas_tabindex.borrow_mut();
        if saved.is_none() {
            *saved = Some(self.canvas.get_attribute("tabindex"));
            self.canvas.set_attribute("tabindex", "-1").ok();
        }
    }

    /// The layer is off: the canvas's `tabindex` is what it was.
    fn restore_canvas_tab_order(&self) {
        match self.canvas_tabindex.borrow_mut().take() {
            Some(Some(v)) => self.canvas.set_attribute("tabindex", &v).ok(),
            Some(None) => self.canvas.remove_attribute("tabindex").ok(),
            None => None,
        };
    }

    /// The layer covers the canvas: same offset parent (they are siblings), same box.
    ///
    /// Reading the canvas's box makes the browser lay out the page then and there when
    /// anything changed since its last layout (the frame's own writes, eframe's text agent),
    /// so the box is read only when egui's root changed size (`resized`: the canvas did) and
    /// otherwise at most once every [`REFIT_MS`], for a canvas that moved without resizing.
    fn fit(&self, resized: bool) {
        let now = js_sys::Date::now();
        match self.state.try_borrow_mut() {
            Ok(mut s) if resized || now - s.fitted_at >= REFIT_MS => s.fitted_at = now,
            _ => return,
        }
        let c = &self.canvas;
        let b = (
            f64::from(c.offset_left()),
            f64::from(c.offset_top()),
            f64::from(c.offset_width()),
            f64::from(c.offset_height()),
        );
        let Ok(mut s) = self.state.try_borrow_mut() else {
            return;
        };
        if s.fitted != b {
            s.fitted = b;
            self.root
                .style()
                .set_css_text(&box_style(b.0, b.1, b.2, b.3));
        }
    }

    /// Fields committed before this frame show egui's value again (it may have refused the
    /// typed text).
    fn resync(&self) {
        let Ok(mut s) = self.state.try_borrow_mut() else {
            return;
        };
        for id in std::mem::take(&mut s.resync) {
            if let Some(m) = s.elements.get(&id)
                && let Some(v) = &m.value
            {
                set_field(&m.el, v);
            }
        }
    }

    fn focus_first(&self) {
        let first = self
            .root
            .query_selector("button:not([tabindex='-1']),input:not([tabindex='-1']),textarea:not([tabindex='-1']),[tabindex='0']")
            .ok()
            .flatten()
            .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
        if let Some(e) = first {
            e.focus().ok();
        }
    }

    fn clear(&self) {
        if let Ok(mut s) = self.state.try_borrow_mut() {
            *s = State::default();
        }
        while let Some(c) = self.root.first_child() {
            if self.root.remove_child(&c).is_err() {
                break;
            }
        }
    }

    fn contains_focus(&self) -> bool {
        self.document
            .active_element()
            .is_some_and(|a| self.root.contains(Some(&a)))
    }

    fn is_active(&self, el: &web_sys::HtmlElement) -> bool {
        self.document
            .active_element()
            .is_some_and(|a| AsRef::<web_sys::Element>::as_ref(el) == &a)
    }
}
