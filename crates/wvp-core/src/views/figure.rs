//! A view's geometry as data: primitives of one role and kind, labels, bounds.

use glam::DVec3;

use super::role::Role;

/// How a primitive's points are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A line list: points 2k, 2k + 1 make segment k.
    Lines,
    /// One marker per point.
    Points,
    /// A triangle list: points 3k, 3k + 1, 3k + 2 make triangle k.
    Triangles,
}

/// A set of segments, markers or triangles with one role.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    /// What it depicts.
    pub role: Role,
    /// How `points` is read.
    pub kind: Kind,
    /// The points, in the figure's space.
    pub points: Vec<DVec3>,
    /// Indices into `points` of markers that [`morph`](super::morph) left in clip coordinates because the
    /// divide by w was impossible (w ≤ 0, behind the camera) or would throw them towards
    /// infinity; empty otherwise.
    pub undivided: Vec<usize>,
}

impl Primitive {
    /// A primitive of `kind`.
    #[must_use]
    pub fn new(role: Role, kind: Kind, points: Vec<DVec3>) -> Self {
        Self {
            role,
            kind,
            points,
            undivided: Vec::new(),
        }
    }

    /// A line list.
    #[must_use]
    pub fn lines(role: Role, points: Vec<DVec3>) -> Self {
        Self::new(role, Kind::Lines, points)
    }

    /// Markers.
    #[must_use]
    pub fn points(role: Role, points: Vec<DVec3>) -> Self {
        Self::new(role, Kind::Points, points)
    }

    /// A triangle list.
    #[must_use]
    pub fn triangles(role: Role, points: Vec<DVec3>) -> Self {
        Self::new(role, Kind::Triangles, points)
    }

    /// A closed polyline through `points` as a line list (the last point joins the first).
    #[must_use]
    pub fn closed_loop(role: Role, points: &[DVec3]) -> Self {
        let n = points.len();
        let mut segs = Vec::with_capacity(2 * n);
        for i in 0..n {
            segs.push(points[i]);
            segs.push(points[(i + 1) % n]);
        }
        Self::lines(role, segs)
    }

    /// An open polyline through `points` as a line list.
    #[must_use]
    pub fn polyline(role: Role, points: &[DVec3]) -> Self {
        let segs = points.windows(2).flat_map(|w| [w[0], w[1]]).collect();
        Self::lines(role, segs)
    }

    /// The segments of a line list (a trailing odd point is ignored).
    pub fn segments(&self) -> impl Iterator<Item = [DVec3; 2]> + '_ {
        self.points.chunks_exact(2).map(|c| [c[0], c[1]])
    }
}

/// Text anchored at a point: axis names at their tips, vertex names at the vertices.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// What it names (the role of the primitive it belongs to).
    pub role: Role,
    /// The text, e.g. "x" or "A".
    pub text: String,
    /// The anchor, in the figure's space.
    pub at: DVec3,
    /// True when [`morph`](super::morph) could not divide the anchor by w (see [`Primitive::undivided`]).
    pub undivided: bool,
}

/// An axis-aligned box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The corner with the smallest coordinates.
    pub min: DVec3,
    /// The corner with the largest coordinates.
    pub max: DVec3,
}

impl Bounds {
    /// The smallest box holding every finite point of `points`; `None` if there is none.
    #[must_use]
    pub fn of(points: impl IntoIterator<Item = DVec3>) -> Option<Self> {
        let mut bounds: Option<Self> = None;
        for p in points {
            if !p.is_finite() {
                continue;
            }
            bounds = Some(match bounds {
                None => Self { min: p, max: p },
                Some(b) => Self {
                    min: b.min.min(p),
                    max: b.max.max(p),
                },
            });
        }
        bounds
    }

    /// The smallest box holding both.
    #[must_use]
    pub fn union(self, other: Self) -> Self {
        Self {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The centre.
    #[must_use]
    pub fn centre(self) -> DVec3 {
        (self.min + self.max) / 2.0
    }

    /// Half the diagonal: the radius of the sphere through the corners.
    #[must_use]
    pub fn radius(self) -> f64 {
        (self.max - self.min).length() / 2.0
    }
}

/// A view's geometry: primitives and labels, in one space.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    /// Segments, markers and triangles.
    pub primitives: Vec<Primitive>,
    /// Text anchors.
    pub labels: Vec<Label>,
}

impl Figure {
    /// Adds a primitive.
    pub fn push(&mut self, primitive: Primitive) {
        self.primitives.push(primitive);
    }

    /// Adds a label.
    pub fn label(&mut self, role: Role, text: impl Into<String>, at: DVec3) {
        self.labels.push(Label {
            role,
            text: text.into(),
            at,
            undivided: false,
        });
    }

    /// Appends another figure's primitives and labels.
    pub fn extend(&mut self, other: Self) {
        self.primitives.extend(other.primitives);
        self.labels.extend(other.labels);
    }

    /// The first primitive with this role and kind.
    #[must_use]
    pub fn find(&self, role: Role, kind: Kind) -> Option<&Primitive> {
        self.primitives
            .iter()
            .find(|p| p.role == role && p.kind == kind)
    }

    /// The box around every finite point of every primitive.
    #[must_use]
    pub fn bounds(&self) -> Option<Bounds> {
        self.bounds_where(|_| true)
    }

    /// The box around the finite points of the primitives whose role passes `keep`: e.g. the
    /// ship and the view volume only, to frame them without the grid.
    #[must_use]
    pub fn bounds_where(&self, keep: impl Fn(Role) -> bool) -> Option<Bounds> {
        Bounds::of(
            self.primitives
                .iter()
                .filter(|p| keep(p.role))
                .flat_map(|p| p.points.iter().copied()),
        )
    }

    /// How many points all primitives hold together.
    #[must_use]
    pub fn point_count(&self) -> usize {
        self.primitives.iter().map(|p| p.points.len()).sum()
    }
}
