//! Shapes that several views draw: model edges, frames and axes, arrows, circles, grid steps.

use glam::{DMat4, DVec3};

use super::figure::{Figure, Primitive};
use super::role::{Axis, Role};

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
