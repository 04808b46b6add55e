//! A screen reader's view of an egui web app: egui's AccessKit tree mirrored into a layer of
//! DOM elements over the canvas.
//!
//! eframe's web runner draws everything on a canvas and drops egui's AccessKit tree; this
//! crate's [`egui::Plugin`] takes that tree each frame and keeps a `<div>` layer over the
//! canvas in step with it: one element per node, with its ARIA role, name, value and states,
//! placed and sized like the widget (so magnifiers and touch exploration find it), real
//! `<input>` elements for text and number fields. What a screen reader does on those elements
//! (click, focus, type, arrow keys) goes back to egui as AccessKit action requests. The layer
//! takes no pointer events: the mouse still reaches the canvas.
//!
//! Like Flutter's web semantics, the layer is off until asked: the first element in the
//! container's tab order is a visually hidden "Turn on screen reader support" button that
//! appears when focused. Off, the plugin costs one atomic load per frame and egui builds no
//! tree.
//!
//! - [`mapping`]: an AccessKit node to an element description (pure Rust, tested natively);
//! - [`mirror`]: a tree update to the DOM operations that apply it, incrementally;
//! - [`mod@plugin`]: the egui plugin and its [`Switch`];
//! - `install` and `Handle` (wasm32 only): the layer on a page.
//!
//! ```ignore
//! // In eframe's app creator:
//! let handle = egui_a11y_dom::install(&cc.egui_ctx, &canvas, egui_a11y_dom::Options::default())?;
//! handle.turn_on(false); // or let the user press the button
//! ```

pub mod mapping;
pub mod mirror;
pub mod plugin;

#[cfg(target_arch = "wasm32")]
mod dom;

#[cfg(target_arch = "wasm32")]
pub use dom::{Handle, install};
pub use plugin::{A11yPlugin, Sink, Switch, plugin};

/// How the layer starts.
#[derive(Clone, Debug)]
pub struct Options {
    /// On from the start (e.g. `a11y=on` in the page's address), as if the button was pressed
    /// but without moving the focus.
    pub start_on: bool,
    /// The text of the button that turns the layer on.
    pub turn_on_label: String,
    /// The start of every mirrored element's `id` (one prefix per app on a page).
    pub id_prefix: String,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            start_on: false,
            turn_on_label: "Turn on screen reader support".to_owned(),
            id_prefix: "a11y-".to_owned(),
        }
    }
}
