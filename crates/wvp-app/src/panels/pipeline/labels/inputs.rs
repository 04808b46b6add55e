//! The editor's inputs with their values, by variant: the ship's position, rotation (Euler
//! angles or a quaternion) and scale, the camera's view and the projection. The editor draws
//! them ([`super::super::editor`]) and the web page's text view lists them, from this one list,
//! so the two cannot drift apart; each is labelled as [`super::FIELDS`] has it.

use wvp_core::scene::{Pose, Projection, Rotation, View};

use super::field_at;

/// A number input of the editor: what it edits (path, label and section), its value, its drag
/// speed and the unit shown after the number.
#[derive(Debug)]
pub struct NumberInput<'a> {
    /// The scene path it edits.
    pub path: &'static str,
    /// Its label in the editor.
    pub label: &'static str,
    /// The name of its section ([`super::Section::name`]).
    pub section: &'static str,
    /// The value it edits.
    pub value: &'a mut f64,
    /// The change per pixel of a drag.
    pub speed: f64,
    /// The unit after the number ("°"), or "".
    pub suffix: &'static str,
}

/// The three inputs of a vector in the editor: what it edits, its value and its drag speed.
#[derive(Debug)]
pub struct VectorInput<'a> {
    /// The scene path it edits.
    pub path: &'static str,
    /// Its label in the editor.
    pub label: &'static str,
    /// The labels of its three inputs.
    pub components: [&'static str; 3],
    /// The name of its section ([`super::Section::name`]).
    pub section: &'static str,
    /// The vector it edits.
    pub value: &'a mut [f64; 3],
    /// The change per pixel of a drag.
    pub speed: f64,
}

/// The number input of the field at `path` (labelled as [`super::FIELDS`] has it).
fn number<'a>(
    path: &'static str,
    value: &'a mut f64,
    speed: f64,
    suffix: &'static str,
) -> NumberInput<'a> {
    let f = field_at(path);
    NumberInput {
        path,
        label: f.map_or(path, |f| f.label),
        section: f.map_or("", |f| f.section.name),
        value,
        speed,
        suffix,
    }
}

/// The inputs of the vector at `path`, labelled as [`super::FIELDS`] has it (its path and x, y, z
/// where [`super::FIELDS`] has no entry: a test checks that every input has one).
fn vector_input<'a>(path: &'static str, value: &'a mut [f64; 3], speed: f64) -> VectorInput<'a> {
    let f = field_at(path);
    VectorInput {
        path,
        label: f.map_or(path, |f| f.label),
        components: f.map_or(["x", "y", "z"], |f| f.components),
        section: f.map_or("", |f| f.section.name),
        value,
        speed,
    }
}

/// The inputs of the ship's position.
#[must_use]
pub fn position_input(ship: &mut Pose) -> VectorInput<'_> {
    vector_input("ship.position", &mut ship.position, 0.1)
}

/// The inputs of the ship's scale.
#[must_use]
pub fn scale_input(ship: &mut Pose) -> VectorInput<'_> {
    vector_input("ship.scale", &mut ship.scale, 0.05)
}

/// The inputs of the ship's rotation: yaw, pitch and roll in degrees, or the quaternion's a, b,
/// c and d (which the editor labels by their unit, and checks as one field,
/// `ship.rotation.quaternion`).
#[must_use]
pub fn rotation_inputs(rotation: &mut Rotation) -> Vec<NumberInput<'_>> {
    match rotation {
        Rotation::Euler {
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => vec![
            number("ship.rotation.euler.yaw_deg", yaw_deg, 1.0, "°"),
            number("ship.rotation.euler.pitch_deg", pitch_deg, 1.0, "°"),
            number("ship.rotation.euler.roll_deg", roll_deg, 1.0, "°"),
        ],
        Rotation::Quaternion(q) => [
            ("a", &mut q.a),
            ("b (i)", &mut q.b),
            ("c (j)", &mut q.c),
            ("d (k)", &mut q.d),
        ]
        .into_iter()
        .map(|(label, value)| NumberInput {
            label,
            ..number("ship.rotation.quaternion", value, 0.01, "")
        })
        .collect(),
    }
}

/// The inputs of the camera's view: its vectors, then its angles in degrees (none for a
/// look-at view).
#[must_use]
pub fn view_inputs(view: &mut View) -> (Vec<VectorInput<'_>>, Vec<NumberInput<'_>>) {
    match view {
        View::LookInDirection {
            position,
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => (
            vec![vector_input(
                "camera.view.look_in_direction.position",
                position,
                0.1,
            )],
            vec![
                number("camera.view.look_in_direction.yaw_deg", yaw_deg, 1.0, "°"),
                number(
                    "camera.view.look_in_direction.pitch_deg",
                    pitch_deg,
                    1.0,
                    "°",
                ),
                number("camera.view.look_in_direction.roll_deg", roll_deg, 1.0, "°"),
            ],
        ),
        View::LookAt { eye, target, up } => (
            vec![
                vector_input("camera.view.look_at.eye", eye, 0.1),
                vector_input("camera.view.look_at.target", target, 0.1),
                vector_input("camera.view.look_at.up", up, 0.05),
            ],
            Vec::new(),
        ),
    }
}

/// The inputs of the projection, in the editor's order.
#[must_use]
pub fn projection_inputs(projection: &mut Projection) -> Vec<NumberInput<'_>> {
    match projection {
        Projection::Perspective {
            fov_y_deg,
            aspect,
            near,
            far,
        } => vec![
            number(
                "camera.projection.perspective.fov_y_deg",
                fov_y_deg,
                0.5,
                "°",
            ),
            number("camera.projection.perspective.aspect", aspect, 0.01, ""),
            number("camera.projection.perspective.near", near, 0.01, ""),
            number("camera.projection.perspective.far", far, 0.1, ""),
        ],
        Projection::Parallel {
            half_height,
            aspect,
            near,
            far,
        } => vec![
            number(
                "camera.projection.parallel.half_height",
                half_height,
                0.05,
                "",
            ),
            number("camera.projection.parallel.aspect", aspect, 0.01, ""),
            number("camera.projection.parallel.near", near, 0.01, ""),
            number("camera.projection.parallel.far", far, 0.1, ""),
        ],
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use wvp_core::Scene;

    /// Every input of every variant is in [`super::super::FIELDS`], in its section, and edits
    /// its own value.
    #[test]
    fn every_input_of_every_variant_has_a_label() {
        let s = Scene::starship();
        let mut rotations = [s.ship.rotation, s.ship.rotation.as_quaternion()];
        let mut views = [s.camera.view, s.camera.view.as_look_at().unwrap()];
        let mut projections = [s.camera.projection, s.camera.projection.as_parallel()];
        // Two copies: the position's and the scale's inputs each hold their pose by `&mut`.
        let (mut ship, mut other) = (s.ship.clone(), s.ship.clone());
        let mut numbers = Vec::new();
        let mut vectors = vec![position_input(&mut ship)];
        for r in &mut rotations {
            numbers.extend(rotation_inputs(r));
        }
        for v in &mut views {
            let (vs, ns) = view_inputs(v);
            vectors.extend(vs);
            numbers.extend(ns);
        }
        for p in &mut projections {
            numbers.extend(projection_inputs(p));
        }
        vectors.push(scale_input(&mut other));
        assert_eq!(
            (numbers.len(), vectors.len()),
            (3 + 4 + 3 + 4 + 4, 1 + 1 + 3 + 1)
        );
        for i in &numbers {
            let f = field_at(i.path).unwrap_or_else(|| panic!("{} has no label", i.path));
            assert_eq!(i.section, f.section.name, "{}", i.path);
        }
        for i in &vectors {
            let f = field_at(i.path).unwrap_or_else(|| panic!("{} has no label", i.path));
            assert_eq!(
                (i.label, i.section),
                (f.label, f.section.name),
                "{}",
                i.path
            );
        }
        let labels: Vec<&str> = numbers.iter().map(|i| i.label).collect();
        assert_eq!(
            labels,
            [
                "Yaw",
                "Pitch",
                "Roll",
                "a",
                "b (i)",
                "c (j)",
                "d (k)",
                "Alpha (yaw)",
                "Beta (pitch)",
                "Rho (roll)",
                "FovY",
                "Aspect",
                "Near",
                "Far",
                "Half height",
                "Aspect",
                "Near",
                "Far",
            ]
        );
        // Each input edits the scene's own number: the near plane's, say.
        let mut p = s.camera.projection;
        *projection_inputs(&mut p)[2].value = 0.25;
        let Projection::Perspective { near, .. } = p else {
            panic!("not a perspective")
        };
        assert!((near - 0.25).abs() < f64::EPSILON, "{near}");
    }
}
