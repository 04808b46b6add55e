//! The layer on the page (wasm32 only): applies the mirror's operations to a `<div>` over the
//! canvas, and turns what happens on its elements into AccessKit actions.
//!
//! The DOM objects live in a thread-local table (egui wants its plugins `Send + Sync`, and
//! browser objects are neither); the plugin's [`DomSink`] and the listeners find their layer
//! there by its key. The listeners sit on the layer itself (event delegation): one closure
//! per event type, not per element.

use std::cell::{Cell, RefCell};
use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use accesskit::{Action, ActionData};
use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};

use crate::Options;
use crate::mapping::{Kind, Tag, parse_number};
use crate::mirror::{Mirror, Op};
use crate::plugin::{Sink, Switch, plugin};

/// The layer's styles: one sheet per document. The mirrored elements are transparent and take
/// no pointer events; their focus ring (white inside black, at least 3:1 on any background) is
/// the one thing they draw. The turn-on button is visually hidden until focused.
const CSS: &str = "\
.eguia11y-layer{position:absolute;overflow:clip;pointer-events:none;z-index:1;margin:0;padding:0}\
.eguia11y-layer *{position:absolute;box-sizing:border-box;margin:0;padding:0;border:0;\
background:transparent;color:transparent;font:12px/1.2 sans-serif;white-space:nowrap;\
caret-color:transparent;appearance:none;-webkit-appearance:none;outline:none;\
pointer-events:none;min-width:0;min-height:0;resize:none}\
.eguia11y-layer *:focus{outline:3px solid #fff;outline-offset:0;box-shadow:0 0 0 5px #000}\
.eguia11y-turn-on{position:absolute;width:1px;height:1px;overflow:hidden;clip-path:inset(50%);\
white-space:nowrap;margin:0;padding:0;border:0}\
.eguia11y-turn-on:focus{position:fixed;z-index:2;top:.5rem;left:.5rem;width:auto;height:auto;\
overflow:visible;clip-path:none;padding:.5em 1em;background:#fff;color:#000;\
border:2px solid #000;font:16px/1.2 sans-serif;outline:3px solid #0b57d0;outline-offset:2px}\
";

thread_local! {
    static LAYERS: RefCell<HashMap<u32, Rc<Layer>>> = RefCell::new(HashMap::new());
    static NEXT_KEY: Cell<u32> = const { Cell::new(1) };
    static STYLED: RefCell<Vec<web_sys::Document>> = const { RefCell::new(Vec::new()) };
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

/// The styles as a constructed sheet (`document.adoptedStyleSheets`), which a strict
/// Content-Security-Policy (`style-src 'self'`) allows, or a `<style>` element where the
/// browser has no constructed sheets.
fn add_styles(document: &web_sys::Document) -> Result<(), JsValue> {
    if STYLED.with(|s| s.borrow().iter().any(|d| d == document)) {
        return Ok(());
    }
    let get = |t: &JsValue, k: &str| js_sys::Reflect::get(t, &JsValue::from_str(k));
    let constructed = (|| -> Result<(), JsValue> {
        let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
        let ctor: js_sys::Function = get(&window, "CSSStyleSheet")?.dyn_into()?;
        let sheet = js_sys::Reflect::construct(&ctor, &js_sys::Array::new())?;
        let replace: js_sys::Function = get(&sheet, "replaceSync")?.dyn_into()?;
        replace.call1(&sheet, &JsValue::from_str(CSS))?;
        let adopted: js_sys::Array = get(document, "adoptedStyleSheets")?.dyn_into()?;
        let sheets = adopted.concat(&js_sys::Array::of1(&sheet));
        js_sys::Reflect::set(document, &JsValue::from_str("adoptedStyleSheets"), &sheets)?;
        Ok(())
    })();
    if constructed.is_err() {
        let style = document.create_element("style")?;
        style.set_text_content(Some(CSS));
        let head = document
            .head()
            .map(web_sys::Element::from)
            .or_else(|| document.document_element())
            .ok_or_else(|| JsValue::from_str("no head"))?;
        head.append_child(&style)?;
    }
    STYLED.with(|s| s.borrow_mut().push(document.clone()));
    Ok(())
}

/// The plugin's end: finds its layer by key.
struct DomSink {
    key: u32,
}

impl Sink for DomSink {
    fn apply(&mut self, ops: Vec<Op>, _mirror: &Mirror, focus_first: bool) {
        let Some(l) = layer(self.key) else {
            return;
        };
        l.fit();
        for op in ops {
            if let Err(err) = l.apply(op) {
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
    fn fit(&self) {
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
            let style = self.root.style();
            for (k, v) in [("left", b.0), ("top", b.1), ("width", b.2), ("height", b.3)] {
                style.set_property(k, &format!("{v}px")).ok();
            }
        }
    }

    fn apply(&self, op: Op) -> Result<(), JsValue> {
        let Ok(mut s) = self.state.try_borrow_mut() else {
            return Err(JsValue::from_str("the layer's state is busy"));
        };
        match op {
            Op::Create {
                id,
                dom_id,
                element,
            } => {
                let el: web_sys::HtmlElement = self
                    .document
                    .create_element(element.tag.name())?
                    .dyn_into()?;
                el.set_id(&dom_id);
                for (name, value) in &element.attrs {
                    el.set_attribute(name, value)?;
                }
                if matches!(element.tag, Tag::Input | Tag::TextArea) {
                    el.set_attribute("autocomplete", "off")?;
                    el.set_attribute("spellcheck", "false")?;
                }
                let text = match &element.text {
                    Some(t) => {
                        let node = self.document.create_text_node(t);
                        el.append_child(&node)?;
                        Some(node)
                    }
                    None => None,
                };
                if let Some(v) = &element.value {
                    set_field(&el, v);
                }
                let old = s.elements.insert(
                    id,
                    Mirrored {
                        el,
                        text,
                        tag: element.tag,
                        kind: element.kind,
                        value: element.value,
                    },
                );
                // Removing an element may fire focus events, whose handlers read the state.
                drop(s);
                if let Some(old) = old {
                    old.el.remove();
                }
            }
            Op::SetAttr { id, name, value } => {
                if let Some(m) = s.elements.get(&id) {
                    m.el.set_attribute(name, &value)?;
                }
            }
            Op::RemoveAttr { id, name } => {
                if let Some(m) = s.elements.get(&id) {
                    m.el.remove_attribute(name)?;
                }
            }
            Op::SetText { id, text } => {
                if let Some(m) = s.elements.get_mut(&id) {
                    match (text, &m.text) {
                        (Some(t), Some(node)) => node.set_data(&t),
                        (Some(t), None) => {
                            let node = self.document.create_text_node(&t);
                            m.el.insert_before(&node, m.el.first_child().as_ref())?;
                            m.text = Some(node);
                        }
                        (None, Some(node)) => {
                            node.remove();
                            m.text = None;
                        }
                        (None, None) => {}
                    }
                }
            }
            Op::SetValue { id, value } => {
                let editing = s.editing.contains(&id);
                if let Some(m) = s.elements.get_mut(&id) {
                    m.value = Some(value.clone());
                    let active = self.document.active_element();
                    let is_active = active
                        .as_ref()
                        .is_some_and(|a| AsRef::<web_sys::Element>::as_ref(&m.el) == a);
                    if !(editing && is_active) {
                        set_field(&m.el, &value);
                    }
                }
            }
            Op::SetKind { id, kind } => {
                if let Some(m) = s.elements.get_mut(&id) {
                    m.kind = kind;
                }
            }
            Op::SetRect { id, rect } => {
                if let Some(m) = s.elements.get(&id) {
                    let style = m.el.style();
                    for (k, v) in [
                        ("left", rect.left),
                        ("top", rect.top),
                        ("width", rect.width),
                        ("height", rect.height),
                    ] {
                        style.set_property(k, &format!("{v}px"))?;
                    }
                }
            }
            Op::Move { id, parent, before } => {
                let Some(el) = s.elements.get(&id).map(|m| m.el.clone()) else {
                    return Ok(());
                };
                let parent: web_sys::Node = match parent {
                    Some(p) => match s.elements.get(&p) {
                        Some(m) => m.el.clone().into(),
                        None => return Ok(()),
                    },
                    None => self.root.clone().into(),
                };
                let before: Option<web_sys::Node> = before
                    .and_then(|b| s.elements.get(&b))
                    .map(|m| m.el.clone().into())
                    .filter(|b: &web_sys::Node| b.parent_node().as_ref() == Some(&parent));
                drop(s);
                // Moving the focused element takes the focus from it: it gets it back.
                let had_focus = self.is_active(&el);
                parent.insert_before(&el, before.as_ref())?;
                if had_focus && !self.is_active(&el) {
                    focus_without_scroll(&el);
                }
            }
            Op::Remove { id } => {
                let m = s.elements.remove(&id);
                s.editing.remove(&id);
                drop(s);
                if let Some(m) = m {
                    m.el.remove();
                }
            }
            Op::Focus { id } => {
                s.egui_focus = id;
                let target = id.and_then(|i| s.elements.get(&i)).map(|m| m.el.clone());
                drop(s);
                // egui moved its focus: the DOM's follows, if the user is in the layer.
                if let Some(el) = target
                    && self.contains_focus()
                    && !self.is_active(&el)
                {
                    focus_without_scroll(&el);
                }
            }
        }
        Ok(())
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

    /// The mirrored node an event happened on.
    fn target(&self, e: &web_sys::Event) -> Option<(u64, web_sys::HtmlElement, Tag, Kind)> {
        let t: web_sys::Element = e.target()?.dyn_into().ok()?;
        let el: web_sys::HtmlElement = t
            .closest(&format!("[id^=\"{}\"]", self.prefix))
            .ok()??
            .dyn_into()
            .ok()?;
        let id: u64 = el.id().strip_prefix(&self.prefix)?.parse().ok()?;
        // Events that the layer's own changes fire (a focused element removed) find the state
        // busy: they are dropped, never a panic.
        let s = self.state.try_borrow().ok()?;
        let m = s.elements.get(&id)?;
        Some((id, el, m.tag, m.kind))
    }

    fn listen(&self, key: u32) -> Result<(), JsValue> {
        let target: &web_sys::EventTarget = self.root.as_ref();
        let mut ls = self.listeners.borrow_mut();
        for name in ["click", "keydown", "input", "change", "focusin", "focusout"] {
            ls.push(Listener::new(target, name, move |e| {
                if let Some(l) = layer(key) {
                    l.on_event(name, &e);
                }
            })?);
        }
        ls.push(Listener::new(self.button.as_ref(), "click", move |_| {
            turn_on(key, true);
        })?);
        Ok(())
    }

    fn on_event(&self, name: &str, e: &web_sys::Event) {
        if name == "focusout" {
            let next = e
                .dyn_ref::<web_sys::FocusEvent>()
                .and_then(web_sys::FocusEvent::related_target)
                .and_then(|t| t.dyn_into::<web_sys::Node>().ok());
            if !next.is_some_and(|n| self.root.contains(Some(&n))) {
                self.switch.set_layer_focused(false);
            }
        }
        let Some((id, el, tag, kind)) = self.target(e) else {
            return;
        };
        let sw = &self.switch;
        match name {
            "click" if kind == Kind::Clickable => sw.action(id, Action::Click, None),
            "focusin" => {
                sw.set_layer_focused(true);
                let already = self
                    .state
                    .try_borrow()
                    .map_or(true, |s| s.egui_focus == Some(id));
                if !already {
                    sw.action(id, Action::Focus, None);
                    sw.action(id, Action::ScrollIntoView, None);
                }
            }
            "input" => {
                if let Ok(mut s) = self.state.try_borrow_mut() {
                    s.editing.insert(id);
                }
                if kind == Kind::Text {
                    let v = field(&el);
                    sw.action(id, Action::SetValue, Some(ActionData::Value(v.into())));
                }
            }
            "change" => self.commit(id, &el, kind, false),
            "keydown" => {
                let Some(k) = e.dyn_ref::<web_sys::KeyboardEvent>() else {
                    return;
                };
                if k.ctrl_key() || k.alt_key() || k.meta_key() {
                    return;
                }
                let key = k.key();
                let handled = match (kind, key.as_str()) {
                    (Kind::Clickable, "Enter" | " ") if tag != Tag::Button => {
                        sw.action(id, Action::Click, None);
                        true
                    }
                    (Kind::Range, "ArrowUp" | "ArrowRight" | "PageUp")
                    | (Kind::Number, "ArrowUp") => {
                        sw.action(id, Action::Increment, None);
                        true
                    }
                    (Kind::Range, "ArrowDown" | "ArrowLeft" | "PageDown")
                    | (Kind::Number, "ArrowDown") => {
                        sw.action(id, Action::Decrement, None);
                        true
                    }
                    (Kind::Range, "Home" | "End") => {
                        let attr = if key == "Home" {
                            "aria-valuemin"
                        } else {
                            "aria-valuemax"
                        };
                        if let Some(v) = el.get_attribute(attr).and_then(|v| v.parse().ok()) {
                            sw.action(id, Action::SetValue, Some(ActionData::NumericValue(v)));
                        }
                        true
                    }
                    (Kind::Number | Kind::Text, "Enter") if tag == Tag::Input => {
                        self.commit(id, &el, kind, true);
                        true
                    }
                    // Other keys on a control that is no field go to egui, whose focus is on
                    // that widget: a custom widget's own keys (a 3D view's orbit) work from the
                    // layer too. Tab stays the browser's; Enter and Space are the click above
                    // (or the native button's), not a second one in egui.
                    (Kind::Clickable | Kind::Static, _)
                        if !matches!(key.as_str(), "Tab" | "Enter" | " ") =>
                    {
                        if let Some(egui_key) = egui::Key::from_name(&key) {
                            for pressed in [true, false] {
                                sw.event(egui::Event::Key {
                                    key: egui_key,
                                    physical_key: None,
                                    pressed,
                                    repeat: false,
                                    modifiers: modifiers(k),
                                });
                            }
                        }
                        false
                    }
                    _ => false,
                };
                if handled {
                    e.prevent_default();
                }
            }
            _ => {}
        }
    }

    /// The field's text goes to egui: a number as `SetValue`, a text with Enter after it.
    fn commit(&self, id: u64, el: &web_sys::HtmlElement, kind: Kind, enter: bool) {
        let Ok(mut s) = self.state.try_borrow_mut() else {
            return;
        };
        s.resync.push(id);
        let was_editing = s.editing.remove(&id);
        drop(s);
        match kind {
            Kind::Number if was_editing || enter => {
                if let Some(v) = parse_number(&field(el)) {
                    self.switch
                        .action(id, Action::SetValue, Some(ActionData::NumericValue(v)));
                }
            }
            Kind::Text if enter => {
                self.switch.action(
                    id,
                    Action::SetValue,
                    Some(ActionData::Value(field(el).into())),
                );
                for pressed in [true, false] {
                    self.switch.event(egui::Event::Key {
                        key: egui::Key::Enter,
                        physical_key: None,
                        pressed,
                        repeat: false,
                        modifiers: egui::Modifiers::NONE,
                    });
                }
            }
            _ => {}
        }
    }
}

/// egui's modifiers of a key event (Shift only: the others leave it to the browser above).
fn modifiers(e: &web_sys::KeyboardEvent) -> egui::Modifiers {
    if e.shift_key() {
        egui::Modifiers::SHIFT
    } else {
        egui::Modifiers::NONE
    }
}

/// The text of an `<input>` or `<textarea>`.
fn field(el: &web_sys::HtmlElement) -> String {
    if let Some(i) = el.dyn_ref::<web_sys::HtmlInputElement>() {
        i.value()
    } else if let Some(t) = el.dyn_ref::<web_sys::HtmlTextAreaElement>() {
        t.value()
    } else {
        String::new()
    }
}

/// Sets a field's text, only if it differs (setting it moves the caret to the end).
fn set_field(el: &web_sys::HtmlElement, v: &str) {
    if let Some(i) = el.dyn_ref::<web_sys::HtmlInputElement>() {
        if i.value() != v {
            i.set_value(v);
        }
    } else if let Some(t) = el.dyn_ref::<web_sys::HtmlTextAreaElement>()
        && t.value() != v
    {
        t.set_value(v);
    }
}

fn focus_without_scroll(e: &web_sys::HtmlElement) {
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    e.focus_with_options(&options).ok();
}

/// An event listener that is removed from its target when dropped.
struct Listener {
    target: web_sys::EventTarget,
    name: &'static str,
    closure: Closure<dyn FnMut(web_sys::Event)>,
}

impl Listener {
    fn new(
        target: &web_sys::EventTarget,
        name: &'static str,
        f: impl FnMut(web_sys::Event) + 'static,
    ) -> Result<Self, JsValue> {
        let closure = Closure::<dyn FnMut(web_sys::Event)>::own_aborting(f);
        target.add_event_listener_with_callback(name, closure.as_ref().unchecked_ref())?;
        Ok(Self {
            target: target.clone(),
            name,
            closure,
        })
    }
}

impl Drop for Listener {
    fn drop(&mut self) {
        self.target
            .remove_event_listener_with_callback(self.name, self.closure.as_ref().unchecked_ref())
            .ok();
    }
}
