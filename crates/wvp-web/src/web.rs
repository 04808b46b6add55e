//! The JavaScript-facing handle, after egui's `egui_demo_app/src/web.rs`.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::{Closure, JsCast as _, JsValue, wasm_bindgen};
use wvp_app::{ExplorerApp, Hooks};

/// Name of the global object the page, the browser test and the measurement read.
const GLOBAL_NAME: &str = "wvp";

/// The explorer as seen from JavaScript: start it on a canvas, watch it for panics, stop it.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
    /// The latest trace JSON, written by [`Hooks::trace_changed`], read by `window.wvp.trace()`.
    trace: Rc<RefCell<String>>,
    /// Keeps `window.wvp.trace` callable: dropping a `Closure` invalidates it on the JS side.
    trace_fn: RefCell<Option<Closure<dyn Fn() -> String>>>,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic hook and the console logger; starts nothing yet.
    #[expect(clippy::new_without_default)] // JavaScript calls `new WebHandle()`, never `default`.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Self {
        // Redirect `log` messages to `console.log` and friends. A second handle finds the logger
        // already set; that is fine.
        eframe::WebLogger::init(log::LevelFilter::Info).ok();
        Self {
            runner: eframe::WebRunner::new(),
            trace: Rc::new(RefCell::new(String::new())),
            trace_fn: RefCell::new(None),
        }
    }

    /// Installs `window.wvp`, then starts the explorer on `canvas`.
    ///
    /// # Errors
    /// When there is no `window` (not a browser page), when the graphics context cannot be created
    /// (neither WebGPU nor WebGL2), or when the app fails to start.
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        let window = web_sys::window().ok_or_else(|| JsValue::from_str("no global window"))?;
        let wvp = self.install_global(&window)?;

        let trace = Rc::clone(&self.trace);
        let hooks = Hooks {
            trace_changed: Some(Box::new(move |json: &str| {
                if let Ok(mut trace) = trace.try_borrow_mut() {
                    json.clone_into(&mut trace);
                }
            })),
            first_frame: Some(Box::new(move || {
                // The app calls this as its first `ui` returns; eframe then paints in the same
                // task. A microtask runs once that task is over, so the time includes the paint.
                if let Some(p) = window.performance() {
                    // For scripts/measure.sh: the first frame's UI, before its paint.
                    p.mark("wvp-first-ui").ok();
                }
                wasm_bindgen_futures::spawn_local(async move {
                    let now = window.performance().map_or(f64::NAN, |p| p.now());
                    if let Err(err) = set(&wvp, "firstFrameMs", &JsValue::from_f64(now)) {
                        log::warn!("could not set window.{GLOBAL_NAME}.firstFrameMs: {err:?}");
                    }
                });
            })),
        };

        self.runner
            .start(
                canvas,
                wvp_app::web_options(),
                Box::new(move |cc| Ok(Box::new(ExplorerApp::new(cc, hooks)))),
            )
            .await
    }

    /// Stops the explorer and removes `window.wvp`.
    pub fn destroy(&self) {
        self.runner.destroy();
        if let Some(window) = web_sys::window() {
            // Best effort: a page that replaced `window.wvp` itself keeps its own value.
            js_sys::Reflect::delete_property(&window, &JsValue::from_str(GLOBAL_NAME)).ok();
        }
        self.trace_fn.replace(None);
    }

    /// Has the app panicked? The page polls this to replace the canvas with a message.
    #[must_use]
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app has panicked.
    #[must_use]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    /// The JavaScript call stack at the panic, if the app has panicked.
    #[must_use]
    pub fn panic_callstack(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.callstack())
    }
}

impl WebHandle {
    /// Sets `window.wvp = { trace, firstFrameMs: null }` and returns that object.
    fn install_global(&self, window: &web_sys::Window) -> Result<js_sys::Object, JsValue> {
        let trace = Rc::clone(&self.trace);
        // Aborting variant: the body cannot panic (a failed borrow answers an empty string), and
        // the unwinding variant would want `Rc<RefCell<_>>` to be `UnwindSafe`.
        let trace_fn = Closure::<dyn Fn() -> String>::own_aborting(move || {
            trace.try_borrow().map(|t| t.clone()).unwrap_or_default()
        });

        let wvp = js_sys::Object::new();
        set(&wvp, "trace", trace_fn.as_ref().unchecked_ref())?;
        set(&wvp, "firstFrameMs", &JsValue::NULL)?;
        set(window, GLOBAL_NAME, &wvp)?;
        self.trace_fn.replace(Some(trace_fn));
        Ok(wvp)
    }
}

/// `target[key] = value`, as an error when JavaScript refuses.
fn set(target: &JsValue, key: &str, value: &JsValue) -> Result<(), JsValue> {
    if js_sys::Reflect::set(target, &JsValue::from_str(key), value)? {
        Ok(())
    } else {
        Err(JsValue::from_str(&format!("could not set {key}")))
    }
}
