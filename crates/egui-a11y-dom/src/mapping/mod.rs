//! From an AccessKit node to the description of the DOM element that stands for it.
//!
//! Pure Rust, no browser: the description is a tag, the attributes (ARIA role, name, value and
//! states), the text it contains and, for `<input>` elements, the value the field shows. The
//! [`crate::mirror::Mirror`] compares descriptions between frames and sends only what changed.
//!
//! The mapping is generic: whatever role and properties a node carries (egui's own widgets or
//! nodes an app adds with `Context::accesskit_node_builder`) become the ARIA equivalent.
//!
//! - [`roles`]: which ARIA role, tag and kind of element an AccessKit role becomes;
//! - `states`: the ARIA states and relations (`aria-checked`, `aria-describedby`, ...);
//! - [`numbers`]: numbers as ARIA writes them and as a reader types them.

use accesskit::{NodeId, Role};
use accesskit_consumer::NodeRef;

pub mod numbers;
pub mod roles;
mod states;

#[cfg(test)]
mod tests;

pub use numbers::{number, parse_number};
pub use roles::{aria_role, presented_role};

use roles::{has_name, is_range, name_from_contents, name_prohibited, tag_for};

/// The HTML element a node becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Tag {
    /// A generic block (most roles, through `role=`).
    Div,
    /// Text without a role of its own (labels).
    Span,
    /// A real `<button>`: focusable, activated by Enter and Space.
    Button,
    /// A real `<input>` for text and number fields.
    Input,
    /// A real `<textarea>` for multiline text fields.
    TextArea,
}

impl Tag {
    /// The HTML tag name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Div => "div",
            Self::Span => "span",
            Self::Button => "button",
            Self::Input => "input",
            Self::TextArea => "textarea",
        }
    }

    /// Whether the element can contain the elements of the node's children (an `<input>`
    /// cannot; a text field's text runs stay inside egui).
    #[must_use]
    pub fn has_children(self) -> bool {
        !matches!(self, Self::Input | Self::TextArea)
    }
}

/// How the DOM events on an element become AccessKit actions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Nothing to do (text, containers, figures).
    Static,
    /// Click (and Enter or Space where the element is not a native button) sends `Click`.
    Clickable,
    /// A text field: each edit sends `SetValue` with the text.
    Text,
    /// A number field: the typed number is sent as `SetValue` when committed (Enter, leaving
    /// the field); arrow keys up and down send `Increment` and `Decrement`.
    Number,
    /// A slider or other range: arrow keys and Page Up/Down send `Increment` and `Decrement`,
    /// Home and End set the minimum and maximum.
    Range,
}

/// The description of one element: what the [`crate::mirror::Mirror`] diffs between frames.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Which element.
    pub tag: Tag,
    /// Which events it listens to.
    pub kind: Kind,
    /// Attributes, sorted by name (`role`, `aria-*`, `tabindex`, `type`, ...).
    pub attrs: Vec<(&'static str, String)>,
    /// Text content (a label's text, a button's name when it has no children).
    pub text: Option<String>,
    /// The value an `<input>` or `<textarea>` shows (its `value` property, not an attribute).
    pub value: Option<String>,
}

impl Element {
    /// The value of attribute `name`, if set.
    #[must_use]
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }
}

/// The tag of `node`'s element: what [`describe`] says, without the rest of the description.
#[must_use]
pub fn tag_of(node: &NodeRef<'_>) -> Tag {
    tag_for(presented_role(node)).0
}

/// Describes `node`'s element. `dom_id` gives the element id of another node (for
/// `aria-errormessage`, `aria-describedby`, `aria-controls`); `has_children` says whether
/// the element will contain elements of its own (then its name cannot be its text).
#[must_use]
pub fn describe(
    node: &NodeRef<'_>,
    dom_id: &dyn Fn(NodeId) -> String,
    has_children: bool,
) -> Element {
    let data = node.data();
    let original = node.role();
    let role = presented_role(node);
    let (tag, input_type) = tag_for(role);
    let mut attrs: Vec<(&'static str, String)> = Vec::new();
    let mut text = None;
    let mut value = None;

    if let Some(r) = aria_role(role) {
        // A `<button>`, a text `<input>` and a `<textarea>` say their role themselves.
        let implicit = matches!(tag, Tag::Input | Tag::TextArea) && r == "searchbox";
        if !implicit {
            attrs.push(("role", r.to_owned()));
        }
    }
    if let Some(t) = input_type {
        attrs.push(("type", t.to_owned()));
    }

    // The name.
    // A label presented as a button is named by its text (egui puts a label's text in its
    // value); the value is not said again.
    // So is a combo box presented as a button that has no label: its choice names it.
    let promoted_label = role != original
        && (original == Role::Label || (original == Role::ComboBox && node.label().is_none()));
    let label = node.label().filter(|l| !l.is_empty()).or_else(|| {
        promoted_label
            .then(|| data.value().map(str::to_owned))
            .flatten()
    });
    let own_value = data.value().map(str::to_owned).filter(|_| !promoted_label);
    let text_like = matches!(tag, Tag::Span) || name_prohibited(role);
    if text_like {
        // Text: a label's value, or whatever label the node has.
        let shown = if node.label_comes_from_value() {
            own_value.clone().or(label)
        } else {
            label.or_else(|| own_value.clone())
        };
        text = shown.filter(|_| !has_children);
    } else if let Some(l) = label {
        if name_from_contents(role) && !has_children && tag != Tag::Input {
            text = Some(l);
        } else {
            attrs.push(("aria-label", l));
        }
    }

    // The value.
    match tag {
        Tag::Input | Tag::TextArea => value = Some(node.value().unwrap_or_default()),
        _ => {}
    }
    if is_range(role) {
        if let Some(v) = data.numeric_value() {
            attrs.push(("aria-valuenow", number(v)));
        }
        if let Some(v) = data.min_numeric_value() {
            attrs.push(("aria-valuemin", number(v)));
        }
        if let Some(v) = data.max_numeric_value() {
            attrs.push(("aria-valuemax", number(v)));
        }
        if let Some(v) = own_value.as_ref().filter(|v| !v.is_empty()) {
            attrs.push(("aria-valuetext", v.clone()));
        }
    } else if !text_like
        && !matches!(tag, Tag::Input | Tag::TextArea)
        && let Some(v) = own_value.filter(|v| !v.is_empty())
    {
        // A value on a node that is not a field (a combo box's choice, a figure's reading):
        // the name says it, the value follows as its description.
        attrs.push(("aria-description", v));
    }
    if let Some(d) = data.description() {
        // Replaces a value description above: an explicit description wins.
        attrs.retain(|(n, _)| *n != "aria-description");
        attrs.push(("aria-description", d.to_owned()));
    }
    if let Some(p) = data.placeholder()
        && matches!(tag, Tag::Input | Tag::TextArea)
    {
        attrs.push(("placeholder", p.to_owned()));
    }

    states::push(data, role, original, tag, dom_id, &mut attrs);

    // Focus: native for buttons and fields, `tabindex` for the rest that egui can focus.
    let focusable = data.supports_action(accesskit::Action::Focus);
    let native = matches!(tag, Tag::Button | Tag::Input | Tag::TextArea);
    // A focusable node that has no role and no name would be a Tab stop that a screen reader
    // announces as nothing: egui may still focus it (a click), so it stays focusable from
    // script, out of the Tab order.
    let silent =
        matches!(role, Role::Unknown | Role::GenericContainer) && !has_name(node) && !has_children;
    if focusable && silent {
        attrs.push(("tabindex", "-1".to_owned()));
    } else if focusable && !native {
        attrs.push(("tabindex", "0".to_owned()));
    } else if !focusable && native {
        attrs.push(("tabindex", "-1".to_owned()));
    }

    let kind = match tag {
        Tag::Input | Tag::TextArea if matches!(role, Role::SpinButton | Role::NumberInput) => {
            Kind::Number
        }
        Tag::Input | Tag::TextArea => Kind::Text,
        _ if is_range(role)
            && (data.supports_action(accesskit::Action::Increment)
                || data.supports_action(accesskit::Action::Decrement)
                || data.supports_action(accesskit::Action::SetValue)) =>
        {
            Kind::Range
        }
        _ if data.supports_action(accesskit::Action::Click) => Kind::Clickable,
        _ => Kind::Static,
    };

    attrs.sort_by(|a, b| a.0.cmp(b.0));
    Element {
        tag,
        kind,
        attrs,
        text,
        value,
    }
}
