//! What happens on the layer's elements, as AccessKit actions and egui events: one delegated
//! listener per event type on the layer.

use accesskit::{Action, ActionData};
use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};

use super::{Layer, layer, turn_on};
use crate::mapping::{Kind, Tag, parse_number};

impl Layer {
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

    pub(super) fn listen(&self, key: u32) -> Result<(), JsValue> {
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

/// An event listener that is removed from its target when dropped.
pub(super) struct Listener {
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
