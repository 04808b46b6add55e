//! The trace as far as it goes: one bad input stops only the steps that depend on it.
//!
//! Steps I, II and III are each built from their own inputs:
//!
//! | step | depends on |
//! |---|---|
//! | I: M_W and its factors | `ship` |
//! | II: M_V and its factors | `camera.view` |
//! | III: M_P | `camera.projection`, `camera.depth` |
//! | M_VP, M_WVP, every vertex's stages | all three, the screen and the model |
//!
//! A compiler reports the first error and keeps going; so does [`trace_partial`]: with near = 0
//! Steps I and II stand, and what needs M_P says so ("needs M_P, which could not be built: …").

use thiserror::Error;

use super::build::{projection_step, view_step, world_step};
use super::failure::Failure;
use super::keys::MatrixKey;
use super::matrices::{MatrixInfo, ViewStep, WorldStep};
use super::trace::{Trace, trace};
use crate::error::SceneError;
use crate::scene::Scene;

/// Why a step of the trace is missing.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    /// The step's own inputs are rejected, or what it computes is beyond f64.
    #[error(transparent)]
    Invalid(SceneError),
    /// A step it needs could not be built; `needs` is the first such matrix in pipeline order.
    #[error("needs {}, which could not be built: {cause}", needs.symbol())]
    Needs {
        /// The matrix that is missing: M_W, M_V or M_P.
        needs: MatrixKey,
        /// Why that matrix could not be built.
        cause: SceneError,
    },
}

impl StepError {
    /// The error of the input at fault, which names its field.
    #[must_use]
    pub fn cause(&self) -> &SceneError {
        match self {
            Self::Invalid(e) | Self::Needs { cause: e, .. } => e,
        }
    }

    /// [`StepError::cause`], by value.
    #[must_use]
    pub fn into_cause(self) -> SceneError {
        match self {
            Self::Invalid(e) | Self::Needs { cause: e, .. } => e,
        }
    }
}

/// Steps I, II and III, each from its own inputs alone.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixSteps {
    /// Step I, from the ship's pose.
    pub world: Result<WorldStep, SceneError>,
    /// Step II, from the camera's view.
    pub view: Result<ViewStep, SceneError>,
    /// Step III's M_P, from the projection and the depth range.
    pub projection: Result<MatrixInfo, SceneError>,
}

impl MatrixSteps {
    /// Builds each step from its own inputs, with the labels [`trace`] gives them.
    ///
    /// A step whose matrix is beyond f64 gets [`SceneError::Overflow`], naming its own inputs:
    /// the search for them runs on the slide's values for the other steps' inputs, which no
    /// input of this step depends on.
    #[must_use]
    pub fn of(scene: &Scene) -> Self {
        let isolated = |f: &dyn Fn(&mut Scene)| {
            let mut s = Scene::starship();
            f(&mut s);
            s
        };
        let error = |failure: Failure, f: &dyn Fn(&mut Scene)| match failure {
            Failure::Scene(e) => e,
            overflow @ Failure::Overflow(_) => overflow.into_scene_error(&isolated(f)),
        };
        Self {
            world: world_step(scene, true).map_err(|e| error(e, &|s| s.ship = scene.ship.clone())),
            view: view_step(scene, true)
                .map_err(|e| error(e, &|s| s.camera.view = scene.camera.view)),
            projection: projection_step(scene, true).map_err(|e| {
                error(e, &|s| {
                    s.camera.projection = scene.camera.projection;
                    s.camera.depth = scene.camera.depth;
                })
            }),
        }
    }

    /// Why what needs all three steps (M_VP, M_WVP and every vertex's p_C, NDC and pixels) is
    /// missing: the first step in pipeline order that could not be built; `None` when all
    /// three stand.
    #[must_use]
    pub fn blocker(&self) -> Option<StepError> {
        let needs = |needs: MatrixKey, e: &SceneError| StepError::Needs {
            needs,
            cause: e.clone(),
        };
        if let Err(e) = &self.world {
            return Some(needs(MatrixKey::WorldFromObject, e));
        }
        if let Err(e) = &self.view {
            return Some(needs(MatrixKey::ViewFromWorld, e));
        }
        self.projection
            .as_ref()
            .err()
            .map(|e| needs(MatrixKey::ClipFromView, e))
    }
}

/// The trace as far as it goes: Steps I to III on their own, and the full trace.
#[derive(Debug, Clone, PartialEq)]
pub struct PartialTrace {
    /// Steps I, II and III, each standing when its own inputs are good.
    pub steps: MatrixSteps,
    /// The full trace; [`StepError::Needs`] when one of the steps failed, otherwise the
    /// error of [`trace`] as [`StepError::Invalid`]. Its [`StepError::into_cause`] is always
    /// what [`trace`] returns.
    pub full: Result<Trace, StepError>,
}

/// Traces `scene` as far as it goes: each of Steps I, II and III stands when its own inputs
/// are good, whatever the others' (see the module docs for what depends on what).
#[must_use]
pub fn trace_partial(scene: &Scene) -> PartialTrace {
    let steps = MatrixSteps::of(scene);
    let full = trace(scene).map_err(|e| match steps.blocker() {
        // The trace's first error is the first failed step's unless the screen or the model,
        // checked before the matrices, is at fault too.
        Some(b) if *b.cause() == e => b,
        _ => StepError::Invalid(e),
    });
    PartialTrace { steps, full }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

    use super::*;
    use crate::error::MathError;
    use crate::quaternion::Quaternion;
    use crate::scene::{Projection, Rotation, View};

    fn with_near_far(near: f64, far: f64) -> Scene {
        let mut s = Scene::starship();
        if let Projection::Perspective {
            near: n, far: f, ..
        } = &mut s.camera.projection
        {
            *n = near;
            *f = far;
        }
        s
    }

    fn assert_steps_i_and_ii_are_the_traces(scene: &Scene) {
        let good = trace(&Scene::starship()).unwrap();
        let steps = MatrixSteps::of(scene);
        let world = steps.world.as_ref().unwrap();
        assert_eq!(world.factors, good.matrices.world_factors);
        assert_eq!(world.world_from_object, good.matrices.world_from_object);
        assert_eq!(world.orientation, good.orientation);
        let view = steps.view.as_ref().unwrap();
        assert_eq!(view.factors, good.matrices.view_factors);
        assert_eq!(view.view_from_world, good.matrices.view_from_world);
    }

    #[test]
    fn near_zero_keeps_steps_i_and_ii() {
        let scene = with_near_far(0.0, 9.5);
        assert_steps_i_and_ii_are_the_traces(&scene);
        let p = trace_partial(&scene);
        let e = p.steps.projection.as_ref().unwrap_err();
        assert!(matches!(
            e,
            SceneError::Invalid {
                error: MathError::NearNotPositive { .. },
                ..
            }
        ));
        let full = p.full.unwrap_err();
        assert_eq!(full.cause(), e);
        assert_eq!(full.clone().into_cause(), trace(&scene).unwrap_err());
        let text = full.to_string();
        assert!(
            text.starts_with("needs M_P, which could not be built: ")
                && text.contains("near must be greater than 0 (got 0)"),
            "{text}"
        );
    }

    #[test]
    fn far_before_near_keeps_steps_i_and_ii() {
        let scene = with_near_far(5.0, 1.0);
        assert_steps_i_and_ii_are_the_traces(&scene);
        let steps = MatrixSteps::of(&scene);
        assert!(matches!(
            steps.projection,
            Err(SceneError::Invalid {
                error: MathError::NearNotLessThanFar { .. },
                ..
            })
        ));
        assert!(matches!(
            steps.blocker(),
            Some(StepError::Needs {
                needs: MatrixKey::ClipFromView,
                ..
            })
        ));
    }

    #[test]
    fn a_bad_ship_pose_loses_step_i_only() {
        let mut scene = Scene::starship();
        scene.ship.rotation = Rotation::Quaternion(Quaternion::new(0.0, 0.0, 0.0, 0.0));
        let good = trace(&Scene::starship()).unwrap();
        let steps = MatrixSteps::of(&scene);
        assert!(steps.world.is_err());
        assert_eq!(
            steps.view.as_ref().unwrap().view_from_world,
            good.matrices.view_from_world
        );
        assert_eq!(
            steps.projection.as_ref().unwrap(),
            &good.matrices.clip_from_view
        );
        let b = steps.blocker().unwrap();
        assert!(
            b.to_string()
                .starts_with("needs M_W, which could not be built: ")
        );
    }

    #[test]
    fn a_bad_view_loses_step_ii_only() {
        let mut scene = with_near_far(0.0, 9.5);
        scene.camera.view = View::LookAt {
            eye: [1.0, 2.0, 3.0],
            target: [1.0, 2.0, 3.0],
            up: [0.0, 1.0, 0.0],
        };
        let steps = MatrixSteps::of(&scene);
        assert!(steps.world.is_ok());
        assert!(steps.view.is_err());
        assert!(steps.projection.is_err());
        // The first missing step in pipeline order is named.
        assert!(matches!(
            trace_partial(&scene).full,
            Err(StepError::Needs {
                needs: MatrixKey::ViewFromWorld,
                ..
            })
        ));
    }

    #[test]
    fn an_overflowing_view_matrix_names_the_camera_even_when_the_projection_is_bad() {
        let mut scene = with_near_far(0.0, 9.5);
        // α = −45°: T(−c)'s x and z add up in M_V's first row, beyond f64.
        if let View::LookInDirection { position, .. } = &mut scene.camera.view {
            *position = [1.7e308, 0.0, 1.7e308];
        }
        let steps = MatrixSteps::of(&scene);
        assert!(steps.world.is_ok());
        let Err(SceneError::Overflow { step, inputs }) = &steps.view else {
            panic!("{:?}", steps.view);
        };
        assert_eq!(step, "M_V");
        let fields: Vec<&str> = inputs.iter().map(|i| i.field.as_str()).collect();
        assert!(
            !fields.is_empty()
                && fields
                    .iter()
                    .all(|f| f.starts_with("camera.view.look_in_direction.position")),
            "{fields:?}"
        );
    }

    #[test]
    fn an_overflow_after_the_steps_keeps_all_three() {
        // M_W, M_V and M_P are finite, M_WVP is not.
        let mut scene = Scene::starship();
        scene.ship.position = [0.0, 0.0, 1e308];
        if let Projection::Perspective { aspect, .. } = &mut scene.camera.projection {
            *aspect = 1e-7;
        }
        let p = trace_partial(&scene);
        let world = p.steps.world.as_ref().unwrap();
        assert!((world.world_from_object.at(2, 3) - 1e308).abs() <= 1e292);
        assert!(p.steps.view.is_ok() && p.steps.projection.is_ok());
        assert!(p.steps.blocker().is_none());
        let Err(StepError::Invalid(SceneError::Overflow { inputs, .. })) = &p.full else {
            panic!("{:?}", p.full.as_ref().map(|_| ()));
        };
        assert!(
            inputs.iter().any(|i| i.field == "ship.position[2]"),
            "{inputs:?}"
        );
    }

    #[test]
    fn a_good_scene_has_every_step_and_the_full_trace() {
        let p = trace_partial(&Scene::starship());
        assert!(p.steps.blocker().is_none());
        assert_eq!(p.full.unwrap(), trace(&Scene::starship()).unwrap());
    }

    #[test]
    fn a_bad_model_keeps_every_matrix() {
        let mut scene = Scene::starship();
        scene.model.edges.push(["A".into(), "nowhere".into()]);
        let p = trace_partial(&scene);
        assert!(p.steps.blocker().is_none());
        assert!(matches!(
            p.full,
            Err(StepError::Invalid(SceneError::UnknownEdgeVertex { .. }))
        ));
    }
}
