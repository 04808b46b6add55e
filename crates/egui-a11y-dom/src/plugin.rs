//! The egui plugin: off until asked, then each frame's AccessKit tree to the layer and the
//! layer's actions back to egui.
//!
//! Off, both hooks return after one atomic load: egui builds no AccessKit tree (it is only
//! built once [`Switch::turn_on`] calls `Context::enable_accesskit`) and the page sees no
//! change. The plugin holds no browser objects (egui wants plugins `Send + Sync`): it hands the
//! operations to a [`Sink`], which on the web is the DOM layer (`dom.rs`).

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use crate::mirror::{Mirror, Op};

/// Where the mirror's operations go: the DOM layer on the web, a recorder in tests.
pub trait Sink: Send + Sync {
    /// Applies one frame's operations, in order. `focus_first` asks to move the keyboard
    /// focus to the first focusable element (the layer was just turned on by a user).
    fn apply(&mut self, ops: Vec<Op>, mirror: &Mirror, focus_first: bool);
}

/// What the plugin and the page share: the switch, the actions waiting for the next frame and
/// whether the keyboard focus is in the layer.
#[derive(Default)]
pub(crate) struct Control {
    on: AtomicBool,
    /// Counts turn-ons, so the plugin starts a new mirror after the layer was emptied.
    epoch: AtomicU32,
    /// The keyboard focus is on a mirrored element: egui is told its window has the focus.
    layer_focused: AtomicBool,
    /// Focus the first mirrored control once the tree is there.
    focus_first: AtomicBool,
    events: Mutex<Vec<egui::Event>>,
}

/// Turns the layer on and off and feeds it actions; cheap to clone.
#[derive(Clone)]
pub struct Switch {
    control: Arc<Control>,
    ctx: egui::Context,
}

impl Switch {
    /// Is the layer on?
    #[must_use]
    pub fn is_on(&self) -> bool {
        self.control.on.load(Ordering::Relaxed)
    }

    /// Turns the layer on: egui builds its AccessKit tree from the next frame. With
    /// `move_focus`, the keyboard focus goes to the first mirrored control once it exists
    /// (the user pressed "Turn on screen reader support").
    pub fn turn_on(&self, move_focus: bool) {
        if !self.is_on() {
            self.control.epoch.fetch_add(1, Ordering::Relaxed);
            self.control.on.store(true, Ordering::Relaxed);
            self.ctx.enable_accesskit();
        }
        if move_focus {
            self.control.focus_first.store(true, Ordering::Relaxed);
        }
        self.ctx.request_repaint();
    }

    /// Turns the layer off: egui stops building the tree. The caller empties the layer.
    pub fn turn_off(&self) {
        self.control.on.store(false, Ordering::Relaxed);
        self.control.layer_focused.store(false, Ordering::Relaxed);
        self.events().clear();
        self.ctx.disable_accesskit();
        self.ctx.request_repaint();
    }

    /// Sends `action` on node `node` to egui in the next frame (and asks for that frame).
    pub fn action(
        &self,
        node: u64,
        action: accesskit::Action,
        data: Option<accesskit::ActionData>,
    ) {
        self.event(egui::Event::AccessKitActionRequest(
            accesskit::ActionRequest {
                action,
                target_tree: accesskit::TreeId::ROOT,
                target_node: accesskit::NodeId(node),
                data,
            },
        ));
    }

    /// Sends any event to egui in the next frame (Enter after an edit, for one).
    pub fn event(&self, event: egui::Event) {
        if self.is_on() {
            self.events().push(event);
            self.ctx.request_repaint();
        }
    }

    /// Says whether the keyboard focus is on a mirrored element.
    pub fn set_layer_focused(&self, focused: bool) {
        if self.control.layer_focused.swap(focused, Ordering::Relaxed) != focused {
            self.ctx.request_repaint();
        }
    }

    fn events(&self) -> std::sync::MutexGuard<'_, Vec<egui::Event>> {
        self.control
            .events
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
    }
}

/// The plugin itself: register it with [`plugin`].
pub struct A11yPlugin {
    control: Arc<Control>,
    mirror: Mirror,
    epoch: u32,
    prefix: String,
    sink: Box<dyn Sink>,
}

/// A plugin that sends its operations to `sink`, and the [`Switch`] that controls it;
/// element ids start with `prefix`. Register the plugin with `Context::add_plugin`.
#[must_use]
pub fn plugin(ctx: &egui::Context, prefix: &str, sink: Box<dyn Sink>) -> (A11yPlugin, Switch) {
    let control = Arc::new(Control::default());
    let plugin = A11yPlugin {
        control: Arc::clone(&control),
        mirror: Mirror::new(prefix),
        epoch: 0,
        prefix: prefix.to_owned(),
        sink,
    };
    let switch = Switch {
        control,
        ctx: ctx.clone(),
    };
    (plugin, switch)
}

impl egui::Plugin for A11yPlugin {
    fn debug_name(&self) -> &'static str {
        "egui-a11y-dom"
    }

    fn input_hook(&mut self, _ctx: &egui::Context, input: &mut egui::RawInput) {
        if !self.control.on.load(Ordering::Relaxed) {
            return;
        }
        let mut events = self
            .control
            .events
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        input.events.append(&mut events);
        if self.control.layer_focused.load(Ordering::Relaxed) {
            // The keys go to the mirrored elements, not the canvas, yet egui must treat its
            // focused widget as focused (text edits take their value, focus rings show).
            input.focused = true;
        }
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        if !self.control.on.load(Ordering::Relaxed) {
            return;
        }
        let epoch = self.control.epoch.load(Ordering::Relaxed);
        if epoch != self.epoch {
            // Turned off and on again: the layer was emptied, so start from nothing.
            self.epoch = epoch;
            self.mirror = Mirror::new(&self.prefix);
        }
        let Some(update) = output.platform_output.accesskit_update.take() else {
            return;
        };
        let scale = f64::from(ctx.native_pixels_per_point().unwrap_or(1.0));
        let ops = self.mirror.update(update, scale);
        let focus_first = self.control.focus_first.swap(false, Ordering::Relaxed);
        self.sink.apply(ops, &self.mirror, focus_first);
    }
}
