//! One update's work on the mirror's state: elements created, described again, removed, and
//! put in the tree's order.

use accesskit::{NodeId, TreeId};
use accesskit_consumer::{NodeRef, TreeState};

use super::ops::{Op, diff};
use super::{IdMap, IdSet, Mirrored};
use crate::mapping::{describe, tag_of};

/// One update's work on the mirror's state.
pub(super) struct Work<'a> {
    pub(super) prefix: &'a str,
    pub(super) state: &'a TreeState,
    pub(super) nodes: &'a mut IdMap<Mirrored>,
    pub(super) root: &'a mut Option<u64>,
    pub(super) ops: Vec<Op>,
    /// Elements whose children must be put in order.
    pub(super) structure: IdSet,
    /// Elements whose box must be placed again.
    pub(super) placed: IdSet,
    pub(super) scale: f64,
}

impl<'a> Work<'a> {
    pub(super) fn node(&self, id: u64) -> Option<NodeRef<'a>> {
        self.state.node_by_tree_local_id(NodeId(id), TreeId::ROOT)
    }

    pub(super) fn remove(&mut self, removed: &[NodeId]) {
        for id in removed {
            self.forget(id.0);
        }
    }

    /// Removes node `id`'s element and the state of every element inside it.
    pub(super) fn forget(&mut self, id: u64) {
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
    pub(super) fn sync(&mut self, changed: &[NodeId]) {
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
        let has_children = tag_of(&n).has_children()
            && n.children()
                .any(|c| !matches!(c.role(), accesskit::Role::TextRun));
        let element = describe(&n, &dom_id, has_children);
        let parent = n.parent().map(|p| p.locate().0.0);
        let is_root = n.is_root();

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
                    for c in n.children() {
                        self.forget(c.locate().0.0);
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
    pub(super) fn reconcile(&mut self) {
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
}
