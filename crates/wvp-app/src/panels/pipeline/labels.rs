//! The editor's labels by the scene path each input edits, and scene errors said with them.
//!
//! The editor draws its sections and inputs with these names, and errors name a field by them
//! ("Near (Projection)") rather than by its JSON path (`camera.projection.perspective.near`):
//! one table for both, so the two cannot drift apart. The JSON paths stay in the JS API and
//! the CLI.
//!
//! The inputs of the ship, of each variant of its rotation, of the view and of the projection,
//! with their values, are listed in [`inputs`] (re-exported here): the editor draws them and the
//! web page's text view lists them, in the same order and words.

use wvp_core::scene::Model;
use wvp_core::{Scene, SceneError};

pub mod inputs;

pub use inputs::{
    NumberInput, VectorInput, position_input, projection_inputs, rotation_inputs, scale_input,
    view_inputs,
};

/// A section of the editor.
#[derive(Debug, Clone, Copy)]
pub struct Section {
    /// Its heading in the editor.
    pub title: &'static str,
    /// How an error names it, after the field's label: "Near (Projection)".
    pub name: &'static str,
}

/// The object in local coordinates.
pub const MODEL: Section = Section {
    title: "Model (local coordinates)",
    name: "Model",
};
/// The ship's pose.
pub const SHIP: Section = Section {
    title: "Ship (world matrix)",
    name: "Ship",
};
/// The camera's view.
pub const CAMERA: Section = Section {
    title: "Camera (view matrix)",
    name: "Camera",
};
/// The projection.
pub const PROJECTION: Section = Section {
    title: "Projection",
    name: "Projection",
};
/// The screen.
pub const SCREEN: Section = Section {
    title: "Screen",
    name: "Screen",
};

/// An input of the editor (or a group of them).
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// The scene path it edits, as [`SceneError::field`] names it.
    pub path: &'static str,
    /// Its label in the editor.
    pub label: &'static str,
    /// The labels of a vector's three inputs.
    pub components: [&'static str; 3],
    /// The section it is in.
    pub section: Section,
}

const fn field(path: &'static str, label: &'static str, section: Section) -> Field {
    Field {
        path,
        label,
        components: ["x", "y", "z"],
        section,
    }
}

const fn vector(
    path: &'static str,
    label: &'static str,
    components: [&'static str; 3],
    section: Section,
) -> Field {
    Field {
        path,
        label,
        components,
        section,
    }
}

/// Every input of the editor, by scene path.
pub const FIELDS: &[Field] = &[
    vector("ship.position", "Position", ["px", "py", "pz"], SHIP),
    vector("ship.scale", "Scale", ["sx", "sy", "sz"], SHIP),
    field("ship.rotation.euler.yaw_deg", "Yaw", SHIP),
    field("ship.rotation.euler.pitch_deg", "Pitch", SHIP),
    field("ship.rotation.euler.roll_deg", "Roll", SHIP),
    field("ship.rotation.euler", "Euler angles", SHIP),
    field("ship.rotation.quaternion", "Quaternion", SHIP),
    vector(
        "camera.view.look_in_direction.position",
        "Position",
        ["cx", "cy", "cz"],
        CAMERA,
    ),
    field(
        "camera.view.look_in_direction.yaw_deg",
        "Alpha (yaw)",
        CAMERA,
    ),
    field(
        "camera.view.look_in_direction.pitch_deg",
        "Beta (pitch)",
        CAMERA,
    ),
    field(
        "camera.view.look_in_direction.roll_deg",
        "Rho (roll)",
        CAMERA,
    ),
    field("camera.view.look_in_direction", "Look-in-direction", CAMERA),
    field("camera.view.look_at.eye", "Eye", CAMERA),
    field("camera.view.look_at.target", "Target", CAMERA),
    field("camera.view.look_at.up", "Up", CAMERA),
    field("camera.view.look_at", "Look-at", CAMERA),
    field(
        "camera.projection.perspective.fov_y_deg",
        "FovY",
        PROJECTION,
    ),
    field("camera.projection.perspective.aspect", "Aspect", PROJECTION),
    field("camera.projection.perspective.near", "Near", PROJECTION),
    field("camera.projection.perspective.far", "Far", PROJECTION),
    field("camera.projection.perspective", "Perspective", PROJECTION),
    field(
        "camera.projection.parallel.half_height",
        "Half height",
        PROJECTION,
    ),
    field("camera.projection.parallel.aspect", "Aspect", PROJECTION),
    field("camera.projection.parallel.near", "Near", PROJECTION),
    field("camera.projection.parallel.far", "Far", PROJECTION),
    field("camera.projection.parallel", "Parallel", PROJECTION),
    field("screen.width", "Width", SCREEN),
    field("screen.height", "Height", SCREEN),
    field("screen", "Width and height", SCREEN),
];

/// The input that edits `path`.
#[must_use]
pub fn field_at(path: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.path == path)
}

/// The label of the input at `path` (the path itself if the editor has none: a test checks
/// that every path the editor uses is in [`FIELDS`]).
#[must_use]
pub fn label(path: &'static str) -> &'static str {
    field_at(path).map_or(path, |f| f.label)
}
/// The model's edges as the editor lists them: each by its two vertices' names ("AB, BC").
#[must_use]
pub fn edge_list(model: &Model) -> String {
    let edges: Vec<String> = model.edges.iter().map(|[a, b]| format!("{a}{b}")).collect();
    edges.join(", ")
}
/// Splits `a.b[2]` into `a.b` and 2; `None` when the path does not end in an index.
fn indexed(path: &str) -> Option<(&str, usize)> {
    let (base, rest) = path.strip_suffix(']')?.rsplit_once('[')?;
    Some((base, rest.parse().ok()?))
}

/// A model path in words: its vertices are labelled by their names in `scene`.
fn model_in_words(path: &str, scene: Option<&Scene>) -> Option<String> {
    let rest = path.strip_prefix("model.")?;
    let name = |i: usize| {
        scene.and_then(|s| s.model.vertices.get(i)).map_or_else(
            || format!("vertex {}", i + 1),
            |v| format!("vertex {}", v.name),
        )
    };
    let words = if rest == "vertices" {
        "Vertices".to_string()
    } else if rest == "edges" {
        "Edges".to_string()
    } else if let Some((_, j)) = indexed(rest).filter(|(b, _)| *b == "edges") {
        format!("Edge {}", j + 1)
    } else if let Some((vertex, part)) = rest.split_once("].") {
        let i: usize = vertex.strip_prefix("vertices[")?.parse().ok()?;
        match part {
            "name" => format!("the name of {}", name(i)),
            "position" => name(i),
            p => {
                let (_, k) = indexed(p)?;
                format!("{} {}", name(i), ["x", "y", "z"].get(k)?)
            }
        }
    } else {
        let (_, i) = indexed(rest).filter(|(b, _)| *b == "vertices")?;
        name(i)
    };
    Some(format!("{words} ({})", MODEL.name))
}

/// The field at `path` as the editor labels it: "Near (Projection)", "Position pz (Ship)";
/// `None` for a path the editor has no input for. `scene` names the model's vertices.
#[must_use]
pub fn field_in_words(path: &str, scene: Option<&Scene>) -> Option<String> {
    if let Some(words) = model_in_words(path, scene) {
        return Some(words);
    }
    if let Some(f) = field_at(path) {
        return Some(format!("{} ({})", f.label, f.section.name));
    }
    let (base, k) = indexed(path)?;
    let f = field_at(base)?;
    let component = f.components.get(k)?;
    Some(format!("{} {component} ({})", f.label, f.section.name))
}

/// The scene paths that `e`'s message names.
fn paths_of(e: &SceneError) -> Vec<String> {
    let mut paths: Vec<String> = e.field().into_iter().collect();
    if let SceneError::Overflow { inputs, step } = e {
        paths.extend(inputs.iter().map(|i| i.field.clone()));
        if let Some((_, vertex)) = step.rsplit_once(" of ") {
            paths.push(vertex.to_string());
        }
    }
    // The longest first, so that `ship.position[2]` is not read as `ship.position` and `[2]`.
    paths.sort_by_key(|p| std::cmp::Reverse(p.len()));
    paths.dedup();
    paths
}

/// `e`'s message with each field named as the editor labels it; `scene` names the model's
/// vertices (the scene the error is about, when known).
#[must_use]
pub fn in_words(e: &SceneError, scene: Option<&Scene>) -> String {
    let mut text = e.to_string();
    for path in paths_of(e) {
        if let Some(words) = field_in_words(&path, scene) {
            text = text.replace(&path, &words);
        }
    }
    text
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use wvp_core::scene::{Projection, Rotation, View};

    #[test]
    fn fields_read_as_their_labels() {
        let s = Scene::starship();
        for (path, words) in [
            ("camera.projection.perspective.near", "Near (Projection)"),
            ("ship.position[2]", "Position pz (Ship)"),
            ("ship.rotation.euler.yaw_deg", "Yaw (Ship)"),
            ("camera.view.look_at.up[1]", "Up y (Camera)"),
            ("model.vertices[1].position[2]", "vertex B z (Model)"),
            ("model.vertices[0].name", "the name of vertex A (Model)"),
            ("model.edges[3]", "Edge 4 (Model)"),
            ("screen", "Width and height (Screen)"),
        ] {
            assert_eq!(
                field_in_words(path, Some(&s)).as_deref(),
                Some(words),
                "{path}"
            );
        }
        assert_eq!(
            field_in_words("model.vertices[9]", None).as_deref(),
            Some("vertex 10 (Model)")
        );
        assert_eq!(field_in_words("nowhere.at_all", None), None);
    }

    /// Every input the core can reject names a field of the editor, not a dotted path.
    #[test]
    fn no_error_of_an_input_shows_a_dotted_path() {
        let edits: Vec<fn(&mut Scene)> = vec![
            |s| s.ship.position[2] = f64::NAN,
            |s| s.ship.scale[0] = f64::NAN,
            |s| {
                s.ship.rotation = Rotation::Euler {
                    yaw_deg: f64::NAN,
                    pitch_deg: 0.0,
                    roll_deg: 0.0,
                }
            },
            |s| {
                s.ship.rotation =
                    Rotation::Quaternion(wvp_core::Quaternion::new(0.0, 0.0, 0.0, 0.0));
            },
            |s| s.model.vertices[1].position[0] = f64::NAN,
            |s| s.screen.width = 0,
            |s| {
                s.camera.view = View::LookAt {
                    eye: [0.0, 0.0, 0.0],
                    target: [0.0, 0.0, 0.0],
                    up: [0.0, 1.0, 0.0],
                };
            },
            |s| {
                if let View::LookInDirection { roll_deg, .. } = &mut s.camera.view {
                    *roll_deg = f64::NAN;
                }
            },
            |s| {
                if let Projection::Perspective { near, .. } = &mut s.camera.projection {
                    *near = 0.0;
                }
            },
            |s| {
                if let Projection::Perspective { far, .. } = &mut s.camera.projection {
                    *far = 0.25;
                }
            },
            |s| {
                if let Projection::Perspective { fov_y_deg, .. } = &mut s.camera.projection {
                    *fov_y_deg = 0.0;
                }
            },
            |s| {
                if let Projection::Perspective { aspect, .. } = &mut s.camera.projection {
                    *aspect = -1.0;
                }
            },
            |s| {
                s.camera.projection = s.camera.projection.as_parallel();
                if let Projection::Parallel { half_height, .. } = &mut s.camera.projection {
                    *half_height = f64::NAN;
                }
            },
        ];
        for (i, edit) in edits.iter().enumerate() {
            let mut s = Scene::starship();
            edit(&mut s);
            let Err(e) = wvp_core::trace(&s) else {
                panic!("edit {i} was accepted")
            };
            let words = in_words(&e, Some(&s));
            for prefix in ["model.", "ship.", "camera.", "screen:", "screen."] {
                assert!(!words.contains(prefix), "edit {i}: {words} (from {e})");
            }
        }
    }

    /// The editor takes its labels from [`FIELDS`] by path: each path it names must be there
    /// (those of the variants' inputs, which it takes from this module, are checked above).
    #[test]
    fn every_path_the_editor_names_has_a_label() {
        let source = include_str!("editor.rs");
        let paths: Vec<&str> = source
            .split('"')
            .skip(1)
            .step_by(2)
            .filter(|s| {
                ["ship.", "camera.", "screen."]
                    .iter()
                    .any(|p| s.starts_with(p))
                    && !s.contains(['{', ' '])
            })
            .collect();
        assert!(paths.len() >= 5, "{paths:?}");
        for path in paths {
            assert!(field_at(path).is_some(), "{path} has no label");
        }
    }

    #[test]
    fn edges_read_as_vertex_pairs() {
        assert_eq!(
            edge_list(&Scene::starship().model),
            "AB, AC, AD, BC, CD, DB"
        );
    }
    #[test]
    fn an_overflow_names_its_inputs_by_their_labels() {
        let e = SceneError::Overflow {
            step: "p_C = M_WVP × p_L of model.vertices[3]".into(),
            inputs: vec![wvp_core::error::InputValue {
                field: "ship.position[0]".into(),
                value: 1e308,
            }],
        };
        let words = in_words(&e, Some(&Scene::starship()));
        assert!(words.contains("Position px (Ship) = "), "{words}");
        assert!(words.contains("of vertex D (Model)"), "{words}");
        assert!(
            !words.contains("ship.") && !words.contains("model."),
            "{words}"
        );
    }

    #[test]
    fn near_zero_says_near_and_what_is_accepted() {
        let mut s = Scene::starship();
        if let Projection::Perspective { near, .. } = &mut s.camera.projection {
            *near = 0.0;
        }
        let e = wvp_core::trace(&s).unwrap_err();
        assert_eq!(
            in_words(&e, Some(&s)),
            "Near (Projection): near must be greater than 0 (got 0)"
        );
    }
}
