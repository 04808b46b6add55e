//! The mirror: turns each frame's AccessKit [`TreeUpdate`] into the DOM operations that bring
//! the layer up to date, and only those.
//!
//! `accesskit_consumer`'s tree computes what changed since the last update (egui sends the
//! whole tree every frame); the mirror keeps the last description, place and position of each
//! element and emits an [`Op`] only where one of them differs. Pure Rust: the browser side
//! (`dom.rs`) applies the operations, and the tests here read them.
//!
//! Positions: each element is placed absolutely, relative to its parent element, from the
//! node's bounding box (egui's root scales points to physical pixels) divided by the device
//! pixels per CSS pixel. A node without bounds sits at its parent's origin with no size.

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

use accesskit::{NodeId, TreeId, TreeUpdate};
use accesskit_consumer::{NodeRef, Tree, TreeChangeHandler, TreeState};

use crate::mapping::{Element, describe};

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

/// What the mirror knows of one element.
struct Mirrored {
    element: Element,
    parent: Option<u64>,
    /// The element's children, in their DOM order.
    children: Vec<u64>,
    /// The top-left corner of the node's box in CSS pixels, relative to the layer.
    origin: (f64, f64),
    rect: Option<CssRect>,
}

/// The change handler: collects the ids `accesskit_consumer` reports.
#[derive(Default)]
struct Changes {
    changed: Vec<NodeId>,
    removed: Vec<NodeId>,
}

impl TreeChangeHandler for Changes {
    fn node_added(&mut self, node: &NodeRef<'_>) {
        self.changed.push(node.locate().0);
    }
    fn node_updated(&mut self, _old: &NodeRef<'_>, new: &NodeRef<'_>) {
        self.changed.push(new.locate().0);
    }
    fn focus_moved(&mut self, _old: Option<&NodeRef<'_>>, _new: Option<&NodeRef<'_>>) {}
    fn node_removed(&mut self, node: &NodeRef<'_>) {
        self.removed.push(node.locate().0);
    }
}

/// egui's node ids are hashes already: hashing them again is wasted work on every node of every
/// frame.
#[derive(Default)]
struct IdHasher(u64);

impl Hasher for IdHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(b);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = v;
    }
}

/// The state of the layer as the operations so far have left it.
pub struct Mirror {
    prefix: String,
    tree: Option<Tree>,
    /// Each node as the last update had it: egui sends every node every frame, and the
    /// consumer is given only those that differ (its diff costs per node it is given).
    last: HashMap<NodeId, accesskit::Node, BuildHasherDefault<IdHasher>>,
    nodes: HashMap<u64, Mirrored>,
    root: Option<u64>,
    focus: Option<u64>,
    /// Device pixels per CSS pixel at the last update.
    scale: f64,
}

impl Mirror {
    /// An empty mirror whose elements get ids `{prefix}{node id}`.
    #[must_use]
    pub fn new(prefix: &str) -> Self {
        Self {
            prefix: prefix.to_owned(),
            tree: None,
            last: HashMap::default(),
            nodes: HashMap::new(),
            root: None,
            focus: None,
            scale: 1.0,
        }
    }

    /// The element id of node `id`.
    #[must_use]
    pub fn dom_id(&self, id: u64) -> String {
        format!("{}{id}", self.prefix)
    }

    /// The node of element id `dom_id`, if it is one of this mirror's.
    #[must_use]
    pub fn node_of(&self, dom_id: &str) -> Option<u64> {
        let id = dom_id.strip_prefix(&self.prefix)?.parse().ok()?;
        self.nodes.contains_key(&id).then_some(id)
    }

    /// The description of node `id`'s element, if it is mirrored.
    #[must_use]
    pub fn element(&self, id: u64) -> Option<&Element> {
        self.nodes.get(&id).map(|m| &m.element)
    }

    /// The numeric range of node `id` as egui last reported it: (min, max).
    #[must_use]
    pub fn range(&self, id: u64) -> (Option<f64>, Option<f64>) {
        let data = self
            .tree
            .as_ref()
            .and_then(|t| t.state().node_by_tree_local_id(NodeId(id), TreeId::ROOT));
        data.map_or((None, None), |n| {
            (n.data().min_numeric_value(), n.data().max_numeric_value())
        })
    }

    /// The node egui's focus is on, if mirrored.
    #[must_use]
    pub fn focus(&self) -> Option<u64> {
        self.focus
    }

    /// The mirrored nodes in document order (depth first), for tests and tab order.
    #[must_use]
    pub fn order(&self) -> Vec<u64> {
        let mut out = Vec::new();
        let mut stack: Vec<u64> = self.root.into_iter().collect();
        while let Some(id) = stack.pop() {
            out.push(id);
            if let Some(m) = self.nodes.get(&id) {
                stack.extend(m.children.iter().rev());
            }
        }
        out
    }

    /// Forgets everything and returns the operations that empty the layer.
    pub fn clear(&mut self) -> Vec<Op> {
        let ops = self
            .order()
            .into_iter()
            .map(|id| Op::Remove { id })
            .collect();
        self.tree = None;
        self.last.clear();
        self.nodes.clear();
        self.root = None;
        self.focus = None;
        ops
    }

    /// Applies one frame's tree. `scale` is the device pixels per CSS pixel (the page's
    /// `devicePixelRatio`, egui's native pixels per point).
    pub fn update(&mut self, mut update: TreeUpdate, scale: f64) -> Vec<Op> {
        let mut changes = Changes::default();
        match &mut self.tree {
            Some(tree) => {
                // Only what differs from the last update: AccessKit's updates are incremental
                // (a node left out is unchanged; one no longer anyone's child is removed).
                let last = &mut self.last;
                update.nodes.retain(|(id, node)| {
                    if last.get(id) == Some(node) {
                        false
                    } else {
                        last.insert(*id, node.clone());
                        true
                    }
                });
                tree.update_and_process_changes(update, &mut changes);
                for id in &changes.removed {
                    self.last.remove(id);
                }
            }
            None => {
                if update.tree.is_none() {
                    // An incremental update before any full tree: nothing to apply it to.
                    return Vec::new();
                }
                self.last = update.nodes.iter().cloned().collect();
                let tree = Tree::new(update, true);
                let mut stack = vec![tree.state().root()];
                while let Some(n) = stack.pop() {
                    changes.changed.push(n.locate().0);
                    stack.extend(n.children());
                }
                self.tree = Some(tree);
            }
        }
        let scale_changed = (scale - self.scale).abs() > 1e-9;
        self.scale = scale;
        let Some(tree) = self.tree.as_ref() else {
            return Vec::new();
        };
        let mut work = Work {
            prefix: &self.prefix,
            state: tree.state(),
            nodes: &mut self.nodes,
            root: &mut self.root,
            ops: Vec::new(),
            structure: HashSet::new(),
            placed: HashSet::new(),
            scale,
        };
        work.remove(&changes.removed);
        work.sync(&changes.changed);
        work.reconcile();
        let dirty: Vec<u64> = if scale_changed {
            work.nodes.keys().copied().collect()
        } else {
            std::mem::take(&mut work.placed).into_iter().collect()
        };
        work.place(&dirty);
        let mut ops = work.ops;

        let focus = tree.state().focus_id().and_then(|_| {
            let mut n = Some(tree.state().focus_in_tree());
            while let Some(node) = n {
                let id = node.locate().0.0;
                if node.is_root() {
                    return None;
                }
                if self.nodes.contains_key(&id) {
                    return Some(id);
                }
                n = node.parent();
            }
            None
        });
        if focus != self.focus {
            self.focus = focus;
            ops.push(Op::Focus { id: focus });
        }
        ops
    }
}

/// One update's work on the mirror's state.
struct Work<'a> {
    prefix: &'a str,
    state: &'a TreeState,
    nodes: &'a mut HashMap<u64, Mirrored>,
    root: &'a mut Option<u64>,
    ops: Vec<Op>,
    /// Elements whose children must be put in order.
    structure: HashSet<u64>,
    /// Elements whose box must be placed again.
    placed: HashSet<u64>,
    scale: f64,
}

impl<'a> Work<'a> {
    fn node(&self, id: u64) -> Option<NodeRef<'a>> {
        self.state.node_by_tree_local_id(NodeId(id), TreeId::ROOT)
    }

    fn remove(&mut self, removed: &[NodeId]) {
        for id in removed {
            self.forget(id.0);
        }
    }

    /// Removes node `id`'s element and the state of every element inside it.
    fn forget(&mut self, id: u64) {
        let Some(m) = self.nodes.remove(&id) else {
            return;
        };
        self.ops.push(Op::Remove { id });
        if let Some(p) = m.parent.and_then(|p| self.nodes.get_mut(&p)) {
            p.children.retain(|&c| c != id);
        }
        if *self.root == Some(id) {
            *self.root = None;
        }
        // The elements inside go with it; each is named, so the page forgets them too.
        let mut stack = m.children;
        while let Some(c) = stack.pop() {
            if let Some(cm) = self.nodes.remove(&c) {
                self.ops.push(Op::Remove { id: c });
                stack.extend(cm.children);
            }
        }
    }

    /// Describes each changed node again, parents before children.
    fn sync(&mut self, changed: &[NodeId]) {
        let mut order: Vec<(usize, u64)> = changed
            .iter()
            .filter_map(|id| {
                let n = self.node(id.0)?;
                let mut depth = 0;
                let mut p = n.parent();
                while let Some(pn) = p {
                    depth += 1;
                    p = pn.parent();
                }
                Some((depth, id.0))
            })
            .collect();
        order.sort_unstable();
        order.dedup();
        for (_, id) in order {
            self.sync_one(id);
        }
    }

    /// Whether node `n` gets an element: the root, and any node whose parent has one that
    /// can hold children.
    fn wanted(&self, n: &NodeRef<'_>) -> bool {
        if n.is_root() {
            return true;
        }
        if matches!(n.role(), accesskit::Role::TextRun) {
            return false;
        }
        n.parent().is_some_and(|p| {
            self.nodes
                .get(&p.locate().0.0)
                .is_some_and(|m| m.element.tag.has_children())
        })
    }

    fn sync_one(&mut self, id: u64) {
        let Some(n) = self.node(id) else {
            return;
        };
        if !self.wanted(&n) {
            self.forget(id);
            return;
        }
        let prefix = self.prefix;
        let dom_id = |n: NodeId| format!("{prefix}{}", n.0);
        let (tag, _) = {
            let e = describe(&n, &dom_id, false);
            (e.tag, e.kind)
        };
        let has_children = tag.has_children()
            && n.children()
                .any(|c| !matches!(c.role(), accesskit::Role::TextRun));
        let element = describe(&n, &dom_id, has_children);
        let parent = n.parent().map(|p| p.locate().0.0);
        let is_root = n.is_root();
        let wanted_children: Vec<u64> = n.children().map(|c| c.locate().0.0).collect();

        let recreate = self
            .nodes
            .get(&id)
            .is_some_and(|m| m.element.tag != element.tag);
        if recreate {
            // Another tag: a new element; the children that stay are moved into it.
            let m = self.nodes.remove(&id);
            self.ops.push(Op::Remove { id });
            if let Some(p) = m
                .as_ref()
                .and_then(|m| m.parent)
                .and_then(|p| self.nodes.get_mut(&p))
            {
                p.children.retain(|&c| c != id);
            }
            if let Some(m) = m {
                self.nodes.insert(
                    id,
                    Mirrored {
                        element: element.clone(),
                        parent: None,
                        children: Vec::new(),
                        origin: m.origin,
                        rect: None,
                    },
                );
                for c in m.children {
                    if let Some(cm) = self.nodes.get_mut(&c) {
                        cm.parent = None;
                    }
                }
                if !element.tag.has_children() {
                    for c in wanted_children {
                        self.forget(c);
                    }
                }
            }
            self.ops.push(Op::Create {
                id,
                dom_id: dom_id(NodeId(id)),
                element,
            });
            self.after_create(id, parent, is_root);
            return;
        }
        match self.nodes.get_mut(&id) {
            Some(m) => {
                let old = std::mem::replace(&mut m.element, element);
                diff(id, &old, &m.element, &mut self.ops);
                if m.element.tag.has_children() {
                    self.structure.insert(id);
                }
                // A parent that changed is reconciled through that parent.
                if m.parent != parent
                    && !is_root
                    && let Some(p) = parent
                {
                    self.structure.insert(p);
                }
                self.placed.insert(id);
            }
            None => {
                self.nodes.insert(
                    id,
                    Mirrored {
                        element: element.clone(),
                        parent: None,
                        children: Vec::new(),
                        origin: (0.0, 0.0),
                        rect: None,
                    },
                );
                self.ops.push(Op::Create {
                    id,
                    dom_id: dom_id(NodeId(id)),
                    element,
                });
                self.after_create(id, parent, is_root);
            }
        }
    }

    fn after_create(&mut self, id: u64, parent: Option<u64>, is_root: bool) {
        if is_root {
            *self.root = Some(id);
            self.ops.push(Op::Move {
                id,
                parent: None,
                before: None,
            });
        } else if let Some(p) = parent {
            self.structure.insert(p);
        }
        self.structure.insert(id);
        self.placed.insert(id);
    }

    /// Puts the children of every element in `structure` in the tree's order.
    fn reconcile(&mut self) {
        let mut parents: Vec<u64> = self.structure.drain().collect();
        parents.sort_unstable();
        for p in parents {
            let Some(n) = self.node(p) else {
                continue;
            };
            let want: Vec<u64> = n
                .children()
                .map(|c| c.locate().0.0)
                .filter(|c| self.nodes.contains_key(c))
                .collect();
            for (i, &c) in want.iter().enumerate() {
                let at = self.nodes.get(&p).and_then(|m| m.children.get(i).copied());
                if at == Some(c) {
                    continue;
                }
                // Take `c` out of its old parent's list (maybe this one), then insert it.
                let old_parent = self.nodes.get(&c).and_then(|m| m.parent);
                if let Some(op) = old_parent.and_then(|op| self.nodes.get_mut(&op)) {
                    op.children.retain(|&x| x != c);
                }
                let Some(pm) = self.nodes.get_mut(&p) else {
                    break;
                };
                let before = pm.children.get(i).copied();
                pm.children.insert(i.min(pm.children.len()), c);
                if let Some(cm) = self.nodes.get_mut(&c) {
                    cm.parent = Some(p);
                }
                self.ops.push(Op::Move {
                    id: c,
                    parent: Some(p),
                    before,
                });
                self.placed.insert(c);
            }
            // Children still listed past the wanted ones left the tree here without an
            // element of their own being removed (their new parent moved them): drop them.
            if let Some(pm) = self.nodes.get_mut(&p) {
                pm.children.truncate(want.len());
            }
        }
    }

    /// Places the boxes of `dirty` (and of the children of any that moved), parents first.
    fn place(&mut self, dirty: &[u64]) {
        let depth = |nodes: &HashMap<u64, Mirrored>, mut id: u64| {
            let mut d = 0_usize;
            while let Some(p) = nodes.get(&id).and_then(|m| m.parent) {
                d += 1;
                id = p;
            }
            d
        };
        let mut keyed: Vec<(usize, u64)> = dirty
            .iter()
            .map(|&id| (depth(self.nodes, id), id))
            .collect();
        keyed.sort_unstable();
        let mut done = HashSet::new();
        for (_, id) in keyed {
            self.place_one(id, &mut done);
        }
    }

    fn place_one(&mut self, id: u64, done: &mut HashSet<u64>) {
        if !done.insert(id) {
            return;
        }
        let bounds = self.node(id).and_then(|n| n.bounding_box());
        let Some(m) = self.nodes.get(&id) else {
            return;
        };
        let parent_origin = m
            .parent
            .and_then(|p| self.nodes.get(&p))
            .map_or((0.0, 0.0), |p| p.origin);
        let s = self.scale;
        let (origin, rect) = match bounds {
            Some(b) => {
                let (x0, y0) = (round(b.x0 / s), round(b.y0 / s));
                let (x1, y1) = (round(b.x1 / s), round(b.y1 / s));
                (
                    (x0, y0),
                    CssRect {
                        left: round(x0 - parent_origin.0),
                        top: round(y0 - parent_origin.1),
                        width: round((x1 - x0).max(0.0)),
                        height: round((y1 - y0).max(0.0)),
                    },
                )
            }
            None => (
                parent_origin,
                CssRect {
                    left: 0.0,
                    top: 0.0,
                    width: 0.0,
                    height: 0.0,
                },
            ),
        };
        let Some(m) = self.nodes.get_mut(&id) else {
            return;
        };
        if m.rect != Some(rect) {
            m.rect = Some(rect);
            self.ops.push(Op::SetRect { id, rect });
        }
        if m.origin != origin {
            m.origin = origin;
            let children = m.children.clone();
            for c in children {
                done.remove(&c);
                self.place_one(c, done);
            }
        }
    }
}

/// To a hundredth of a CSS pixel: finer changes are noise, and exact values compare.
fn round(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

/// The operations that turn element `old` into `new` (same tag).
fn diff(id: u64, old: &Element, new: &Element, ops: &mut Vec<Op>) {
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
