//! The trace's JSON export (see README, "JSON export"), as types that derive `Serialize`.
//!
//! The text is made through [`serde_json::Value`], whose objects keep their keys sorted (the
//! workspace does not enable `preserve_order`), so every object of the export lists its keys
//! alphabetically whatever the order of the fields below.

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use super::keys::MatrixKey;
use super::matrices::{MatrixInfo, rows};
use super::planes::Planes;
use super::stages::Stage;
use super::trace::{Trace, VertexTrace};
use crate::projection::DepthRange;
use crate::quaternion::Quaternion;
use crate::scene::{PixelY, Scene};

/// The whole export.
#[derive(Serialize)]
struct TraceJson<'a> {
    conventions: Conventions,
    scene: &'a Scene,
    orientation: Quaternion,
    matrices: BTreeMap<&'static str, MatrixJson<'a>>,
    stages: &'a [Stage],
    vertices: Vec<VertexJson>,
    edges: Vec<[&'a str; 2]>,
    screen: ScreenJson,
}

/// What the numbers mean.
#[derive(Serialize)]
struct Conventions {
    vectors: &'static str,
    handedness: &'static str,
    depth: DepthRange,
    angles: &'static str,
    pixel: &'static str,
}

/// One matrix, keyed by its [`MatrixKey`] in `matrices`.
#[derive(Serialize)]
struct MatrixJson<'a> {
    symbol: &'static str,
    name: &'static str,
    formula: &'a str,
    rows: [[f64; 4]; 4],
    factors: Vec<MatrixKey>,
}

impl<'a> MatrixJson<'a> {
    fn of(m: &'a MatrixInfo) -> Self {
        Self {
            symbol: m.symbol,
            name: m.name,
            formula: &m.formula,
            rows: m.rows(),
            factors: m.factors.clone(),
        }
    }
}

/// One vertex with every stage, keyed as `StageKey::as_str`, and its flags.
#[derive(Serialize)]
struct VertexJson {
    name: String,
    object: [f64; 3],
    local: [f64; 4],
    world: [f64; 4],
    view: [f64; 4],
    clip: [f64; 4],
    ndc: Option<[f64; 3]>,
    pixel: Option<[f64; 2]>,
    pixel_y_up: Option<[f64; 2]>,
    pixel_rounded: Option<[i64; 2]>,
    pixel_y_up_rounded: Option<[i64; 2]>,
    inside: bool,
    outside: Planes,
    behind_camera: bool,
    error: Option<String>,
}

impl VertexJson {
    fn of(v: VertexTrace) -> Self {
        Self {
            object: v.object.to_array(),
            local: v.local.to_array(),
            world: v.world.to_array(),
            view: v.view.to_array(),
            clip: v.clip.to_array(),
            ndc: v.ndc.as_ref().ok().map(|n| n.to_array()),
            pixel: v.pixel.map(|p| p.to_array()),
            pixel_y_up: v.pixel_y_up.map(|p| p.to_array()),
            pixel_rounded: v.pixel_rounded(PixelY::Down),
            pixel_y_up_rounded: v.pixel_rounded(PixelY::Up),
            inside: v.inside,
            outside: v.outside,
            behind_camera: v.behind_camera,
            error: v.error().map(|e| e.to_string()),
            name: v.name,
        }
    }
}

/// The screen.
#[derive(Serialize)]
struct ScreenJson {
    width: u32,
    height: u32,
    pixel_y: PixelY,
}

impl Trace {
    fn export(&self) -> TraceJson<'_> {
        let mut matrices: BTreeMap<&'static str, MatrixJson<'_>> = self
            .matrices
            .all()
            .into_iter()
            .chain(std::iter::once(&self.gpu.conversion))
            .map(|m| (m.key.as_str(), MatrixJson::of(m)))
            .collect();
        let gpu = MatrixKey::GpuClipFromObject;
        matrices.insert(
            gpu.as_str(),
            MatrixJson {
                symbol: gpu.symbol(),
                name: gpu.name(),
                formula: gpu.symbol(),
                rows: rows(self.gpu.clip_from_object),
                factors: vec![MatrixKey::GpuClipFromClip, MatrixKey::ClipFromObject],
            },
        );
        let name = |i: usize| self.vertex_name(i).unwrap_or_default();
        TraceJson {
            conventions: Conventions {
                vectors: "column vectors, p' = M · p; rows listed top to bottom, translation in the last column",
                handedness: "right-handed; the camera looks down −z with y up",
                depth: self.depth,
                angles: "degrees in the scene, radians in the maths",
                pixel: "pixel: Step V formula, origin at the top-left pixel centre, y down; pixel_y_up: the slide's table, y up",
            },
            scene: &self.scene,
            orientation: self.orientation,
            matrices,
            stages: &self.stages,
            vertices: self.vertices().into_iter().map(VertexJson::of).collect(),
            edges: self
                .edges
                .iter()
                .map(|[a, b]| [name(*a), name(*b)])
                .collect(),
            screen: ScreenJson {
                width: self.screen.width,
                height: self.screen.height,
                pixel_y: self.screen.pixel_y,
            },
        }
    }

    /// The trace as the documented JSON value (see README, "JSON export").
    #[must_use]
    pub fn to_json_value(&self) -> Value {
        // Plain structs of finite numbers and strings cannot fail to serialize; `Null` anyway
        // rather than panic.
        serde_json::to_value(self.export()).unwrap_or(Value::Null)
    }

    /// The trace as pretty-printed JSON text.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_json_value()).unwrap_or_else(|_| "{}".into())
    }
}
