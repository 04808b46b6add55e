//! The role table: which ARIA role, HTML tag and states an AccessKit role takes, and the role a
//! node is presented with where its own would be invalid ARIA.

use accesskit::Role;
use accesskit_consumer::NodeRef;

use super::Tag;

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
pub(super) fn name_from_contents(role: Role) -> bool {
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
pub(super) fn name_prohibited(role: Role) -> bool {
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
pub(super) fn is_range(role: Role) -> bool {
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
pub(super) fn is_checkable(role: Role) -> bool {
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
pub(super) fn is_selectable(role: Role) -> bool {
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
pub(super) fn has_orientation(role: Role) -> bool {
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
///   `CollapsingState::show_header`) is presented as nothing (see [`super::describe`]);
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
pub(super) fn has_name(node: &NodeRef<'_>) -> bool {
    node.label().is_some_and(|l| !l.trim().is_empty())
        || node.data().value().is_some_and(|v| !v.trim().is_empty())
}

/// The tag, and the `type` of an `<input>`, for a role.
pub(super) fn tag_for(role: Role) -> (Tag, Option<&'static str>) {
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
