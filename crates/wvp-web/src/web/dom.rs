//! Small helpers over web-sys: event listeners that remove themselves, elements with text.

use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};

/// An event listener that is removed from its target when dropped, so that `destroy` (or a
/// replaced text view) leaves no handler behind that would call into a stopped app.
pub struct Listener {
    target: web_sys::EventTarget,
    name: &'static str,
    capture: bool,
    closure: Closure<dyn FnMut(web_sys::Event)>,
}

impl Listener {
    /// Calls `f` for every `name` event on `target`; in the capture phase when `capture`.
    ///
    /// # Errors
    /// When the target refuses the listener.
    pub fn new(
        target: &web_sys::EventTarget,
        name: &'static str,
        capture: bool,
        f: impl FnMut(web_sys::Event) + 'static,
    ) -> Result<Self, JsValue> {
        // Aborting: a panic in a handler is a bug that eframe's panic hook reports; unwinding
        // would want every captured `Rc<RefCell<_>>` to be `UnwindSafe`.
        let closure = Closure::<dyn FnMut(web_sys::Event)>::own_aborting(f);
        let options = web_sys::AddEventListenerOptions::new();
        options.set_capture(capture);
        target.add_event_listener_with_callback_and_add_event_listener_options(
            name,
            closure.as_ref().unchecked_ref(),
            &options,
        )?;
        Ok(Self {
            target: target.clone(),
            name,
            capture,
            closure,
        })
    }
}

impl Drop for Listener {
    fn drop(&mut self) {
        self.target
            .remove_event_listener_with_callback_and_bool(
                self.name,
                self.closure.as_ref().unchecked_ref(),
                self.capture,
            )
            .ok();
    }
}

/// A new `<tag>` with an optional class and text (set as text, never parsed as HTML).
///
/// # Errors
/// When the document refuses to create the element.
pub fn el(
    doc: &web_sys::Document,
    tag: &str,
    class: Option<&str>,
    text: Option<&str>,
) -> Result<web_sys::Element, JsValue> {
    let e = doc.create_element(tag)?;
    if let Some(c) = class {
        e.set_class_name(c);
    }
    if let Some(t) = text {
        e.set_text_content(Some(t));
    }
    Ok(e)
}

/// A new `<tag>` with text, appended to `parent`.
///
/// # Errors
/// When the document refuses to create or insert the element.
pub fn add(
    parent: &web_sys::Element,
    tag: &str,
    class: Option<&str>,
    text: Option<&str>,
) -> Result<web_sys::Element, JsValue> {
    let doc = parent
        .owner_document()
        .ok_or_else(|| JsValue::from_str("element without a document"))?;
    let e = el(&doc, tag, class, text)?;
    parent.append_child(&e)?;
    Ok(e)
}

/// `target[key] = value`, as an error when JavaScript refuses.
///
/// # Errors
/// When the property cannot be set (a frozen object, a setter that throws).
pub fn set(target: &JsValue, key: &str, value: &JsValue) -> Result<(), JsValue> {
    if js_sys::Reflect::set(target, &JsValue::from_str(key), value)? {
        Ok(())
    } else {
        Err(JsValue::from_str(&format!("could not set {key}")))
    }
}

/// A JavaScript error value with `message`, for functions that throw.
pub fn error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}
