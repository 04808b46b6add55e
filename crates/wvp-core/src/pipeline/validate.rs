//! Checks of the scene's inputs that no matrix makes: finite numbers, screen, names, edges.

use std::collections::HashMap;

use glam::DVec3;

use crate::error::{MathError, SceneError, finite};
use crate::scene::{Scene, Screen};

pub(super) fn check_vec(field: &str, v: [f64; 3]) -> Result<DVec3, SceneError> {
    for (i, c) in v.iter().enumerate() {
        finite("coordinate", *c).map_err(|e| SceneError::invalid(format!("{field}[{i}]"), e))?;
    }
    Ok(DVec3::from_array(v))
}

pub(super) fn check_num(field: &str, v: f64) -> Result<f64, SceneError> {
    finite("value", v).map_err(|e| SceneError::invalid(field, e))
}

/// Checks that the screen has at least 2 × 2 pixels, which Step V's (S − 1)/2 needs.
pub(super) fn validate_screen(screen: Screen) -> Result<(), SceneError> {
    if screen.width < 2 || screen.height < 2 {
        return Err(SceneError::invalid(
            "screen",
            MathError::ScreenTooSmall {
                width: screen.width,
                height: screen.height,
            },
        ));
    }
    Ok(())
}

/// Checks the model and returns its edges as indices.
///
/// Linear in the model's size: names are looked up in a map, and a field path is formatted
/// only for the vertex at fault.
pub(super) fn validate_model(scene: &Scene) -> Result<Vec<[usize; 2]>, SceneError> {
    let vs = &scene.model.vertices;
    if vs.is_empty() {
        return Err(SceneError::NoVertices);
    }
    let mut index: HashMap<&str, usize> = HashMap::with_capacity(vs.len());
    for (i, v) in vs.iter().enumerate() {
        if v.name.trim().is_empty() {
            return Err(SceneError::EmptyVertexName { index: i });
        }
        if index.insert(v.name.as_str(), i).is_some() {
            return Err(SceneError::DuplicateVertexName {
                index: i,
                name: v.name.clone(),
            });
        }
        for (k, c) in v.position.iter().enumerate() {
            if !c.is_finite() {
                return Err(SceneError::invalid(
                    format!("model.vertices[{i}].position[{k}]"),
                    MathError::NonFinite {
                        what: "coordinate",
                        value: *c,
                    },
                ));
            }
        }
    }
    let find = |edge: usize, name: &str| {
        index
            .get(name)
            .copied()
            .ok_or_else(|| SceneError::UnknownEdgeVertex {
                edge,
                name: name.to_string(),
            })
    };
    scene
        .model
        .edges
        .iter()
        .enumerate()
        .map(|(i, [a, b])| Ok([find(i, a)?, find(i, b)?]))
        .collect()
}
