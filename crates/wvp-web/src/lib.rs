//! WebAssembly entry of the explorer.
//!
//! `index.html` loads the wasm-bindgen glue (`pkg/wvp_web.js`), builds a [`WebHandle`] and calls
//! `start(canvas)`. The handle also installs `window.wvp`, the read-only view that the browser test
//! and `scripts/measure.sh` use:
//!
//! - `window.wvp.trace()` returns the app's current pipeline trace as a JSON string;
//! - `window.wvp.firstFrameMs` is `performance.now()` at the first rendered frame, `null` before.
//!
//! On targets other than `wasm32` this crate is empty, so that `cargo build --workspace` works
//! natively. It is a `cdylib` only: with an `rlib` beside it, release LTO silently stops applying.

#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(target_arch = "wasm32")]
pub use web::WebHandle;
