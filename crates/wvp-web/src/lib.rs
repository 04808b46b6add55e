//! WebAssembly entry of the explorer.
//!
//! `web/boot.js` loads the wasm-bindgen glue (`pkg/wvp_web.js`), builds a `WebHandle` (wasm32 only) and calls
//! `start(canvas)`. The handle bridges the app to its page (README, "On a web page"):
//!
//! - `window.wvp`: `trace()`, `getScene()`, `setScene(scene)`, `on('change', cb)`, `state()`,
//!   `notice()`, `firstFrameMs` and `frameCount`, for tests, `scripts/measure.sh` and course
//!   pages (`web/boot.js` offers the same through `postMessage`);
//! - the address's fragment, kept up to date with the state and read back on `hashchange`;
//! - the file picker, dropped files, downloads (JSON, CSV, PNG) and the text view;
//! - a guest's manners in an iframe: no focus taken on load, Tab and Esc leave, the wheel scrolls
//!   the host page except over an area that scrolls itself.
//!
//! On targets other than `wasm32` this crate is empty, so that `cargo build --workspace` works
//! natively. It is a `cdylib` only: with an `rlib` beside it, release LTO silently stops applying.

#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(target_arch = "wasm32")]
pub use web::WebHandle;
