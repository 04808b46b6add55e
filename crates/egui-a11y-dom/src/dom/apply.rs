//! The mirror's operations on the layer's elements.

use wasm_bindgen::prelude::{JsCast as _, JsValue};

use super::{Layer, Mirrored};
use crate::mapping::Tag;
use crate::mirror::Op;

impl Layer {
    /// Applies `op`. `active` is the document's focused element, read once per frame and
    /// read again here after an operation that may move the focus (each read is a call into
    /// the page).
    pub(super) fn apply(
        &self,
        op: Op,
        active: &mut Option<web_sys::Element>,
    ) -> Result<(), JsValue> {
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
                    *active = self.document.active_element();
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
                    let is_active = editing
                        && active
                            .as_ref()
                            .is_some_and(|a| AsRef::<web_sys::Element>::as_ref(&m.el) == a);
                    if !is_active {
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
                    // One write of the whole inline style (the mirror's four properties are all
                    // it holds), not four: one call into the page and one style invalidation.
                    m.el.style().set_css_text(&box_style(
                        rect.left,
                        rect.top,
                        rect.width,
                        rect.height,
                    ));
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
                let had_focus = active
                    .as_ref()
                    .is_some_and(|a| AsRef::<web_sys::Element>::as_ref(&el) == a);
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
                    *active = self.document.active_element();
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
                *active = self.document.active_element();
            }
        }
        Ok(())
    }
}

/// The inline style that places an element: `left`, `top`, `width` and `height` in CSS
/// pixels. Set as `style.cssText`, which a strict Content-Security-Policy allows (it is the
/// CSSOM, not a `style` attribute in markup).
pub(super) fn box_style(left: f64, top: f64, width: f64, height: f64) -> String {
    format!("left:{left}px;top:{top}px;width:{width}px;height:{height}px")
}

/// Sets a field's text, only if it differs (setting it moves the caret to the end).
pub(super) fn set_field(el: &web_sys::HtmlElement, v: &str) {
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

pub(super) fn focus_without_scroll(e: &web_sys::HtmlElement) {
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    e.focus_with_options(&options).ok();
}
