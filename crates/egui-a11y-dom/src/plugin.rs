//! The egui plugin: off until asked, then each frame's AccessKit tree to the layer and the
//! layer's actions back to egui.
//!
//! Off, both hooks return after one atomic load: egui builds no AccessKit tree and the page
//! sees no change. The plugin holds no browser objects (egui wants plugins `Send + Sync`): it
//! hands the operations to a [`Sink`], which on the web is the DOM layer (`dom.rs`).
//!
//! On, the plugin throttles the tree, not the app: building egui's AccessKit nodes (hundreds
//! in a rich UI) and diffing them costs milliseconds, so the plugin calls
//! `Context::enable_accesskit` in its input hook only for the frames that need a tree, and
//! `Context::disable_accesskit` in its output hook once it has taken that frame's update:
//!
//! - at most one frame every [`TREE_INTERVAL`] seconds while frames keep coming (the clock is
//!   egui's input time, `RawInput::time`, so tests can fake it);
//! - one trailing frame after a burst: a frame without a tree asks egui for a repaint when the
//!   interval is over, so the last state is always mirrored;
//! - at once on frames that carry what a screen reader user is waiting for: an action or any
//!   event from the layer, a pointer press or a Tab (they move egui's focus), and the frame
//!   after one whose egui focus moved without a tree;
//! - at once after [`Switch::turn_on`].
//!
//! That is safe with egui 0.37: egui answers actions (`Event::AccessKitActionRequest`) and
//! focus requests from the input events and its own widget lists, whether or not it builds
//! nodes that frame; each tree update it sends is the whole tree with its root and focus, and
//! the mirror diffs it against the last one it applied, so a frame without a tree just leaves
//! the layer as it was. While the layer is on, the plugin owns egui's AccessKit switch: an app
//! that calls `enable_accesskit` itself sees it turned off after each frame.

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

use crate::mirror::{Mirror, Op};

/// The shortest time between two frames that build the AccessKit tree, in seconds (of egui's
/// input time), while frames keep coming and nothing asks for a tree at once. An edit reaches
/// the layer at most this long (plus a frame) after it was drawn.
pub const TREE_INTERVAL: f64 = 0.125;

/// A trailing frame may start this much before the interval is over (timer rounding).
const SLACK: f64 = 0.001;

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
    /// Build the tree in the next frame, whatever the interval says.
    tree_now: AtomicBool,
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

    /// Turns the layer on: egui builds its AccessKit tree in the next frame, then as the
    /// module's documentation says. With `move_focus`, the keyboard focus goes to the first
    /// mirrored control once it exists (the user pressed "Turn on screen reader support").
    pub fn turn_on(&self, move_focus: bool) {
        if !self.is_on() {
            self.control.epoch.fetch_add(1, Ordering::Relaxed);
            self.control.on.store(true, Ordering::Relaxed);
        }
        self.control.tree_now.store(true, Ordering::Relaxed);
        if move_focus {
            self.control.focus_first.store(true, Ordering::Relaxed);
        }
        self.ctx.request_repaint();
    }

    /// Turns the layer off: egui stops building the tree. The caller empties the layer.
    pub fn turn_off(&self) {
        self.control.on.store(false, Ordering::Relaxed);
        self.control.layer_focused.store(false, Ordering::Relaxed);
        self.control.tree_now.store(false, Ordering::Relaxed);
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
    /// This frame builds the tree (the input hook turned AccessKit on).
    building: bool,
    /// egui's input time of this frame, in seconds.
    now: f64,
    /// egui's input time of the last frame that built the tree.
    last_tree: Option<f64>,
    /// egui's focus in the last frame that built the tree.
    tree_focus: Option<egui::Id>,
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
        building: false,
        now: 0.0,
        last_tree: None,
        tree_focus: None,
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

    fn input_hook(&mut self, ctx: &egui::Context, input: &mut egui::RawInput) {
        if !self.control.on.load(Ordering::Relaxed) {
            return;
        }
        let mut events = self
            .control
            .events
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        // Anything from the layer (an action, Enter after an edit) is answered in this frame.
        let from_layer = !events.is_empty();
        input.events.append(&mut events);
        drop(events);
        if self.control.layer_focused.load(Ordering::Relaxed) {
            // The keys go to the mirrored elements, not the canvas, yet egui must treat its
            // focused widget as focused (text edits take their value, focus rings show).
            input.focused = true;
        }

        self.now = input
            .time
            .unwrap_or_else(|| ctx.input(|i| i.time) + f64::from(input.predicted_dt));
        let due = self
            .last_tree
            .is_none_or(|t| self.now < t || self.now - t >= TREE_INTERVAL - SLACK);
        self.building = self.control.tree_now.swap(false, Ordering::Relaxed)
            || from_layer
            || due
            || input.events.iter().any(moves_focus);
        if self.building {
            ctx.enable_accesskit();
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
        if !std::mem::take(&mut self.building) {
            // No tree this frame: the layer may be behind, so come back when the interval is
            // over (at once if egui's focus moved: the screen reader must follow it).
            if ctx.memory(egui::Memory::focused) == self.tree_focus {
                let since = self.last_tree.map_or(0.0, |t| self.now - t);
                let wait = (TREE_INTERVAL - since).clamp(0.0, TREE_INTERVAL);
                ctx.request_repaint_after(Duration::from_secs_f64(wait));
            } else {
                self.control.tree_now.store(true, Ordering::Relaxed);
                ctx.request_repaint();
            }
            return;
        }
        ctx.disable_accesskit();
        let Some(update) = output.platform_output.accesskit_update.take() else {
            return;
        };
        self.last_tree = Some(self.now);
        self.tree_focus = ctx.memory(egui::Memory::focused);
        let scale = f64::from(ctx.native_pixels_per_point().unwrap_or(1.0));
        let ops = self.mirror.update(update, scale);
        let focus_first = self.control.focus_first.swap(false, Ordering::Relaxed);
        self.sink.apply(ops, &self.mirror, focus_first);
    }
}

/// Does this event (probably) move egui's focus in the frame that gets it? Then that frame
/// builds the tree, so the screen reader hears the new focus at once.
fn moves_focus(event: &egui::Event) -> bool {
    matches!(
        event,
        egui::Event::AccessKitActionRequest(_)
            | egui::Event::PointerButton { pressed: true, .. }
            | egui::Event::Key {
                key: egui::Key::Tab,
                pressed: true,
                ..
            }
    )
}
