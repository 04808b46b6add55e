//! What a primitive depicts ([`Role`]) and the names it is built from: axes, flags, rings, bodies.

use glam::DVec3;

use crate::pipeline::Plane;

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
