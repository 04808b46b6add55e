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
//!
//! - [`ops`]: the operations and the boxes they place;
//! - `work`: one update's changes to the elements and their order;
//! - `boxes`: where each element goes.

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

use accesskit::{NodeId, TreeId, TreeUpdate};
use accesskit_consumer::{NodeRef, Tree, TreeChangeHandler};

use crate::mapping::Element;

mod boxes;
pub mod ops;
mod work;

pub use ops::{CssRect, Op};

use work::Work;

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

/// A map keyed by node id, hashed as it is.
type IdMap<V> = HashMap<u64, V, BuildHasherDefault<IdHasher>>;

/// A set of node ids, hashed as they are.
type IdSet = HashSet<u64, BuildHasherDefault<IdHasher>>;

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
    nodes: IdMap<Mirrored>,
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
            nodes: IdMap::default(),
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

    /// The root node, once mirrored: its element is the layer's first child, the size of
    /// egui's whole screen.
    #[must_use]
    pub fn root(&self) -> Option<u64> {
        self.root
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
                // egui sends every node every frame, and the consumer's diff costs per node it
                // is given; its tree holds each node as the last update had it, so that is
                // what a node is compared with (no copy of the tree of our own).
                let state = tree.state();
                update.nodes.retain(|(id, node)| {
                    state
                        .node_by_tree_local_id(*id, TreeId::ROOT)
                        .is_none_or(|old| old.data() != node)
                });
                tree.update_and_process_changes(update, &mut changes);
            }
            None => {
                if update.tree.is_none() {
                    // An incremental update before any full tree: nothing to apply it to.
                    return Vec::new();
                }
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
            structure: IdSet::default(),
            placed: IdSet::default(),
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
