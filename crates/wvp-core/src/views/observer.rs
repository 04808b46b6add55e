//! The scene seen from outside: world, ship, camera and the camera's view volume.
//!
//! Everything comes from the trace's matrices: the ship's vertices are the trace's world
//! coordinates, its axes are the columns of M_W, the camera's pose is the inverse of M_V, and the
//! view volume's corners are the NDC cube's corners mapped back through the inverse of
//! M_P · M_V (`clip_from_world`), so a perspective gives a frustum and a parallel projection a
//! box, in either depth convention.

use glam::{DMat4, DVec3};

use super::error::{ViewError, inverse};
use super::figure::{Bounds, Figure, Primitive};
use super::role::{Axis, FrustumEdges, Role, VertexFlag};
use super::shapes::nice_step;
use crate::pipeline::{Plane, Trace};
use crate::projection::DepthRange;

/// Corners of the view volume, near rectangle first: for each of near and far, the corners at
/// NDC (x, y) = (−1, −1), (1, −1), (1, 1), (−1, 1).
pub const CORNER_NDC_XY: [[f64; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];

/// The corner indices of each face of the view volume, in order around the face.
pub const FACES: [(Plane, [usize; 4]); 6] = [
    (Plane::Near, [0, 3, 2, 1]),
    (Plane::Far, [4, 5, 6, 7]),
    (Plane::Left, [0, 4, 7, 3]),
    (Plane::Right, [1, 2, 6, 5]),
    (Plane::Bottom, [0, 1, 5, 4]),
    (Plane::Top, [3, 7, 6, 2]),
];

/// The corners of the NDC cube in [`CORNER_NDC_XY`] order, near (z = −1 or 0) then far (z = 1).
#[must_use]
pub fn ndc_cube(depth: DepthRange) -> [DVec3; 8] {
    let z = [depth.near_z(), 1.0];
    std::array::from_fn(|i| {
        let [x, y] = CORNER_NDC_XY[i % 4];
        DVec3::new(x, y, z[i / 4])
    })
}

/// The view volume in world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewVolume {
    /// World-space corners, near rectangle then far, in [`CORNER_NDC_XY`] order.
    pub corners: [DVec3; 8],
    /// The NDC corners they came from ([`ndc_cube`]).
    pub ndc: [DVec3; 8],
}

impl ViewVolume {
    /// The corners of the view volume of `clip_from_world` (M_P · M_V) with depth convention
    /// `depth`: p = (M_P · M_V)⁻¹ · (x_n, y_n, z_n, 1), divided by its w.
    ///
    /// # Errors
    /// [`ViewError::Singular`] when `clip_from_world` has no inverse or a corner maps to
    /// infinity (w = 0).
    pub fn new(clip_from_world: DMat4, depth: DepthRange) -> Result<Self, ViewError> {
        let world_from_clip = inverse(
            clip_from_world,
            "M_P · M_V",
            "the view volume has no corners in world space",
        )?;
        let ndc = ndc_cube(depth);
        let mut corners = [DVec3::ZERO; 8];
        for (corner, n) in corners.iter_mut().zip(ndc) {
            let h = world_from_clip * n.extend(1.0);
            let p = h.truncate() / h.w;
            if !(h.w.abs() > f64::MIN_POSITIVE && p.is_finite()) {
                return Err(ViewError::Singular {
                    what: "M_P · M_V",
                    determinant: clip_from_world.determinant(),
                    consequence: "a corner of the view volume lies at infinity",
                });
            }
            *corner = p;
        }
        Ok(Self { corners, ndc })
    }

    /// The line list of one group of edges.
    #[must_use]
    pub fn edges(&self, which: FrustumEdges) -> Vec<DVec3> {
        let c = &self.corners;
        let pairs: [[usize; 2]; 4] = match which {
            FrustumEdges::Near => [[0, 1], [1, 2], [2, 3], [3, 0]],
            FrustumEdges::Far => [[4, 5], [5, 6], [6, 7], [7, 4]],
            FrustumEdges::Side => [[0, 4], [1, 5], [2, 6], [3, 7]],
        };
        pairs.iter().flat_map(|&[a, b]| [c[a], c[b]]).collect()
    }

    /// The two triangles of one face.
    #[must_use]
    pub fn face(&self, plane: Plane) -> Vec<DVec3> {
        let Some((_, [a, b, c, d])) = FACES.iter().find(|(p, _)| *p == plane) else {
            return Vec::new();
        };
        let k = &self.corners;
        vec![k[*a], k[*b], k[*c], k[*a], k[*c], k[*d]]
    }
}

/// Sizes chosen from the scene's extent, so that a small or a large scene looks alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sizes {
    /// Spacing of the ground grid's lines (1, 2 or 5 times a power of ten).
    pub grid_step: f64,
    /// The grid covers x, z ∈ [−half, half]: a multiple of the step.
    pub grid_half: f64,
    /// Length of the world axes.
    pub world_axis: f64,
    /// Length of the ship's axes, in object units (scaled by M_W with the ship).
    pub ship_axis: f64,
    /// Depth of the camera's body (at most 0.6 of the near distance, so it stays inside the
    /// view volume's tip), and half the length of its axes.
    pub camera: f64,
}

/// The observer's figure and what it was built from.
#[derive(Debug, Clone, PartialEq)]
pub struct ObserverScene {
    /// Everything to draw, in world space.
    pub figure: Figure,
    /// The view volume's corners.
    pub volume: ViewVolume,
    /// The camera's own matrix, the inverse of M_V: its columns are the camera's axes in world
    /// space, its translation the eye.
    pub world_from_camera: DMat4,
    /// The eye, in world space.
    pub eye: DVec3,
    /// The box around the ship, the camera and the view volume (not the grid): what "reset
    /// view" frames.
    pub extent: Bounds,
    /// The sizes used.
    pub sizes: Sizes,
}

/// Lines on each side of the origin for the grid, at most.
const GRID_LINES_PER_SIDE: f64 = 8.0;

fn sizes(extent: Bounds, ship_object_size: f64, near_distance: f64) -> Sizes {
    let reach = [extent.min, extent.max]
        .iter()
        .flat_map(|p| [p.x.abs(), p.z.abs()])
        .fold(0.0_f64, f64::max);
    let grid_step = nice_step(reach / GRID_LINES_PER_SIDE);
    let grid_half = (reach / grid_step).ceil().max(1.0) * grid_step;
    Sizes {
        grid_step,
        grid_half,
        world_axis: 2.0 * grid_step,
        ship_axis: 1.5 * ship_object_size,
        camera: if near_distance > 0.0 {
            (0.5 * grid_step).min(0.6 * near_distance)
        } else {
            0.5 * grid_step
        },
    }
}

/// The grid's lines; the lines through the origin leave out the stretch the world x and z axes
/// cover, so that no grey line lies on top of a coloured axis.
fn grid(sizes: &Sizes) -> Vec<DVec3> {
    let h = sizes.grid_half;
    let n = (h / sizes.grid_step).round() as i64;
    let axis = sizes.world_axis.min(h);
    let mut lines = Vec::new();
    for i in -n..=n {
        let c = i as f64 * sizes.grid_step;
        if i == 0 {
            lines.extend([
                DVec3::new(0.0, 0.0, -h),
                DVec3::ZERO,
                DVec3::new(0.0, 0.0, axis),
                DVec3::new(0.0, 0.0, h),
                DVec3::new(-h, 0.0, 0.0),
                DVec3::ZERO,
                DVec3::new(axis, 0.0, 0.0),
                DVec3::new(h, 0.0, 0.0),
            ]);
        } else {
            lines.extend([
                DVec3::new(c, 0.0, -h),
                DVec3::new(c, 0.0, h),
                DVec3::new(-h, 0.0, c),
                DVec3::new(h, 0.0, c),
            ]);
        }
    }
    lines
}

/// A pyramid from the eye to a rectangle `d` in front, with a triangle on its top edge, in
/// camera coordinates (looking down −z, y up).
fn camera_body(d: f64) -> Vec<DVec3> {
    let (w, h) = (0.6 * d, 0.45 * d);
    let r = [
        DVec3::new(-w, -h, -d),
        DVec3::new(w, -h, -d),
        DVec3::new(w, h, -d),
        DVec3::new(-w, h, -d),
    ];
    let mut lines = Vec::with_capacity(22);
    for i in 0..4 {
        lines.extend([DVec3::ZERO, r[i], r[i], r[(i + 1) % 4]]);
    }
    let notch = [
        DVec3::new(-0.3 * w, h * 1.1, -d),
        DVec3::new(0.3 * w, h * 1.1, -d),
        DVec3::new(0.0, h * 1.6, -d),
    ];
    lines.extend([notch[0], notch[1], notch[1], notch[2], notch[2], notch[0]]);
    lines
}

/// Builds the observer's figure from a trace.
///
/// | role | what |
/// |---|---|
/// | [`Role::Grid`] | the ground y = 0, sized to cover the scene's x and z |
/// | [`Role::WorldAxis`] | x, y, z from the origin, labelled at the tips |
/// | [`Role::ShipEdge`] | the model's edges at the trace's world coordinates |
/// | [`Role::ShipAxis`] | M_W's columns from M_W's origin, labelled |
/// | [`Role::CameraBody`], [`Role::CameraAxis`] | from the inverse of M_V |
/// | [`Role::FrustumEdges`], [`Role::FrustumFace`] | the view volume: near, far, side edges; six faces |
/// | [`Role::Ray`] | eye to each vertex |
/// | [`Role::Vertex`] | each vertex with its trace flag, labelled with its name |
///
/// # Errors
/// [`ViewError::Singular`] if M_V or M_P · M_V cannot be inverted (a valid trace never has
/// such matrices).
pub fn observer(trace: &Trace) -> Result<ObserverScene, ViewError> {
    let m = &trace.matrices;
    let world_from_camera = inverse(
        m.view_from_world.matrix,
        "M_V",
        "the camera has no position in world space",
    )?;
    let eye = world_from_camera.transform_point3(DVec3::ZERO);
    let volume = ViewVolume::new(m.clip_from_world.matrix, trace.depth)?;
    let world: Vec<DVec3> = trace
        .vertices()
        .iter()
        .map(|v| v.world.truncate())
        .collect();

    let extent = Bounds::of(
        world
            .iter()
            .copied()
            .chain(volume.corners)
            .chain([eye, DVec3::ZERO]),
    )
    .unwrap_or(Bounds {
        min: DVec3::splat(-1.0),
        max: DVec3::splat(1.0),
    });
    let ship_size = trace
        .vertices()
        .iter()
        .map(|v| v.object.length())
        .filter(|l| l.is_finite())
        .fold(0.0_f64, f64::max);
    let near_centre = volume.corners[..4].iter().copied().sum::<DVec3>() / 4.0;
    let sizes = sizes(
        extent,
        if ship_size > 0.0 { ship_size } else { 1.0 },
        (near_centre - eye).length(),
    );

    let mut figure = Figure::default();
    figure.push(Primitive::lines(Role::Grid, grid(&sizes)));
    for axis in Axis::ALL {
        let tip = axis.unit() * sizes.world_axis;
        figure.push(Primitive::lines(
            Role::WorldAxis(axis),
            vec![DVec3::ZERO, tip],
        ));
        figure.label(Role::WorldAxis(axis), axis.name(), tip);
    }

    let edges: Vec<DVec3> = trace
        .edges
        .iter()
        .filter_map(|&[a, b]| Some([*world.get(a)?, *world.get(b)?]))
        .flatten()
        .collect();
    figure.push(Primitive::lines(Role::ShipEdge, edges));
    let world_from_object = m.world_from_object.matrix;
    let ship_origin = world_from_object.transform_point3(DVec3::ZERO);
    for axis in Axis::ALL {
        let tip = world_from_object.transform_point3(axis.unit() * sizes.ship_axis);
        figure.push(Primitive::lines(
            Role::ShipAxis(axis),
            vec![ship_origin, tip],
        ));
        figure.label(Role::ShipAxis(axis), axis.name(), tip);
    }

    let body = camera_body(sizes.camera)
        .into_iter()
        .map(|p| world_from_camera.transform_point3(p))
        .collect();
    figure.push(Primitive::lines(Role::CameraBody, body));
    for axis in Axis::ALL {
        let tip = world_from_camera.transform_point3(axis.unit() * sizes.camera * 2.0);
        figure.push(Primitive::lines(Role::CameraAxis(axis), vec![eye, tip]));
    }

    for which in [FrustumEdges::Near, FrustumEdges::Far, FrustumEdges::Side] {
        figure.push(Primitive::lines(
            Role::FrustumEdges(which),
            volume.edges(which),
        ));
    }
    for (plane, _) in FACES {
        figure.push(Primitive::triangles(
            Role::FrustumFace(plane),
            volume.face(plane),
        ));
    }

    for (i, (v, p)) in trace.vertices().iter().zip(&world).enumerate() {
        figure.push(Primitive::lines(Role::Ray { vertex: i }, vec![eye, *p]));
        let role = Role::Vertex {
            vertex: i,
            flag: VertexFlag::of(v),
        };
        figure.push(Primitive::points(role, vec![*p]));
        figure.label(role, v.name.clone(), *p);
    }

    Ok(ObserverScene {
        figure,
        volume,
        world_from_camera,
        eye,
        extent,
        sizes,
    })
}

/// The camera's axes in world space: the first three columns of the inverse of M_V.
#[must_use]
pub fn camera_axes(world_from_camera: DMat4) -> [DVec3; 3] {
    [
        world_from_camera.x_axis.truncate(),
        world_from_camera.y_axis.truncate(),
        world_from_camera.z_axis.truncate(),
    ]
}
