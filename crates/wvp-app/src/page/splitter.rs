//! The resizable panels' splitters take the keyboard: focused (Tab), Left and Right move them.
//!
//! egui 0.37 already makes a panel's resize handle a focusable AccessKit splitter (its value the
//! panel's share of the width) that answers Increment and Decrement; the keys are turned into
//! those requests, so pointer, screen reader and keyboard go through egui's one resize path
//! (its clamping, and a collapsible panel closing below its smallest size).

use egui::accesskit::{Action, ActionRequest, TreeId};
use egui::{Event, EventFilter, Id, IdSalt, Key, Ui};

/// The edge a resizable panel stands on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// `egui::Panel::left`: its splitter is its right edge.
    Left,
    /// `egui::Panel::right`: its splitter is its left edge.
    Right,
}

/// The id of the resize handle of the panel `id_salt` shown in `ui`: egui 0.37's own scheme
/// (the panel's id is `ui.scope_id()` with its salt, the handle's that with `"__resize"`).
/// The keyboard test reaches the handle by Tab and moves it, so a change of scheme in egui
/// fails that test rather than the keys going quiet.
#[must_use]
pub fn handle_id(ui: &Ui, id_salt: &str) -> Id {
    ui.scope_id()
        .with_salt(IdSalt::new(id_salt))
        .with("__resize")
}

/// Call just before showing the resizable panel `id_salt` on `side` of `ui`: while its
/// splitter has the keyboard focus, Left and Right move the splitter that way, one step of
/// egui's (the width of a control, `interact_size`) per press, and keep the focus on it rather
/// than moving it to a neighbour.
pub fn keys(ui: &Ui, id_salt: &str, side: Side) {
    let id = handle_id(ui, id_salt);
    if !ui.memory(|m| m.has_focus(id)) {
        return;
    }
    ui.memory_mut(|m| {
        m.set_focus_lock_filter(
            id,
            EventFilter {
                horizontal_arrows: true,
                vertical_arrows: false,
                tab: false,
                escape: false,
            },
        );
    });
    let (left, right) = ui.input(|i| {
        if i.modifiers.any() {
            return (0, 0);
        }
        (
            i.num_presses(Key::ArrowLeft),
            i.num_presses(Key::ArrowRight),
        )
    });
    // Increment widens the panel: rightwards for a left panel, leftwards for a right one.
    let (wider, narrower) = match side {
        Side::Left => (right, left),
        Side::Right => (left, right),
    };
    let request = |action| {
        Event::AccessKitActionRequest(ActionRequest {
            action,
            target_tree: TreeId::ROOT,
            target_node: id.accesskit_id(),
            data: None,
        })
    };
    if wider == narrower {
        return;
    }
    let (action, n) = if wider > narrower {
        (Action::Increment, wider - narrower)
    } else {
        (Action::Decrement, narrower - wider)
    };
    ui.ctx().input_mut(|i| {
        i.events.extend(std::iter::repeat_n(request(action), n));
    });
}

/// Call first inside a resizable panel: its content takes the panel's whole width, so the width
/// the splitter set stays. egui keeps the width the content used, and a vertical scroll area
/// inside shrinks to its content's width of the frame before: without this, a panel widened
/// by the splitter narrows back a few points a frame.
pub fn fill(ui: &mut Ui) {
    ui.set_min_width(ui.available_width());
}
