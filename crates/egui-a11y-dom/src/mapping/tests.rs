//! The mapping of single nodes, each in a one-node tree.

use super::*;
use accesskit::{Action, Node, Rect, TreeInfo, TreeUpdate};
use accesskit::{Invalid, Live, NodeId, Orientation, Role, Toggled};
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
