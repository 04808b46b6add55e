//! The ARIA states and relations of an element: disabled, checked, selected, expanded,
//! invalid, the ids it points at, table positions, live regions.

use accesskit::{AriaCurrent, HasPopup, Invalid, Live, NodeId, Orientation, Role, Toggled};

use super::Tag;
use super::roles::{has_orientation, is_checkable, is_selectable};

/// Appends the states of node `data`, presented as `role` (AccessKit's `original`) in a `tag`
/// element, to `attrs`.
pub(super) fn push(
    data: &accesskit::Node,
    role: Role,
    original: Role,
    tag: Tag,
    dom_id: &dyn Fn(NodeId) -> String,
    attrs: &mut Vec<(&'static str, String)>,
) {
    // States.
    if data.is_disabled() {
        attrs.push(("aria-disabled", "true".to_owned()));
    }
    if data.is_read_only() && matches!(tag, Tag::Input | Tag::TextArea) {
        attrs.push(("readonly", String::new()));
    }
    if data.is_required() {
        attrs.push(("aria-required", "true".to_owned()));
    }
    if let Some(t) = data.toggled() {
        let v = match t {
            Toggled::True => "true",
            Toggled::False => "false",
            Toggled::Mixed => "mixed",
        };
        let name = if is_checkable(role) {
            "aria-checked"
        } else {
            "aria-pressed"
        };
        attrs.push((name, v.to_owned()));
    }
    if let Some(s) = data.is_selected()
        && is_selectable(role)
    {
        attrs.push(("aria-selected", s.to_string()));
    }
    if let Some(e) = data.is_expanded() {
        attrs.push(("aria-expanded", e.to_string()));
    }
    if let Some(i) = data.invalid() {
        let v = match i {
            Invalid::True => "true",
            Invalid::Grammar => "grammar",
            Invalid::Spelling => "spelling",
        };
        attrs.push(("aria-invalid", v.to_owned()));
    }
    if let Some(e) = data.error_message() {
        attrs.push(("aria-errormessage", dom_id(e)));
    }
    // The error message is also a description: screen readers that do not read
    // aria-errormessage yet read aria-describedby.
    let described: Vec<NodeId> = data
        .described_by()
        .iter()
        .copied()
        .chain(data.error_message().filter(|_| data.invalid().is_some()))
        .collect();
    if !described.is_empty() {
        attrs.push(("aria-describedby", ids(&described, dom_id)));
    }
    if !data.controls().is_empty() {
        attrs.push(("aria-controls", ids(data.controls(), dom_id)));
    }
    if !data.details().is_empty() {
        attrs.push(("aria-details", ids(data.details(), dom_id)));
    }
    if let Some(a) = data.active_descendant() {
        attrs.push(("aria-activedescendant", dom_id(a)));
    }
    if let Some(l) = data.level() {
        attrs.push(("aria-level", l.to_string()));
    } else if role == Role::Heading {
        attrs.push(("aria-level", "2".to_owned()));
    }
    for (name, v) in [
        ("aria-rowcount", data.row_count()),
        ("aria-colcount", data.column_count()),
        // ARIA counts rows and columns from 1, AccessKit from 0.
        ("aria-rowindex", data.row_index().map(|i| i + 1)),
        ("aria-colindex", data.column_index().map(|i| i + 1)),
        ("aria-rowspan", data.row_span()),
        ("aria-colspan", data.column_span()),
        ("aria-posinset", data.position_in_set()),
        ("aria-setsize", data.size_of_set()),
    ] {
        if let Some(v) = v {
            attrs.push((name, v.to_string()));
        }
    }
    match data.live() {
        Some(Live::Polite) => attrs.push(("aria-live", "polite".to_owned())),
        Some(Live::Assertive) => attrs.push(("aria-live", "assertive".to_owned())),
        Some(Live::Off) => attrs.push(("aria-live", "off".to_owned())),
        None => {}
    }
    if data.is_live_atomic() {
        attrs.push(("aria-atomic", "true".to_owned()));
    }
    if data.is_busy() {
        attrs.push(("aria-busy", "true".to_owned()));
    }
    if let Some(o) = data.orientation()
        && has_orientation(role)
    {
        let v = match o {
            Orientation::Horizontal => "horizontal",
            Orientation::Vertical => "vertical",
        };
        attrs.push(("aria-orientation", v.to_owned()));
    }
    if let Some(p) = data.has_popup() {
        let v = match p {
            HasPopup::Menu => "menu",
            HasPopup::Listbox => "listbox",
            HasPopup::Tree => "tree",
            HasPopup::Grid => "grid",
            HasPopup::Dialog => "dialog",
        };
        attrs.push(("aria-haspopup", v.to_owned()));
    }
    if let Some(c) = data.aria_current() {
        let v = match c {
            AriaCurrent::False => "false",
            AriaCurrent::True => "true",
            AriaCurrent::Page => "page",
            AriaCurrent::Step => "step",
            AriaCurrent::Location => "location",
            AriaCurrent::Date => "date",
            AriaCurrent::Time => "time",
        };
        attrs.push(("aria-current", v.to_owned()));
    }
    if original == Role::ComboBox && role == Role::Button && data.has_popup().is_none() {
        attrs.push(("aria-haspopup", "listbox".to_owned()));
    }
    if data.is_multiselectable() {
        attrs.push(("aria-multiselectable", "true".to_owned()));
    }
    if data.is_modal() {
        attrs.push(("aria-modal", "true".to_owned()));
    }
    if let Some(d) = data.role_description() {
        attrs.push(("aria-roledescription", d.to_owned()));
    }
    if let Some(k) = data.keyboard_shortcut() {
        attrs.push(("aria-keyshortcuts", k.to_owned()));
    }
    if let Some(l) = data.language() {
        attrs.push(("lang", l.to_owned()));
    }
    if data.is_hidden() {
        attrs.push(("aria-hidden", "true".to_owned()));
    }
}

fn ids(nodes: &[NodeId], dom_id: &dyn Fn(NodeId) -> String) -> String {
    nodes
        .iter()
        .map(|&n| dom_id(n))
        .collect::<Vec<_>>()
        .join(" ")
}
