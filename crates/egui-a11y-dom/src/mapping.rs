//! From an AccessKit node to the description of the DOM element that stands for it.
//!
//! Pure Rust, no browser: the description is a tag, the attributes (ARIA role, name, value and
//! states), the text it contains and, for `<input>` elements, the value the field shows. The
//! [`crate::mirror::Mirror`] compares descriptions between frames and sends only what changed.
//!
//! The mapping is generic: whatever role and properties a node carries (egui's own widgets or
//! nodes an app adds with `Context::accesskit_node_builder`) become the ARIA equivalent.

use accesskit::{AriaCurrent, HasPopup, Invalid, Live, NodeId, Orientation, Role, Toggled};
use accesskit_consumer::NodeRef;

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

/// The ARIA role for an AccessKit role, or `None` where the element's own semantics say it
/// (buttons, inputs) or it has none (generic containers and text).
#[must_use]
pub fn aria_role(role: Role) -> Option<&'static str> {
    use Role as R;
    Some(match role {
        R::Cell | R::LayoutTableCell => "cell",
        R::GridCell => "gridcell",
        R::Image | R::Canvas | R::SvgRoot | R::Video | R::GraphicsDocument => "img",
        R::GraphicsObject => "graphics-object",
        R::GraphicsSymbol => "graphics-symbol",
        R::Link => "link",
        R::Row | R::LayoutTableRow => "row",
        R::ListItem => "listitem",
        R::TreeItem => "treeitem",
        R::ListBoxOption | R::MenuListOption => "option",
        R::MenuItem => "menuitem",
        R::MenuItemCheckBox => "menuitemcheckbox",
        R::MenuItemRadio => "menuitemradio",
        R::Paragraph => "paragraph",
        R::CheckBox => "checkbox",
        R::RadioButton => "radio",
        R::Switch => "switch",
        R::RowHeader => "rowheader",
        R::ColumnHeader => "columnheader",
        R::RowGroup => "rowgroup",
        R::List | R::DescriptionList => "list",
        R::Table | R::LayoutTable => "table",
        R::Grid | R::ListGrid => "grid",
        R::TreeGrid => "treegrid",
        R::Menu | R::MenuListPopup => "menu",
        R::MenuBar => "menubar",
        R::SpinButton | R::NumberInput => "spinbutton",
        R::SearchInput => "searchbox",
        R::Alert => "alert",
        R::AlertDialog => "alertdialog",
        R::Application => "application",
        R::Article => "article",
        R::Banner | R::Header => "banner",
        R::Blockquote => "blockquote",
        R::Caption | R::FigureCaption => "caption",
        R::Code => "code",
        R::ComboBox | R::EditableComboBox => "combobox",
        R::Complementary => "complementary",
        R::Comment => "comment",
        R::ContentDeletion => "deletion",
        R::ContentInsertion => "insertion",
        R::ContentInfo | R::Footer => "contentinfo",
        R::Definition => "definition",
        R::Dialog => "dialog",
        R::Document | R::RootWebArea => "document",
        R::Emphasis => "emphasis",
        R::Feed => "feed",
        R::Figure => "figure",
        R::Form => "form",
        R::Group | R::Details | R::RadioGroup => "group",
        R::Heading => "heading",
        R::ListBox => "listbox",
        R::Log => "log",
        R::Main => "main",
        R::Mark => "mark",
        R::Marquee => "marquee",
        R::Math => "math",
        R::Meter => "meter",
        R::Navigation => "navigation",
        R::Note => "note",
        R::ProgressIndicator => "progressbar",
        R::Region => "region",
        R::ScrollBar => "scrollbar",
        R::Search => "search",
        R::Slider => "slider",
        R::Splitter => "separator",
        R::Status => "status",
        R::Strong => "strong",
        R::Suggestion => "suggestion",
        R::Tab => "tab",
        R::TabList => "tablist",
        R::TabPanel => "tabpanel",
        R::Term => "term",
        R::Time => "time",
        R::Timer => "timer",
        R::Toolbar => "toolbar",
        R::Tooltip => "tooltip",
        R::Tree => "tree",
        _ => return None,
    })
}

/// Roles whose name screen readers read from the element's content: with no children of
/// their own, the name goes in as text (read in browse mode too) rather than `aria-label`.
fn name_from_contents(role: Role) -> bool {
    use Role as R;
    matches!(
        role,
        R::Button
            | R::DefaultButton
            | R::Heading
            | R::Cell
            | R::GridCell
            | R::LayoutTableCell
            | R::ColumnHeader
            | R::RowHeader
            | R::Link
            | R::Tab
            | R::MenuItem
            | R::MenuItemCheckBox
            | R::MenuItemRadio
            | R::ListBoxOption
            | R::MenuListOption
            | R::ListItem
            | R::TreeItem
            | R::CheckBox
            | R::RadioButton
            | R::Switch
            | R::Tooltip
            | R::Caption
            | R::FigureCaption
            | R::Paragraph
    )
}

/// Roles that take no name at all in ARIA (`aria-label` is prohibited on them): their label
/// goes in as text.
fn name_prohibited(role: Role) -> bool {
    use Role as R;
    matches!(
        role,
        R::Unknown
            | R::Label
            | R::TextRun
            | R::GenericContainer
            | R::Pane
            | R::ScrollView
            | R::Window
            | R::Paragraph
            | R::Caption
            | R::Code
            | R::Emphasis
            | R::Strong
            | R::Mark
            | R::Term
            | R::Time
            | R::Section
            | R::LineBreak
            | R::Abbr
            | R::Ruby
            | R::Legend
            | R::ListMarker
    )
}

/// Roles whose value is a range (`aria-valuenow`, `-min`, `-max`, `-text`).
fn is_range(role: Role) -> bool {
    matches!(
        role,
        Role::Slider
            | Role::SpinButton
            | Role::NumberInput
            | Role::ScrollBar
            | Role::ProgressIndicator
            | Role::Meter
            | Role::Splitter
    )
}

/// Roles that take `aria-checked` from the toggled state; other toggled roles (buttons) take
/// `aria-pressed`.
fn is_checkable(role: Role) -> bool {
    matches!(
        role,
        Role::CheckBox
            | Role::RadioButton
            | Role::Switch
            | Role::MenuItemCheckBox
            | Role::MenuItemRadio
            | Role::ListBoxOption
            | Role::TreeItem
    )
}

/// Roles that take `aria-selected`.
fn is_selectable(role: Role) -> bool {
    matches!(
        role,
        Role::Tab
            | Role::ListBoxOption
            | Role::MenuListOption
            | Role::Row
            | Role::TreeItem
            | Role::GridCell
            | Role::Cell
            | Role::ColumnHeader
            | Role::RowHeader
    )
}

/// Roles that take `aria-orientation`.
fn has_orientation(role: Role) -> bool {
    matches!(
        role,
        Role::Slider
            | Role::ScrollBar
            | Role::Splitter
            | Role::TabList
            | Role::Toolbar
            | Role::ListBox
            | Role::Menu
            | Role::MenuBar
            | Role::RadioGroup
            | Role::Tree
            | Role::TreeGrid
    )
}

/// Roles that ARIA (and axe) require `aria-valuenow` on; a separator only when it can take
/// the focus (a static one is a plain divider).
fn needs_numeric_value(role: Role, focusable: bool) -> bool {
    matches!(role, Role::Slider | Role::ScrollBar | Role::Meter)
        || (role == Role::Splitter && focusable)
}

/// The role `node` is presented with, which differs from its AccessKit role where the ARIA
/// equivalent would be invalid or say nothing:
/// - a disclosure triangle (egui's `CollapsingHeader`) is a button (with `aria-expanded`);
/// - a label or unknown node that can be clicked and focused and has a name (egui's
///   `Label::sense(Sense::click())`) is a button: a Tab stop must say what it is;
/// - an unknown node with no name (egui's bare `ui.interact`, such as the toggle icon of
///   `CollapsingState::show_header`) is presented as nothing (see [`describe`]);
/// - a range (slider, scroll bar, meter, focusable separator) with no numeric value, which
///   ARIA requires, is a generic container (egui's scroll bars carry no position);
/// - a combo box that says neither whether it is expanded nor which popup it controls (egui's
///   `ComboBox`, whose popup is a separate layer) is a button with `aria-haspopup`, which
///   needs neither.
#[must_use]
pub fn presented_role(node: &NodeRef<'_>) -> Role {
    let data = node.data();
    let role = node.role();
    let focusable = data.supports_action(accesskit::Action::Focus);
    let clickable = data.supports_action(accesskit::Action::Click);
    match role {
        Role::DisclosureTriangle => Role::Button,
        Role::Label | Role::Unknown if focusable && clickable && has_name(node) => Role::Button,
        Role::ComboBox if data.is_expanded().is_none() && data.controls().is_empty() => {
            Role::Button
        }
        r if needs_numeric_value(r, focusable) && data.numeric_value().is_none() => {
            Role::GenericContainer
        }
        r => r,
    }
}

/// Whether the node has a name of its own: a label, or a label's text.
fn has_name(node: &NodeRef<'_>) -> bool {
    node.label().is_some_and(|l| !l.trim().is_empty())
        || node.data().value().is_some_and(|v| !v.trim().is_empty())
}

/// The tag, and the `type` of an `<input>`, for a role.
fn tag_for(role: Role) -> (Tag, Option<&'static str>) {
    use Role as R;
    match role {
        R::Button | R::DefaultButton => (Tag::Button, None),
        R::TextInput
        | R::DateInput
        | R::DateTimeInput
        | R::WeekInput
        | R::MonthInput
        | R::TimeInput
        | R::EditableComboBox => (Tag::Input, Some("text")),
        R::SearchInput => (Tag::Input, Some("search")),
        R::EmailInput => (Tag::Input, Some("email")),
        R::UrlInput => (Tag::Input, Some("url")),
        R::PhoneNumberInput => (Tag::Input, Some("tel")),
        R::PasswordInput => (Tag::Input, Some("password")),
        // A number field's text may carry a unit or a decimal comma: a text input with the
        // spinbutton role, not `type=number` (which would refuse "90°" and "1,5").
        R::SpinButton | R::NumberInput => (Tag::Input, Some("text")),
        R::MultilineTextInput => (Tag::TextArea, None),
        R::Label | R::TextRun | R::Unknown => (Tag::Span, None),
        _ => (Tag::Div, None),
    }
}

/// A number as CSS and ARIA write it: no trailing `.0`, no exponent for ordinary values.
#[must_use]
pub fn number(v: f64) -> String {
    if v.is_finite() && v.fract().abs() < f64::EPSILON && v.abs() < 1e15 {
        // Exact: an integer below 2^53 prints as one.
        #[expect(clippy::cast_possible_truncation)]
        let i = v as i64;
        i.to_string()
    } else {
        let s = format!("{v}");
        if s == "-0" { "0".to_owned() } else { s }
    }
}

/// The number in a field's text, as a reader types it: `90`, `-1.5`, `1,5` (decimal comma),
/// `−2` (Unicode minus), `45°` (a unit after it). `None` when there is no number.
#[must_use]
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim().replace(['\u{2212}', '\u{2013}'], "-");
    let t = if t.contains('.') {
        t.replace(',', "")
    } else {
        t.replace(',', ".")
    };
    let t: String = t.chars().filter(|c| !c.is_whitespace()).collect();
    // The longest prefix that parses: "45°" -> 45, "1e3 m" -> 1000.
    let end = t
        .char_indices()
        .take_while(|(_, c)| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'))
        .map(|(i, c)| i + c.len_utf8())
        .last()?;
    (1..=end)
        .rev()
        .filter(|&n| t.is_char_boundary(n))
        .find_map(|n| t[..n].parse::<f64>().ok())
        .filter(|v| v.is_finite())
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

fn ids(nodes: &[NodeId], dom_id: &dyn Fn(NodeId) -> String) -> String {
    nodes
        .iter()
        .map(|&n| dom_id(n))
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use accesskit::{Action, Node, Rect, TreeInfo, TreeUpdate};
    use accesskit_consumer::Tree;

    fn one(node: Node) -> Element {
        let mut root = Node::new(Role::Window);
        root.set_children(vec![NodeId(1)]);
        let update = TreeUpdate {
            nodes: vec![(NodeId(0), root), (NodeId(1), node)],
            tree: Some(TreeInfo::new(NodeId(0))),
            tree_id: accesskit::TreeId::ROOT,
            focus: NodeId(0),
        };
        let tree = Tree::new(update, true);
        let n = tree
            .state()
            .node_by_tree_local_id(NodeId(1), accesskit::TreeId::ROOT);
        let Some(n) = n else {
            panic!("node 1 missing");
        };
        describe(&n, &|id| format!("ak-{}", id.0), false)
    }

    #[test]
    fn a_button_is_a_real_button_named_by_its_text() {
        let mut b = Node::new(Role::Button);
        b.set_label("Copy link");
        b.add_action(Action::Click);
        b.add_action(Action::Focus);
        b.set_bounds(Rect::new(0.0, 0.0, 10.0, 10.0));
        let e = one(b);
        assert_eq!(e.tag, Tag::Button);
        assert_eq!(e.kind, Kind::Clickable);
        assert_eq!(e.text.as_deref(), Some("Copy link"));
        assert_eq!(e.attr("role"), None);
        assert_eq!(e.attr("tabindex"), None);
    }

    #[test]
    fn a_toggled_button_is_pressed_and_a_checkbox_checked() {
        let mut b = Node::new(Role::Button);
        b.set_label("Compact");
        b.set_toggled(Toggled::True);
        assert_eq!(one(b).attr("aria-pressed"), Some("true"));
        let mut c = Node::new(Role::CheckBox);
        c.set_label("Show axes");
        c.set_toggled(Toggled::Mixed);
        c.add_action(Action::Focus);
        let e = one(c);
        assert_eq!(e.attr("role"), Some("checkbox"));
        assert_eq!(e.attr("aria-checked"), Some("mixed"));
        assert_eq!(e.attr("tabindex"), Some("0"));
    }

    #[test]
    fn a_slider_has_its_range_and_value_text() {
        let mut s = Node::new(Role::Slider);
        s.set_label("Journey");
        s.set_numeric_value(0.25);
        s.set_min_numeric_value(0.0);
        s.set_max_numeric_value(1.0);
        s.set_value("25 %");
        s.add_action(Action::Focus);
        s.add_action(Action::Increment);
        s.set_orientation(Orientation::Horizontal);
        let e = one(s);
        assert_eq!(e.tag, Tag::Div);
        assert_eq!(e.kind, Kind::Range);
        assert_eq!(e.attr("role"), Some("slider"));
        assert_eq!(e.attr("aria-label"), Some("Journey"));
        assert_eq!(e.attr("aria-valuenow"), Some("0.25"));
        assert_eq!(e.attr("aria-valuemin"), Some("0"));
        assert_eq!(e.attr("aria-valuemax"), Some("1"));
        assert_eq!(e.attr("aria-valuetext"), Some("25 %"));
        assert_eq!(e.attr("aria-orientation"), Some("horizontal"));
        assert_eq!(e.attr("tabindex"), Some("0"));
    }

    #[test]
    fn a_number_field_is_an_input_with_the_spinbutton_role() {
        let mut s = Node::new(Role::SpinButton);
        s.set_label("Yaw");
        s.set_numeric_value(30.0);
        s.set_value("30°");
        s.add_action(Action::Focus);
        s.add_action(Action::SetValue);
        let e = one(s);
        assert_eq!(e.tag, Tag::Input);
        assert_eq!(e.kind, Kind::Number);
        assert_eq!(e.attr("role"), Some("spinbutton"));
        assert_eq!(e.attr("type"), Some("text"));
        assert_eq!(e.attr("aria-valuenow"), Some("30"));
        assert_eq!(e.value.as_deref(), Some("30°"));
        assert_eq!(e.attr("aria-label"), Some("Yaw"));
    }

    #[test]
    fn a_text_field_with_an_error_points_at_its_message() {
        let mut t = Node::new(Role::TextInput);
        t.set_label("Scene JSON");
        t.set_value("{ bad");
        t.set_invalid(Invalid::True);
        t.set_error_message(NodeId(7));
        t.set_placeholder("Paste a scene");
        t.add_action(Action::Focus);
        let e = one(t);
        assert_eq!(e.tag, Tag::Input);
        assert_eq!(e.kind, Kind::Text);
        assert_eq!(e.attr("role"), None);
        assert_eq!(e.value.as_deref(), Some("{ bad"));
        assert_eq!(e.attr("aria-invalid"), Some("true"));
        assert_eq!(e.attr("aria-errormessage"), Some("ak-7"));
        assert_eq!(e.attr("aria-describedby"), Some("ak-7"));
        assert_eq!(e.attr("placeholder"), Some("Paste a scene"));
    }

    #[test]
    fn a_heading_has_its_level_and_text() {
        let mut h = Node::new(Role::Heading);
        h.set_label("Step III: projection");
        h.set_level(3);
        let e = one(h);
        assert_eq!(e.attr("role"), Some("heading"));
        assert_eq!(e.attr("aria-level"), Some("3"));
        assert_eq!(e.text.as_deref(), Some("Step III: projection"));
    }

    #[test]
    fn a_label_is_text_without_aria_label() {
        let mut l = Node::new(Role::Label);
        l.set_value("near");
        let e = one(l);
        assert_eq!(e.tag, Tag::Span);
        assert_eq!(e.text.as_deref(), Some("near"));
        assert!(e.attrs.is_empty(), "{:?}", e.attrs);
    }

    #[test]
    fn table_cells_count_from_one_and_live_regions_are_polite() {
        let mut c = Node::new(Role::Cell);
        c.set_label("0.5");
        c.set_row_index(0);
        c.set_column_index(2);
        let e = one(c);
        assert_eq!(e.attr("role"), Some("cell"));
        assert_eq!(e.attr("aria-rowindex"), Some("1"));
        assert_eq!(e.attr("aria-colindex"), Some("3"));
        let mut s = Node::new(Role::Status);
        s.set_label("Gimbal lock");
        s.set_live(Live::Polite);
        let e = one(s);
        assert_eq!(e.attr("role"), Some("status"));
        assert_eq!(e.attr("aria-live"), Some("polite"));
        let mut t = Node::new(Role::Tab);
        t.set_label("Euler angles");
        t.set_selected(true);
        t.add_action(Action::Click);
        let e = one(t);
        assert_eq!(e.attr("role"), Some("tab"));
        assert_eq!(e.attr("aria-selected"), Some("true"));
        assert_eq!(e.kind, Kind::Clickable);
        assert_eq!(e.text.as_deref(), Some("Euler angles"));
    }

    #[test]
    fn a_disclosure_triangle_is_a_button_that_says_whether_it_is_open() {
        let mut d = Node::new(Role::DisclosureTriangle);
        d.set_label("Inputs");
        d.set_expanded(true);
        d.add_action(Action::Click);
        d.add_action(Action::Focus);
        let e = one(d);
        assert_eq!(e.tag, Tag::Button);
        assert_eq!(e.kind, Kind::Clickable);
        assert_eq!(e.attr("role"), None);
        assert_eq!(e.attr("aria-expanded"), Some("true"));
        assert_eq!(e.text.as_deref(), Some("Inputs"));
        assert_eq!(e.attr("tabindex"), None);
    }

    #[test]
    fn a_clickable_label_is_a_button_named_by_its_text() {
        // egui's `Label::sense(Sense::click())`: the text is the label's value.
        let mut l = Node::new(Role::Label);
        l.set_value("Step II · Camera space");
        l.add_action(Action::Click);
        l.add_action(Action::Focus);
        let e = one(l);
        assert_eq!(e.tag, Tag::Button);
        assert_eq!(e.kind, Kind::Clickable);
        assert_eq!(e.text.as_deref(), Some("Step II · Camera space"));
        assert_eq!(e.attr("aria-description"), None);
        // A label that is only clickable (no focus) stays text.
        let mut t = Node::new(Role::Label);
        t.set_value("near");
        t.add_action(Action::Click);
        assert_eq!(one(t).tag, Tag::Span);
    }

    #[test]
    fn a_focusable_node_without_role_or_name_is_no_tab_stop() {
        // The toggle icon of egui's `CollapsingState::show_header`: a bare `ui.interact`.
        let mut u = Node::new(Role::Unknown);
        u.add_action(Action::Click);
        u.add_action(Action::Focus);
        let e = one(u);
        assert_eq!(e.tag, Tag::Span);
        assert_eq!(e.attr("tabindex"), Some("-1"));
        assert_eq!(e.attr("role"), None);
        assert_eq!(e.text, None);
    }

    #[test]
    fn a_range_without_a_number_is_no_range() {
        // egui's scroll bars: `WidgetInfo::new(Role::ScrollBar)`, no value.
        let mut b = Node::new(Role::ScrollBar);
        b.add_action(Action::Click);
        let e = one(b);
        assert_eq!(e.attr("role"), None);
        assert_eq!(e.attr("aria-valuenow"), None);
        let mut b = Node::new(Role::ScrollBar);
        b.set_numeric_value(0.5);
        assert_eq!(one(b).attr("role"), Some("scrollbar"));
        // A static separator needs no value; a slider with one keeps its role.
        assert_eq!(
            one(Node::new(Role::Splitter)).attr("role"),
            Some("separator")
        );
        let mut s = Node::new(Role::Slider);
        s.set_numeric_value(1.0);
        assert_eq!(one(s).attr("aria-valuenow"), Some("1"));
    }

    #[test]
    fn a_combo_box_without_its_popup_is_a_button_with_a_popup() {
        // egui's `ComboBox`: no expanded state, no link to its popup.
        let mut c = Node::new(Role::ComboBox);
        c.set_label("Exercise");
        c.set_value("1 · Euler angles");
        c.add_action(Action::Click);
        c.add_action(Action::Focus);
        let e = one(c);
        assert_eq!(e.tag, Tag::Button);
        assert_eq!(e.attr("role"), None);
        assert_eq!(e.attr("aria-haspopup"), Some("listbox"));
        assert_eq!(e.attr("aria-description"), Some("1 · Euler angles"));
        assert_eq!(e.text.as_deref(), Some("Exercise"));
        // Without a label, its choice names it.
        let mut c = Node::new(Role::ComboBox);
        c.set_value("1 · Euler angles");
        c.add_action(Action::Click);
        let e = one(c);
        assert_eq!(e.text.as_deref(), Some("1 · Euler angles"));
        assert_eq!(e.attr("aria-description"), None);
        // One that says both stays a combo box.
        let mut c = Node::new(Role::ComboBox);
        c.set_label("Exercise");
        c.set_expanded(false);
        c.set_controls(vec![NodeId(9)]);
        let e = one(c);
        assert_eq!(e.attr("role"), Some("combobox"));
        assert_eq!(e.attr("aria-expanded"), Some("false"));
        assert_eq!(e.attr("aria-controls"), Some("ak-9"));
    }

    #[test]
    fn numbers_read_as_typed() {
        assert_eq!(parse_number("90"), Some(90.0));
        assert_eq!(parse_number(" -1.5 "), Some(-1.5));
        assert_eq!(parse_number("1,5"), Some(1.5));
        assert_eq!(parse_number("\u{2212}2"), Some(-2.0));
        assert_eq!(parse_number("45°"), Some(45.0));
        assert_eq!(parse_number("1e3 m"), Some(1000.0));
        assert_eq!(parse_number("1,000.5"), Some(1000.5));
        assert_eq!(parse_number("abc"), None);
        assert_eq!(parse_number(""), None);
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(3.0), "3");
    }
}
