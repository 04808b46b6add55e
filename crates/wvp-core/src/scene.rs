//! The scene: a model, its pose, the camera, the projection and the screen.
//!
//! Scenes are read and written as JSON (`wvp scene` prints the starship). Angles are in degrees
//! there, as people type them; the maths converts to radians. Unknown fields are rejected, so a
//! typo is reported with its name instead of silently falling back to a default.

use serde::{Deserialize, Serialize};

use glam::DVec3;

use crate::error::{MathError, SceneError};

mod parse;
use crate::projection::DepthRange;
use crate::quaternion::Quaternion;

/// Everything [`crate::trace`] needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The object, in local (model) coordinates.
    pub model: Model,
    /// Where the object is and how it is turned: the world matrix.
    pub ship: Pose,
    /// The camera: view and projection.
    pub camera: Camera,
    /// The screen the pixels land on.
    pub screen: Screen,
}

/// A wireframe model: named vertices and edges between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Model {
    /// The vertices in local coordinates p_M.
    pub vertices: Vec<NamedVertex>,
    /// Edges as pairs of vertex names, e.g. `["A", "B"]`.
    pub edges: Vec<[String; 2]>,
}

/// A vertex with a name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NamedVertex {
    /// The label shown in tables and on the plot.
    pub name: String,
    /// Local coordinates (x, y, z).
    pub position: [f64; 3],
}

/// An object's pose: M_W = T · R · S.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// (px, py, pz), world units.
    pub position: [f64; 3],
    /// The rotation R.
    pub rotation: Rotation,
    /// (sx, sy, sz), unitless factors.
    pub scale: [f64; 3],
}

/// How the object's rotation is given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Rotation {
    /// R = Ry(yaw) · Rx(pitch) · Rz(roll), angles in degrees.
    Euler {
        /// About y, degrees.
        yaw_deg: f64,
        /// About x, degrees.
        pitch_deg: f64,
        /// About z, degrees.
        roll_deg: f64,
    },
    /// R = R(q); q is normalized first (and must not be zero).
    Quaternion(Quaternion),
}

/// The camera: where it is, where it looks, and how it projects.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// The view matrix technique and its parameters.
    pub view: View,
    /// The projection and its parameters.
    pub projection: Projection,
    /// The NDC depth range of the projection matrix.
    pub depth: DepthRange,
}

/// The view matrix technique.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum View {
    /// M_V = Rz(−ρ) · Rx(−β) · Ry(−α) · T(−c).
    LookInDirection {
        /// Camera position c.
        position: [f64; 3],
        /// α, about y, degrees.
        yaw_deg: f64,
        /// β, about x, degrees.
        pitch_deg: f64,
        /// ρ, about z, degrees.
        roll_deg: f64,
    },
    /// M_V from eye, target and up.
    LookAt {
        /// Camera position c.
        eye: [f64; 3],
        /// The point aimed at, a.
        target: [f64; 3],
        /// The up vector u.
        up: [f64; 3],
    },
}

/// The projection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Projection {
    /// Perspective with a vertical field of view.
    Perspective {
        /// Vertical field of view, degrees, in (0, 180).
        fov_y_deg: f64,
        /// Aspect ratio a = width / height of the view volume.
        aspect: f64,
        /// Near plane distance n > 0.
        near: f64,
        /// Far plane distance f > n.
        far: f64,
    },
    /// Parallel (orthographic) projection of a box.
    Parallel {
        /// Half the height of the box, world units.
        half_height: f64,
        /// Aspect ratio a = width / height of the box.
        aspect: f64,
        /// Near plane distance n > 0.
        near: f64,
        /// Far plane distance f > n.
        far: f64,
    },
}

/// Which way pixel y grows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PixelY {
    /// The slides' Step V formula: y_s = (S_h − 1)/2 · (1 − y_n), row 0 at the top.
    #[default]
    Down,
    /// The slides' pixel table: y_s = (S_h − 1)/2 · (1 + y_n), row 0 at the bottom, like a chart.
    Up,
}

/// The screen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Screen {
    /// S_w, pixels.
    pub width: u32,
    /// S_h, pixels.
    pub height: u32,
    /// The pixel-y convention used for display; the trace carries both.
    pub pixel_y: PixelY,
}

impl Scene {
    /// The seed's "complete projection example": the tetrahedron starship.
    ///
    /// Vertices A (0, 0, −2), B (1, 0, 1), C (0, 1, 1), D (−1, 0, 1), modelled along −z; edges AB,
    /// AC, AD, BC, CD, DB. Ship at (3, −1, −5), yaw 120°, pitch 45°, roll 0°, scale 1. Camera at
    /// (0, 3, 0), α = −45°, β = −30°, ρ = 0 (look-in-direction); perspective with fov 90°,
    /// a = 1.25, n = 0.5, f = 9.5, OpenGL depth; a 960 × 540 screen.
    #[must_use]
    pub fn starship() -> Self {
        let v = |name: &str, position| NamedVertex {
            name: name.into(),
            position,
        };
        let e = |a: &str, b: &str| [a.to_string(), b.to_string()];
        Self {
            model: Model {
                vertices: vec![
                    v("A", [0.0, 0.0, -2.0]),
                    v("B", [1.0, 0.0, 1.0]),
                    v("C", [0.0, 1.0, 1.0]),
                    v("D", [-1.0, 0.0, 1.0]),
                ],
                edges: vec![
                    e("A", "B"),
                    e("A", "C"),
                    e("A", "D"),
                    e("B", "C"),
                    e("C", "D"),
                    e("D", "B"),
                ],
            },
            ship: Pose {
                position: [3.0, -1.0, -5.0],
                rotation: Rotation::Euler {
                    yaw_deg: 120.0,
                    pitch_deg: 45.0,
                    roll_deg: 0.0,
                },
                scale: [1.0, 1.0, 1.0],
            },
            camera: Camera {
                view: View::LookInDirection {
                    position: [0.0, 3.0, 0.0],
                    yaw_deg: -45.0,
                    pitch_deg: -30.0,
                    roll_deg: 0.0,
                },
                projection: Projection::Perspective {
                    fov_y_deg: 90.0,
                    aspect: 1.25,
                    near: 0.5,
                    far: 9.5,
                },
                depth: DepthRange::NegativeOneToOne,
            },
            screen: Screen {
                width: 960,
                height: 540,
                pixel_y: PixelY::Down,
            },
        }
    }

    /// Parses a scene from JSON text.
    ///
    /// # Errors
    /// [`SceneError::Parse`] with the JSON path of the value at fault (`ship.position[2]`), its
    /// line and column, and serde's message in plain words (naming the missing, unknown or
    /// mistyped field).
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        // Natively the plain parse is the fast one (a million-vertex scene is the scale the core
        // is built for); only a failed one is parsed again, tracking the path, to say where it
        // failed. The page parses with the path tracked at once: its scenes are small, and the
        // plain parse would be a second copy of the scene's reading code in its download. Both
        // give the same scene and the same error.
        #[cfg(target_arch = "wasm32")]
        return parse::tracked(text);
        #[cfg(not(target_arch = "wasm32"))]
        serde_json::from_str(text).map_err(|plain| parse::error::<Self>(text, &plain))
    }

    /// The scene as pretty-printed JSON.
    #[must_use]
    pub fn to_json(&self) -> String {
        // Serializing plain structs of numbers and strings cannot fail; fall back to "{}" anyway
        // rather than panic.
        serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".into())
    }
}

impl Rotation {
    /// The same rotation given as a quaternion (Euler angles via qy·qx·qz).
    #[must_use]
    pub fn as_quaternion(self) -> Self {
        match self {
            Self::Euler {
                yaw_deg,
                pitch_deg,
                roll_deg,
            } => Self::Quaternion(
                crate::euler::EulerAngles::from_degrees(yaw_deg, pitch_deg, roll_deg)
                    .to_quaternion(),
            ),
            q @ Self::Quaternion(_) => q,
        }
    }

    /// The same rotation given as course-order Euler angles (the first solution; roll = 0 at
    /// gimbal lock).
    ///
    /// # Errors
    /// [`MathError::ZeroQuaternionNormalize`] for the zero quaternion, or NaN input.
    pub fn as_euler(self) -> Result<Self, MathError> {
        match self {
            e @ Self::Euler { .. } => Ok(e),
            Self::Quaternion(q) => {
                let q = q.check_finite()?.try_normalize()?;
                let [yaw_deg, pitch_deg, roll_deg] =
                    crate::euler::extract_course_order(q.to_mat3())?
                        .primary()
                        .to_degrees();
                Ok(Self::Euler {
                    yaw_deg,
                    pitch_deg,
                    roll_deg,
                })
            }
        }
    }
}

impl View {
    /// The same camera as look-at: target one unit ahead along the view direction (for a
    /// camera more than 2^20 from the origin, 2^-20 of its largest coordinate, so the target
    /// differs from the eye), up the camera's y axis. Eye and target differ by far more than
    /// [`crate::camera::look_at`]'s tolerance, and up is perpendicular to the view direction.
    ///
    /// # Errors
    /// [`MathError::NonFinite`] for NaN or infinite input, [`MathError::Overflow`] when the
    /// target would be beyond f64 (a coordinate near f64::MAX, looking outwards).
    pub fn as_look_at(self) -> Result<Self, MathError> {
        match self {
            l @ Self::LookAt { .. } => Ok(l),
            Self::LookInDirection {
                position,
                yaw_deg,
                pitch_deg,
                roll_deg,
            } => {
                let r = crate::euler::EulerAngles::from_degrees(yaw_deg, pitch_deg, roll_deg)
                    .check_finite()?
                    .to_mat3();
                for c in position {
                    crate::error::finite("camera position", c)?;
                }
                let eye = DVec3::from_array(position);
                let forward = r * DVec3::NEG_Z;
                let up = r * DVec3::Y;
                // One unit ahead is lost in the rounding of a far-away eye (1e300 + 1 = 1e300).
                let reach = (eye.abs().max_element() * f64::powi(2.0, -20)).max(1.0);
                let target = eye + forward * reach;
                if !target.is_finite() {
                    return Err(MathError::Overflow {
                        step: "the look-at target, eye + view direction",
                    });
                }
                Ok(Self::LookAt {
                    eye: position,
                    target: target.to_array(),
                    up: up.to_array(),
                })
            }
        }
    }

    /// The same camera as look-in-direction: α, β, ρ are the course-order Euler angles of the
    /// camera's axes [u v w].
    ///
    /// # Errors
    /// The look-at errors ([`MathError::EyeEqualsTarget`], [`MathError::UpParallelToView`]).
    pub fn as_look_in_direction(self) -> Result<Self, MathError> {
        match self {
            l @ Self::LookInDirection { .. } => Ok(l),
            Self::LookAt { eye, target, up } => {
                let f = crate::camera::look_at(
                    DVec3::from_array(eye),
                    DVec3::from_array(target),
                    DVec3::from_array(up),
                )?;
                let axes = glam::DMat3::from_cols(f.u, f.v, f.w);
                let [yaw_deg, pitch_deg, roll_deg] = crate::euler::extract_course_order(axes)?
                    .primary()
                    .to_degrees();
                Ok(Self::LookInDirection {
                    position: eye,
                    yaw_deg,
                    pitch_deg,
                    roll_deg,
                })
            }
        }
    }
}

impl Projection {
    /// A parallel projection covering, at the middle of the depth range, what this perspective
    /// covers: h = tan(fov/2) · (n + f)/2, kept where [`crate::projection::parallel`] accepts it
    /// (at most f64::MAX, and not so small that 1/h or 1/(a·h) leave f64) when this perspective
    /// is valid.
    #[must_use]
    pub fn as_parallel(self) -> Self {
        match self {
            p @ Self::Parallel { .. } => p,
            Self::Perspective {
                fov_y_deg,
                aspect,
                near,
                far,
            } => {
                // n/2 + f/2, not (n + f)/2, which overflows for both near f64::MAX.
                let h = (fov_y_deg.to_radians() / 2.0).tan() * (near / 2.0 + far / 2.0);
                let valid = fov_y_deg > 0.0 && fov_y_deg < 180.0 && aspect > 0.0;
                Self::Parallel {
                    half_height: if valid {
                        h.clamp(crate::projection::min_half_height(aspect), f64::MAX)
                    } else {
                        h
                    },
                    aspect,
                    near,
                    far,
                }
            }
        }
    }

    /// The perspective whose frustum has the same half height at the middle of the depth range,
    /// kept where [`crate::projection::perspective_deg`] accepts it (inside (0°, 180°) after the
    /// conversion to radians, and wide enough that 1/tan(fov/2) stays within f64) when this
    /// parallel projection is valid. (The depth row depends on near and far alone; it can
    /// overflow for a perspective where it does not for a parallel box, near ≈ far ≈ 1e296.)
    #[must_use]
    pub fn as_perspective(self) -> Self {
        match self {
            p @ Self::Perspective { .. } => p,
            Self::Parallel {
                half_height,
                aspect,
                near,
                far,
            } => {
                let fov = (2.0 * (half_height / (near / 2.0 + far / 2.0)).atan()).to_degrees();
                let valid = half_height > 0.0 && aspect > 0.0 && near > 0.0;
                let fov_y_deg = if valid {
                    let t = crate::projection::min_half_height(aspect);
                    let min = (2.0 * t.atan()).to_degrees();
                    fov.max(min).min(crate::projection::max_fov_deg())
                } else {
                    fov
                };
                Self::Perspective {
                    fov_y_deg,
                    aspect,
                    near,
                    far,
                }
            }
        }
    }

    /// The aspect ratio.
    #[must_use]
    pub fn aspect(self) -> f64 {
        match self {
            Self::Perspective { aspect, .. } | Self::Parallel { aspect, .. } => aspect,
        }
    }
}
