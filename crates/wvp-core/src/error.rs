//! Typed errors: every degenerate input has its own variant and its own message.
//!
//! Numbers in messages are written by [`short`]: as typed for ordinary magnitudes, in
//! exponent form (`1e308`, `1e-310`) for the extreme ones, so a message never spells out 309 digits.

use std::fmt;

use thiserror::Error;

use crate::format;

/// A number as a message shows it ([`format::MESSAGE`]): Rust's shortest round-trip form, with
/// an exponent outside 1e-5 ≤ |v| < 1e9 (`0.5`, `-1`, `1e10`, `1e308`, `1.0000000000000002e154`,
/// `NaN`, `inf`).
#[must_use]
pub fn short(v: f64) -> String {
    format::MESSAGE.format(v)
}

/// A mathematical operation that has no meaningful result for its input.
///
/// Each variant's message is written for the person who typed the input: it says what is wrong
/// and, where it helps, what would be valid.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MathError {
    /// A rotation axis of length zero has no direction.
    #[error("the rotation axis is the zero vector, so it has no direction")]
    ZeroAxis,
    /// The zero quaternion has no inverse (its norm is 0).
    #[error("the zero quaternion has no inverse (its norm is 0)")]
    ZeroQuaternionInverse,
    /// The zero quaternion cannot be scaled to unit length.
    #[error("the zero quaternion cannot be normalized (its norm is 0)")]
    ZeroQuaternionNormalize,
    /// The phase arccos(a / ‖q‖) is undefined for the zero quaternion.
    #[error("the zero quaternion has no phase")]
    ZeroQuaternionPhase,
    /// 0 raised to an exponent ≤ 0 is undefined.
    #[error("the zero quaternion raised to the exponent {} (≤ 0) is undefined", short(*exponent))]
    ZeroToNonPositivePower {
        /// The exponent that was asked for.
        exponent: f64,
    },
    /// A negative real quaternion has no unique rotation axis, so q^α is not unique.
    #[error(
        "a negative real quaternion raised to a non-integer power has no unique result: its vector part is zero, so the axis of (b, c, d)/|(b, c, d)| is undefined"
    )]
    PowerOfNegativeReal,
    /// An input was NaN or infinite.
    #[error("{what} must be a finite number (got {})", short(*value))]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The value received.
        value: f64,
    },
    /// The near plane must be in front of the camera.
    #[error("near must be greater than 0 (got {})", short(*near))]
    NearNotPositive {
        /// The near distance received.
        near: f64,
    },
    /// The near plane must be closer than the far plane.
    #[error("near ({}) must be less than far ({})", short(*near), short(*far))]
    NearNotLessThanFar {
        /// The near distance.
        near: f64,
        /// The far distance.
        far: f64,
    },
    /// A vertical field of view must lie strictly between 0° and 180°.
    #[error(
        "the vertical field of view must be strictly between 0° and 180° (got {}°)",
        short(*fov_deg)
    )]
    FovOutOfRange {
        /// The field of view received, in degrees.
        fov_deg: f64,
    },
    /// The aspect ratio (width / height) must be positive.
    #[error("the aspect ratio must be greater than 0 (got {})", short(*aspect))]
    AspectNotPositive {
        /// The aspect ratio received.
        aspect: f64,
    },
    /// The parallel view volume needs a positive half height.
    #[error(
        "the half height of the parallel view volume must be greater than 0 (got {})",
        short(*half_height)
    )]
    HalfHeightNotPositive {
        /// The half height received.
        half_height: f64,
    },
    /// Look-at needs a direction: the eye cannot sit on the target.
    #[error("look-at: the eye and the target are the same point, so there is no view direction")]
    EyeEqualsTarget,
    /// Look-at needs an up vector that is not parallel to the view direction.
    #[error(
        "look-at: the up vector is zero or parallel to the view direction, so the camera's roll is undefined"
    )]
    UpParallelToView,
    /// The perspective divide needs w > 0.
    #[error(
        "w = {} ≤ 0 at the divide by w: the vertex is behind the camera or on its plane",
        short(*w)
    )]
    NonPositiveW {
        /// The clip-space w received.
        w: f64,
    },
    /// w > 0 but so small that (x, y, z) / w exceeds f64: the vertex is all but on the camera's
    /// plane and has no finite normalized coordinates.
    #[error(
        "(x, y, z) / w overflows at w = {}: the vertex is all but on the camera's plane, so it has no finite normalized coordinates",
        short(*w)
    )]
    NdcOverflow {
        /// The clip-space w received.
        w: f64,
    },
    /// A step whose exact result, for this finite input, lies beyond f64 (about ±1.8e308).
    #[error("{step} overflows: its value is beyond the range of f64 (about ±1.8e308)")]
    Overflow {
        /// The step, e.g. "M_P" or "Step V: (S_w − 1)/2 · (1 + x_n)".
        step: &'static str,
    },
    /// The screen must have at least 2 × 2 pixels for Step V's (S − 1)/2 to be positive.
    #[error("the screen must be at least 2 × 2 pixels (got {width} × {height})")]
    ScreenTooSmall {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// Euler angles can only be extracted from a rotation matrix.
    #[error("the matrix is not a rotation (R^T·R differs from I by {deviation:.3e}, or det R ≠ 1)")]
    NotARotation {
        /// Largest deviation of RᵀR from the identity.
        deviation: f64,
    },
}

/// A scene that cannot be traced, with the field that is at fault.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SceneError {
    /// A field holds a value the maths rejects.
    #[error("{field}: {error}")]
    Invalid {
        /// Dotted path of the field, e.g. `camera.projection.perspective.near`.
        field: String,
        /// Why the value is rejected.
        error: MathError,
    },
    /// The scene text is not valid scene JSON, or a value in it has the wrong type or is
    /// missing: `ship.position[2]: expected a number, found the string "abc" at line 9 column 7`.
    #[error(
        "{}: {message} at line {line} column {column}",
        if path.is_empty() { "the top level" } else { path }
    )]
    Parse {
        /// The JSON path of the value at fault (`ship.position[2]`,
        /// `camera.projection.perspective.near`), keys escaped with [`format::escape`]; empty
        /// for the document itself.
        path: String,
        /// The line of the error, from 1.
        line: usize,
        /// The column of the error, from 1, in bytes (serde_json's count).
        column: usize,
        /// What is wrong, in plain words (serde's data errors reworded: `expected a number,
        /// found the string "abc"`, `"bogus" is not one of perspective or parallel`), with
        /// the input's keys and variant names escaped.
        message: String,
    },
    /// The model has no vertices.
    #[error("model.vertices: the model has no vertices")]
    NoVertices,
    /// Two vertices share a name, so edges could not tell them apart.
    #[error("model.vertices[{index}].name: the name {name:?} is used twice")]
    DuplicateVertexName {
        /// Index of the second vertex with that name.
        index: usize,
        /// The repeated name.
        name: String,
    },
    /// A vertex has an empty name.
    #[error("model.vertices[{index}].name: a vertex needs a non-empty name")]
    EmptyVertexName {
        /// Index of the vertex.
        index: usize,
    },
    /// A matrix or a vertex's stage overflows f64 although every input is finite; names the
    /// inputs that drive it there.
    #[error("{step} overflows: {}", InputList(inputs))]
    Overflow {
        /// The step, e.g. `M_WVP` or `p_C = M_WVP × p_L of model.vertices[3]`.
        step: String,
        /// The inputs responsible, in scene order; empty when none could be singled out.
        inputs: Vec<InputValue>,
    },
    /// An edge names a vertex that does not exist.
    #[error("model.edges[{edge}]: there is no vertex named {name:?}")]
    UnknownEdgeVertex {
        /// Index of the edge.
        edge: usize,
        /// The name that was not found.
        name: String,
    },
}

impl SceneError {
    /// Wraps a [`MathError`] with the field it came from.
    #[must_use]
    pub fn invalid(field: impl Into<String>, error: MathError) -> Self {
        Self::Invalid {
            field: field.into(),
            error,
        }
    }

    /// The dotted path of the field at fault, when one is known (for a parse error, the JSON
    /// path of the value serde rejected).
    #[must_use]
    pub fn field(&self) -> Option<String> {
        match self {
            Self::Invalid { field, .. } => Some(field.clone()),
            Self::Parse { path, .. } => (!path.is_empty()).then(|| path.clone()),
            Self::NoVertices => Some("model.vertices".into()),
            Self::DuplicateVertexName { index, .. } | Self::EmptyVertexName { index } => {
                Some(format!("model.vertices[{index}].name"))
            }
            Self::UnknownEdgeVertex { edge, .. } => Some(format!("model.edges[{edge}]")),
            Self::Overflow { inputs, .. } => inputs.first().map(|i| i.field.clone()),
        }
    }

    /// Whether this error concerns the field at `path`: the field at fault is `path` or lies
    /// under it (`ship.position` covers `ship.position[2]`), and a near ≥ far error concerns
    /// the far field as well as the near one, so an editor can show it under both.
    #[must_use]
    pub fn concerns(&self, path: &str) -> bool {
        let Some(field) = self.field() else {
            return false;
        };
        let under = |f: &str, p: &str| {
            f == p
                || f.strip_prefix(p)
                    .is_some_and(|rest| rest.starts_with(['[', '.']))
        };
        if under(&field, path) {
            return true;
        }
        let near_far = matches!(
            self,
            Self::Invalid {
                error: MathError::NearNotLessThanFar { .. },
                ..
            }
        );
        near_far
            && field
                .strip_suffix(".near")
                .is_some_and(|parent| path.strip_suffix(".far") == Some(parent))
    }
}

/// One input of a scene: its dotted field path and its value.
#[derive(Debug, Clone, PartialEq)]
pub struct InputValue {
    /// Dotted path, e.g. `ship.position[2]`.
    pub field: String,
    /// The value in the scene.
    pub value: f64,
}

impl fmt::Display for InputValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}", self.field, short(self.value))
    }
}

/// "a = 1 with b = 2 and c = 3", or a note that no single input could be named.
struct InputList<'a>(&'a [InputValue]);

impl fmt::Display for InputList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            [] => f.write_str("no single input is responsible"),
            [first, rest @ ..] => {
                write!(f, "{first}")?;
                for (i, input) in rest.iter().enumerate() {
                    f.write_str(if i == 0 { " with " } else { " and " })?;
                    write!(f, "{input}")?;
                }
                Ok(())
            }
        }
    }
}

/// Checks that `value` is finite.
///
/// # Errors
/// [`MathError::NonFinite`] for NaN or ±∞.
pub fn finite(what: &'static str, value: f64) -> Result<f64, MathError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MathError::NonFinite { what, value })
    }
}
