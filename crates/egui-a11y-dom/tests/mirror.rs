//! The mirror's operations for hand-built tree updates, and the whole plugin on a real egui
//! context (a button, a slider, a text field, driven through the actions the layer sends).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp)]

use std::sync::{Arc, Mutex};

use accesskit::{Action, Node, NodeId, Rect, Role, TreeId, TreeInfo, TreeUpdate};
use egui_a11y_dom::mapping::{Kind, Tag};
use egui_a11y_dom::mirror::{CssRect, Mirror, Op};

fn update(nodes: Vec<(u64, Node)>, focus: u64) -> TreeUpdate {
    TreeUpdate {
        nodes: nodes.into_iter().map(|(i, n)| (NodeId(i), n)).collect(),
        tree: Some(TreeInfo::new(NodeId(0))),
        tree_id: TreeId::ROOT,
        focus: NodeId(focus),
    }
}

fn root(children: &[u64]) -> Node {
    let mut r = Node::new(Role::Window);
    // egui's root scales points to device pixels.
    r.set_transform(accesskit::Affine::scale(2.0));
    r.set_children(children.iter().map(|&c| NodeId(c)).collect::<Vec<_>>());
    r
}

fn button(label: &str, x: f64) -> Node {
    let mut b = Node::new(Role::Button);
    b.set_label(label);
    b.add_action(Action::Click);
    b.add_action(Action::Focus);
    b.set_bounds(Rect::new(x, 10.0, x + 40.0, 30.0));
    b
}

fn creates(ops: &[Op]) -> Vec<u64> {
    ops.iter()
        .filter_map(|o| match o {
            Op::Create { id, .. } => Some(*id),
            _ => None,
        })
        .collect()
}

#[test]
fn the_first_tree_creates_every_element_placed_in_css_pixels() {
    let mut m = Mirror::new("ak");
    let ops = m.update(
        update(
            vec![
                (0, root(&[1, 2])),
                (1, button("Copy", 5.0)),
                (2, button("Reset", 50.0)),
            ],
            0,
        ),
        2.0,
    );
    assert_eq!(creates(&ops), vec![0, 1, 2]);
    // Root into the layer, then the buttons in order.
    assert!(ops.contains(&Op::Move {
        id: 0,
        parent: None,
        before: None
    }));
    assert!(ops.contains(&Op::Move {
        id: 1,
        parent: Some(0),
        before: None
    }));
    assert!(ops.contains(&Op::Move {
        id: 2,
        parent: Some(0),
        before: None
    }));
    // Points x scale 2 (egui's root) / device pixel ratio 2 = CSS pixels.
    assert!(ops.contains(&Op::SetRect {
        id: 2,
        rect: CssRect {
            left: 50.0,
            top: 10.0,
            width: 40.0,
            height: 20.0
        }
    }));
    let Some(Op::Create {
        dom_id, element, ..
    }) = ops.iter().find(|o| matches!(o, Op::Create { id: 1, .. }))
    else {
        panic!("no create of 1: {ops:?}");
    };
    assert_eq!(dom_id, "ak1");
    assert_eq!(element.tag, Tag::Button);
    assert_eq!(element.text.as_deref(), Some("Copy"));
    assert_eq!(m.order(), vec![0, 1, 2]);
    assert_eq!(m.node_of("ak2"), Some(2));
    assert_eq!(m.node_of("ak9"), None);
    // No focus yet: the root holds it.
    assert!(!ops.iter().any(|o| matches!(o, Op::Focus { .. })));
}

#[test]
fn an_unchanged_frame_sends_nothing_and_a_change_only_itself() {
    let mut m = Mirror::new("ak");
    let tree = || {
        vec![
            (0, root(&[1, 2])),
            (1, button("Copy", 5.0)),
            (2, button("Reset", 50.0)),
        ]
    };
    m.update(update(tree(), 0), 2.0);
    assert_eq!(m.update(update(tree(), 0), 2.0), vec![]);

    let mut nodes = tree();
    nodes[2].1.set_label("Reset to the slide's values");
    nodes[2].1.set_disabled();
    let ops = m.update(update(nodes, 0), 2.0);
    assert_eq!(
        ops,
        vec![
            Op::SetAttr {
                id: 2,
                name: "aria-disabled",
                value: "true".into()
            },
            Op::SetText {
                id: 2,
                text: Some("Reset to the slide's values".into())
            },
        ]
    );
}

#[test]
fn a_slider_and_a_text_field_with_an_error() {
    let mut m = Mirror::new("ak");
    let mut s = Node::new(Role::Slider);
    s.set_label("Journey");
    s.set_numeric_value(0.5);
    s.set_min_numeric_value(0.0);
    s.set_max_numeric_value(1.0);
    s.add_action(Action::Focus);
    s.add_action(Action::Increment);
    s.add_action(Action::Decrement);
    let mut t = Node::new(Role::TextInput);
    t.set_label("near");
    t.set_value("abc");
    t.set_invalid(accesskit::Invalid::True);
    t.set_error_message(NodeId(3));
    t.add_action(Action::Focus);
    t.add_action(Action::SetValue);
    let mut err = Node::new(Role::Label);
    err.set_value("near must be a number");
    let ops = m.update(
        update(
            vec![(0, root(&[1, 2, 3])), (1, s.clone()), (2, t), (3, err)],
            0,
        ),
        1.0,
    );
    let slider = m.element(1).unwrap();
    assert_eq!(slider.kind, Kind::Range);
    assert_eq!(slider.attr("aria-valuenow"), Some("0.5"));
    let field = m.element(2).unwrap();
    assert_eq!((field.tag, field.kind), (Tag::Input, Kind::Text));
    assert_eq!(field.value.as_deref(), Some("abc"));
    assert_eq!(field.attr("aria-errormessage"), Some("ak3"));
    assert_eq!(field.attr("aria-describedby"), Some("ak3"));
    assert_eq!(
        m.element(3).unwrap().text.as_deref(),
        Some("near must be a number")
    );
    assert_eq!(creates(&ops).len(), 4);

    // The slider moves: its value, and nothing else.
    s.set_numeric_value(0.75);
    let mut t2 = Node::new(Role::TextInput);
    t2.set_label("near");
    t2.set_value("abc");
    t2.set_invalid(accesskit::Invalid::True);
    t2.set_error_message(NodeId(3));
    t2.add_action(Action::Focus);
    t2.add_action(Action::SetValue);
    let mut err = Node::new(Role::Label);
    err.set_value("near must be a number");
    let ops = m.update(
        update(vec![(0, root(&[1, 2, 3])), (1, s), (2, t2), (3, err)], 0),
        1.0,
    );
    assert_eq!(
        ops,
        vec![Op::SetAttr {
            id: 1,
            name: "aria-valuenow",
            value: "0.75".into()
        }]
    );
}

#[test]
fn a_table_nests_rows_and_cells_with_positions_relative_to_the_parent() {
    let mut m = Mirror::new("ak");
    let mut table = Node::new(Role::Table);
    table.set_label("M_W");
    table.set_bounds(Rect::new(100.0, 100.0, 200.0, 140.0));
    table.set_children(vec![NodeId(2)]);
    let mut row = Node::new(Role::Row);
    row.set_bounds(Rect::new(100.0, 120.0, 200.0, 140.0));
    row.set_children(vec![NodeId(3), NodeId(4)]);
    let mut h = Node::new(Role::RowHeader);
    h.set_label("x");
    h.set_bounds(Rect::new(100.0, 120.0, 150.0, 140.0));
    let mut c = Node::new(Role::Cell);
    c.set_label("0.5");
    c.set_bounds(Rect::new(150.0, 120.0, 200.0, 140.0));
    let mut heading = Node::new(Role::Heading);
    heading.set_label("Step I");
    heading.set_level(2);
    let ops = m.update(
        update(
            vec![
                (0, root(&[5, 1])),
                (5, heading),
                (1, table),
                (2, row),
                (3, h),
                (4, c),
            ],
            0,
        ),
        2.0,
    );
    assert_eq!(m.order(), vec![0, 5, 1, 2, 3, 4]);
    assert_eq!(m.element(5).unwrap().attr("aria-level"), Some("2"));
    assert_eq!(m.element(1).unwrap().attr("role"), Some("table"));
    assert_eq!(m.element(1).unwrap().attr("aria-label"), Some("M_W"));
    assert_eq!(m.element(3).unwrap().attr("role"), Some("rowheader"));
    assert_eq!(m.element(4).unwrap().text.as_deref(), Some("0.5"));
    // The cell sits 50 points right of its row's corner: 50 CSS px (scale 2 / 2).
    assert!(ops.contains(&Op::SetRect {
        id: 4,
        rect: CssRect {
            left: 50.0,
            top: 0.0,
            width: 50.0,
            height: 20.0
        }
    }));
    assert!(ops.contains(&Op::SetRect {
        id: 2,
        rect: CssRect {
            left: 0.0,
            top: 20.0,
            width: 100.0,
            height: 20.0
        }
    }));
    // A heading without bounds sits at its parent's corner with no size.
    assert!(ops.contains(&Op::SetRect {
        id: 5,
        rect: CssRect {
            left: 0.0,
            top: 0.0,
            width: 0.0,
            height: 0.0
        }
    }));
}

#[test]
fn removal_reorder_and_focus() {
    let mut m = Mirror::new("ak");
    let tree = |order: &[u64], focus| {
        let mut nodes = vec![(0, root(order))];
        for &i in order {
            #[expect(clippy::cast_precision_loss)]
            nodes.push((i, button(&format!("b{i}"), i as f64 * 50.0)));
        }
        update(nodes, focus)
    };
    m.update(tree(&[1, 2, 3], 0), 1.0);

    // Focus moves to 2.
    let ops = m.update(tree(&[1, 2, 3], 2), 1.0);
    assert_eq!(ops, vec![Op::Focus { id: Some(2) }]);
    assert_eq!(m.focus(), Some(2));

    // 3 moves before 1; 2 (focused) goes away.
    let ops = m.update(tree(&[3, 1], 0), 1.0);
    assert!(ops.contains(&Op::Remove { id: 2 }), "{ops:?}");
    assert!(
        ops.contains(&Op::Move {
            id: 3,
            parent: Some(0),
            before: Some(1)
        }),
        "{ops:?}"
    );
    assert!(ops.contains(&Op::Focus { id: None }), "{ops:?}");
    assert_eq!(m.order(), vec![0, 3, 1]);
    assert!(m.element(2).is_none());

    // A node that comes back is created again, in its place.
    let ops = m.update(tree(&[3, 2, 1], 0), 1.0);
    assert_eq!(creates(&ops), vec![2]);
    assert!(
        ops.contains(&Op::Move {
            id: 2,
            parent: Some(0),
            before: Some(1)
        }),
        "{ops:?}"
    );
    assert_eq!(m.order(), vec![0, 3, 2, 1]);

    // Clearing removes everything.
    assert_eq!(m.clear(), [0, 3, 2, 1].map(|id| Op::Remove { id }).to_vec());
    assert!(m.order().is_empty());
}

#[test]
fn a_role_that_changes_the_tag_recreates_the_element_and_keeps_its_children() {
    let mut m = Mirror::new("ak");
    let mut g = Node::new(Role::Group);
    g.set_children(vec![NodeId(2)]);
    m.update(
        update(vec![(0, root(&[1])), (1, g), (2, button("x", 0.0))], 0),
        1.0,
    );
    let mut g = Node::new(Role::Button);
    g.set_children(vec![NodeId(2)]);
    let ops = m.update(
        update(vec![(0, root(&[1])), (1, g), (2, button("x", 0.0))], 0),
        1.0,
    );
    assert_eq!(ops[0], Op::Remove { id: 1 });
    assert_eq!(creates(&ops), vec![1]);
    assert!(
        ops.contains(&Op::Move {
            id: 1,
            parent: Some(0),
            before: None
        }),
        "{ops:?}"
    );
    assert!(
        ops.contains(&Op::Move {
            id: 2,
            parent: Some(1),
            before: None
        }),
        "{ops:?}"
    );
    assert_eq!(m.element(1).unwrap().tag, Tag::Button);
}

/// Records the operations the plugin hands over.
#[derive(Clone, Default)]
struct Recorder(Arc<Mutex<Vec<Vec<Op>>>>);

impl egui_a11y_dom::Sink for Recorder {
    fn apply(&mut self, ops: Vec<Op>, _mirror: &Mirror, _focus_first: bool) {
        self.0.lock().unwrap().push(ops);
    }
}

#[test]
fn the_plugin_mirrors_real_egui_widgets_and_their_actions_reach_the_app() {
    let ctx = egui::Context::default();
    let rec = Recorder::default();
    let (plugin, switch) = egui_a11y_dom::plugin(&ctx, "ak", Box::new(rec.clone()));
    ctx.add_plugin(plugin);

    let mut clicks = 0;
    let mut value = 10.0_f64;
    let mut text = String::from("hello");
    let frame = |ctx: &egui::Context, clicks: &mut i32, value: &mut f64, text: &mut String| {
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            if ui.button("Press me").clicked() {
                *clicks += 1;
            }
            ui.add(egui::DragValue::new(value).range(0.0..=100.0));
            ui.add(egui::Slider::new(value, 0.0..=100.0).text("Yaw"));
            ui.text_edit_singleline(text);
        });
        out.textures_delta.clear();
    };

    // Off: no tree, nothing recorded.
    frame(&ctx, &mut clicks, &mut value, &mut text);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    assert!(rec.0.lock().unwrap().is_empty());
    assert!(!switch.is_on());

    switch.turn_on(false);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    let first = rec.0.lock().unwrap().last().cloned().unwrap();
    let created: Vec<_> = first
        .iter()
        .filter_map(|o| match o {
            Op::Create { id, element, .. } => Some((*id, element.clone())),
            _ => None,
        })
        .collect();
    let find = |pred: &dyn Fn(&egui_a11y_dom::mapping::Element) -> bool| {
        created
            .iter()
            .find(|(_, e)| pred(e))
            .map(|(id, e)| (*id, e.clone()))
            .unwrap_or_else(|| panic!("not found in {created:#?}"))
    };
    let (button_id, b) = find(&|e| e.tag == Tag::Button && e.text.as_deref() == Some("Press me"));
    assert_eq!(b.kind, Kind::Clickable);
    let (drag_id, d) = find(&|e| e.attr("role") == Some("spinbutton"));
    assert_eq!((d.tag, d.kind), (Tag::Input, Kind::Number));
    assert_eq!(d.attr("aria-valuenow"), Some("10"));
    let (slider_id, s) = find(&|e| e.attr("role") == Some("slider"));
    assert_eq!(s.attr("aria-valuemax"), Some("100"));
    assert_eq!(s.attr("aria-label"), Some("Yaw"));
    let (text_id, t) = find(&|e| e.kind == Kind::Text);
    assert_eq!(t.value.as_deref(), Some("hello"));

    // A click on the mirrored button clicks egui's.
    switch.action(button_id, Action::Click, None);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    assert_eq!(clicks, 1);

    // Set value on the number field, then increment the slider.
    switch.action(
        drag_id,
        Action::SetValue,
        Some(accesskit::ActionData::NumericValue(90.0)),
    );
    frame(&ctx, &mut clicks, &mut value, &mut text);
    assert_eq!(value, 90.0);
    let ops = rec.0.lock().unwrap().last().cloned().unwrap();
    assert!(
        ops.contains(&Op::SetAttr {
            id: drag_id,
            name: "aria-valuenow",
            value: "90".into()
        }),
        "{ops:?}"
    );
    switch.action(slider_id, Action::Increment, None);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    assert!(value > 90.0, "{value}");

    // Typing into the mirrored text field sets egui's text.
    switch.action(
        text_id,
        Action::SetValue,
        Some(accesskit::ActionData::Value("near = 0.1".into())),
    );
    frame(&ctx, &mut clicks, &mut value, &mut text);
    assert_eq!(text, "near = 0.1");

    // Focus from the layer moves egui's focus, and the mirror reports it back.
    switch.action(slider_id, Action::Focus, None);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    let all: Vec<Op> = rec.0.lock().unwrap().iter().flatten().cloned().collect();
    assert!(
        all.contains(&Op::Focus {
            id: Some(slider_id)
        }),
        "no focus op"
    );

    // Off again: nothing more recorded.
    switch.turn_off();
    let n = rec.0.lock().unwrap().len();
    frame(&ctx, &mut clicks, &mut value, &mut text);
    frame(&ctx, &mut clicks, &mut value, &mut text);
    assert_eq!(rec.0.lock().unwrap().len(), n);
}
