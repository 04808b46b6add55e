//! The World-View-Projection pipeline as data: [`trace`] returns every matrix with its factors
//! and every stage of every vertex, each with its name, formula and convention.
//!
//! | stage | step | formula |
//! |---|---|---|
//! | object | model | p_M = (x, y, z) |
//! | local | Step I.a | p_L = (x, y, z, 1) |
//! | world | Step I.b | p_W = M_W × p_L |
//! | view | Step II | p_V = M_V × p_W |
//! | clip | Step III | p_C = M_P × p_V = M_WVP × p_L |
//! | ndc | Step IV | (x_n, y_n, z_n) = (x_C, y_C, z_C) / w_C |
//! | pixel | Step V | (x_s, y_s) = ((S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 − y_n)) |
//! | pixel_y_up | Step V, as the slide's table | y_s = (S_h − 1)/2 · (1 + y_n) |

use glam::{DMat4, DVec2, DVec3, DVec4};
use serde::Serialize;
use serde_json::{Value, json};

use crate::camera::{look_at, look_in_direction};
use crate::error::{MathError, SceneError, finite};
use crate::euler::EulerAngles;
use crate::projection::{DepthRange, parallel, perspective, zero_to_one_from};
use crate::quaternion::Quaternion;
use crate::scene::{PixelY, Projection, Rotation, Scene, Screen, View};
use crate::transform::{rotation_x, rotation_y, rotation_z, scaling, translation};

/// A matrix of the trace, with what produced it.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixInfo {
    /// Stable key, used in the JSON export: `world_from_object`, `world_translation`, …
    pub key: &'static str,
    /// The slides' symbol: "T", "Ry", "M_W", "M_WVP", …
    pub symbol: &'static str,
    /// A short human name.
    pub name: &'static str,
    /// How it was built, with the actual parameters, e.g. "Ry(120°)".
    pub formula: String,
    /// The matrix (column vectors: p' = M · p).
    pub matrix: DMat4,
    /// Keys of the factors whose product this is, left to right; empty for elementary ones.
    pub factors: Vec<&'static str>,
}

impl MatrixInfo {
    fn new(
        key: &'static str,
        symbol: &'static str,
        name: &'static str,
        formula: String,
        matrix: DMat4,
    ) -> Self {
        Self {
            key,
            symbol,
            name,
            formula,
            matrix,
            factors: Vec::new(),
        }
    }

    fn product(
        key: &'static str,
        symbol: &'static str,
        name: &'static str,
        factors: &[&MatrixInfo],
    ) -> Self {
        let matrix = factors
            .iter()
            .fold(DMat4::IDENTITY, |acc, f| acc * f.matrix);
        let formula = factors
            .iter()
            .map(|f| f.symbol)
            .collect::<Vec<_>>()
            .join(" · ");
        Self {
            key,
            symbol,
            name,
            formula,
            matrix,
            factors: factors.iter().map(|f| f.key).collect(),
        }
    }

    /// Element at (row, col), 0-based.
    #[must_use]
    pub fn at(&self, row: usize, col: usize) -> f64 {
        self.matrix.col(col)[row]
    }

    /// The rows, as printed on the slides.
    #[must_use]
    pub fn rows(&self) -> [[f64; 4]; 4] {
        rows(self.matrix)
    }
}

/// The rows of a matrix, row-major, in the column-vector convention (translation in the last column).
#[must_use]
pub fn rows(m: DMat4) -> [[f64; 4]; 4] {
    let t = m.transpose();
    [
        t.x_axis.to_array(),
        t.y_axis.to_array(),
        t.z_axis.to_array(),
        t.w_axis.to_array(),
    ]
}

/// All matrices of the pipeline.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// The world matrix's factors: T, Ry, Rx, Rz, S (Euler) or T, R(q), S (quaternion).
    pub world_factors: Vec<MatrixInfo>,
    /// M_W.
    pub world_from_object: MatrixInfo,
    /// The view matrix's factors: Rz(−ρ), Rx(−β), Ry(−α), T(−c) (look-in-direction) or R_c, T(−c) (look-at).
    pub view_factors: Vec<MatrixInfo>,
    /// M_V.
    pub view_from_world: MatrixInfo,
    /// M_P.
    pub clip_from_view: MatrixInfo,
    /// M_P · M_V.
    pub clip_from_world: MatrixInfo,
    /// M_WVP = M_P · M_V · M_W.
    pub clip_from_object: MatrixInfo,
}

impl Matrices {
    /// Every matrix in pipeline order: world factors, M_W, view factors, M_V, M_P, M_P·M_V, M_WVP.
    #[must_use]
    pub fn all(&self) -> Vec<&MatrixInfo> {
        let mut v: Vec<&MatrixInfo> = self.world_factors.iter().collect();
        v.push(&self.world_from_object);
        v.extend(self.view_factors.iter());
        v.push(&self.view_from_world);
        v.push(&self.clip_from_view);
        v.push(&self.clip_from_world);
        v.push(&self.clip_from_object);
        v
    }

    /// The matrix with this key, if any.
    #[must_use]
    pub fn get(&self, key: &str) -> Option<&MatrixInfo> {
        self.all().into_iter().find(|m| m.key == key)
    }
}

/// The step that hands the matrix to wgpu, whose clip volume has 0 ≤ z ≤ w.
#[derive(Debug, Clone, PartialEq)]
pub struct GpuStep {
    /// z' = (z + w)/2 for the [−1, 1] convention, the identity for [0, 1].
    pub conversion: MatrixInfo,
    /// conversion · M_WVP: what the renderer multiplies the vertices with.
    pub clip_from_object: DMat4,
}

/// A plane of the view volume.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Plane {
    /// x_C < −w_C.
    Left,
    /// x_C > w_C.
    Right,
    /// y_C < −w_C.
    Bottom,
    /// y_C > w_C.
    Top,
    /// z_C < −w_C (or < 0 for z ∈ [0, 1]).
    Near,
    /// z_C > w_C.
    Far,
}

impl Plane {
    /// Lower-case name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
            Self::Bottom => "bottom",
            Self::Top => "top",
            Self::Near => "near",
            Self::Far => "far",
        }
    }
}

/// One stage of the per-vertex pipeline.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stage {
    /// JSON key of the stage in each vertex: "object", "world", …
    pub key: &'static str,
    /// The slides' step: "Step I.b", …
    pub step: &'static str,
    /// Name of the space.
    pub name: &'static str,
    /// The formula.
    pub formula: &'static str,
    /// The convention it follows.
    pub convention: String,
}

/// Every stage of one vertex.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexTrace {
    /// The vertex's name.
    pub name: String,
    /// p_M, local Cartesian coordinates.
    pub object: DVec3,
    /// p_L = (p_M, 1), Step I.a.
    pub local: DVec4,
    /// p_W = M_W · p_L, Step I.b.
    pub world: DVec4,
    /// p_V = M_V · p_W, Step II.
    pub view: DVec4,
    /// p_C = M_P · p_V, Step III.
    pub clip: DVec4,
    /// (x_n, y_n, z_n) = p_C.xyz / w_C, Step IV; an error when w_C ≤ 0.
    pub ndc: Result<DVec3, MathError>,
    /// Step V as the formula states it: y grows downwards.
    pub pixel: Option<DVec2>,
    /// Step V as the slide's table has it: y grows upwards.
    pub pixel_y_up: Option<DVec2>,
    /// Inside the view volume (all six plane tests pass).
    pub inside: bool,
    /// The planes it is outside of.
    pub outside: Vec<Plane>,
    /// Behind the camera: z_V > 0 (perspective: w_C ≤ 0, so no divide is possible).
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

    /// The closest integer pixel, as the slide's table prints it.
    #[must_use]
    pub fn pixel_rounded(&self, y: PixelY) -> Option<[i64; 2]> {
        // `as` saturates on huge values, so far-off-screen vertices cannot overflow.
        self.pixel_in(y)
            .map(|p| [p.x.round() as i64, p.y.round() as i64])
    }
}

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
    /// Every vertex through every stage.
    pub vertices: Vec<VertexTrace>,
    /// Edges as indices into `vertices`.
    pub edges: Vec<[usize; 2]>,
    /// The screen.
    pub screen: Screen,
    /// The depth convention of M_P.
    pub depth: DepthRange,
}

fn deg(v: f64) -> String {
    format!("{}°", fmt_num(v))
}

/// Formats a number for formulas: up to 4 decimals, trailing zeros dropped, − for minus.
#[must_use]
pub fn fmt_num(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    let s = if s == "-0" { "0".to_string() } else { s };
    s.replace('-', "−")
}

fn vec_text(v: [f64; 3]) -> String {
    format!("{}, {}, {}", fmt_num(v[0]), fmt_num(v[1]), fmt_num(v[2]))
}

fn check_vec(field: &str, v: [f64; 3]) -> Result<DVec3, SceneError> {
    for (i, c) in v.iter().enumerate() {
        finite("coordinate", *c).map_err(|e| SceneError::invalid(format!("{field}[{i}]"), e))?;
    }
    Ok(DVec3::from_array(v))
}

fn check_num(field: &str, v: f64) -> Result<f64, SceneError> {
    finite("value", v).map_err(|e| SceneError::invalid(field, e))
}

fn world_matrices(scene: &Scene) -> Result<(Quaternion, Vec<MatrixInfo>), SceneError> {
    let pose = &scene.ship;
    let p = check_vec("ship.position", pose.position)?;
    let s = check_vec("ship.scale", pose.scale)?;
    let t = MatrixInfo::new(
        "world_translation",
        "T",
        "Translation",
        format!("T({})", vec_text(pose.position)),
        translation(p),
    );
    let sc = MatrixInfo::new(
        "world_scale",
        "S",
        "Scaling",
        format!("S({})", vec_text(pose.scale)),
        scaling(s),
    );
    match pose.rotation {
        Rotation::Euler {
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => {
            let y = check_num("ship.rotation.euler.yaw_deg", yaw_deg)?;
            let x = check_num("ship.rotation.euler.pitch_deg", pitch_deg)?;
            let z = check_num("ship.rotation.euler.roll_deg", roll_deg)?;
            let angles = EulerAngles::from_degrees(y, x, z);
            let ry = MatrixInfo::new(
                "world_yaw",
                "Ry",
                "Yaw",
                format!("Ry({})", deg(y)),
                rotation_y(angles.yaw),
            );
            let rx = MatrixInfo::new(
                "world_pitch",
                "Rx",
                "Pitch",
                format!("Rx({})", deg(x)),
                rotation_x(angles.pitch),
            );
            let rz = MatrixInfo::new(
                "world_roll",
                "Rz",
                "Roll",
                format!("Rz({})", deg(z)),
                rotation_z(angles.roll),
            );
            Ok((angles.to_quaternion(), vec![t, ry, rx, rz, sc]))
        }
        Rotation::Quaternion(q) => {
            let q = q
                .check_finite()
                .and_then(Quaternion::try_normalize)
                .map_err(|e| SceneError::invalid("ship.rotation.quaternion", e))?;
            let r = MatrixInfo::new(
                "world_rotation",
                "R(q)",
                "Rotation",
                format!("R({q:.4})"),
                q.to_mat4(),
            );
            Ok((q, vec![t, r, sc]))
        }
    }
}

fn view_matrices(view: &View) -> Result<Vec<MatrixInfo>, SceneError> {
    match *view {
        View::LookInDirection {
            position,
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => {
            let c = check_vec("camera.view.look_in_direction.position", position)?;
            let a = check_num("camera.view.look_in_direction.yaw_deg", yaw_deg)?;
            let b = check_num("camera.view.look_in_direction.pitch_deg", pitch_deg)?;
            let r = check_num("camera.view.look_in_direction.roll_deg", roll_deg)?;
            let f = look_in_direction(c, a.to_radians(), b.to_radians(), r.to_radians())
                .map_err(|e| SceneError::invalid("camera.view.look_in_direction", e))?;
            Ok(vec![
                MatrixInfo::new(
                    "view_roll",
                    "Rz",
                    "Roll⁻¹",
                    format!("Rz(−ρ) = Rz({})", deg(-r)),
                    f.roll,
                ),
                MatrixInfo::new(
                    "view_pitch",
                    "Rx",
                    "Pitch⁻¹",
                    format!("Rx(−β) = Rx({})", deg(-b)),
                    f.pitch,
                ),
                MatrixInfo::new(
                    "view_yaw",
                    "Ry",
                    "Yaw⁻¹",
                    format!("Ry(−α) = Ry({})", deg(-a)),
                    f.yaw,
                ),
                MatrixInfo::new(
                    "view_translation",
                    "T",
                    "Translation⁻¹",
                    format!("T(−c) = T({})", vec_text((-c).to_array())),
                    f.translation,
                ),
            ])
        }
        View::LookAt { eye, target, up } => {
            let e = check_vec("camera.view.look_at.eye", eye)?;
            let t = check_vec("camera.view.look_at.target", target)?;
            let u = check_vec("camera.view.look_at.up", up)?;
            let f = look_at(e, t, u).map_err(|err| {
                let field = match err {
                    MathError::EyeEqualsTarget => "camera.view.look_at.target",
                    _ => "camera.view.look_at.up",
                };
                SceneError::invalid(field, err)
            })?;
            Ok(vec![
                MatrixInfo::new(
                    "view_rotation",
                    "R_c",
                    "Camera axes (rows u, v, w)",
                    format!(
                        "rows u = ({}), v = ({}), w = ({})",
                        vec_text(f.u.to_array()),
                        vec_text(f.v.to_array()),
                        vec_text(f.w.to_array())
                    ),
                    f.rotation,
                ),
                MatrixInfo::new(
                    "view_translation",
                    "T",
                    "Translation⁻¹",
                    format!("T(−c) = T({})", vec_text((-e).to_array())),
                    f.translation,
                ),
            ])
        }
    }
}

fn projection_matrix(p: &Projection, depth: DepthRange) -> Result<MatrixInfo, SceneError> {
    // One match gives each variant's matrix, labels and leading formula term.
    let (kind, symbol, name, result, lead, aspect, near, far) = match *p {
        Projection::Perspective {
            fov_y_deg,
            aspect,
            near,
            far,
        } => (
            "perspective",
            "M_P-Persp",
            "Perspective projection",
            perspective(fov_y_deg.to_radians(), aspect, near, far, depth),
            format!("fovy = {}", deg(fov_y_deg)),
            aspect,
            near,
            far,
        ),
        Projection::Parallel {
            half_height,
            aspect,
            near,
            far,
        } => (
            "parallel",
            "M_P-Ort",
            "Parallel projection",
            parallel(half_height, aspect, near, far, depth),
            format!("h = {}", fmt_num(half_height)),
            aspect,
            near,
            far,
        ),
    };
    let m = result.map_err(|e| {
        let param = match &e {
            MathError::FovOutOfRange { .. } => Some("fov_y_deg"),
            MathError::HalfHeightNotPositive { .. } => Some("half_height"),
            MathError::AspectNotPositive { .. } => Some("aspect"),
            MathError::NearNotPositive { .. } | MathError::NearNotLessThanFar { .. } => {
                Some("near")
            }
            MathError::NonFinite { what, .. } => Some(match *what {
                "fov" => "fov_y_deg",
                "half height" => "half_height",
                "aspect" => "aspect",
                "near" => "near",
                _ => "far",
            }),
            _ => None,
        };
        let field = match param {
            Some(param) => format!("camera.projection.{kind}.{param}"),
            None => format!("camera.projection.{kind}"),
        };
        SceneError::invalid(field, e)
    })?;
    let formula = format!(
        "{kind}({lead}, a = {}, n = {}, f = {}), {}",
        fmt_num(aspect),
        fmt_num(near),
        fmt_num(far),
        depth.label()
    );
    Ok(MatrixInfo::new("clip_from_view", symbol, name, formula, m))
}

fn validate_model(scene: &Scene) -> Result<Vec<[usize; 2]>, SceneError> {
    let vs = &scene.model.vertices;
    if vs.is_empty() {
        return Err(SceneError::NoVertices);
    }
    for (i, v) in vs.iter().enumerate() {
        if v.name.trim().is_empty() {
            return Err(SceneError::EmptyVertexName { index: i });
        }
        if vs[..i].iter().any(|w| w.name == v.name) {
            return Err(SceneError::DuplicateVertexName {
                index: i,
                name: v.name.clone(),
            });
        }
        check_vec(&format!("model.vertices[{i}].position"), v.position)?;
    }
    let find = |edge: usize, name: &str| {
        vs.iter()
            .position(|v| v.name == name)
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

/// Step IV: the perspective divide (x_C, y_C, z_C) / w_C.
///
/// # Errors
/// [`MathError::NonPositiveW`] when w_C ≤ 0: the vertex is behind the camera (or on its plane)
/// and has no normalized coordinates.
pub fn perspective_divide(clip: DVec4) -> Result<DVec3, MathError> {
    if clip.w.is_nan() || clip.w <= 0.0 {
        return Err(MathError::NonPositiveW { w: clip.w });
    }
    Ok(clip.truncate() / clip.w)
}

/// Step V: normalized x_n, y_n to pixel coordinates on an S_w × S_h screen.
///
/// x_s = (S_w − 1)/2 · (1 + x_n); y_s = (S_h − 1)/2 · (1 − y_n) for [`PixelY::Down`] (the
/// formula), (1 + y_n) for [`PixelY::Up`] (the slide's table). Pixel centres sit on integers,
/// x_n = −1 on column 0 and x_n = +1 on column S_w − 1.
#[must_use]
pub fn pixel_from_ndc(ndc: DVec3, width: u32, height: u32, y: PixelY) -> DVec2 {
    let hw = (f64::from(width) - 1.0) / 2.0;
    let hh = (f64::from(height) - 1.0) / 2.0;
    let ys = match y {
        PixelY::Down => hh * (1.0 - ndc.y),
        PixelY::Up => hh * (1.0 + ndc.y),
    };
    DVec2::new(hw * (1.0 + ndc.x), ys)
}

/// The planes of the view volume a clip-space point lies outside of.
#[must_use]
pub fn outside_planes(clip: DVec4, depth: DepthRange) -> Vec<Plane> {
    let w = clip.w;
    let near_bound = match depth {
        DepthRange::NegativeOneToOne => -w,
        DepthRange::ZeroToOne => 0.0,
    };
    let mut out = Vec::new();
    let tests = [
        (clip.x < -w, Plane::Left),
        (clip.x > w, Plane::Right),
        (clip.y < -w, Plane::Bottom),
        (clip.y > w, Plane::Top),
        (clip.z < near_bound, Plane::Near),
        (clip.z > w, Plane::Far),
    ];
    for (hit, plane) in tests {
        if hit {
            out.push(plane);
        }
    }
    out
}

fn stages(scene: &Scene) -> Vec<Stage> {
    let depth = scene.camera.depth;
    let persp = matches!(scene.camera.projection, Projection::Perspective { .. });
    vec![
        Stage {
            key: "object",
            step: "Model",
            name: "Local coordinates",
            formula: "p_M = (x, y, z)",
            convention: "model space, right-handed, the ship modelled along −z".into(),
        },
        Stage {
            key: "local",
            step: "Step I.a",
            name: "Homogeneous local coordinates",
            formula: "p_L = (x, y, z, 1)",
            convention: "a fourth component equal to one".into(),
        },
        Stage {
            key: "world",
            step: "Step I.b",
            name: "World space",
            formula: "p_W = M_W × p_L",
            convention: "column vectors, M_W = T · R · S".into(),
        },
        Stage {
            key: "view",
            step: "Step II",
            name: "Camera space",
            formula: "p_V = M_V × p_W",
            convention: "right-handed, camera at the origin looking down −z, y up".into(),
        },
        Stage {
            key: "clip",
            step: "Step III",
            name: "Clipping coordinates",
            formula: "p_C = M_P × p_V = M_WVP × p_L",
            convention: format!(
                "{}; inside when −w ≤ x, y ≤ w and {} ≤ z ≤ w",
                depth.label(),
                if depth == DepthRange::ZeroToOne {
                    "0"
                } else {
                    "−w"
                }
            ),
        },
        Stage {
            key: "ndc",
            step: "Step IV",
            name: "Normalized screen coordinates",
            formula: "(x_n, y_n, z_n) = (x_C / w_C, y_C / w_C, z_C / w_C)",
            convention: if persp {
                format!("needs w_C > 0; x, y ∈ [−1, 1], {}", depth.label())
            } else {
                format!("w_C = 1 for a parallel projection; {}", depth.label())
            },
        },
        Stage {
            key: "pixel",
            step: "Step V",
            name: "Pixel coordinates (y down)",
            formula: "(x_s, y_s) = ((S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 − y_n))",
            convention:
                "as the slide's formula states: origin at the top-left pixel centre, y down".into(),
        },
        Stage {
            key: "pixel_y_up",
            step: "Step V (table)",
            name: "Pixel coordinates (y up)",
            formula: "(x_s, y_s) = ((S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 + y_n))",
            convention: "as the slide's pixel table has it: origin at the bottom-left, y up".into(),
        },
    ]
}

/// Traces a scene through the whole pipeline.
///
/// A vertex behind the camera is not an error of the scene: its `ndc` holds
/// [`MathError::NonPositiveW`] and its flags say why.
///
/// # Errors
/// A [`SceneError`] naming the field when the scene is degenerate: a bad projection, look-at
/// with up parallel to the view direction, a zero quaternion, NaN or infinite numbers, a screen
/// smaller than 2 × 2, unknown edge vertices.
pub fn trace(scene: &Scene) -> Result<Trace, SceneError> {
    let screen = scene.screen;
    if screen.width < 2 || screen.height < 2 {
        return Err(SceneError::invalid(
            "screen",
            MathError::ScreenTooSmall {
                width: screen.width,
                height: screen.height,
            },
        ));
    }
    let edges = validate_model(scene)?;
    let (orientation, world_factors) = world_matrices(scene)?;
    let world_refs: Vec<&MatrixInfo> = world_factors.iter().collect();
    let world = MatrixInfo::product("world_from_object", "M_W", "World matrix", &world_refs);
    let view_factors = view_matrices(&scene.camera.view)?;
    let view_refs: Vec<&MatrixInfo> = view_factors.iter().collect();
    let view = MatrixInfo::product("view_from_world", "M_V", "View matrix", &view_refs);
    let depth = scene.camera.depth;
    let proj = projection_matrix(&scene.camera.projection, depth)?;
    let clip_from_world = MatrixInfo::product(
        "clip_from_world",
        "M_VP",
        "View-projection",
        &[&proj, &view],
    );
    let wvp = MatrixInfo::product(
        "clip_from_object",
        "M_WVP",
        "World-View-Projection",
        &[&proj, &view, &world],
    );
    let conversion = MatrixInfo::new(
        "gpu_clip_from_clip",
        "C_wgpu",
        "Depth conversion for wgpu",
        match depth {
            DepthRange::NegativeOneToOne => {
                "z' = (z + w)/2: from z ∈ [−1, 1] to wgpu's z ∈ [0, 1]".into()
            }
            DepthRange::ZeroToOne => "identity: M_P already gives wgpu's z ∈ [0, 1]".into(),
        },
        zero_to_one_from(depth),
    );
    let gpu = GpuStep {
        clip_from_object: conversion.matrix * wvp.matrix,
        conversion,
    };
    let vertices = scene
        .model
        .vertices
        .iter()
        .map(|v| {
            let object = DVec3::from_array(v.position);
            let local = object.extend(1.0);
            let world_p = world.matrix * local;
            let view_p = view.matrix * world_p;
            let clip = proj.matrix * view_p;
            let ndc = perspective_divide(clip);
            let pixel = |y| {
                ndc.as_ref()
                    .ok()
                    .map(|n| pixel_from_ndc(*n, screen.width, screen.height, y))
            };
            let outside = outside_planes(clip, depth);
            VertexTrace {
                name: v.name.clone(),
                object,
                local,
                world: world_p,
                view: view_p,
                clip,
                pixel: pixel(PixelY::Down),
                pixel_y_up: pixel(PixelY::Up),
                inside: outside.is_empty() && ndc.is_ok(),
                behind_camera: view_p.z > 0.0 || clip.w.is_nan() || clip.w <= 0.0,
                outside,
                ndc,
            }
        })
        .collect();
    Ok(Trace {
        scene: scene.clone(),
        orientation,
        matrices: Matrices {
            world_factors,
            world_from_object: world,
            view_factors,
            view_from_world: view,
            clip_from_view: proj,
            clip_from_world,
            clip_from_object: wvp,
        },
        gpu,
        stages: stages(scene),
        vertices,
        edges,
        screen,
        depth,
    })
}

fn matrix_json(m: &MatrixInfo) -> Value {
    json!({
        "symbol": m.symbol,
        "name": m.name,
        "formula": m.formula,
        "rows": m.rows(),
        "factors": m.factors,
    })
}

impl Trace {
    /// The vertex with this name.
    #[must_use]
    pub fn vertex(&self, name: &str) -> Option<&VertexTrace> {
        self.vertices.iter().find(|v| v.name == name)
    }

    /// Edge labels such as "AB", in the model's order.
    #[must_use]
    pub fn edge_names(&self) -> Vec<String> {
        self.edges
            .iter()
            .map(|[a, b]| format!("{}{}", self.vertices[*a].name, self.vertices[*b].name))
            .collect()
    }

    /// The trace as the documented JSON value (see README, "JSON export").
    #[must_use]
    pub fn to_json_value(&self) -> Value {
        let mut matrices = serde_json::Map::new();
        for m in self.matrices.all() {
            matrices.insert(m.key.to_string(), matrix_json(m));
        }
        matrices.insert(
            self.gpu.conversion.key.to_string(),
            matrix_json(&self.gpu.conversion),
        );
        matrices.insert(
            "gpu_clip_from_object".into(),
            json!({
                "symbol": "C_wgpu · M_WVP",
                "name": "Matrix fed to wgpu",
                "formula": "C_wgpu · M_WVP",
                "rows": rows(self.gpu.clip_from_object),
                "factors": ["gpu_clip_from_clip", "clip_from_object"],
            }),
        );
        let vertices: Vec<Value> = self
            .vertices
            .iter()
            .map(|v| {
                json!({
                    "name": v.name,
                    "object": v.object.to_array(),
                    "local": v.local.to_array(),
                    "world": v.world.to_array(),
                    "view": v.view.to_array(),
                    "clip": v.clip.to_array(),
                    "ndc": v.ndc.as_ref().ok().map(|n| n.to_array()),
                    "pixel": v.pixel.map(|p| p.to_array()),
                    "pixel_y_up": v.pixel_y_up.map(|p| p.to_array()),
                    "pixel_rounded": v.pixel_rounded(PixelY::Down),
                    "pixel_y_up_rounded": v.pixel_rounded(PixelY::Up),
                    "inside": v.inside,
                    "outside": v.outside.iter().map(|p| p.name()).collect::<Vec<_>>(),
                    "behind_camera": v.behind_camera,
                    "error": v.ndc.as_ref().err().map(ToString::to_string),
                })
            })
            .collect();
        json!({
            "conventions": {
                "vectors": "column vectors, p' = M · p; rows listed top to bottom, translation in the last column",
                "handedness": "right-handed; the camera looks down −z with y up",
                "depth": self.depth,
                "angles": "degrees in the scene, radians in the maths",
                "pixel": "pixel: Step V formula, origin at the top-left pixel centre, y down; pixel_y_up: the slide's table, y up",
            },
            "scene": self.scene,
            "orientation": self.orientation,
            "matrices": Value::Object(matrices),
            "stages": self.stages,
            "vertices": vertices,
            "edges": self.edges.iter().map(|[a, b]| [self.vertices[*a].name.clone(), self.vertices[*b].name.clone()]).collect::<Vec<_>>(),
            "screen": { "width": self.screen.width, "height": self.screen.height, "pixel_y": self.screen.pixel_y },
        })
    }

    /// The trace as pretty-printed JSON text.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_json_value()).unwrap_or_else(|_| "{}".into())
    }
}
