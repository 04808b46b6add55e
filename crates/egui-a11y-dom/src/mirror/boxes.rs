//! Where each element goes: its box from the node's bounds, relative to its parent element, in
//! CSS pixels.

use super::ops::{CssRect, Op};
use super::work::Work;
use super::{IdMap, IdSet, Mirrored};

impl Work<'_> {
    /// Places the boxes of `dirty` (and of the children of any that moved), parents first.
    pub(super) fn place(&mut self, dirty: &[u64]) {
        let depth = |nodes: &IdMap<Mirrored>, mut id: u64| {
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
        let mut done = IdSet::default();
        for (_, id) in keyed {
            self.place_one(id, &mut done);
        }
    }

    fn place_one(&mut self, id: u64, done: &mut IdSet) {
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
