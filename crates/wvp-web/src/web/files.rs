//! Files in and out of the page: a file picker, downloads, and PNGs encoded by the browser.
//!
//! The picker is a hidden file input; downloads go through a Blob and an `<a download>`; the
//! camera image is encoded to PNG by a 2D canvas, so the wasm carries no PNG encoder.

use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue};
use wasm_bindgen_futures::JsFuture;

use super::dom::Listener;

/// How long a download's object URL stays valid: the browser has started the download long
/// before, and revoking at once can cancel it in some browsers.
const REVOKE_AFTER_MS: i32 = 10_000;

/// A hidden `<input type="file">` that calls back with the chosen file.
pub struct Picker {
    input: web_sys::HtmlInputElement,
    _change: Listener,
}

impl Picker {
    /// Adds the input to `doc`'s body; `on_file` gets each file the user picks.
    ///
    /// # Errors
    /// When the document has no body or refuses the element.
    pub fn new(
        doc: &web_sys::Document,
        mut on_file: impl FnMut(web_sys::File) + 'static,
    ) -> Result<Self, JsValue> {
        let input: web_sys::HtmlInputElement = doc.create_element("input")?.dyn_into()?;
        input.set_type("file");
        input.set_accept(".json,application/json");
        // Out of sight and out of the Tab order; `click()` still opens the picker.
        input.set_hidden(true);
        input.set_tab_index(-1);
        input.set_attribute("aria-hidden", "true")?;
        doc.body()
            .ok_or_else(|| JsValue::from_str("no document body"))?
            .append_child(&input)?;
        let target = input.clone();
        let change = Listener::new(&input, "change", false, move |_| {
            if let Some(file) = target.files().and_then(|f| f.get(0)) {
                on_file(file);
            }
            // Choosing the same file again must fire `change` again.
            target.set_value("");
        })?;
        Ok(Self {
            input,
            _change: change,
        })
    }

    /// Opens the browser's file dialog (the app asks only in answer to a click or a key).
    pub fn open(&self) {
        self.input.click();
    }
}

impl Drop for Picker {
    fn drop(&mut self) {
        self.input.remove();
    }
}

/// A scene file's text, or why it cannot be one: the same checks as a file dropped on the
/// native app.
pub fn text_of(bytes: Vec<u8>) -> Result<String, String> {
    String::from_utf8(bytes).map_err(|_| "it is not UTF-8 text".to_owned())
}

/// The bytes of a file the user picked.
///
/// # Errors
/// The browser's reason when the file cannot be read (removed, no permission).
pub async fn bytes_of(file: &web_sys::File) -> Result<Vec<u8>, String> {
    let buffer = JsFuture::from(file.array_buffer())
        .await
        .map_err(|e| describe(&e))?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
}

/// Offers `bytes` as a download called `file_name`.
///
/// # Errors
/// When the browser refuses the Blob, the URL or the link.
pub fn download(
    window: &web_sys::Window,
    file_name: &str,
    mime: &str,
    bytes: &[u8],
) -> Result<(), JsValue> {
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    download_blob(window, file_name, &blob)
}

/// Offers a tightly packed RGBA image as a PNG download called `file_name`.
///
/// # Errors
/// When the size does not match the pixels, or the browser cannot encode the image.
pub async fn download_png(
    window: &web_sys::Window,
    file_name: &str,
    width: usize,
    height: usize,
    rgba: &[u8],
) -> Result<(), JsValue> {
    let too_big = || JsValue::from_str("the image is too large");
    let w = u32::try_from(width).map_err(|_| too_big())?;
    let h = u32::try_from(height).map_err(|_| too_big())?;
    if width.checked_mul(height).and_then(|n| n.checked_mul(4)) != Some(rgba.len()) || w == 0 {
        return Err(JsValue::from_str(
            "the image's size does not match its pixels",
        ));
    }
    let doc = document(window)?;
    let canvas: web_sys::HtmlCanvasElement = doc.create_element("canvas")?.dyn_into()?;
    canvas.set_width(w);
    canvas.set_height(h);
    let ctx: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")?
        .ok_or_else(|| JsValue::from_str("no 2D canvas context"))?
        .dyn_into()?;
    // ImageData views the wasm memory; putImageData copies it before anything can grow it.
    let image =
        web_sys::ImageData::new_with_u8_clamped_array_and_sh(wasm_bindgen::Clamped(rgba), w, h)?;
    ctx.put_image_data(&image, 0.0, 0.0)?;
    let encoded = js_sys::Promise::new(&mut |resolve, reject| {
        let done = Closure::once_into_js(move |blob: JsValue| {
            resolve.call1(&JsValue::NULL, &blob).ok();
        });
        if let Err(e) = canvas.to_blob(done.unchecked_ref()) {
            reject.call1(&JsValue::NULL, &e).ok();
        }
    });
    let blob = JsFuture::from(encoded).await?;
    let blob: web_sys::Blob = blob
        .dyn_into()
        .map_err(|_| JsValue::from_str("the browser could not encode the image as PNG"))?;
    download_blob(window, file_name, &blob)
}

fn download_blob(
    window: &web_sys::Window,
    file_name: &str,
    blob: &web_sys::Blob,
) -> Result<(), JsValue> {
    let doc = document(window)?;
    let url = web_sys::Url::create_object_url_with_blob(blob)?;
    let a: web_sys::HtmlAnchorElement = doc.create_element("a")?.dyn_into()?;
    a.set_href(&url);
    a.set_download(file_name);
    a.set_hidden(true);
    let body = doc
        .body()
        .ok_or_else(|| JsValue::from_str("no document body"))?;
    body.append_child(&a)?;
    a.click();
    a.remove();
    let revoke = Closure::once_into_js(move || {
        web_sys::Url::revoke_object_url(&url).ok();
    });
    window.set_timeout_with_callback_and_timeout_and_arguments_0(
        revoke.unchecked_ref(),
        REVOKE_AFTER_MS,
    )?;
    Ok(())
}

fn document(window: &web_sys::Window) -> Result<web_sys::Document, JsValue> {
    window
        .document()
        .ok_or_else(|| JsValue::from_str("no document"))
}

/// A JavaScript error as one line of text.
pub fn describe(e: &JsValue) -> String {
    e.dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| format!("{e:?}"))
}
