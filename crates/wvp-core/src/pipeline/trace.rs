//! The trace of a scene: its matrices, its stages and every vertex's pixel.
//!
//! Every stage of a vertex is computed on demand, from the same matrices.

use glam::{DMat4, DVec2, DVec3, DVec4};

use super::build::build;
use super::matrices::{GpuStep, Matrices};
use super::overflow::overflow_error;
use super::planes::{Plane, Planes, outside_planes};
use super::projector::{ProjectedVertex, Projector};
use super::screen::{divide, pixel_from_ndc, round_pixel};
use super::stages::{Stage, stages};
use super::validate::{validate_model, validate_screen};
use crate::error::{MathError, SceneError};
use crate::projection::DepthRange;
use crate::quaternion::Quaternion;
use crate::scene::{NamedVertex, PixelY, Scene, Screen};

/// Every stage of one vertex, built on demand by [`Trace::vertex_at`] (with its name and the
/// intermediate stages, for the vertices that are shown).
#[derive(Debug, Clone, PartialEq)]
pub struct VertexTrace {
    /// Index in `scene.model.vertices`.
    pub index: usize,
    /// The vertex's name.
    pub name: String,
    /// p_M, local Cartesian coordinates.
    pub object: DVec3,
    /// p_L = (p_M, 1), Step I.a.
    pub local: DVec4,
    /// p_W = M_W · p_L, Step I.b.
    pub world: DVec4,
    /// p_V = M_V · p_W, Step II, computed as (M_V · M_W) · p_L.
    pub view: DVec4,
    /// p_C = M_P · p_V, Step III, computed as M_WVP · p_L.
    pub clip: DVec4,
    /// (x_n, y_n, z_n) = p_C.xyz / w_C, Step IV; [`MathError::NonPositiveW`] when w_C ≤ 0,
    /// [`MathError::NdcOverflow`] when w_C > 0 is so small that the quotient overflows.
    pub ndc: Result<DVec3, MathError>,
    /// Step V as the formula states it: y grows downwards. `None` without normalized
    /// coordinates, or where the pixel would be beyond f64.
    pub pixel: Option<DVec2>,
    /// Step V as the slide's table has it: y grows upwards. `None` as for `pixel`.
    pub pixel_y_up: Option<DVec2>,
    /// Inside the view volume (normalized coordinates exist and all six plane tests pass).
    pub inside: bool,
    /// The planes it is outside of.
    pub outside: Planes,
    /// Behind the camera or on its plane: z_V ≥ 0 for a perspective (w_C = −z_V ≤ 0, so no
    /// divide is possible), z_V > 0 for a parallel projection.
    pub behind_camera: bool,
}

impl VertexTrace {
    /// The pixel coordinates in the given convention.
    #[must_use]
    pub fn pixel_in(&self, y: PixelY) -> Option<DVec2> {
        match y {
            PixelY::Down => self.pixel,
            PixelY::Up => self.pixel_y_up,
        }
    }

    /// The closest integer pixel, as the slide's table prints it: `None` where there is no
    /// pixel, or where its rounded value does not fit an `i64` (|x| ≥ 2⁶³, far off screen).
    #[must_use]
    pub fn pixel_rounded(&self, y: PixelY) -> Option<[i64; 2]> {
        self.pixel_in(y).and_then(round_pixel)
    }

    /// Why a stage is missing: the error of Step IV, or of Step V where normalized coordinates
    /// exist but a pixel coordinate would be beyond f64. `None` when every stage exists.
    #[must_use]
    pub fn error(&self) -> Option<MathError> {
        match &self.ndc {
            Err(e) => Some(e.clone()),
            Ok(_) if self.pixel.is_none() || self.pixel_y_up.is_none() => {
                Some(MathError::Overflow { step: STEP_V })
            }
            Ok(_) => None,
        }
    }
}

const STEP_V: &str = "Step V: (S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 ∓ y_n)";

/// The whole trace of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The scene that was traced.
    pub scene: Scene,
    /// The ship's orientation as a unit quaternion (from Euler angles via qy·qx·qz, or given).
    pub orientation: Quaternion,
    /// Every matrix.
    pub matrices: Matrices,
    /// The conversion to wgpu's clip space.
    pub gpu: GpuStep,
    /// The per-vertex stages, in order.
    pub stages: Vec<Stage>,
    /// Every vertex's pixel, in model order; [`Trace::vertex_at`] gives all stages and flags.
    pub projected: Vec<ProjectedVertex>,
    /// Edges as indices into the model's vertices.
    pub edges: Vec<[usize; 2]>,
    /// The screen.
    pub screen: Screen,
    /// The depth convention of M_P.
    pub depth: DepthRange,
    /// M_V · M_W, for p_V; not a matrix of the slides, so not in `matrices`.
    view_from_object: DMat4,
}

/// Traces a scene through the whole pipeline.
///
/// A vertex behind the camera is not an error of the scene: it has no normalized coordinates
/// ([`MathError::NonPositiveW`], or [`MathError::NdcOverflow`] just in front of the camera's
/// plane) and its flags say why. Every number an `Ok` trace holds, or computes on demand in
/// [`Trace::vertex_at`], is finite; a stage without a finite value is `None` or an `Err`.
///
/// Linear in the model's size; per vertex it stores 16 bytes ([`ProjectedVertex`]).
///
/// # Errors
/// A [`SceneError`] naming the field when the scene is degenerate: a bad projection, look-at
/// with up parallel to the view direction, a zero quaternion, NaN or infinite numbers, a screen
/// smaller than 2 × 2, unknown edge vertices; [`SceneError::Overflow`] naming the step and the
/// inputs when a matrix or a vertex's p_W, p_V or p_C is beyond f64 although every input is
/// finite (`ship.position[2] = 1e308` with `aspect = 1e-7` overflows M_WVP).
pub fn trace(scene: &Scene) -> Result<Trace, SceneError> {
    trace_owned(scene.clone())
}

/// [`trace`], keeping `scene` in the trace instead of a copy of it: for a big model, whose names
/// and edges are millions of strings, the copy costs more than the projection.
///
/// # Errors
/// As [`trace`].
pub fn trace_owned(scene_owned: Scene) -> Result<Trace, SceneError> {
    let scene = &scene_owned;
    let screen = scene.screen;
    validate_screen(screen)?;
    let edges = validate_model(scene)?;
    let built = build(scene, true).map_err(|f| f.into_scene_error(scene))?;
    let projected = built
        .projector(scene)
        .project(&scene.model.vertices)
        .map_err(|(i, step)| {
            let vertex = scene.model.vertices.get(i);
            overflow_error(
                scene,
                step,
                vertex.map(|v| (v, format!("model.vertices[{i}]"))),
            )
        })?;
    let stages = stages(scene);
    let depth = scene.camera.depth;
    Ok(Trace {
        scene: scene_owned,
        orientation: built.world.orientation,
        matrices: Matrices {
            world_factors: built.world.factors,
            world_from_object: built.world.world_from_object,
            view_factors: built.view.factors,
            view_from_world: built.view.view_from_world,
            clip_from_view: built.clip_from_view,
            clip_from_world: built.clip_from_world,
            clip_from_object: built.clip_from_object,
        },
        gpu: built.gpu,
        stages,
        projected,
        edges,
        screen,
        depth,
        view_from_object: built.view_from_object,
    })
}

impl Trace {
    /// Every stage of vertex `index`, computed now from the trace's matrices: p_W = M_W · p_L,
    /// p_V = (M_V · M_W) · p_L, p_C = M_WVP · p_L, then Steps IV and V and the flags, with the
    /// arithmetic [`trace`] used, so the pixel is the one in `projected`. `None` past the end of
    /// the model.
    #[must_use]
    pub fn vertex_at(&self, index: usize) -> Option<VertexTrace> {
        let v = self.scene.model.vertices.get(index)?;
        let object = DVec3::from_array(v.position);
        let p_local = object.extend(1.0);
        let p_clip = self.matrices.clip_from_object.matrix * p_local;
        let ndc = divide(p_clip);
        let pixel = |y| {
            ndc.as_ref()
                .ok()
                .map(|n| pixel_from_ndc(*n, self.screen.width, self.screen.height, y))
                .filter(|p| p.is_finite())
        };
        let behind_camera = self.projector().behind(p_local, p_clip);
        let mut outside = outside_planes(p_clip, self.depth);
        if behind_camera {
            // z_V ≥ 0 > −n is beyond the near plane. The clip-space test says so too, except
            // where a parallel projection's z_C rounds onto the plane (far = 1e300 with
            // near = 1 gives z_C = −1 for every z_V up to about 1e284).
            outside = outside.with(Plane::Near);
        }
        Some(VertexTrace {
            index,
            name: v.name.clone(),
            object,
            local: p_local,
            world: self.matrices.world_from_object.matrix * p_local,
            view: self.view_from_object * p_local,
            clip: p_clip,
            pixel: pixel(PixelY::Down),
            pixel_y_up: pixel(PixelY::Up),
            // Inside the six planes with w > 0: then x/w, y/w ∈ [−1, 1] and z/w ∈ [near_z, 1].
            inside: outside.is_empty() && p_clip.w > 0.0,
            outside,
            behind_camera,
            ndc,
        })
    }

    fn projector(&self) -> Projector {
        Projector::new(
            self.matrices.world_from_object.matrix,
            self.view_from_object,
            self.matrices.clip_from_object.matrix,
            &self.scene,
        )
    }

    /// Every vertex's full trace, in model order, built now (for the few vertices a table
    /// shows; [`Trace::projected`] is what a big model needs).
    #[must_use]
    pub fn vertices(&self) -> Vec<VertexTrace> {
        (0..self.projected.len())
            .filter_map(|i| self.vertex_at(i))
            .collect()
    }

    /// The vertex with this name.
    #[must_use]
    pub fn vertex(&self, name: &str) -> Option<VertexTrace> {
        let i = self
            .scene
            .model
            .vertices
            .iter()
            .position(|v| v.name == name)?;
        self.vertex_at(i)
    }

    /// The name of vertex `index`, if it exists.
    #[must_use]
    pub fn vertex_name(&self, index: usize) -> Option<&str> {
        self.scene
            .model
            .vertices
            .get(index)
            .map(|v| v.name.as_str())
    }

    /// Projects `vertices` with this trace's matrices and screen, exactly as [`trace`] does for
    /// the scene's own model: for a model that changes under a fixed camera, and for measuring
    /// the per-vertex cost.
    ///
    /// # Errors
    /// [`SceneError::Invalid`] for a NaN or infinite coordinate, [`SceneError::Overflow`] when
    /// a vertex's p_W, p_V or p_C is beyond f64.
    pub fn project_vertices(
        &self,
        vertices: &[NamedVertex],
    ) -> Result<Vec<ProjectedVertex>, SceneError> {
        self.projector().project(vertices).map_err(|(i, step)| {
            // NaN or ∞ in the input shows as an overflow of p_W; name it for what it is.
            if let Some(e) = vertices.iter().enumerate().find_map(|(i, v)| {
                let (k, c) = v
                    .position
                    .iter()
                    .enumerate()
                    .find(|(_, c)| !c.is_finite())?;
                Some(SceneError::invalid(
                    format!("vertices[{i}].position[{k}]"),
                    MathError::NonFinite {
                        what: "coordinate",
                        value: *c,
                    },
                ))
            }) {
                return e;
            }
            overflow_error(
                &self.scene,
                step,
                vertices.get(i).map(|v| (v, format!("vertices[{i}]"))),
            )
        })
    }

    /// Edge labels such as "AB", in the model's order.
    #[must_use]
    pub fn edge_names(&self) -> Vec<String> {
        self.edges
            .iter()
            .map(|[a, b]| {
                format!(
                    "{}{}",
                    self.vertex_name(*a).unwrap_or_default(),
                    self.vertex_name(*b).unwrap_or_default()
                )
            })
            .collect()
    }
}
