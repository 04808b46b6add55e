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

use std::collections::HashMap;

use glam::{DMat4, DVec2, DVec3, DVec4};
use serde::Serialize;
use serde_json::{Value, json};

use crate::camera::{look_at, look_in_direction};
use crate::error::{InputValue, MathError, SceneError, finite};
use crate::euler::EulerAngles;
use crate::projection::{DepthRange, parallel, perspective, zero_to_one_from};
use crate::quaternion::Quaternion;
use crate::scene::{Model, NamedVertex, PixelY, Projection, Rotation, Scene, Screen, View};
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
        labels: bool,
    ) -> Self {
        let matrix = factors
            .iter()
            .fold(DMat4::IDENTITY, |acc, f| acc * f.matrix);
        let formula = text(labels, || {
            factors
                .iter()
                .map(|f| f.symbol)
                .collect::<Vec<_>>()
                .join(" · ")
        });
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
    /// All six, in the order of the tests.
    pub const ALL: [Self; 6] = [
        Self::Left,
        Self::Right,
        Self::Bottom,
        Self::Top,
        Self::Near,
        Self::Far,
    ];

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

    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// A set of [`Plane`]s in one byte: what a vertex is outside of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Planes(u8);

impl Planes {
    /// No plane.
    pub const NONE: Self = Self(0);

    /// Whether `plane` is in the set.
    #[must_use]
    pub fn contains(self, plane: Plane) -> bool {
        self.0 & plane.bit() != 0
    }

    /// The set with `plane` added.
    #[must_use]
    pub fn with(self, plane: Plane) -> Self {
        Self(self.0 | plane.bit())
    }

    /// Whether the set is empty.
    #[must_use]
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// How many planes are in the set.
    #[must_use]
    pub fn len(self) -> usize {
        self.0.count_ones() as usize
    }

    /// The planes in the set, in [`Plane::ALL`] order.
    pub fn iter(self) -> impl Iterator<Item = Plane> {
        Plane::ALL.into_iter().filter(move |p| self.contains(*p))
    }
}

impl FromIterator<Plane> for Planes {
    fn from_iter<I: IntoIterator<Item = Plane>>(iter: I) -> Self {
        iter.into_iter().fold(Self::NONE, Self::with)
    }
}

impl Serialize for Planes {
    /// As the list of plane names, e.g. `["left", "far"]`.
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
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

/// What [`trace`] keeps of each vertex, in 16 bytes: its pixel in the screen's convention
/// (`scene.screen.pixel_y`), which is what drawing a big model needs. Every other stage and the
/// flags (inside, outside which planes, behind the camera) are computed on demand, for the
/// vertices shown, by [`Trace::vertex_at`], from the same matrices and with the same
/// arithmetic, so the numbers agree to the bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProjectedVertex {
    /// Step V, or NaN where there is none (w ≤ 0, or an NDC or pixel coordinate beyond f64).
    pixel: DVec2,
}

impl ProjectedVertex {
    /// Step V in the screen's convention; `None` without normalized coordinates (w ≤ 0, or w
    /// so small that x/w, y/w or z/w overflows) or where the pixel itself would be beyond f64.
    #[must_use]
    pub fn pixel(&self) -> Option<DVec2> {
        self.pixel.is_finite().then_some(self.pixel)
    }

    /// The closest integer pixel, where the pixel exists and its rounded value fits an `i64`.
    #[must_use]
    pub fn pixel_rounded(&self) -> Option<[i64; 2]> {
        self.pixel().and_then(round_pixel)
    }
}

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

/// The closest integers, where they fit an `i64`.
fn round_pixel(p: DVec2) -> Option<[i64; 2]> {
    // 2⁶³: every rounded value in [−2⁶³, 2⁶³) converts exactly.
    const LIMIT: f64 = 9_223_372_036_854_775_808.0;
    let r = p.round();
    let fits = |v: f64| (-LIMIT..LIMIT).contains(&v);
    (fits(r.x) && fits(r.y)).then_some([r.x as i64, r.y as i64])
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

fn deg(v: f64) -> String {
    format!("{}°", fmt_num(v))
}

/// Formats a number for formulas: up to 4 decimals, trailing zeros dropped, − for minus; from
/// 1e9 on, a mantissa with up to 4 decimals and an exponent (`1e308`, `1.2346e9`), where fixed
/// notation would spell out every digit.
#[must_use]
pub fn fmt_num(v: f64) -> String {
    fn trim(s: &str) -> &str {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            s
        }
    }
    let s = if v.is_finite() && v.abs() >= 1e9 {
        let e = format!("{v:.4e}");
        match e.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa)),
            None => e,
        }
    } else {
        trim(&format!("{v:.4}")).to_string()
    };
    let s = if s == "-0" { "0".to_string() } else { s };
    s.replace('-', "−")
}

/// The text `f` builds, or nothing when no labels are wanted (the overflow search rebuilds the
/// matrices many times and reads only their numbers).
fn text(labels: bool, f: impl FnOnce() -> String) -> String {
    if labels { f() } else { String::new() }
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

fn world_matrices(
    scene: &Scene,
    labels: bool,
) -> Result<(Quaternion, Vec<MatrixInfo>), SceneError> {
    let pose = &scene.ship;
    let p = check_vec("ship.position", pose.position)?;
    let s = check_vec("ship.scale", pose.scale)?;
    let t = MatrixInfo::new(
        "world_translation",
        "T",
        "Translation",
        text(labels, || format!("T({})", vec_text(pose.position))),
        translation(p),
    );
    let sc = MatrixInfo::new(
        "world_scale",
        "S",
        "Scaling",
        text(labels, || format!("S({})", vec_text(pose.scale))),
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
                text(labels, || format!("Ry({})", deg(y))),
                rotation_y(angles.yaw),
            );
            let rx = MatrixInfo::new(
                "world_pitch",
                "Rx",
                "Pitch",
                text(labels, || format!("Rx({})", deg(x))),
                rotation_x(angles.pitch),
            );
            let rz = MatrixInfo::new(
                "world_roll",
                "Rz",
                "Roll",
                text(labels, || format!("Rz({})", deg(z))),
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
                text(labels, || format!("R({q:.4})")),
                q.to_mat4(),
            );
            Ok((q, vec![t, r, sc]))
        }
    }
}

fn view_matrices(view: &View, labels: bool) -> Result<Vec<MatrixInfo>, Failure> {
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
            let f = look_in_direction(c, a.to_radians(), b.to_radians(), r.to_radians()).map_err(
                |e| match e {
                    MathError::Overflow { .. } => Failure::Overflow(Step::ViewMatrix),
                    e => SceneError::invalid("camera.view.look_in_direction", e).into(),
                },
            )?;
            Ok(vec![
                MatrixInfo::new(
                    "view_roll",
                    "Rz",
                    "Roll⁻¹",
                    text(labels, || format!("Rz(−ρ) = Rz({})", deg(-r))),
                    f.roll,
                ),
                MatrixInfo::new(
                    "view_pitch",
                    "Rx",
                    "Pitch⁻¹",
                    text(labels, || format!("Rx(−β) = Rx({})", deg(-b))),
                    f.pitch,
                ),
                MatrixInfo::new(
                    "view_yaw",
                    "Ry",
                    "Yaw⁻¹",
                    text(labels, || format!("Ry(−α) = Ry({})", deg(-a))),
                    f.yaw,
                ),
                MatrixInfo::new(
                    "view_translation",
                    "T",
                    "Translation⁻¹",
                    text(labels, || {
                        format!("T(−c) = T({})", vec_text((-c).to_array()))
                    }),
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
                    MathError::Overflow { .. } => return Failure::Overflow(Step::ViewMatrix),
                    MathError::EyeEqualsTarget => "camera.view.look_at.target",
                    _ => "camera.view.look_at.up",
                };
                SceneError::invalid(field, err).into()
            })?;
            Ok(vec![
                MatrixInfo::new(
                    "view_rotation",
                    "R_c",
                    "Camera axes (rows u, v, w)",
                    text(labels, || {
                        format!(
                            "rows u = ({}), v = ({}), w = ({})",
                            vec_text(f.u.to_array()),
                            vec_text(f.v.to_array()),
                            vec_text(f.w.to_array())
                        )
                    }),
                    f.rotation,
                ),
                MatrixInfo::new(
                    "view_translation",
                    "T",
                    "Translation⁻¹",
                    text(labels, || {
                        format!("T(−c) = T({})", vec_text((-e).to_array()))
                    }),
                    f.translation,
                ),
            ])
        }
    }
}

fn projection_matrix(
    p: &Projection,
    depth: DepthRange,
    labels: bool,
) -> Result<MatrixInfo, Failure> {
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
            text(labels, || format!("fovy = {}", deg(fov_y_deg))),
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
            text(labels, || format!("h = {}", fmt_num(half_height))),
            aspect,
            near,
            far,
        ),
    };
    let m = result.map_err(|e| {
        if let MathError::Overflow { .. } = e {
            return Failure::Overflow(Step::Projection);
        }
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
        SceneError::invalid(field, e).into()
    })?;
    let formula = text(labels, || {
        format!(
            "{kind}({lead}, a = {}, n = {}, f = {}), {}",
            fmt_num(aspect),
            fmt_num(near),
            fmt_num(far),
            depth.label()
        )
    });
    Ok(MatrixInfo::new("clip_from_view", symbol, name, formula, m))
}

/// Checks the model and returns its edges as indices.
///
/// Linear in the model's size: names are looked up in a map, and a field path is formatted
/// only for the vertex at fault.
fn validate_model(scene: &Scene) -> Result<Vec<[usize; 2]>, SceneError> {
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

/// Step IV: the perspective divide (x_C, y_C, z_C) / w_C.
///
/// # Errors
/// [`MathError::NonFinite`] for a NaN or infinite coordinate (a NaN w is not "behind the
/// camera": it is no number at all), [`MathError::NonPositiveW`] when w_C ≤ 0 (the vertex is
/// behind the camera or on its plane), [`MathError::NdcOverflow`] when w_C > 0 is so small
/// that a quotient overflows (x_C = 1, w_C = 1e-310).
pub fn perspective_divide(clip: DVec4) -> Result<DVec3, MathError> {
    for v in clip.to_array() {
        finite("clip coordinate", v)?;
    }
    divide(clip)
}

/// The divide for a finite clip point.
#[inline]
fn divide(clip: DVec4) -> Result<DVec3, MathError> {
    if clip.w <= 0.0 {
        return Err(MathError::NonPositiveW { w: clip.w });
    }
    let n = clip.truncate() / clip.w;
    if n.is_finite() {
        Ok(n)
    } else {
        Err(MathError::NdcOverflow { w: clip.w })
    }
}

/// (S_w − 1)/2 and (S_h − 1)/2.
fn half_screen(width: u32, height: u32) -> (f64, f64) {
    (
        (f64::from(width) - 1.0) / 2.0,
        (f64::from(height) - 1.0) / 2.0,
    )
}

#[inline(always)]
fn step_v(ndc: DVec3, hw: f64, hh: f64, y_sign: f64) -> DVec2 {
    // 1 + (−1 · y_n) is 1 − y_n to the bit; a sign instead of a branch keeps the per-vertex
    // loop straight.
    DVec2::new(hw * (1.0 + ndc.x), hh * (1.0 + y_sign * ndc.y))
}

/// −1 for y down (1 − y_n), +1 for y up (1 + y_n).
fn y_sign(y: PixelY) -> f64 {
    match y {
        PixelY::Down => -1.0,
        PixelY::Up => 1.0,
    }
}

/// Step V: normalized x_n, y_n to pixel coordinates on an S_w × S_h screen.
///
/// x_s = (S_w − 1)/2 · (1 + x_n); y_s = (S_h − 1)/2 · (1 − y_n) for [`PixelY::Down`] (the
/// formula), (1 + y_n) for [`PixelY::Up`] (the slide's table). Pixel centres sit on integers,
/// x_n = −1 on column 0 and x_n = +1 on column S_w − 1. The formula as it stands: for |x_n|
/// beyond about 1.8e308 / (S_w − 1) the result is ±∞, which [`trace`] reports as no pixel.
#[must_use]
pub fn pixel_from_ndc(ndc: DVec3, width: u32, height: u32, y: PixelY) -> DVec2 {
    let (hw, hh) = half_screen(width, height);
    step_v(ndc, hw, hh, y_sign(y))
}

/// The planes of the view volume a clip-space point lies outside of.
///
/// Each test is written as the negation of "inside", so a NaN coordinate, which passes no
/// comparison, is outside every plane it takes part in and never inside.
#[must_use]
pub fn outside_planes(clip: DVec4, depth: DepthRange) -> Planes {
    let w = clip.w;
    let near_bound = match depth {
        DepthRange::NegativeOneToOne => -w,
        DepthRange::ZeroToOne => 0.0,
    };
    // `passes(a, b)` is a ≤ b, false for NaN; a plane's bit is set when its test does not pass.
    let passes = |a: f64, b: f64| a <= b;
    let bit = |pass: bool, plane: Plane| if pass { 0 } else { plane.bit() };
    Planes(
        bit(passes(-w, clip.x), Plane::Left)
            | bit(passes(clip.x, w), Plane::Right)
            | bit(passes(-w, clip.y), Plane::Bottom)
            | bit(passes(clip.y, w), Plane::Top)
            | bit(passes(near_bound, clip.z), Plane::Near)
            | bit(passes(clip.z, w), Plane::Far),
    )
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

/// The steps that can overflow, in the order they are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Step {
    WorldMatrix,
    ViewMatrix,
    Projection,
    ViewProjection,
    ViewWorld,
    Wvp,
    Gpu,
    World,
    View,
    Clip,
}

impl Step {
    fn name(self) -> &'static str {
        match self {
            Self::WorldMatrix => "M_W",
            Self::ViewMatrix => "M_V",
            Self::Projection => "M_P",
            Self::ViewProjection => "M_P · M_V",
            Self::ViewWorld => "M_V · M_W",
            Self::Wvp => "M_WVP",
            Self::Gpu => "C_wgpu · M_WVP",
            Self::World => "p_W = M_W × p_L",
            Self::View => "p_V = M_V × p_W",
            Self::Clip => "p_C = M_WVP × p_L",
        }
    }
}

/// Why the matrices could not be built: a rejected field, or a product beyond f64.
enum Failure {
    Scene(SceneError),
    Overflow(Step),
}

impl From<SceneError> for Failure {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}

fn finite_matrix(m: MatrixInfo, step: Step) -> Result<MatrixInfo, Failure> {
    if m.matrix.is_finite() {
        Ok(m)
    } else {
        Err(Failure::Overflow(step))
    }
}

/// Every matrix of a scene, without its model.
struct Built {
    orientation: Quaternion,
    world_factors: Vec<MatrixInfo>,
    world: MatrixInfo,
    view_factors: Vec<MatrixInfo>,
    view: MatrixInfo,
    proj: MatrixInfo,
    clip_from_world: MatrixInfo,
    wvp: MatrixInfo,
    view_from_object: DMat4,
    gpu: GpuStep,
}

impl Built {
    fn projector(&self, scene: &Scene) -> Projector {
        Projector::new(
            self.world.matrix,
            self.view_from_object,
            self.wvp.matrix,
            scene,
        )
    }
}

fn build(scene: &Scene, labels: bool) -> Result<Built, Failure> {
    let (orientation, world_factors) = world_matrices(scene, labels)?;
    let world_refs: Vec<&MatrixInfo> = world_factors.iter().collect();
    let world = finite_matrix(
        MatrixInfo::product(
            "world_from_object",
            "M_W",
            "World matrix",
            &world_refs,
            labels,
        ),
        Step::WorldMatrix,
    )?;
    let view_factors = view_matrices(&scene.camera.view, labels)?;
    let view_refs: Vec<&MatrixInfo> = view_factors.iter().collect();
    let view = finite_matrix(
        MatrixInfo::product("view_from_world", "M_V", "View matrix", &view_refs, labels),
        Step::ViewMatrix,
    )?;
    let depth = scene.camera.depth;
    let proj = projection_matrix(&scene.camera.projection, depth, labels)?;
    let clip_from_world = finite_matrix(
        MatrixInfo::product(
            "clip_from_world",
            "M_VP",
            "View-projection",
            &[&proj, &view],
            labels,
        ),
        Step::ViewProjection,
    )?;
    let view_from_object = view.matrix * world.matrix;
    if !view_from_object.is_finite() {
        return Err(Failure::Overflow(Step::ViewWorld));
    }
    let wvp = finite_matrix(
        MatrixInfo::product(
            "clip_from_object",
            "M_WVP",
            "World-View-Projection",
            &[&proj, &view, &world],
            labels,
        ),
        Step::Wvp,
    )?;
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
    let gpu_matrix = conversion.matrix * wvp.matrix;
    if !gpu_matrix.is_finite() {
        return Err(Failure::Overflow(Step::Gpu));
    }
    Ok(Built {
        orientation,
        world_factors,
        world,
        view_factors,
        view,
        proj,
        clip_from_world,
        wvp,
        view_from_object,
        gpu: GpuStep {
            conversion,
            clip_from_object: gpu_matrix,
        },
    })
}

/// The per-vertex part of [`trace`]: what a big model costs per vertex.
struct Projector {
    world: DMat4,
    view_from_object: DMat4,
    wvp: DMat4,
    perspective: bool,
    hw: f64,
    hh: f64,
    y_sign: f64,
}

/// |z| ≤ w · Z_SAFE guarantees a finite z/w, with a margin of 16 for rounding.
const Z_SAFE: f64 = f64::MAX / 16.0;

/// The largest |coordinate| for which no partial sum of M · (x, y, z, 1) can leave f64: each
/// row's Σ|m|·limit + |translation| stays below a quarter of f64::MAX, which leaves room for the
/// rounding of the sums and of this bound.
fn coordinate_limit(m: &DMat4) -> f64 {
    let t = m.transpose();
    [t.x_axis, t.y_axis, t.z_axis, t.w_axis]
        .iter()
        .map(|row| (f64::MAX / 4.0 - row.w.abs()) / (row.x.abs() + row.y.abs() + row.z.abs()))
        .fold(f64::INFINITY, f64::min)
}

impl Projector {
    fn new(world: DMat4, view_from_object: DMat4, wvp: DMat4, scene: &Scene) -> Self {
        let (hw, hh) = half_screen(scene.screen.width, scene.screen.height);
        Self {
            world,
            view_from_object,
            wvp,
            perspective: matches!(scene.camera.projection, Projection::Perspective { .. }),
            hw,
            hh,
            y_sign: y_sign(scene.screen.pixel_y),
        }
    }

    /// Behind the camera or on its plane, from p_L and p_C. For a perspective w_C = −z_V to the
    /// bit (M_P's last row is (0, 0, −1, 0), so M_WVP's last row is −(M_V · M_W)'s third row,
    /// and both dot products round alike), so w_C ≤ 0 is z_V ≥ 0; a parallel projection has
    /// w_C = 1 and needs z_V > 0.
    fn behind(&self, local: DVec4, clip: DVec4) -> bool {
        if self.perspective {
            clip.w <= 0.0
        } else {
            (self.view_from_object * local).z > 0.0
        }
    }

    /// Steps IV and V of a finite clip point: the per-vertex cost of a big model. The result is
    /// the pixel [`perspective_divide`] and [`pixel_from_ndc`] give, or NaN where they give none.
    #[inline(always)]
    fn pixel(&self, clip: DVec4) -> ProjectedVertex {
        let w = clip.w;
        let none = if w > 0.0 { 0.0 } else { f64::NAN };
        let p = step_v(
            DVec3::new(clip.x / w, clip.y / w, 0.0),
            self.hw,
            self.hh,
            self.y_sign,
        );
        // NaN where there is no pixel; adding +0 changes nothing, as no pixel coordinate is −0
        // (1 ± n is never −0). x_s and y_s are not finite when x_n or y_n is not, or when the
        // pixel itself overflows.
        ProjectedVertex {
            pixel: DVec2::new(p.x + none, p.y + none),
        }
    }

    /// Whether z/w might not be finite. Step V needs x_n and y_n only, but z_n must exist:
    /// |z| ≤ w · f64::MAX/16 makes |z/w| ≤ f64::MAX/16 with room for rounding, so only a vertex
    /// all but on the camera's plane needs the divide.
    fn z_suspect(clip: DVec4) -> bool {
        (clip.w > 0.0) & (clip.z.abs() > clip.w * Z_SAFE)
    }

    /// [`Projector::pixel`], with the exact z/w test.
    fn pixel_exact(&self, clip: DVec4) -> ProjectedVertex {
        if Self::z_suspect(clip) && !(clip.z / clip.w).is_finite() {
            ProjectedVertex { pixel: DVec2::NAN }
        } else {
            self.pixel(clip)
        }
    }

    /// Projects every vertex.
    ///
    /// The loop computes x_C, y_C and w_C of M_WVP · p_L and the pixel, in straight-line code,
    /// and gathers two numbers that settle afterwards whether that was enough: the sum of every
    /// |coordinate|, which bounds each of them (NaN or ∞ for NaN or ∞ input, or for a sum beyond
    /// f64), and the smallest w_C > 0. While the sum stays within [`coordinate_limit`] of all
    /// three matrices, no p_W, p_V or p_C can overflow; and then z_C is bounded too, so z_C/w_C
    /// is finite for every vertex when that bound over the smallest w_C is. Otherwise the model
    /// goes through the exact path, which computes and checks p_W, p_V and p_C and z_C/w_C and
    /// returns the first failure.
    fn project(&self, vertices: &[NamedVertex]) -> Result<Vec<ProjectedVertex>, (usize, Step)> {
        let limit = coordinate_limit(&self.world)
            .min(coordinate_limit(&self.view_from_object))
            .min(coordinate_limit(&self.wvp));
        let local = |v: &NamedVertex| DVec4::new(v.position[0], v.position[1], v.position[2], 1.0);
        let (mut total, mut w_min) = (0.0_f64, f64::INFINITY);
        let fast: Vec<ProjectedVertex> = vertices
            .iter()
            .map(|v| {
                let [x, y, z] = v.position;
                total += x.abs() + y.abs() + z.abs();
                let clip = self.wvp * local(v);
                let w = if clip.w > 0.0 { clip.w } else { f64::INFINITY };
                w_min = if w < w_min { w } else { w_min };
                self.pixel(clip)
            })
            .collect();
        // |z_C| ≤ Σ|m_z|·total + |t_z| for every vertex.
        let z_row = self.wvp.row(2);
        let z_bound = (z_row.x.abs() + z_row.y.abs() + z_row.z.abs()) * total + z_row.w.abs();
        let within = total <= limit;
        if within && z_bound <= w_min * Z_SAFE {
            return Ok(fast);
        }
        vertices
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let l = local(v);
                if !within {
                    self.check(l).map_err(|step| (i, step))?;
                }
                Ok(self.pixel_exact(self.wvp * l))
            })
            .collect()
    }

    /// The first of p_W, p_V, p_C that is not finite, exactly.
    fn check(&self, local: DVec4) -> Result<(), Step> {
        if !(self.world * local).is_finite() {
            return Err(Step::World);
        }
        if !(self.view_from_object * local).is_finite() {
            return Err(Step::View);
        }
        if !(self.wvp * local).is_finite() {
            return Err(Step::Clip);
        }
        Ok(())
    }
}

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
            let local = DVec4::new(p[0], p[1], p[2], 1.0);
            Ok(built.projector(scene).check(local).err())
        }
    }
}

/// The error for an overflow at `step`, naming the inputs that drive it there.
///
/// An input is named when replacing it by an ordinary value (1, or 90° for the field of view,
/// far/2 for near and 2·near for far) lets the scene past `step`; when no single input does,
/// the most extreme are replaced one by one until it passes, and those are named. Only inputs
/// of extreme magnitude (beyond 2^±10) are candidates.
fn overflow_error(scene: &Scene, step: Step, vertex: Option<(&NamedVertex, String)>) -> SceneError {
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
    let built = match build(scene, true) {
        Ok(b) => b,
        Err(Failure::Scene(e)) => return Err(e),
        Err(Failure::Overflow(step)) => return Err(overflow_error(scene, step, None)),
    };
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
        orientation: built.orientation,
        matrices: Matrices {
            world_factors: built.world_factors,
            world_from_object: built.world,
            view_factors: built.view_factors,
            view_from_world: built.view,
            clip_from_view: built.proj,
            clip_from_world: built.clip_from_world,
            clip_from_object: built.wvp,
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
    /// Every stage of vertex `index`, computed now from the trace's matrices: p_W = M_W · p_L,
    /// p_V = (M_V · M_W) · p_L, p_C = M_WVP · p_L, then Steps IV and V and the flags, with the
    /// arithmetic [`trace`] used, so the pixel is the one in `projected`. `None` past the end of
    /// the model.
    #[must_use]
    pub fn vertex_at(&self, index: usize) -> Option<VertexTrace> {
        let v = self.scene.model.vertices.get(index)?;
        let object = DVec3::from_array(v.position);
        let local = object.extend(1.0);
        let clip = self.matrices.clip_from_object.matrix * local;
        let ndc = divide(clip);
        let pixel = |y| {
            ndc.as_ref()
                .ok()
                .map(|n| pixel_from_ndc(*n, self.screen.width, self.screen.height, y))
                .filter(|p| p.is_finite())
        };
        let behind_camera = self.projector().behind(local, clip);
        let mut outside = outside_planes(clip, self.depth);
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
            local,
            world: self.matrices.world_from_object.matrix * local,
            view: self.view_from_object * local,
            clip,
            pixel: pixel(PixelY::Down),
            pixel_y_up: pixel(PixelY::Up),
            // Inside the six planes with w > 0: then x/w, y/w ∈ [−1, 1] and z/w ∈ [near_z, 1].
            inside: outside.is_empty() && clip.w > 0.0,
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
            .vertices()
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
                    "outside": v.outside,
                    "behind_camera": v.behind_camera,
                    "error": v.error().map(|e| e.to_string()),
                })
            })
            .collect();
        let name = |i: usize| self.vertex_name(i).unwrap_or_default();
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
            "edges": self.edges.iter().map(|[a, b]| [name(*a), name(*b)]).collect::<Vec<_>>(),
            "screen": { "width": self.screen.width, "height": self.screen.height, "pixel_y": self.screen.pixel_y },
        })
    }

    /// The trace as pretty-printed JSON text.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_json_value()).unwrap_or_else(|_| "{}".into())
    }
}
