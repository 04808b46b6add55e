//! The operations that bring the layer up to date, and the boxes they place elements in.

use crate::mapping::Element;

/// A box in CSS pixels, relative to the parent element's box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CssRect {
    /// Left edge.
    pub left: f64,
    /// Top edge.
    pub top: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
}

/// One change to the layer. Elements are named by their AccessKit node id.
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    /// Make a new element, not yet in the document (a [`Op::Move`] places it).
    Create {
        /// The node.
        id: u64,
        /// Its `id` attribute (for `aria-errormessage` and friends).
        dom_id: String,
        /// What it is.
        element: Element,
    },
    /// Set an attribute.
    SetAttr {
        /// The node.
        id: u64,
        /// The attribute.
        name: &'static str,
        /// Its new value.
        value: String,
    },
    /// Remove an attribute.
    RemoveAttr {
        /// The node.
        id: u64,
        /// The attribute.
        name: &'static str,
    },
    /// Replace the text content (before the child elements).
    SetText {
        /// The node.
        id: u64,
        /// The text, or none.
        text: Option<String>,
    },
    /// Set the value an `<input>` shows.
    SetValue {
        /// The node.
        id: u64,
        /// The text of the field.
        value: String,
    },
    /// Change what the DOM listeners do with events on the element.
    SetKind {
        /// The node.
        id: u64,
        /// The new kind.
        kind: crate::mapping::Kind,
    },
    /// Place the element's box.
    SetRect {
        /// The node.
        id: u64,
        /// Where, relative to its parent element.
        rect: CssRect,
    },
    /// Insert the element into `parent` (the layer itself when `None`) before `before` (at
    /// the end when `None`), taking it from wherever it was.
    Move {
        /// The node.
        id: u64,
        /// The new parent.
        parent: Option<u64>,
        /// The sibling it goes before.
        before: Option<u64>,
    },
    /// Remove the element (its listeners go with it).
    Remove {
        /// The node.
        id: u64,
    },
    /// egui's focus moved to this element (`None`: to no mirrored element).
    Focus {
        /// The node.
        id: Option<u64>,
    },
}

/// The operations that turn element `old` into `new` (same tag).
pub(super) fn diff(id: u64, old: &Element, new: &Element, ops: &mut Vec<Op>) {
    for (name, value) in &new.attrs {
        if old.attr(name) != Some(value.as_str()) {
            ops.push(Op::SetAttr {
                id,
                name,
                value: value.clone(),
            });
        }
    }
    for (name, _) in &old.attrs {
        if new.attr(name).is_none() {
            ops.push(Op::RemoveAttr { id, name });
        }
    }
    if old.text != new.text {
        ops.push(Op::SetText {
            id,
            text: new.text.clone(),
        });
    }
    if old.value != new.value
        && let Some(v) = &new.value
    {
        ops.push(Op::SetValue {
            id,
            value: v.clone(),
        });
    }
    if old.kind != new.kind {
        ops.push(Op::SetKind { id, kind: new.kind });
    }
}
