//! Geometry of the 3D views, as data: what to draw, never how it looks.
//!
//! Every view is a [`Figure`]: a list of [`Primitive`]s (line segments, points or triangles in
//! world coordinates, f64) and [`Label`]s (text anchored at a point). Each primitive carries a
//! [`Role`] that names what it is (a world axis, a frustum edge, a vertex behind the camera, the
//! inner gimbal ring…); the app maps roles to its theme's colours and widths, and wvp-render
//! draws the result. The core computes every point; the app computes none.
//!
//! | module | figure |
//! |---|---|
//! | [`observer`] | world axes, ground grid, ship with its axes, camera with its axes and view volume, rays, flagged vertices |
//! | [`camera_image`] | what the camera sees, drawn through the trace's `gpu.clip_from_object`, and where Step V's pixels fall on it |
//! | [`morph`] | any figure carried through the spaces object → world → view → clip → NDC, continuously |
//! | [`orbit`] | the observer's own camera: orbit, zoom, fit, wgpu `clip_from_world` |
//! | [`screen`] | projection to pixels (wgpu's rasterization convention), rays through pixels, picking |
//! | [`gimbal`] | three nested rings for an Euler order, gimbal lock and the angle that survives it |
//! | [`motion`] | world- versus local-space increments on two copies of a body |
//! | [`arcs`] | the axis-angle picture of a quaternion; slerp versus matrix lerp |
//!
//! ## Conventions
//!
//! | what | convention |
//! |---|---|
//! | coordinates | world space, right-handed, y up, f64 (the morph's output is in the chosen space) |
//! | [`Kind::Lines`] | a line list: points 2k and 2k + 1 form segment k |
//! | [`Kind::Triangles`] | a triangle list: points 3k, 3k + 1, 3k + 2 |
//! | [`Kind::Points`] | one marker per point |
//! | angles | radians |
//!
//! Nothing here panics: non-finite or degenerate input gives a [`ViewError`], and points that a
//! step cannot map (the divide by w ≤ 0) are flagged, not moved.

use glam::{DMat4, DVec3};
use thiserror::Error;

use crate::error::MathError;
use crate::pipeline::Plane;

pub mod arcs;
pub mod camera_image;
pub mod gimbal;
pub mod morph;
pub mod motion;
pub mod observer;
pub mod orbit;
pub mod screen;

/// Why a view's geometry could not be computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ViewError {
    /// An input was NaN or infinite.
    #[error("{what} must be a finite number (got {value})")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The value received.
        value: f64,
    },
    /// A matrix that must be inverted is singular (or not finite).
    #[error("{what} is not invertible (determinant {determinant:e}), so {consequence}")]
    Singular {
        /// The matrix, e.g. "M_W".
        what: &'static str,
        /// Its determinant.
        determinant: f64,
        /// What cannot be computed because of it.
        consequence: &'static str,
    },
    /// A size or length must be positive.
    #[error("{what} must be greater than 0 (got {value})")]
    NotPositive {
        /// Which input.
        what: &'static str,
        /// The value received.
        value: f64,
    },
    /// A direction was the zero vector.
    #[error("{what} is the zero vector, so it has no direction")]
    ZeroVector {
        /// Which input.
        what: &'static str,
    },
    /// The point is behind the camera that looks at it (w ≤ 0 in its clip space).
    #[error("the point is behind the camera (w = {w} ≤ 0), so it has no pixel")]
    BehindCamera {
        /// The clip-space w.
        w: f64,
    },
    /// A viewport without pixels.
    #[error("the viewport must be at least 1 × 1 pixels (got {width} × {height})")]
    EmptyViewport {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// A maths error of the core (an invalid projection, look-at, quaternion…).
    #[error(transparent)]
    Math(#[from] MathError),
}

/// Checks that `value` is finite.
pub(crate) fn finite(what: &'static str, value: f64) -> Result<f64, ViewError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ViewError::NonFinite { what, value })
    }
}

/// Checks that every component of `v` is finite.
pub(crate) fn finite_vec(what: &'static str, v: DVec3) -> Result<DVec3, ViewError> {
    for c in v.to_array() {
        finite(what, c)?;
    }
    Ok(v)
}

/// The inverse of `m`, or [`ViewError::Singular`] when it has none worth the name.
pub(crate) fn inverse(
    m: DMat4,
    what: &'static str,
    consequence: &'static str,
) -> Result<DMat4, ViewError> {
    let determinant = m.determinant();
    // Relative to the size of the entries, so that a tiny but regular matrix still inverts.
    let scale = m
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |acc, v| acc.max(v.abs()));
    let singular = ViewError::Singular {
        what,
        determinant,
        consequence,
    };
    if !determinant.is_finite() || !scale.is_finite() || scale == 0.0 {
        return Err(singular);
    }
    if determinant.abs() <= 1e-14 * scale.powi(4) {
        return Err(singular);
    }
    let inv = m.inverse();
    if inv.to_cols_array().iter().all(|v| v.is_finite()) {
        Ok(inv)
    } else {
        Err(singular)
    }
}

/// One of the three coordinate axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// x (the theme's red).
    X,
    /// y (green).
    Y,
    /// z (blue).
    Z,
}

impl Axis {
    /// x, y, z in order.
    pub const ALL: [Self; 3] = [Self::X, Self::Y, Self::Z];

    /// The unit vector along the axis.
    #[must_use]
    pub fn unit(self) -> DVec3 {
        match self {
            Self::X => DVec3::X,
            Self::Y => DVec3::Y,
            Self::Z => DVec3::Z,
        }
    }

    /// "x", "y" or "z".
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
        }
    }

    /// 0, 1 or 2.
    #[must_use]
    pub fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }
}

/// How a vertex fares in the view volume, as the trace flags it (the stage table's colours).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VertexFlag {
    /// Inside all six planes.
    Inside,
    /// In front of the camera but outside at least one plane (the trace names them).
    Outside,
    /// Behind the camera: w ≤ 0, no divide possible.
    BehindCamera,
}

impl VertexFlag {
    /// The flag of a traced vertex.
    #[must_use]
    pub fn of(v: &crate::pipeline::VertexTrace) -> Self {
        if v.behind_camera {
            Self::BehindCamera
        } else if v.inside {
            Self::Inside
        } else {
            Self::Outside
        }
    }
}

/// Which edges of the view volume.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FrustumEdges {
    /// The four edges of the near rectangle.
    Near,
    /// The four edges of the far rectangle.
    Far,
    /// The four edges from the near corners to the far corners.
    Side,
}

/// Levels of a gimbal, outermost first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RingLevel {
    /// Turns about a fixed world axis; carries the other two.
    Outer,
    /// Turns about an axis of the outer ring; carries the inner one.
    Middle,
    /// Turns about an axis of the middle ring; carries the object.
    Inner,
}

impl RingLevel {
    /// Outer, middle, inner.
    pub const ALL: [Self; 3] = [Self::Outer, Self::Middle, Self::Inner];

    /// 0, 1 or 2.
    #[must_use]
    pub fn index(self) -> usize {
        match self {
            Self::Outer => 0,
            Self::Middle => 1,
            Self::Inner => 2,
        }
    }
}

/// An order of the three elementary rotations about the fixed y (yaw), x (pitch) and z (roll).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum EulerOrder {
    /// The course's R = Ry(yaw) · Rx(pitch) · Rz(roll): outer ring y, middle x, inner z.
    #[default]
    Course,
    /// GLM's `quat(vec3(pitch, yaw, roll))`, R = Rz(roll) · Ry(yaw) · Rx(pitch): outer ring z,
    /// middle y, inner x.
    GlmVec3,
}

/// A body drawn with its own frame: the ship in several views, the two stepped copies, the
/// interpolated frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Body {
    /// The object held by the inner ring of a gimbal of this order.
    Gimbal(EulerOrder),
    /// The copy stepped in world space, q ← Δq · q.
    WorldStepped,
    /// The copy stepped in local space, q ← q · Δq.
    LocalStepped,
    /// The start orientation of an interpolation (t = 0).
    From,
    /// The end orientation of an interpolation (t = 1).
    To,
    /// The slerped orientation at t.
    Slerp,
    /// The component-wise lerp of the two rotation matrices at t (not a rotation in general).
    MatrixLerp,
}

/// What a primitive depicts. The app maps each role to a colour and a width.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    /// A world axis, from the origin to its tip (the label sits at the tip).
    WorldAxis(Axis),
    /// The ground grid in the plane y = 0.
    Grid,
    /// The ship's edges (the model's edges in world space).
    ShipEdge,
    /// One of the ship's own axes: the columns of M_W from its origin.
    ShipAxis(Axis),
    /// The camera drawn as a small pyramid with a notch on top (its up side).
    CameraBody,
    /// One of the camera's axes (its −z is the viewing direction).
    CameraAxis(Axis),
    /// Edges of the view volume (frustum, or the box of a parallel projection).
    FrustumEdges(FrustumEdges),
    /// A face of the view volume, two triangles, named by its plane.
    FrustumFace(Plane),
    /// The line from the camera to a vertex (index into the trace's vertices).
    Ray {
        /// Index into `Trace::vertices`.
        vertex: usize,
    },
    /// A vertex of the model, with its flag.
    Vertex {
        /// Index into `Trace::vertices`.
        vertex: usize,
        /// Inside, outside or behind the camera.
        flag: VertexFlag,
    },
    /// A gimbal ring: the circle perpendicular to the axis it turns about.
    Ring {
        /// Which order's gimbal.
        order: EulerOrder,
        /// Which ring.
        level: RingLevel,
        /// True for the outer and inner rings when they are (nearly) coplanar: gimbal lock.
        locked: bool,
    },
    /// The axle a ring turns about, through the gimbal's centre.
    RingAxle {
        /// Which order's gimbal.
        order: EulerOrder,
        /// Which ring.
        level: RingLevel,
    },
    /// The point of a ring at angle 0: it moves as the ring turns.
    RingMark {
        /// Which order's gimbal.
        order: EulerOrder,
        /// Which ring.
        level: RingLevel,
    },
    /// The edges of a body's model.
    BodyEdge(Body),
    /// One axis of a body's frame (for [`Body::MatrixLerp`] the lerped matrix's columns).
    BodyAxis(Body, Axis),
    /// The path the tip of a body's axis takes as t runs over [0, 1].
    AxisPath(Body, Axis),
    /// The axis a rotation turns about, as an arrow: shaft (lines) and head (triangles).
    RotationAxis(Body),
    /// The quaternion's rotation axis, as an arrow (shaft and head).
    QuaternionAxis,
    /// The arc that v sweeps as the rotation runs from 0 to its angle.
    RotationArc,
    /// The vector v, from the origin.
    Vector,
    /// Its image q · v · q*, from the origin.
    RotatedVector,
    /// From the arc's centre on the axis to v and to its image: the angle's two legs.
    ArcSpoke,
}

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
    /// Indices into `points` of markers that [`morph`] left in clip coordinates because the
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
    /// True when [`morph`] could not divide the anchor by w (see [`Primitive::undivided`]).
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

/// A model's edges transformed by `world_from_object`, as one line list with `role`.
///
/// Edges naming a vertex that does not exist are skipped.
#[must_use]
pub fn model_edges(
    role: Role,
    vertices: &[DVec3],
    edges: &[[usize; 2]],
    world_from_object: DMat4,
) -> Primitive {
    let points = edges
        .iter()
        .filter_map(|&[a, b]| Some([*vertices.get(a)?, *vertices.get(b)?]))
        .flat_map(|pair| pair.map(|p| world_from_object.transform_point3(p)))
        .collect();
    Primitive::lines(role, points)
}

/// The three axes of a frame as line lists from `origin` to `origin + length · columns`.
///
/// `columns` are the frame's axes in world space (a rotation's columns, or any matrix's, to show
/// a frame that is not orthonormal).
#[must_use]
pub fn frame_axes(
    role: impl Fn(Axis) -> Role,
    origin: DVec3,
    columns: [DVec3; 3],
    length: f64,
) -> Vec<Primitive> {
    Axis::ALL
        .iter()
        .map(|&a| Primitive::lines(role(a), vec![origin, origin + columns[a.index()] * length]))
        .collect()
}

/// The world's axes from `origin`, `length` long, each a line ([`Role::WorldAxis`]) labelled
/// "x", "y" or "z" at its tip: the reference a body's own axes are read against.
#[must_use]
pub fn world_axes(origin: DVec3, length: f64) -> Figure {
    let mut figure = Figure::default();
    for axis in Axis::ALL {
        let tip = origin + axis.unit() * length;
        figure.push(Primitive::lines(Role::WorldAxis(axis), vec![origin, tip]));
        figure.label(Role::WorldAxis(axis), axis.name(), tip);
    }
    figure
}

/// The factor that brings the farthest finite vertex of a model to `size` from its origin
/// (1 for a model without extent).
#[must_use]
pub(crate) fn model_scale(vertices: &[DVec3], size: f64) -> f64 {
    let extent = vertices
        .iter()
        .map(|v| v.length())
        .filter(|l| l.is_finite())
        .fold(0.0_f64, f64::max);
    if extent > 0.0 { size / extent } else { 1.0 }
}

/// Segments of the cone that makes an arrow's head.
const ARROW_SIDES: usize = 12;

/// An arrow from `from` to `to`: a shaft (line list) and a cone for its head (triangles), both
/// with `role`. The head is `head` long (clamped to the arrow's length) and `head / 3` in radius.
///
/// A zero-length arrow gives no primitives.
#[must_use]
pub fn arrow(role: Role, from: DVec3, to: DVec3, head: f64) -> Vec<Primitive> {
    let v = to - from;
    let len = v.length();
    if !(len.is_finite() && len > 0.0 && head.is_finite()) {
        return Vec::new();
    }
    let dir = v / len;
    let head = head.clamp(0.0, len);
    let base = to - dir * head;
    let radius = head / 3.0;
    let (u, w) = dir.any_orthonormal_pair();
    let mut tris = Vec::with_capacity(ARROW_SIDES * 6);
    for i in 0..ARROW_SIDES {
        let angle = |k: usize| std::f64::consts::TAU * k as f64 / ARROW_SIDES as f64;
        let rim = |k: usize| base + (u * angle(k).cos() + w * angle(k).sin()) * radius;
        let (p0, p1) = (rim(i), rim(i + 1));
        // The side of the cone and its base disc, so it looks solid from any direction.
        tris.extend([p0, p1, to, p1, p0, base]);
    }
    vec![
        Primitive::lines(role, vec![from, base]),
        Primitive::triangles(role, tris),
    ]
}

/// Points of the circle about `centre` with unit normal `normal`, radius `radius`, starting at
/// `centre + radius · start` (a unit vector perpendicular to `normal`) and turning right-handed
/// about `normal`; `segments` points, the last one before the start.
#[must_use]
pub(crate) fn circle(
    centre: DVec3,
    normal: DVec3,
    start: DVec3,
    radius: f64,
    segments: usize,
) -> Vec<DVec3> {
    let side = normal.cross(start);
    (0..segments)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / segments as f64;
            centre + (start * a.cos() + side * a.sin()) * radius
        })
        .collect()
}

/// The smallest of 1, 2 and 5 times a power of ten that is at least `x` (for grid steps);
/// 1 for a non-positive or non-finite `x`.
#[must_use]
pub fn nice_step(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= x * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}
