//! The layer's style sheet, added once per document.

use std::cell::RefCell;

use wasm_bindgen::prelude::{JsCast as _, JsValue};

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
    static STYLED: RefCell<Vec<web_sys::Document>> = const { RefCell::new(Vec::new()) };
}

/// The styles as a constructed sheet (`document.adoptedStyleSheets`), which a strict
/// Content-Security-Policy (`style-src 'self'`) allows, or a `<style>` element where the
/// browser has no constructed sheets.
pub(super) fn add_styles(document: &web_sys::Document) -> Result<(), JsValue> {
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
