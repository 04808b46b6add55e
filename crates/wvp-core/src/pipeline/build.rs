//! Every matrix of a scene from Steps I, II and III, checked finite, without its model.

use glam::DMat4;

use super::factors::{projection_matrix, view_matrices, world_matrices};
use super::failure::{Failure, Step};
use super::keys::MatrixKey;
use super::matrices::{GpuStep, MatrixInfo, ViewStep, WorldStep};
use super::projector::Projector;
use crate::projection::{DepthRange, zero_to_one_from};
use crate::scene::Scene;

fn finite_matrix(m: MatrixInfo, step: Step) -> Result<MatrixInfo, Failure> {
    if m.matrix.is_finite() {
        Ok(m)
    } else {
        Err(Failure::Overflow(step))
    }
}

/// Every matrix of a scene, without its model.
pub(super) struct Built {
    pub(super) world: WorldStep,
    pub(super) view: ViewStep,
    pub(super) clip_from_view: MatrixInfo,
    pub(super) clip_from_world: MatrixInfo,
    pub(super) clip_from_object: MatrixInfo,
    pub(super) view_from_object: DMat4,
    pub(super) gpu: GpuStep,
}

impl Built {
    pub(super) fn projector(&self, scene: &Scene) -> Projector {
        Projector::new(
            self.world.world_from_object.matrix,
            self.view_from_object,
            self.clip_from_object.matrix,
            scene,
        )
    }
}

/// Step I, from the ship's pose alone.
pub(super) fn world_step(scene: &Scene, labels: bool) -> Result<WorldStep, Failure> {
    let (orientation, factors) = world_matrices(scene, labels)?;
    let refs: Vec<&MatrixInfo> = factors.iter().collect();
    let world_from_object = finite_matrix(
        MatrixInfo::product(MatrixKey::WorldFromObject, &refs, labels),
        Step::WorldMatrix,
    )?;
    Ok(WorldStep {
        orientation,
        factors,
        world_from_object,
    })
}

/// Step II, from the camera's view alone.
pub(super) fn view_step(scene: &Scene, labels: bool) -> Result<ViewStep, Failure> {
    let factors = view_matrices(&scene.camera.view, labels)?;
    let refs: Vec<&MatrixInfo> = factors.iter().collect();
    let view_from_world = finite_matrix(
        MatrixInfo::product(MatrixKey::ViewFromWorld, &refs, labels),
        Step::ViewMatrix,
    )?;
    Ok(ViewStep {
        factors,
        view_from_world,
    })
}

/// Step III's M_P, from the projection and the depth range alone.
pub(super) fn projection_step(scene: &Scene, labels: bool) -> Result<MatrixInfo, Failure> {
    projection_matrix(&scene.camera.projection, scene.camera.depth, labels)
}

/// Every matrix, the steps in the order the overflow search expects.
pub(super) fn build(scene: &Scene, labels: bool) -> Result<Built, Failure> {
    let world = world_step(scene, labels)?;
    let view = view_step(scene, labels)?;
    let clip_from_view = projection_step(scene, labels)?;
    let world_from_object = &world.world_from_object;
    let view_from_world = &view.view_from_world;
    let clip_from_world = finite_matrix(
        MatrixInfo::product(
            MatrixKey::ClipFromWorld,
            &[&clip_from_view, view_from_world],
            labels,
        ),
        Step::ViewProjection,
    )?;
    let view_from_object = view_from_world.matrix * world_from_object.matrix;
    if !view_from_object.is_finite() {
        return Err(Failure::Overflow(Step::ViewWorld));
    }
    let clip_from_object = finite_matrix(
        MatrixInfo::product(
            MatrixKey::ClipFromObject,
            &[&clip_from_view, view_from_world, world_from_object],
            labels,
        ),
        Step::Wvp,
    )?;
    let depth = scene.camera.depth;
    let conversion = MatrixInfo::new(
        MatrixKey::GpuClipFromClip,
        match depth {
            DepthRange::NegativeOneToOne => {
                "z' = (z + w)/2: from z ∈ [−1, 1] to wgpu's z ∈ [0, 1]".into()
            }
            DepthRange::ZeroToOne => "identity: M_P already gives wgpu's z ∈ [0, 1]".into(),
        },
        zero_to_one_from(depth),
    );
    let gpu_clip_from_object = conversion.matrix * clip_from_object.matrix;
    if !gpu_clip_from_object.is_finite() {
        return Err(Failure::Overflow(Step::Gpu));
    }
    Ok(Built {
        world,
        view,
        clip_from_view,
        clip_from_world,
        clip_from_object,
        view_from_object,
        gpu: GpuStep {
            conversion,
            clip_from_object: gpu_clip_from_object,
        },
    })
}
