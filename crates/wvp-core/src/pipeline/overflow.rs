//! Where a finite scene overflows f64, and the error that names the inputs driving it there.

use glam::DVec4;

use super::build::build;
use super::failure::{Failure, Step};
use crate::error::{InputValue, SceneError};
use crate::scene::{Model, NamedVertex, Projection, Scene, View};

/// Visits the inputs that can drive a matrix or a vertex beyond f64, with their field paths:
/// positions, scales, the camera position, the projection's parameters, and the coordinates of
/// the model's first vertex, under the path `vertex` (its place in the original scene). Angles and
/// quaternions are left out: rotations have entries in [−1, 1].
fn visit_inputs(
    scene: &mut Scene,
    vertex: Option<&str>,
    f: &mut dyn FnMut(&dyn Fn() -> String, &mut f64),
) {
    for (k, v) in scene.ship.position.iter_mut().enumerate() {
        f(&|| format!("ship.position[{k}]"), v);
    }
    for (k, v) in scene.ship.scale.iter_mut().enumerate() {
        f(&|| format!("ship.scale[{k}]"), v);
    }
    match &mut scene.camera.view {
        View::LookInDirection { position, .. } => {
            for (k, v) in position.iter_mut().enumerate() {
                f(
                    &|| format!("camera.view.look_in_direction.position[{k}]"),
                    v,
                );
            }
        }
        View::LookAt { eye, target, .. } => {
            for (k, v) in eye.iter_mut().enumerate() {
                f(&|| format!("camera.view.look_at.eye[{k}]"), v);
            }
            for (k, v) in target.iter_mut().enumerate() {
                f(&|| format!("camera.view.look_at.target[{k}]"), v);
            }
        }
    }
    let (kind, params) = match &mut scene.camera.projection {
        Projection::Perspective {
            fov_y_deg,
            aspect,
            near,
            far,
        } => (
            "perspective",
            [
                ("fov_y_deg", fov_y_deg),
                ("aspect", aspect),
                ("near", near),
                ("far", far),
            ],
        ),
        Projection::Parallel {
            half_height,
            aspect,
            near,
            far,
        } => (
            "parallel",
            [
                ("half_height", half_height),
                ("aspect", aspect),
                ("near", near),
                ("far", far),
            ],
        ),
    };
    for (name, v) in params {
        f(&|| format!("camera.projection.{kind}.{name}"), v);
    }
    if let (Some(path), Some(first)) = (vertex, scene.model.vertices.first_mut()) {
        for (k, v) in first.position.iter_mut().enumerate() {
            f(&|| format!("{path}.position[{k}]"), v);
        }
    }
}

/// Where a scene first overflows: `Err(())` when it is rejected for another reason, `Ok(None)`
/// when its matrices and the first vertex's stages (if `vertex`) are all finite.
fn first_overflow(scene: &Scene, vertex: bool) -> Result<Option<Step>, ()> {
    match build(scene, false) {
        Err(Failure::Overflow(step)) => Ok(Some(step)),
        Err(Failure::Scene(_)) => Err(()),
        Ok(built) => {
            let Some(v) = scene.model.vertices.first().filter(|_| vertex) else {
                return Ok(None);
            };
            let p = v.position;
            let p_local = DVec4::new(p[0], p[1], p[2], 1.0);
            Ok(built.projector(scene).check(p_local).err())
        }
    }
}

/// The error for an overflow at `step`, naming the inputs that drive it there.
///
/// An input is named when replacing it by an ordinary value (1, or 90° for the field of view,
/// far/2 for near and 2·near for far) lets the scene past `step`; when no single input does,
/// the most extreme are replaced one by one until it passes, and those are named. Only inputs
/// of extreme magnitude (beyond 2^±10) are candidates.
pub(super) fn overflow_error(
    scene: &Scene,
    step: Step,
    vertex: Option<(&NamedVertex, String)>,
) -> SceneError {
    let (vertex, path) = vertex.unzip();
    let path = path.as_deref();
    // A small scene with only the vertex concerned, so that a million-vertex model is not
    // copied once per candidate.
    let mut small = Scene {
        model: Model {
            vertices: vertex.cloned().into_iter().collect(),
            edges: Vec::new(),
        },
        ship: scene.ship.clone(),
        camera: scene.camera.clone(),
        screen: scene.screen,
    };
    let mut inputs: Vec<InputValue> = Vec::new();
    visit_inputs(&mut small, path, &mut |field, v| {
        inputs.push(InputValue {
            field: field(),
            value: *v,
        });
    });
    let (near, far) = match scene.camera.projection {
        Projection::Perspective { near, far, .. } | Projection::Parallel { near, far, .. } => {
            (near, far)
        }
    };
    let ordinary = |field: &str| {
        if field.ends_with(".near") {
            far / 2.0
        } else if field.ends_with(".far") {
            near * 2.0
        } else if field.ends_with(".fov_y_deg") {
            90.0
        } else {
            1.0
        }
    };
    let extremeness = |v: f64| if v == 0.0 { 0.0 } else { v.abs().log2().abs() };
    let candidates: Vec<usize> = (0..inputs.len())
        .filter(|&i| extremeness(inputs[i].value) > 10.0)
        .collect();
    let replaced = |base: &Scene, which: &[usize]| {
        let mut s = base.clone();
        let mut k = 0;
        visit_inputs(&mut s, path, &mut |_, v| {
            if which.contains(&k) {
                *v = ordinary(&inputs[k].field);
            }
            k += 1;
        });
        s
    };
    let passes = |s: &Scene| match first_overflow(s, vertex.is_some()) {
        Ok(None) => true,
        Ok(Some(later)) => later > step,
        Err(()) => false,
    };
    let mut named: Vec<usize> = candidates
        .iter()
        .copied()
        .filter(|&i| passes(&replaced(&small, &[i])))
        .collect();
    if named.is_empty() {
        let mut by_extremeness = candidates.clone();
        by_extremeness.sort_by(|&a, &b| {
            extremeness(inputs[b].value).total_cmp(&extremeness(inputs[a].value))
        });
        for i in by_extremeness {
            named.push(i);
            if passes(&replaced(&small, &named)) {
                break;
            }
        }
        named.sort_unstable();
    }
    let step = match path {
        Some(path) => format!("{} of {path}", step.name()),
        None => step.name().to_string(),
    };
    SceneError::Overflow {
        step,
        inputs: named.into_iter().map(|i| inputs[i].clone()).collect(),
    }
}

impl Failure {
    /// The error for the user: the rejected field, or the inputs that drive `scene` beyond f64.
    pub(super) fn into_scene_error(self, scene: &Scene) -> SceneError {
        match self {
            Self::Scene(e) => e,
            Self::Overflow(step) => overflow_error(scene, step, None),
        }
    }
}
